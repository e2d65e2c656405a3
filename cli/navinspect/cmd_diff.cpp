/// @file cmd_diff.cpp
/// `navinspect diff A.nav B.nav [--json] [--svg FILE]`: which tiles were added, removed, changed
/// or left unchanged between two bakes (matched by x, z, layer; compared by content hash), with
/// polygon counts and walkable areas before and after. The JSON keys are a contract
/// (docs/format.md, "Looking inside: navinspect").

#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.h"
#include "diff_svg.h"
#include "nav_json.h"
#include "tile_diff.h"

namespace nav::cli {

namespace {

constexpr const char* kTool = "navinspect diff";

struct DiffOptions {
  std::string before;
  std::string after;
  bool json = false;
  std::string svgPath;
};

nlohmann::json coordinates(const TileDiffEntry& e) { return nlohmann::json::array({e.x, e.z, e.layer}); }

// Polygon count and walkable area of one side of an entry, or nulls when the tile is absent there.
void addSide(nlohmann::json& j, const char* suffix, const LoadedNav& nav, const std::optional<size_t>& index) {
  if (index) {
    j[std::string("polygons_") + suffix] = nav.tiles[*index].polys.size();
    j[std::string("walkable_area_m2_") + suffix] = walkableAreaXZ(nav.tiles[*index]);
  } else {
    j[std::string("polygons_") + suffix] = nullptr;
    j[std::string("walkable_area_m2_") + suffix] = nullptr;
  }
}

nlohmann::json diffToJson(const DiffOptions& options, const LoadedNav& a, const LoadedNav& b,
                          const std::vector<TileDiffEntry>& diff) {
  nlohmann::json j;
  j["before"] = options.before;
  j["after"] = options.after;
  j["config_changed"] = !(a.file.header.config == b.file.header.config);
  j["added"] = nlohmann::json::array();
  j["removed"] = nlohmann::json::array();
  j["changed"] = nlohmann::json::array();
  j["unchanged"] = 0;
  j["tiles"] = nlohmann::json::array();
  for (const TileDiffEntry& e : diff) {
    if (e.change == TileChange::Unchanged) {
      j["unchanged"] = j["unchanged"].get<int64_t>() + 1;
    } else {
      j[changeName(e.change)].push_back(coordinates(e));
    }
    nlohmann::json tile = {{"x", e.x}, {"z", e.z}, {"layer", e.layer}, {"status", changeName(e.change)}};
    addSide(tile, "before", a, e.before);
    addSide(tile, "after", b, e.after);
    j["tiles"].push_back(std::move(tile));
  }
  return j;
}

std::string sideText(const LoadedNav& nav, const std::optional<size_t>& index, bool area) {
  if (!index) return "-";
  char text[32];
  if (area) {
    std::snprintf(text, sizeof text, "%.2f", walkableAreaXZ(nav.tiles[*index]));
  } else {
    std::snprintf(text, sizeof text, "%zu", nav.tiles[*index].polys.size());
  }
  return text;
}

void printText(const DiffOptions& options, const LoadedNav& a, const LoadedNav& b, const std::vector<TileDiffEntry>& diff) {
  size_t counts[4] = {};
  for (const TileDiffEntry& e : diff) ++counts[static_cast<int>(e.change)];
  std::printf("%s -> %s: %zu added, %zu removed, %zu changed, %zu unchanged\n", options.before.c_str(),
              options.after.c_str(), counts[0], counts[1], counts[2], counts[3]);
  if (!(a.file.header.config == b.file.header.config)) std::printf("bake config differs\n");
  if (counts[0] + counts[1] + counts[2] == 0) return;
  std::printf("%-9s %6s %6s %5s %19s %25s\n", "status", "x", "z", "layer", "polygons", "walkable m2");
  for (const TileDiffEntry& e : diff) {
    if (e.change == TileChange::Unchanged) continue;
    std::string polygons = sideText(a, e.before, false) + " -> " + sideText(b, e.after, false);
    std::string area = sideText(a, e.before, true) + " -> " + sideText(b, e.after, true);
    std::printf("%-9s %6d %6d %5u %19s %25s\n", changeName(e.change), e.x, e.z, e.layer, polygons.c_str(), area.c_str());
  }
}

int runDiff(const DiffOptions& options) {
  Result<LoadedNav> a = loadNavWithTiles(options.before);
  if (!a.ok()) return fail(kTool, a.error());
  Result<LoadedNav> b = loadNavWithTiles(options.after);
  if (!b.ok()) return fail(kTool, b.error());
  const std::vector<TileDiffEntry> diff = diffTiles(a.value(), b.value());
  if (!options.svgPath.empty()) {
    std::string svg = renderDiffSvg(a.value(), b.value(), diff, options.before, options.after);
    Status written = writeFileAtomic(options.svgPath, std::span(reinterpret_cast<const uint8_t*>(svg.data()), svg.size()));
    if (!written.ok()) return fail(kTool, written.error());
  }
  if (options.json) {
    std::cout << diffToJson(options, a.value(), b.value(), diff).dump(2) << '\n';
  } else {
    printText(options, a.value(), b.value(), diff);
  }
  return std::cout.flush() ? kExitOk : kExitFailure;
}

}  // namespace

Subcommand addDiff(CLI::App& app) {
  auto options = std::make_shared<DiffOptions>();
  CLI::App* sub = app.add_subcommand("diff", "Which tiles differ between two .nav files (matched by x, z, layer; compared by content hash)");
  sub->add_option("before", options->before, "The old .nav file (A)")->required();
  sub->add_option("after", options->after, "The new .nav file (B)")->required();
  sub->add_flag("--json", options->json,
                "Print JSON on stdout: added/removed/changed as [[x,z,layer],...], unchanged (a count), and tiles "
                "[{x,z,layer,status,polygons_before,polygons_after,walkable_area_m2_before,walkable_area_m2_after}] "
                "(null where the tile is absent)");
  sub->add_option("--svg", options->svgPath, "Also write a top-down SVG picture of both meshes and the changed tiles");
  return {sub, [options] { return runDiff(*options); }};
}

}  // namespace nav::cli
