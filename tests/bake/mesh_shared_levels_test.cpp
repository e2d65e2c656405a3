/// @file mesh_shared_levels_test.cpp
/// A measurement, hidden from the default run ([.shared]): bakes every level of ../shared/levels
/// with the recast-demo preset on 1 and 2 threads and prints polygons, walkable area and bake
/// time beside the Recast reference. The pass/fail quality check lives in the e2e tests.

#include <catch2/catch.hpp>

#include <ctime>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "nav/bake/bake.h"
#include "nav/bake/import.h"
#include "raster_pipeline.h"
#include "test_paths.h"
#include "tile_pipeline.h"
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

double cpuMs(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

/// CPU time (this thread) of the mesh half over every tile of the level, heightfields made first.
double meshHalfCpuMs(const nav::bake::InputMesh& mesh, const nav::BakeConfig& config) {
  auto level = nav::bake::RasterLevel::create(mesh, config);
  REQUIRE(level.ok());
  const nav::TileGrid grid = nav::bake::tileGridFor(mesh, config);
  std::vector<std::pair<nav::bake::TileCellRect, nav::bake::CompactHeightfield>> tiles;
  for (int32_t tz = 0; tz < grid.tilesZ; ++tz) {
    for (int32_t tx = 0; tx < grid.tilesX; ++tx) {
      nav::bake::RasterTimings timings;
      const nav::bake::TileCellRect rect = level.value()->tileRect(tx, tz);
      auto chf = level.value()->rasterizeTile(rect, timings);
      REQUIRE(chf.ok());
      tiles.push_back({rect, std::move(chf).value()});
    }
  }
  const double start = cpuMs(CLOCK_THREAD_CPUTIME_ID);
  for (const auto& [rect, chf] : tiles) (void)nav::bake::bakeTileMesh(chf, rect, config);
  return cpuMs(CLOCK_THREAD_CPUTIME_ID) - start;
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
    std::cout << level << " mesh half (contours .. assemble) cpu_ms=" << meshHalfCpuMs(imported.value().mesh, config)
              << "\n";
    for (int threads : {1, 2}) {
      nav::bake::BakeOptions options;
      options.threads = threads;
      const double cpuStart = cpuMs(CLOCK_PROCESS_CPUTIME_ID);
      auto result = nav::bake::bakeLevel(imported.value().mesh, config, options);
      const double processCpuMs = cpuMs(CLOCK_PROCESS_CPUTIME_ID) - cpuStart;
      REQUIRE(result.ok());
      const auto& stats = result.value().stats;
      const double refArea = reference["detour"]["walkable_area_xz_m2"];
      const double refPolys = reference["detour"]["polygons"];
      const double refMs = reference["detour"]["solo_bake_ms"];
      std::cout << level << " threads=" << threads << " tiles=" << stats.tilesTotal
                << " written=" << result.value().tiles.size() << " polys=" << stats.polygons << " (ref " << refPolys
                << ", x" << double(stats.polygons) / refPolys << ") area=" << stats.walkableAreaM2
                << " (ref " << refArea << ", " << 100.0 * (stats.walkableAreaM2 / refArea - 1) << "%) bake_ms="
                << stats.timingsMs.at("bake") << " process_cpu_ms=" << processCpuMs << " (ref " << refMs << ", x" << stats.timingsMs.at("bake") / refMs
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
