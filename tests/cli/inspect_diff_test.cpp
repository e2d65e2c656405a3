/// @file inspect_diff_test.cpp
/// `navinspect diff`: names exactly the tiles that differ, the JSON contract, text and SVG.

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <regex>

#include "inspect_support.h"
#include "test_paths.h"
#include "test_tiles.h"

using namespace nav;
using nlohmann::json;

namespace {

// A: the golden tiles. B: (1,0,0) loses a polygon, (0,1,0) is gone, (2,0,0) is new, and
// (1,1,1) has the same content at another position in the file (so another input hash).
struct DiffPair {
  std::filesystem::path before;
  std::filesystem::path after;
};

DiffPair writePair(const std::filesystem::path& dir) {
  std::vector<TileData> a = test::goldenTiles();
  test::GridTileSpec changed;
  changed.x = 1;
  changed.waterArea = 2;
  changed.dropLastPoly = true;
  test::GridTileSpec added;
  added.x = 2;
  added.cells = 1;
  std::vector<TileData> b = {a[0], test::makeGridTile(changed), a[3], test::makeGridTile(added)};
  DiffPair pair{dir / "before.nav", dir / "after.nav"};
  test::writeNav(pair.before, a);
  test::writeNav(pair.after, b);
  return pair;
}

size_t count(const std::string& text, const std::string& needle) {
  size_t n = 0;
  for (size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("navinspect diff --json names exactly the added, removed and changed tiles", "[cli][inspect][diff]") {
  auto dir = test::scratchDir("inspect_diff_json");
  DiffPair pair = writePair(dir);
  test::ToolRun run = test::runNavinspect({"diff", pair.before.string(), pair.after.string(), "--json"}, dir);
  REQUIRE(run.exitCode == 0);
  CHECK(run.err.empty());
  json j = json::parse(run.out);
  CHECK(j["added"] == json::parse("[[2,0,0]]"));
  CHECK(j["removed"] == json::parse("[[0,1,0]]"));
  CHECK(j["changed"] == json::parse("[[1,0,0]]"));
  CHECK(j["unchanged"] == 2);
  CHECK(j["config_changed"] == false);
  REQUIRE(j["tiles"].size() == 5);
  for (const json& t : j["tiles"]) {
    for (const char* key : {"x", "z", "layer", "status", "polygons_before", "polygons_after", "walkable_area_m2_before",
                            "walkable_area_m2_after"}) {
      CHECK(t.contains(key));
    }
  }
  auto tile = [&](int x, int z, int layer) {
    for (const json& t : j["tiles"])
      if (t["x"] == x && t["z"] == z && t["layer"] == layer) return t;
    return json();
  };
  json changed = tile(1, 0, 0);
  CHECK(changed["status"] == "changed");
  CHECK(changed["polygons_before"] == 9);
  CHECK(changed["polygons_after"] == 8);
  CHECK(changed["walkable_area_m2_before"].get<double>() == Approx(36.0));
  CHECK(changed["walkable_area_m2_after"].get<double>() == Approx(32.0));
  json added = tile(2, 0, 0);
  CHECK(added["status"] == "added");
  CHECK(added["polygons_before"].is_null());
  CHECK(added["polygons_after"] == 1);
  json removed = tile(0, 1, 0);
  CHECK(removed["status"] == "removed");
  CHECK(removed["polygons_before"] == 4);
  CHECK(removed["polygons_after"].is_null());
  CHECK(tile(1, 1, 1)["status"] == "unchanged");  // same content, different input hash and offset
  CHECK(tile(0, 0, 0)["status"] == "unchanged");
}

TEST_CASE("navinspect diff of a file with itself reports nothing changed", "[cli][inspect][diff]") {
  auto dir = test::scratchDir("inspect_diff_same");
  DiffPair pair = writePair(dir);
  test::ToolRun run = test::runNavinspect({"diff", pair.before.string(), pair.before.string(), "--json"}, dir);
  REQUIRE(run.exitCode == 0);
  json j = json::parse(run.out);
  CHECK(j["added"].empty());
  CHECK(j["removed"].empty());
  CHECK(j["changed"].empty());
  CHECK(j["unchanged"] == 4);
}

TEST_CASE("navinspect diff text mode lists the differing tiles in a table", "[cli][inspect][diff]") {
  auto dir = test::scratchDir("inspect_diff_text");
  DiffPair pair = writePair(dir);
  test::ToolRun run = test::runNavinspect({"diff", pair.before.string(), pair.after.string()}, dir);
  REQUIRE(run.exitCode == 0);
  CHECK_THAT(run.out, Catch::Contains("1 added, 1 removed, 1 changed, 2 unchanged"));
  CHECK(std::regex_search(run.out, std::regex(R"(changed\s+1\s+0\s+0\s+9 -> 8\s+36.00 -> 32.00)")));
  CHECK(std::regex_search(run.out, std::regex(R"(added\s+2\s+0\s+0\s+- -> 1)")));
  CHECK(std::regex_search(run.out, std::regex(R"(removed\s+0\s+1\s+0\s+4 -> -)")));
  CHECK(test::lineCount(run.out) == 5);  // summary, heading, three tiles
}

TEST_CASE("navinspect diff fails with exit 2 naming a missing or corrupt file", "[cli][inspect][diff]") {
  auto dir = test::scratchDir("inspect_diff_errors");
  DiffPair pair = writePair(dir);
  const auto missing = dir / "missing.nav";
  test::ToolRun run = test::runNavinspect({"diff", pair.before.string(), missing.string(), "--svg", (dir / "d.svg").string()}, dir);
  CHECK(run.exitCode == 2);
  CHECK(run.out.empty());
  CHECK(test::lineCount(run.err) == 1);
  CHECK_THAT(run.err, Catch::Contains(missing.string()));
  CHECK_FALSE(std::filesystem::exists(dir / "d.svg"));
}

TEST_CASE("navinspect diff --svg draws both meshes, the grid, coloured tiles and a legend", "[cli][inspect][diff][svg]") {
  auto dir = test::scratchDir("inspect_diff_svg");
  DiffPair pair = writePair(dir);
  const auto svgPath = dir / "diff.svg";
  test::ToolRun run = test::runNavinspect({"diff", pair.before.string(), pair.after.string(), "--svg", svgPath.string()}, dir);
  REQUIRE(run.exitCode == 0);
  const std::string svg = test::readText(svgPath);
  CHECK_THAT(svg, Catch::StartsWith("<?xml"));
  CHECK_THAT(svg, Catch::Contains("<svg xmlns=\"http://www.w3.org/2000/svg\""));
  CHECK_THAT(svg, Catch::EndsWith("</svg>\n"));
  CHECK(count(svg, "<g") == count(svg, "</g>"));
  CHECK_THAT(svg, Catch::Contains(pair.before.string()));
  CHECK_THAT(svg, Catch::Contains(pair.after.string()));
  // After polygons: 9 + 8 + 8 + 1; before polygons of the changed and removed tiles: 9 + 4.
  CHECK(count(svg, "<polygon ") == 26 + 13);
  for (const char* colour : {"#2ca02c", "#d62728", "#ff7f0e"}) CHECK(count(svg, colour) >= 2);  // tile and legend
  for (const char* label : {"added tile", "removed tile", "changed tile", "unchanged tile"}) CHECK_THAT(svg, Catch::Contains(label));
  CHECK(count(svg, "<line ") >= 6);  // grid lines

  if (std::system("command -v rsvg-convert >/dev/null 2>&1") != 0) {
    WARN("skipped rendering check: rsvg-convert absent (apt-get install librsvg2-bin)");
    return;
  }
  const auto png = dir / "diff.png";
  std::string command = "rsvg-convert -o '" + png.string() + "' '" + svgPath.string() + "' 2>/dev/null";
  CHECK(std::system(command.c_str()) == 0);
  CHECK(std::filesystem::file_size(png) > 1000);
}
