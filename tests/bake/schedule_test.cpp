/// @file schedule_test.cpp
/// The level-wide half of the bake and its scheduling: the triangle-count bound that orders the
/// tiles, the Embree scene and triangle index built on several threads, and the critical-path
/// figures bakeLevel() reports.

#include <catch2/catch.hpp>

#include <string>

#include "nav/bake/bake.h"
#include "nav/bake/import.h"
#include "raster_pipeline.h"
#include "test_paths.h"
#include "tiled_bake.h"

namespace {

nav::bake::InputMesh courtyardMesh() {
  auto level = nav::bake::importLevel(nav::test::samplePath("courtyard.glb").string());
  if (!level.ok()) FAIL(level.error().message);
  return std::move(level).value().mesh;
}

/// Two 4 m floors 40 m apart along x, with nothing in between.
nav::bake::InputMesh twoFloorsMesh() {
  nav::bake::InputMesh mesh;
  for (const float x0 : {0.0f, 40.0f}) {
    const uint32_t base = uint32_t(mesh.verts.size());
    mesh.verts.push_back({x0, 0, 0});
    mesh.verts.push_back({x0, 0, 4});
    mesh.verts.push_back({x0 + 4, 0, 4});
    mesh.verts.push_back({x0 + 4, 0, 0});
    for (const uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + k);
    mesh.triAreas.insert(mesh.triAreas.end(), 2, nav::kAreaGround);
  }
  for (const nav::Vec3& v : mesh.verts) mesh.bounds.expand(v);
  return mesh;
}

/// Every array of two compact heightfields is equal.
bool sameField(const nav::bake::CompactHeightfield& a, const nav::bake::CompactHeightfield& b) {
  if (a.spans.size() != b.spans.size() || a.cells.size() != b.cells.size()) return false;
  for (size_t i = 0; i < a.spans.size(); ++i) {
    if (a.spans[i].floorY != b.spans[i].floorY || a.spans[i].clearance != b.spans[i].clearance ||
        a.spans[i].neighbourLayer != b.spans[i].neighbourLayer) {
      return false;
    }
  }
  return a.areas == b.areas && a.distances == b.distances && a.regions == b.regions && a.regionCount == b.regionCount;
}

}  // namespace

TEST_CASE("triangleCountBound bounds every tile's triangle list and is 0 only where no triangle reaches",
          "[bake][schedule][raster]") {
  const nav::bake::InputMesh mesh = twoFloorsMesh();
  nav::BakeConfig config;
  config.tileSizeCells = 32;  // 3.2 m tiles: 14 x 2 tiles, most of them between the floors
  auto level = nav::bake::RasterLevel::create(mesh, config);
  REQUIRE(level.ok());
  const nav::TileGrid grid = nav::bake::tileGridFor(mesh, config);
  int emptyTiles = 0, fullTiles = 0;
  for (int32_t z = 0; z < grid.tilesZ; ++z) {
    for (int32_t x = 0; x < grid.tilesX; ++x) {
      const nav::bake::TileCellRect rect = level.value()->tileRect(x, z);
      const size_t listed = level.value()->trianglesInTile(rect).size();
      const size_t bound = level.value()->triangleCountBound(rect);
      INFO("tile " << x << ", " << z);
      CHECK(bound >= listed);
      if (listed == 0) ++emptyTiles;
      else ++fullTiles;
      if (bound == 0) CHECK(listed == 0);
    }
  }
  CHECK(fullTiles >= 2);
  CHECK(emptyTiles >= 10);
  // Tiles far from both floors are skipped by the bound alone.
  CHECK(level.value()->triangleCountBound(level.value()->tileRect(6, 0)) == 0);
}

TEST_CASE("triangleCountBound bounds the triangle list of every courtyard tile", "[bake][schedule][raster]") {
  const nav::bake::InputMesh mesh = courtyardMesh();
  nav::BakeConfig config;
  config.tileSizeCells = 64;
  auto level = nav::bake::RasterLevel::create(mesh, config);
  REQUIRE(level.ok());
  const nav::TileGrid grid = nav::bake::tileGridFor(mesh, config);
  for (int32_t z = 0; z < grid.tilesZ; ++z) {
    for (int32_t x = 0; x < grid.tilesX; ++x) {
      const nav::bake::TileCellRect rect = level.value()->tileRect(x, z);
      INFO("tile " << x << ", " << z);
      CHECK(level.value()->triangleCountBound(rect) >= level.value()->trianglesInTile(rect).size());
    }
  }
}

TEST_CASE("a RasterLevel built on 2 threads rasterizes every tile as one built on 1", "[bake][schedule][determinism]") {
  const nav::bake::InputMesh mesh = courtyardMesh();
  nav::BakeConfig config;
  config.tileSizeCells = 96;
  auto serial = nav::bake::RasterLevel::create(mesh, config, 1);
  auto parallel = nav::bake::RasterLevel::create(mesh, config, 2);
  REQUIRE(serial.ok());
  REQUIRE(parallel.ok());
  const nav::TileGrid grid = nav::bake::tileGridFor(mesh, config);
  int tilesWithSpans = 0;
  for (int32_t z = 0; z < grid.tilesZ; ++z) {
    for (int32_t x = 0; x < grid.tilesX; ++x) {
      const nav::bake::TileCellRect rect = serial.value()->tileRect(x, z);
      INFO("tile " << x << ", " << z);
      REQUIRE(serial.value()->trianglesInTile(rect) == parallel.value()->trianglesInTile(rect));
      nav::bake::RasterTimings timings;
      auto a = serial.value()->rasterizeTile(rect, timings);
      auto b = parallel.value()->rasterizeTile(rect, timings);
      REQUIRE(a.ok());
      REQUIRE(b.ok());
      CHECK(sameField(a.value(), b.value()));
      if (!a.value().spans.empty()) ++tilesWithSpans;
    }
  }
  CHECK(tilesWithSpans >= 2);
}

TEST_CASE("bakeLevel reports the scene build, the planning and the slowest tile", "[bake][schedule][stats]") {
  const nav::bake::InputMesh mesh = courtyardMesh();
  nav::BakeConfig config;
  config.tileSizeCells = 64;
  for (const int threads : {1, 2}) {
    INFO(threads << " threads");
    nav::bake::BakeOptions options;
    options.threads = threads;
    auto result = nav::bake::bakeLevel(mesh, config, options);
    REQUIRE(result.ok());
    const nav::bake::BakeStats& stats = result.value().stats;
    REQUIRE(stats.timingsMs.count("scene") == 1);
    REQUIRE(stats.timingsMs.count("plan") == 1);
    REQUIRE(stats.timingsMs.count("bake") == 1);
    CHECK(stats.timingsMs.at("scene") > 0);
    CHECK(stats.timingsMs.at("plan") > 0);
    CHECK(stats.slowestTileMs > 0);
    // One tile, the scene build and the planning before the tiles are parts of the whole
    // bake's wall time, one after the other.
    CHECK(stats.slowestTileMs + stats.timingsMs.at("scene") + stats.timingsMs.at("plan") <= stats.timingsMs.at("bake"));
  }
}
