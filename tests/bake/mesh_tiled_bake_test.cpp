/// @file mesh_tiled_bake_test.cpp
/// bakeLevel(): determinism across thread counts and runs, incremental reuse, the tile grid.

#include <catch2/catch.hpp>

#include <algorithm>
#include <set>

#include "mesh_support.h"
#include "nav/bake/bake.h"
#include "nav/format/container.h"
#include "raster_pipeline.h"
#include "tiled_bake.h"

namespace {

nav::BakeConfig planeConfig() {
  nav::BakeConfig config = nav::recastDemoPreset();
  config.tileSizeCells = 32;  // 9.6 m tiles: a 30 m floor is a 4 x 4 grid
  return config;
}

std::vector<uint8_t> fileBytes(const nav::bake::BakeResult& r) {
  auto bytes = nav::encodeNavFile(r.header, r.tiles);
  REQUIRE(bytes.ok());
  return bytes.value();
}

nav::bake::BakeResult bakeOrFail(const nav::bake::InputMesh& mesh, const nav::BakeConfig& config,
                                 const nav::bake::BakeOptions& options) {
  auto result = nav::bake::bakeLevel(mesh, config, options);
  if (!result.ok()) FAIL(result.error().message);
  return std::move(result).value();
}

TEST_CASE("bakeLevel on a flat floor: every tile, the whole area, valid tiles", "[bake][mesh][tiled]") {
  const auto mesh = nav::test::makeFloorMesh(30.0f, 10);
  const auto config = planeConfig();
  nav::bake::BakeOptions options;
  options.threads = 2;
  std::vector<std::pair<int32_t, int32_t>> progress;
  options.progress = [&](int32_t done, int32_t total) { progress.push_back({done, total}); };
  const auto result = bakeOrFail(mesh, config, options);
  CHECK(result.header.grid.tilesX == 4);
  CHECK(result.header.grid.tilesZ == 4);
  CHECK(result.header.grid.tileSizeM == Approx(9.6f));
  CHECK(result.header.config == config);
  CHECK(result.stats.tilesTotal == 16);
  CHECK(result.stats.tilesBaked == 16);
  CHECK(result.stats.tilesReused == 0);
  CHECK(result.stats.threads == 2);
  REQUIRE(result.tiles.size() == 16);
  for (size_t i = 1; i < result.tiles.size(); ++i) {
    const auto& a = result.tiles[i - 1].record;
    const auto& b = result.tiles[i].record;
    CHECK((a.z < b.z || (a.z == b.z && a.x < b.x)));
  }
  // The floor minus the erosion by the agent radius along its outer edge: 2 to 3 cells of 0.3 m
  // (the raster half's rounding of 0.6 m) on each side, a little less around the corner pillar.
  CHECK(result.stats.walkableAreaM2 <= 28.8 * 28.8 + 1e-3);
  CHECK(result.stats.walkableAreaM2 >= 0.99 * 28.2 * 28.2);
  CHECK(progress.size() == 16);
  CHECK(progress.back() == std::pair<int32_t, int32_t>{16, 16});
  for (const char* key : {"bake", "voxelize", "regions", "contours", "polygons", "detail", "assemble", "compress"}) {
    CHECK(result.stats.timingsMs.count(key) == 1);
  }
  auto file = nav::parseNavFile(fileBytes(result));
  REQUIRE(file.ok());
  for (size_t i = 0; i < file.value().tiles.size(); ++i) CHECK(file.value().loadTile(i).ok());
}

TEST_CASE("bakeLevel output is byte-identical on 1 and 2 threads and across runs", "[bake][mesh][tiled][determinism]") {
  const auto mesh = nav::test::makeFloorMesh(30.0f, 10);
  const auto config = planeConfig();
  nav::bake::BakeOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = fileBytes(bakeOrFail(mesh, config, one));
  const auto b = fileBytes(bakeOrFail(mesh, config, two));
  const auto c = fileBytes(bakeOrFail(mesh, config, two));
  CHECK(a == b);
  CHECK(b == c);
}

TEST_CASE("a densely tessellated floor (Morton-built scene, split preparation) bakes to the same tiles as a coarse one",
          "[bake][mesh][tiled][determinism]") {
  // 200 triangles on 100 x 100 cells of floor take the SAH builder; 24,200 (2.42 a cell of their
  // projected area) the Morton one (kMortonTrianglesPerCell), and on two threads the split
  // preparation (kParallelPrepareTriangles).
  // The floor is the same surface, so every tile must come out equal.
  const auto coarse = nav::test::makeFloorMesh(30.0f, 10);
  const auto dense = nav::test::makeFloorMesh(30.0f, 110);
  const auto config = planeConfig();
  nav::bake::BakeOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const auto coarseBake = bakeOrFail(coarse, config, two);
  const auto denseBytes = fileBytes(bakeOrFail(dense, config, one));
  CHECK(denseBytes == fileBytes(bakeOrFail(dense, config, two)));
  auto a = nav::parseNavFile(fileBytes(coarseBake));
  auto b = nav::parseNavFile(denseBytes);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  REQUIRE(a.value().tiles.size() == 16);
  REQUIRE(b.value().tiles.size() == a.value().tiles.size());
  for (size_t i = 0; i < a.value().tiles.size(); ++i) {
    auto tileA = a.value().loadTile(i);
    auto tileB = b.value().loadTile(i);
    REQUIRE(tileA.ok());
    REQUIRE(tileB.ok());
    CHECK(tileA.value() == tileB.value());
    CHECK(a.value().tiles[i].inputHash != b.value().tiles[i].inputHash);  // different triangles
  }
}

/// A full two-thread bake of the 30 m floor and its parsed file, the input of incremental bakes.
struct Baseline {
  nav::bake::InputMesh mesh = nav::test::makeFloorMesh(30.0f, 10);
  nav::BakeConfig config = planeConfig();
  nav::bake::BakeResult full;
  nav::NavFile previous;
  nav::bake::BakeOptions options;  ///< two threads, previous = the full bake

