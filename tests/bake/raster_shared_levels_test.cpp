/// @file raster_shared_levels_test.cpp
/// The real levels in ../shared/levels through import + every tile of the raster half at the
/// recast-demo preset: no crash, and the walkable area of the compact heightfields (tile
/// borders excluded) close to Recast's walkable area from ../shared/reference. Skipped when
/// ../shared is absent.

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "nav/bake/import.h"
#include "raster_pipeline.h"
#include "test_paths.h"

namespace {

/// detour.walkable_area_xz_m2 from a reference JSON (the first such key is the solo bake's).
double referenceWalkableArea(const std::filesystem::path& json) {
  std::ifstream in(json);
  std::stringstream text;
  text << in.rdbuf();
  std::smatch match;
  const std::string content = text.str();
  if (!std::regex_search(content, match, std::regex("\"walkable_area_xz_m2\":([0-9.]+)"))) return 0;
  return std::stod(match[1].str());
}

/// Walkable area of the cells inside the tile proper (border cells excluded), m^2.
double walkableAreaM2(const nav::bake::CompactHeightfield& field) {
  int64_t spans = 0;
  for (int32_t cz = field.borderCells; cz < field.depth - field.borderCells; ++cz) {
    for (int32_t cx = field.borderCells; cx < field.width - field.borderCells; ++cx) {
      const auto& cell = field.cells[static_cast<size_t>(field.cellIndex(cx, cz))];
      for (uint32_t s = cell.firstSpan; s < cell.firstSpan + cell.spanCount; ++s) {
        if (field.areas[s] != nav::kAreaNull && field.regions[s] != nav::bake::kNoRegion) ++spans;
      }
    }
  }
  return static_cast<double>(spans) * field.cellSizeM * field.cellSizeM;
}

}  // namespace

TEST_CASE("shared levels: import and rasterize every tile at the recast-demo preset", "[bake][raster][shared]") {
  const auto shared = nav::test::sharedDir();
  if (!shared) {
    WARN("skipped: ../shared absent");
    return;
  }
  for (const char* name : {"dungeon", "nav_test", "undulating", "ctf_inyard", "oa_dm5"}) {
    INFO(name);
    auto imported = nav::bake::importLevel(*shared / "levels" / (std::string(name) + ".glb"));
    REQUIRE(imported.ok());
    const auto& mesh = imported.value().mesh;
    const nav::BakeConfig config = nav::recastDemoPreset();
    auto level = nav::bake::RasterLevel::create(mesh, config);
    REQUIRE(level.ok());
    const float tileM = static_cast<float>(config.tileSizeCells) * config.cellSizeM;
    const auto tilesX = static_cast<int32_t>(std::ceil((mesh.bounds.max.x - mesh.bounds.min.x) / tileM));
    const auto tilesZ = static_cast<int32_t>(std::ceil((mesh.bounds.max.z - mesh.bounds.min.z) / tileM));
    double areaM2 = 0;
    nav::bake::RasterTimings timings;
    for (int32_t tz = 0; tz < tilesZ; ++tz) {
      for (int32_t tx = 0; tx < tilesX; ++tx) {
        auto field = level.value()->rasterizeTile(level.value()->tileRect(tx, tz), timings);
        REQUIRE(field.ok());
        areaM2 += walkableAreaM2(field.value());
      }
    }
    const double reference = referenceWalkableArea(*shared / "reference" / (std::string(name) + "_recastdemo.json"));
    const double rasterMs = timings.voxelizeMs + timings.filterMs + timings.compactMs + timings.erodeMs +
                            timings.distanceMs + timings.regionsMs;
    WARN(name << ": " << mesh.triangleCount() << " triangles, " << tilesX * tilesZ << " tiles, raster walkable "
              << areaM2 << " m2 vs Recast " << reference << " m2; raster " << rasterMs << " ms (voxelize "
              << timings.voxelizeMs << ", filter " << timings.filterMs << ", compact " << timings.compactMs
              << ", erode " << timings.erodeMs << ", distance " << timings.distanceMs << ", regions "
              << timings.regionsMs << ")");
    REQUIRE(reference > 0);
    // Loose: the mesh half's polygons (tested end to end against 3%) trim region edges further.
    CHECK(areaM2 == Approx(reference).epsilon(0.10));
  }
}
