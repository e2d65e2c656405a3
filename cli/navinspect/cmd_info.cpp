/// @file cmd_info.cpp
/// `navinspect info FILE.nav [--json] [--tiles]`: what a .nav holds. Every tile is decoded (to
/// count vertices and to prove the file is sound), so a corrupt file is an error, exit 2.
/// The JSON keys are a contract: docs/format.md, "Looking inside: navinspect".

#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.h"
#include "config_json.h"
#include "loaded_nav.h"
#include "nav/format/doors.h"
#include "nav_json.h"

namespace nav::cli {

namespace {

struct InfoOptions {
  std::string path;
  bool json = false;
  bool listTiles = false;
};

// Totals over every tile of a file.
struct InfoTotals {
  uint64_t polygons = 0;
  uint64_t vertices = 0;
  double walkableAreaM2 = 0;
};

InfoTotals totalsOf(const LoadedNav& nav) {
  InfoTotals totals;
  for (const TileData& tile : nav.tiles) {
    totals.polygons += tile.polys.size();
    totals.vertices += tile.verts.size();
    totals.walkableAreaM2 += walkableAreaXZ(tile);
  }
  return totals;
}

/// One door of the file (nav/format/doors.h): its polygons over every tile.
struct DoorSummary {
  DoorName door;          ///< name and area id
  uint64_t polygons = 0;  ///< polygons carrying its area id
  Aabb bounds;            ///< box of those polygons' vertices (empty without polygons)
};

std::vector<DoorSummary> doorsOfNav(const LoadedNav& nav) {
  std::vector<DoorSummary> doors;
  for (DoorName& door : doorsOf(nav.file.header.areas)) doors.push_back({std::move(door), 0, Aabb{}});
  for (DoorSummary& summary : doors) {
    for (const TileData& tile : nav.tiles) {
      for (const Poly& poly : tile.polys) {
        if (poly.area != summary.door.areaId) continue;
        ++summary.polygons;
        for (uint8_t v = 0; v < poly.vertCount; ++v) summary.bounds.expand(tile.verts[poly.verts[v]]);
      }
    }
  }
  return doors;
}

nlohmann::json doorsToJson(const std::vector<DoorSummary>& doors) {
  nlohmann::json list = nlohmann::json::array();
  for (const DoorSummary& d : doors) {
    list.push_back({{"name", d.door.name},
                    {"id", d.door.areaId},
                    {"polygons", d.polygons},
                    {"bounds", d.polygons > 0 ? boundsToJson(d.bounds) : nlohmann::json(nullptr)}});
  }
  return list;
}

void printDoors(const std::vector<DoorSummary>& doors) {
  for (const DoorSummary& d : doors) {
    std::printf("  door      %s (area %u): %llu polygons", d.door.name.c_str(), unsigned{d.door.areaId},
                static_cast<unsigned long long>(d.polygons));
    if (d.polygons > 0) {
      std::printf(", (%.6g, %.6g, %.6g) .. (%.6g, %.6g, %.6g) m", double{d.bounds.min.x}, double{d.bounds.min.y},
                  double{d.bounds.min.z}, double{d.bounds.max.x}, double{d.bounds.max.y}, double{d.bounds.max.z});
    }
    std::printf("\n");
  }
}

nlohmann::json tileToJson(const TileRecord& record, const TileData& tile) {
  return {{"x", record.x},
          {"z", record.z},
          {"layer", record.layer},
          {"polygons", tile.polys.size()},
          {"vertices", tile.verts.size()},
          {"walkable_area_m2", walkableAreaXZ(tile)},
          {"bounds", boundsToJson(record.bounds)},
          {"content_hash", hashHex(record.contentHash)},
          {"input_hash", hashHex(record.inputHash)},
          {"compressed_bytes", record.compressedBytes},
          {"raw_bytes", record.rawBytes}};
}

nlohmann::json infoToJson(const InfoOptions& options, const LoadedNav& nav) {
  const NavHeader& header = nav.file.header;
  const InfoTotals totals = totalsOf(nav);
  nlohmann::json j;
  j["file"] = options.path;
  j["format_version"] = header.formatVersion;
  j["tiles"] = nav.file.tiles.size();
  j["polygons"] = totals.polygons;
  j["vertices"] = totals.vertices;
  j["walkable_area_m2"] = totals.walkableAreaM2;
  j["bounds"] = boundsToJson(navmeshBounds(nav));
  j["world_bounds"] = boundsToJson(header.worldBounds);
  j["file_bytes"] = nav.file.bytes.size();
  j["config"] = configToJson(header.config);
  j["grid"] = {{"origin_x_m", jsonFloat(header.grid.originX)},
               {"origin_z_m", jsonFloat(header.grid.originZ)},
               {"tile_size_m", jsonFloat(header.grid.tileSizeM)},
               {"tiles_x", header.grid.tilesX},
               {"tiles_z", header.grid.tilesZ}};
  j["areas"] = nlohmann::json::array();
  for (const AreaName& area : header.areas) j["areas"].push_back({{"id", area.id}, {"name", area.name}});
  j["doors"] = doorsToJson(doorsOfNav(nav));
  j["tile_list"] = nlohmann::json::array();
  for (size_t i = 0; i < nav.tiles.size(); ++i) j["tile_list"].push_back(tileToJson(nav.file.tiles[i], nav.tiles[i]));
  return j;
}

void printText(const InfoOptions& options, const LoadedNav& nav) {
  const NavHeader& h = nav.file.header;
  const InfoTotals totals = totalsOf(nav);
  const Aabb box = navmeshBounds(nav);
  const BakeConfig& c = h.config;
  std::printf("%s: .nav format v%u, %zu bytes\n", options.path.c_str(), h.formatVersion, nav.file.bytes.size());
  std::printf("  tiles     %zu (grid %d x %d of %.6g m)\n", nav.file.tiles.size(), h.grid.tilesX, h.grid.tilesZ,
              double{h.grid.tileSizeM});
  std::printf("  polygons  %llu, vertices %llu\n", static_cast<unsigned long long>(totals.polygons),
              static_cast<unsigned long long>(totals.vertices));
  std::printf("  walkable  %.2f m2 (projected on XZ)\n", totals.walkableAreaM2);
  std::printf("  bounds    (%.6g, %.6g, %.6g) .. (%.6g, %.6g, %.6g) m\n", double{box.min.x}, double{box.min.y},
              double{box.min.z}, double{box.max.x}, double{box.max.y}, double{box.max.z});
  std::printf("  config    cell %.6g x %.6g m, agent height %.6g m radius %.6g m climb %.6g m, slope %.6g deg, tile %d cells\n",
              double{c.cellSizeM}, double{c.cellHeightM}, double{c.agentHeightM}, double{c.agentRadiusM},
              double{c.agentClimbM}, double{c.maxSlopeDeg}, c.tileSizeCells);
  std::printf("  areas     1 ground");
  for (const AreaName& area : h.areas) std::printf(", %u %s", unsigned{area.id}, area.name.c_str());
  std::printf("\n");
  printDoors(doorsOfNav(nav));
  if (!options.listTiles) return;
  std::printf("  %6s %6s %5s %8s %10s  %-16s\n", "x", "z", "layer", "polygons", "area_m2", "content_hash");
  for (size_t i = 0; i < nav.tiles.size(); ++i) {
    const TileRecord& r = nav.file.tiles[i];
    std::printf("  %6d %6d %5u %8zu %10.2f  %s\n", r.x, r.z, r.layer, nav.tiles[i].polys.size(),
                walkableAreaXZ(nav.tiles[i]), hashHex(r.contentHash).c_str());
  }
}

int runInfo(const InfoOptions& options) {
  Result<LoadedNav> nav = loadNavWithTiles(options.path);
  if (!nav.ok()) return fail("navinspect info", nav.error());
  if (options.json) {
    std::cout << infoToJson(options, nav.value()).dump(2) << '\n';
  } else {
    printText(options, nav.value());
  }
  return std::cout.flush() ? kExitOk : kExitFailure;
}

}  // namespace

Subcommand addInfo(CLI::App& app) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* sub = app.add_subcommand("info", "Summarise a .nav file: tiles, polygons, vertices, walkable area, config");
  sub->add_option("file", options->path, "The .nav file")->required();
  sub->add_flag("--json", options->json,
                "Print JSON on stdout: format_version, tiles, polygons, vertices, walkable_area_m2, bounds, "
                "file_bytes, config, areas, doors, tile_list (hashes as 16-digit hex)");
  sub->add_flag("--tiles", options->listTiles, "Text mode: also list every tile");
  return {sub, [options] { return runInfo(*options); }};
}

}  // namespace nav::cli