  Baseline() {
    options.threads = 2;
    full = bakeOrFail(mesh, config, options);
    auto parsed = nav::parseNavFile(fileBytes(full));
    REQUIRE(parsed.ok());
    previous = std::move(parsed).value();
    options.previous = &previous;
  }
};

TEST_CASE("an incremental bake of the same input reuses every tile, same bytes", "[bake][mesh][tiled][incremental]") {
  Baseline base;
  const auto& [mesh, config, full, previous, options] = base;
  const auto again = bakeOrFail(mesh, config, options);
  CHECK(again.stats.tilesReused == full.stats.tilesTotal);
  CHECK(again.stats.tilesBaked == 0);
  CHECK(fileBytes(again) == fileBytes(full));

  SECTION("a config change rebakes everything") {
    nav::BakeConfig changed = config;
    changed.maxEdgeErrorCells = 1.0f;
    const auto rebaked = bakeOrFail(mesh, changed, options);
    CHECK(rebaked.stats.tilesReused == 0);
  }
}

TEST_CASE("a tile with geometry but no polygon is written, so an incremental bake reuses it", "[bake][mesh][tiled][incremental]") {
  // The 30 m floor (tile columns 0..3) and a lone 2 m wall in column 4: nothing walkable there.
  nav::bake::InputMesh mesh = nav::test::makeFloorMesh(30.0f, 10);
  const nav::Vec3 wall[4] = {{45, 0, 2}, {45, 2, 2}, {45, 2, 3}, {45, 0, 3}};
  for (const int corner : {0, 1, 2, 0, 2, 3}) {
    mesh.indices.push_back(uint32_t(mesh.verts.size()));
    mesh.verts.push_back(wall[corner]);
    mesh.bounds.expand(wall[corner]);
  }
  mesh.triAreas.insert(mesh.triAreas.end(), 2, nav::kAreaGround);
  const nav::BakeConfig config = planeConfig();
  nav::bake::BakeOptions options;
  options.threads = 2;
  const auto full = bakeOrFail(mesh, config, options);
  REQUIRE(full.header.grid.tilesX == 5);
  const auto wallTile = std::find_if(full.tiles.begin(), full.tiles.end(),
                                     [](const nav::EncodedTile& t) { return t.record.x == 4 && t.record.z == 0; });
  REQUIRE(wallTile != full.tiles.end());
  CHECK(wallTile->record.polygonCount == 0);
  CHECK(wallTile->record.walkableAreaM2 == 0);
  CHECK(full.stats.tilesBaked == full.stats.tilesTotal);
  CHECK(full.stats.tilesTotal == int32_t(full.tiles.size()));
  auto parsed = nav::parseNavFile(fileBytes(full));
  REQUIRE(parsed.ok());
  const nav::NavFile previous = std::move(parsed).value();
  for (size_t i = 0; i < previous.tiles.size(); ++i) CHECK(previous.loadTile(i).ok());

  options.previous = &previous;
  const auto again = bakeOrFail(mesh, config, options);
  CHECK(again.stats.tilesBaked == 0);  // the wall tile too: its input hash is in the file
  CHECK(again.stats.tilesReused == full.stats.tilesTotal);
  CHECK(fileBytes(again) == fileBytes(full));
}

TEST_CASE("changing one triangle rebakes only the tiles it reaches", "[bake][mesh][tiled][incremental]") {
  Baseline base;
  const auto& [mesh, config, full, previous, options] = base;

  // Move one vertex of a triangle near the middle (quad 4, 4) a little within the floor plane.
  auto edited = mesh;
  const size_t triangle = 2 * (4 * 10 + 4);
  edited.verts[edited.indices[3 * triangle]].x += 0.2f;
  edited.verts[edited.indices[3 * triangle]].z += 0.1f;

  auto level = nav::bake::RasterLevel::create(edited, config);
  REQUIRE(level.ok());
  std::set<std::pair<int32_t, int32_t>> reached;
  const auto grid = nav::bake::tileGridFor(edited, config);
  for (int32_t z = 0; z < grid.tilesZ; ++z) {
    for (int32_t x = 0; x < grid.tilesX; ++x) {
      const auto tris = level.value()->trianglesInTile(level.value()->tileRect(x, z));
      if (std::find(tris.begin(), tris.end(), uint32_t(triangle)) != tris.end()) reached.insert({x, z});
    }
  }
  REQUIRE(!reached.empty());
  REQUIRE(reached.size() < 16);

  const auto incremental = bakeOrFail(edited, config, options);
  CHECK(incremental.stats.tilesBaked == int32_t(reached.size()));
  CHECK(incremental.stats.tilesReused == 16 - int32_t(reached.size()));
  // And the result is exactly a full bake of the edited input.
  nav::bake::BakeOptions fresh;
  fresh.threads = 1;
  CHECK(fileBytes(incremental) == fileBytes(bakeOrFail(edited, config, fresh)));
}

TEST_CASE("bakeLevel rejects a bad config, an empty mesh and a level too large for the format", "[bake][mesh][tiled]") {
  const auto mesh = nav::test::makeFloorMesh(30.0f, 2);
  nav::BakeConfig bad = planeConfig();
  bad.cellSizeM = -1;
  auto r = nav::bake::bakeLevel(mesh, bad, {});
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message.find("cellSizeM") != std::string::npos);

  r = nav::bake::bakeLevel(nav::bake::InputMesh{}, planeConfig(), {});
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().kind == nav::ErrorKind::InvalidInput);

  const auto huge = nav::test::makeFloorMesh(100000.0f, 1);  // 100 km at 0.1 m cells
  nav::BakeConfig fine;
  fine.tileSizeCells = 16;
  r = nav::bake::bakeLevel(huge, fine, {});
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().kind == nav::ErrorKind::Limit);
  CHECK(r.error().message.find("cell size") != std::string::npos);
}

}  // namespace
