/// @file mesh_accuracy_test.cpp
/// The detail mesh on a real level: at every walkable cell of the bundled courtyard sample, the
/// detail surface of the polygon above the cell lies close to the heightfield floor.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "mesh_support.h"
#include "nav/bake/import.h"
#include "raster_pipeline.h"
#include "test_paths.h"
#include "tile_pipeline.h"
#include "tiled_bake.h"

namespace {

/// |detail height - floor| at the centre of every region cell covered by a polygon of its tile.
std::vector<double> detailErrors(const nav::bake::InputMesh& mesh, const nav::BakeConfig& config) {
  auto level = nav::bake::RasterLevel::create(mesh, config);
  REQUIRE(level.ok());
  const nav::TileGrid grid = nav::bake::tileGridFor(mesh, config);
  std::vector<double> errors;
  for (int32_t tz = 0; tz < grid.tilesZ; ++tz) {
    for (int32_t tx = 0; tx < grid.tilesX; ++tx) {
      const nav::bake::TileCellRect rect = level.value()->tileRect(tx, tz);
      nav::bake::RasterTimings timings;
      auto chf = level.value()->rasterizeTile(rect, timings);
      REQUIRE(chf.ok());
      const auto& field = chf.value();
      const nav::TileData tile = nav::bake::bakeTileMesh(field, rect, config).tile;
      for (int32_t cz = field.borderCells; cz < field.depth - field.borderCells; ++cz) {
        for (int32_t cx = field.borderCells; cx < field.width - field.borderCells; ++cx) {
          const auto& cell = field.cells[field.cellIndex(cx, cz)];
          for (uint32_t s = cell.firstSpan; s < cell.firstSpan + cell.spanCount; ++s) {
            if (field.regions[s] == nav::bake::kNoRegion) continue;
            const double x = field.origin.x + (cx + 0.5) * field.cellSizeM;
            const double z = field.origin.z + (cz + 0.5) * field.cellSizeM;
            const double floorY = field.origin.y + field.spans[s].floorY * double(field.cellHeightM);
            // The polygon above this span: the covering one with the closest detail height.
            double best = 1e9;
            for (size_t p = 0; p < tile.polys.size(); ++p) {
              if (!nav::test::polygonContains(tile, tile.polys[p], x, z)) continue;
              if (const auto h = nav::test::detailHeight(tile, p, x, z)) best = std::min(best, std::abs(*h - floorY));
            }
            if (best < 1e9) errors.push_back(best);
          }
        }
      }
    }
  }
  return errors;
}

TEST_CASE("courtyard: the detail mesh follows the heightfield floor", "[bake][mesh][detail]") {
  auto imported = nav::bake::importLevel(nav::test::samplePath("courtyard.glb"));
  REQUIRE(imported.ok());
  const nav::BakeConfig config = nav::paperPreset();
  std::vector<double> errors = detailErrors(imported.value().mesh, config);
  REQUIRE(errors.size() > 10000);
  std::sort(errors.begin(), errors.end());
  const double p95 = errors[errors.size() * 95 / 100];
  const auto far = size_t(std::count_if(errors.begin(), errors.end(), [&](double e) { return e > config.agentClimbM; }));
  INFO("cells " << errors.size() << ", p95 " << p95 << " m, p99.9 " << errors[errors.size() * 999 / 1000] << " m, worst " << errors.back()
                << " m, beyond climb " << far);
  // Within the detail error (plus one cell height of quantization) almost everywhere, and within
  // a climbable step (stair edges are the worst a triangle mesh can do) at 99.9 % of the cells. The
  // rest are cells the simplified outline left uncovered at their own level, where the only
  // covering polygon is another storey's.
  CHECK(p95 <= (config.detailMaxErrorCellHeights + 1) * config.cellHeightM + 1e-4);
  CHECK(errors[errors.size() * 999 / 1000] <= config.agentClimbM);
  CHECK(far * 1000 <= errors.size());
}

}  // namespace
