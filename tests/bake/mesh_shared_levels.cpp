/// @file mesh_shared_levels.cpp
/// A measurement, hidden from the default run ([.shared]): bakes every level of ../shared/levels
/// with the recast-demo preset on 1 and 2 threads and prints polygons, walkable area and bake
/// time beside the Recast reference. The pass/fail quality check lives in the e2e tests.

#include <catch2/catch.hpp>

#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "nav/bake/bake.h"
#include "nav/bake/import.h"
#include "raster_pipeline.h"
#include "test_paths.h"
#include "tiled_bake.h"

namespace {

/// Area of the region cells in every tile proper (what the polygons should cover), m^2.
double regionCellArea(const nav::bake::InputMesh& mesh, const nav::BakeConfig& config) {
  auto level = nav::bake::RasterLevel::create(mesh, config);
  REQUIRE(level.ok());
  const nav::TileGrid grid = nav::bake::tileGridFor(mesh, config);
  int64_t cells = 0;
  for (int32_t tz = 0; tz < grid.tilesZ; ++tz) {
    for (int32_t tx = 0; tx < grid.tilesX; ++tx) {
      nav::bake::RasterTimings timings;
      auto chf = level.value()->rasterizeTile(level.value()->tileRect(tx, tz), timings);
      REQUIRE(chf.ok());
      for (uint16_t region : chf.value().regions) {
        if (region != nav::bake::kNoRegion && !(region & nav::bake::kBorderRegionBit)) ++cells;
      }
    }
  }
  return double(cells) * config.cellSizeM * config.cellSizeM;
}

}  // namespace

TEST_CASE("shared levels against the Recast reference (measurement)", "[.shared][bake][mesh]") {
  const auto shared = nav::test::sharedDir();
  if (!shared) {
    WARN("skipped: ../shared absent");
    return;
  }
  for (const char* level : {"nav_test", "dungeon", "undulating", "ctf_inyard", "oa_dm5"}) {
    const auto path = *shared / "levels" / (std::string(level) + ".glb");
    auto imported = nav::bake::importLevel(path);
    REQUIRE(imported.ok());
    nlohmann::json reference;
    std::ifstream(*shared / "reference" / (std::string(level) + "_recastdemo.json")) >> reference;
    const nav::BakeConfig config = nav::recastDemoPreset();
    const double cellArea = regionCellArea(imported.value().mesh, config);
    for (int threads : {1, 2}) {
      nav::bake::BakeOptions options;
      options.threads = threads;
      auto result = nav::bake::bakeLevel(imported.value().mesh, config, options);
      REQUIRE(result.ok());
      const auto& stats = result.value().stats;
      const double refArea = reference["detour"]["walkable_area_xz_m2"];
      const double refPolys = reference["detour"]["polygons"];
      const double refMs = reference["detour"]["solo_bake_ms"];
      std::cout << level << " threads=" << threads << " tiles=" << stats.tilesTotal
                << " written=" << result.value().tiles.size() << " polys=" << stats.polygons << " (ref " << refPolys
                << ", x" << double(stats.polygons) / refPolys << ") area=" << stats.walkableAreaM2
                << " (ref " << refArea << ", " << 100.0 * (stats.walkableAreaM2 / refArea - 1) << "%) bake_ms="
                << stats.timingsMs.at("bake") << " (ref " << refMs << ", x" << stats.timingsMs.at("bake") / refMs
                << ") warnings=" << stats.warnings.size() << " region_cell_area=" << cellArea << " ("
                << 100.0 * (stats.walkableAreaM2 / cellArea - 1) << "%)\n";
      if (threads == 1) {
        for (const auto& [key, ms] : stats.timingsMs) std::cout << "  " << key << "=" << ms;
        std::cout << "\n";
        for (size_t i = 0; i < stats.warnings.size() && i < 5; ++i) std::cout << "  warning: " << stats.warnings[i] << "\n";
      }
    }
  }
}
