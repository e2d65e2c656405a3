/// @file raster_scenes_test.cpp
/// The raster half on analytic scenes (default paper config: 0.1 m cells, agent 2 m tall,
/// 0.5 m radius, 0.5 m climb, 30 degree slope): walkable where expected and nowhere else.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <thread>
#include <tuple>

#include "raster_scene.h"
#include "contours.h"
#include "tiled_bake.h"

using nav::Vec3;
using nav::test::rasterize;
using nav::test::SceneBuilder;

namespace {

constexpr float kPi = 3.14159265f;

/// A 20 x 10 m ground with a ramp of `angleDeg` rising along +x from x = 6 over 4 m of run,
/// then a landing up to x = 16.
nav::bake::InputMesh rampScene(float angleDeg) {
  const float top = 4.0f * std::tan(angleDeg * kPi / 180.0f);
  SceneBuilder scene;
  scene.floor(0, 0, 6, 10, 0);
  scene.quad({6, 0, 0}, {6, 0, 10}, {10, top, 10}, {10, top, 0}, {0, 1, 0});
  scene.box({10, -0.2f, 0}, {16, top, 10});
  return scene.mesh();
}

/// A floor 0 .. 5 m and a 6 m wide step box of height `stepM` beside it.
nav::bake::InputMesh stepScene(float stepM) {
  SceneBuilder scene;
  scene.floor(0, 0, 5, 10, 0);
  scene.box({5, -0.2f, 0}, {11, stepM, 10});
  return scene.mesh();
}

}  // namespace

TEST_CASE("a flat floor is walkable inside and eroded at its edges", "[bake][raster]") {
  SceneBuilder scene;
  scene.floor(0, 0, 10, 10, 0);
  const auto r = rasterize(scene.mesh());
  REQUIRE(r.level);
  CHECK(r.walkable(5, 0, 5));
  CHECK(r.walkable(1.0f, 0, 5));
  CHECK_FALSE(r.walkable(0.3f, 0, 5));  // within the agent radius of the drop at the edge
  CHECK_FALSE(r.walkable(-1, 0, 5));    // outside the floor
  const auto span = r.walkableSpanAt(5, 0, 5);
  REQUIRE(span);
  CHECK(r.field.spans[*span].clearance >= r.field.walkableHeightCells);
}

TEST_CASE("a 25 degree ramp is walkable and a 35 degree one is not", "[bake][raster][slope]") {
  const auto gentleMesh = rampScene(25);
  const auto gentle = rasterize(gentleMesh);
  const float gentleMidY = 2.0f * std::tan(25 * kPi / 180);
  CHECK(gentle.walkable(8, gentleMidY, 5));
  CHECK(gentle.connected({3, 0, 5}, {13, 4 * std::tan(25 * kPi / 180), 5}));

  const auto steepMesh = rampScene(35);
  const auto steep = rasterize(steepMesh);
  const float steepMidY = 2.0f * std::tan(35 * kPi / 180);
  CHECK_FALSE(steep.walkable(8, steepMidY, 5));
  CHECK(steep.walkable(3, 0, 5));
  CHECK(steep.walkable(13, 4 * std::tan(35 * kPi / 180), 5));
  CHECK_FALSE(steep.connected({3, 0, 5}, {13, 4 * std::tan(35 * kPi / 180), 5}));
}

TEST_CASE("a 0.4 m step is climbable and a 0.7 m step is not", "[bake][raster][climb]") {
  const auto lowMesh = stepScene(0.4f);
  const auto low = rasterize(lowMesh);
  CHECK(low.walkable(2.5f, 0, 5));
  CHECK(low.walkable(8, 0.4f, 5));
  CHECK(low.connected({2.5f, 0, 5}, {8, 0.4f, 5}));

  const auto highMesh = stepScene(0.7f);
  const auto high = rasterize(highMesh);
  CHECK(high.walkable(2.5f, 0, 5));
  CHECK(high.walkable(8, 0.7f, 5));
  CHECK_FALSE(high.connected({2.5f, 0, 5}, {8, 0.7f, 5}));
}

TEST_CASE("a 5 cm wall and a one-sided wall quad both block", "[bake][raster][walls]") {
  const Vec3 west{2.5f, 0, 5}, east{7.5f, 0, 5};
  SceneBuilder open;
  open.floor(0, 0, 10, 10, 0);
  const auto openField = rasterize(open.mesh());
  REQUIRE(openField.connected(west, east));  // control: without a wall the sides join

  SceneBuilder thin;
  thin.floor(0, 0, 10, 10, 0);
  thin.box({5.06f, 0, -0.5f}, {5.11f, 2.0f, 10.5f});  // between two cell centres: no ray hits its top
  const auto thinField = rasterize(thin.mesh());
  CHECK(thinField.walkable(west.x, 0, west.z));
  CHECK(thinField.walkable(east.x, 0, east.z));
  CHECK_FALSE(thinField.connected(west, east));

  SceneBuilder quad;
  quad.floor(0, 0, 10, 10, 0);
  quad.quad({5.03f, 0, -0.5f}, {5.03f, 2.0f, -0.5f}, {5.03f, 2.0f, 10.5f}, {5.03f, 0, 10.5f}, {-1, 0, 0});
  const auto quadField = rasterize(quad.mesh());
  CHECK(quadField.walkable(west.x, 0, west.z));
  CHECK(quadField.walkable(east.x, 0, east.z));
  CHECK_FALSE(quadField.connected(west, east));
}

TEST_CASE("a 1.5 m ceiling blocks and a 2.4 m ceiling does not", "[bake][raster][clearance]") {
  SceneBuilder low;
  low.floor(0, 0, 10, 10, 0).ceiling(3, 3, 7, 7, 1.5f);
  const auto lowField = rasterize(low.mesh());
  CHECK_FALSE(lowField.walkable(5, 0, 5));
  CHECK(lowField.walkable(1.5f, 0, 5));

  SceneBuilder high;
  high.floor(0, 0, 10, 10, 0).ceiling(3, 3, 7, 7, 2.4f);
  const auto highField = rasterize(high.mesh());
  const auto span = highField.walkableSpanAt(5, 0, 5);
  REQUIRE(span);
  CHECK(highField.field.spans[*span].clearance >= 20);
  CHECK(highField.field.spans[*span].clearance <= 24);
}

TEST_CASE("a hole in the floor is not walkable and is eroded around", "[bake][raster][hole]") {
  SceneBuilder scene;
  scene.floor(0, 0, 4, 10, 0).floor(6, 0, 10, 10, 0).floor(4, 0, 6, 4, 0).floor(4, 6, 6, 10, 0);
  const auto r = rasterize(scene.mesh());
  CHECK_FALSE(r.walkable(5, 0, 5));
  CHECK_FALSE(r.walkable(3.8f, 0, 5));  // 0.2 m from the hole's edge
  CHECK(r.walkable(2.5f, 0, 5));
  CHECK(r.connected({2.5f, 0, 5}, {7.5f, 0, 5}));  // around the hole
}

TEST_CASE("erosion by a 0.5 m radius removes 5 cells next to a wall", "[bake][raster][erode]") {
  SceneBuilder scene;
  scene.floor(0, 0, 10, 10, 0).box({5.05f, 0, -0.5f}, {5.5f, 2.5f, 10.5f});
  const auto r = rasterize(scene.mesh());
  // The wall face (x = 5.05) lies inside cell [5.0, 5.1), which is solid. Walk west from the
  // next cell along z = 5 and count the eroded cells before the first walkable one.
  CHECK_FALSE(r.walkable(5.05f, 0, 5));
  int eroded = 0;
  for (int i = 0; i < 20 && !r.walkable(4.95f - 0.1f * static_cast<float>(i), 0, 5); ++i) ++eroded;
  CHECK(eroded == 5);
}

TEST_CASE("a floor cut by a wall gives separate regions on each side", "[bake][raster][regions]") {
  SceneBuilder scene;
  scene.floor(0, 0, 20, 10, 0).box({10.0f, 0, -0.5f}, {10.2f, 2.5f, 10.5f});
  const auto r = rasterize(scene.mesh());
  const uint16_t west = r.regionAt(5, 0, 5), east = r.regionAt(15, 0, 5);
  CHECK(west != nav::bake::kNoRegion);
  CHECK(east != nav::bake::kNoRegion);
  CHECK(west != east);
  CHECK(r.field.regionCount >= 2);
  CHECK(r.field.maxDistance > 0);
}

TEST_CASE("regions never join two areas", "[bake][raster][regions][areas]") {
  SceneBuilder scene;
  scene.floor(0, 0, 10, 10, 0).floor(10, 0, 20, 10, 0, 2);  // ground | area 2
  const auto r = rasterize(scene.mesh());
  const auto ground = r.walkableSpanAt(5, 0, 5), water = r.walkableSpanAt(15, 0, 5);
  REQUIRE(ground);
  REQUIRE(water);
  CHECK(r.field.areas[*ground] == nav::kAreaGround);
  CHECK(r.field.areas[*water] == 2);
  CHECK(r.field.regions[*ground] != r.field.regions[*water]);
  for (size_t s = 0; s < r.field.spans.size(); ++s) {
    if (r.field.regions[s] == r.field.regions[*water]) CHECK(r.field.areas[s] == 2);
  }
}

TEST_CASE("the same tile rasterizes to identical arrays, on any thread", "[bake][raster][determinism]") {
  SceneBuilder scene;
  scene.floor(0, 0, 30, 30, 0).box({10, 0, 4}, {11, 2.5f, 26}).box({15, -0.2f, 15}, {25, 0.4f, 25});
  scene.quad({20, 0, 0}, {20, 0, 10}, {28, 3, 10}, {28, 3, 0}, {0, 1, 0});
  nav::BakeConfig config;
  config.tileSizeCells = 128;
  auto level = nav::bake::RasterLevel::create(scene.mesh(), config);
  REQUIRE(level.ok());
  const auto& raster = *level.value();
  nav::bake::RasterTimings timings;
  const auto rect = raster.tileRect(1, 1);
  auto first = raster.rasterizeTile(rect, timings);
  nav::bake::CompactHeightfield threaded;
  std::thread worker([&] {
    nav::bake::RasterTimings own;
    auto again = raster.rasterizeTile(rect, own);
    if (again.ok()) threaded = std::move(again).value();
  });
  worker.join();
  REQUIRE(first.ok());
  const auto& a = first.value();
  CHECK(a.spans.size() > 1000);
  CHECK(a.regionCount > 0);
  CHECK(a.spans.size() == threaded.spans.size());
  bool sameSpans = a.spans.size() == threaded.spans.size();
  for (size_t i = 0; sameSpans && i < a.spans.size(); ++i) {
    sameSpans = a.spans[i].floorY == threaded.spans[i].floorY && a.spans[i].clearance == threaded.spans[i].clearance &&
                a.spans[i].neighbourLayer == threaded.spans[i].neighbourLayer;
  }
  CHECK(sameSpans);
  CHECK(a.areas == threaded.areas);
  CHECK(a.distances == threaded.distances);
  CHECK(a.regions == threaded.regions);
  CHECK(a.regionCount == threaded.regionCount);
}

TEST_CASE("tile rects and the triangle index follow the global grid", "[bake][raster][tiles]") {
  SceneBuilder scene;
  scene.floor(0, 0, 10, 10, 0).floor(20, 20, 30, 30, 0);
  nav::BakeConfig config;
  config.tileSizeCells = 64;  // 6.4 m tiles
  auto level = nav::bake::RasterLevel::create(scene.mesh(), config);
  REQUIRE(level.ok());
  const auto rect = level.value()->tileRect(2, 3);
  CHECK(rect.minCellX == 128);
  CHECK(rect.minCellZ == 192);
  CHECK(rect.widthCells == 64);
  CHECK(rect.borderCells == 8);  // ceil(0.5 / 0.1) + 3
  CHECK(level.value()->trianglesInTile(level.value()->tileRect(0, 0)) == std::vector<uint32_t>{0, 1});
  CHECK(level.value()->trianglesInTile(level.value()->tileRect(4, 4)) == std::vector<uint32_t>{2, 3});
  CHECK(level.value()->trianglesInTile(level.value()->tileRect(2, 0)).empty());
}

namespace {

/// Random triangles (most small, some long slivers) over an extentM x extentM square.
nav::bake::InputMesh triangleSoup(std::mt19937& rng, float extentM, int triangles) {
  nav::bake::InputMesh mesh;
  std::uniform_real_distribution<float> at(0.0f, extentM), offset(-2.0f, 2.0f), height(0.0f, 3.0f);
  for (int t = 0; t < triangles; ++t) {
    const float x = at(rng), z = at(rng), reach = (t % 10 == 0) ? 8.0f : 1.0f;
    for (int k = 0; k < 3; ++k) {
      const Vec3 v{std::clamp(x + offset(rng) * reach, 0.0f, extentM), height(rng),
                   std::clamp(z + offset(rng) * reach, 0.0f, extentM)};
      mesh.indices.push_back(static_cast<uint32_t>(mesh.verts.size()));
      mesh.verts.push_back(v);
      mesh.bounds.expand(v);
    }
    mesh.triAreas.push_back(nav::kAreaGround);
  }
  return mesh;
}

/// `triangles` up-facing floor triangles 2 cm to 35 cm across at random over [1, extentM - 1]^2,
/// heights 0 .. 0.3 m: many are smaller than a cell and lie between the ray sample points, some
/// cover only a floor-edge sub-sample of a cell.
nav::bake::InputMesh tinyFloorTriangles(std::mt19937& rng, float extentM, int triangles) {
  nav::bake::InputMesh mesh;
  std::uniform_real_distribution<float> at(1.0f, extentM - 1.0f), size(0.02f, 0.35f), unit(-1.0f, 1.0f),
      height(0.0f, 0.3f);
  for (int t = 0; t < triangles; ++t) {
    const float x = at(rng), z = at(rng), s = size(rng), y = height(rng);
    Vec3 v[3];
    for (Vec3& p : v) p = {x + s * unit(rng), y, z + s * unit(rng)};
    // Counter-clockwise seen from above (an up-facing normal): swap two corners if needed.
    const float normalY = (v[1].z - v[0].z) * (v[2].x - v[0].x) - (v[1].x - v[0].x) * (v[2].z - v[0].z);
    if (normalY < 0) std::swap(v[1], v[2]);
    for (const Vec3& p : v) {
      mesh.indices.push_back(static_cast<uint32_t>(mesh.verts.size()));
      mesh.verts.push_back(p);
      mesh.bounds.expand(p);
    }
    mesh.triAreas.push_back(nav::kAreaGround);
  }
  return mesh;
}

/// Every triangle whose XZ box reaches tile `rect` (border included), ascending: what
/// trianglesInTile must list.
std::vector<uint32_t> bruteForceTileTriangles(const nav::bake::InputMesh& mesh, const nav::BakeConfig& config,
                                              const nav::bake::TileCellRect& rect) {
  const float cs = config.cellSizeM;
  const float minX = mesh.bounds.min.x + static_cast<float>(rect.minCellX - rect.borderCells) * cs;
  const float minZ = mesh.bounds.min.z + static_cast<float>(rect.minCellZ - rect.borderCells) * cs;
  const float maxX = minX + static_cast<float>(rect.widthCells + 2 * rect.borderCells) * cs;
  const float maxZ = minZ + static_cast<float>(rect.depthCells + 2 * rect.borderCells) * cs;
  std::vector<uint32_t> found;
  for (uint32_t t = 0; t < mesh.triangleCount(); ++t) {
    nav::Aabb box;
    for (int k = 0; k < 3; ++k) box.expand(mesh.verts[mesh.indices[3 * t + k]]);
    if (box.max.x >= minX && box.min.x <= maxX && box.max.z >= minZ && box.min.z <= maxZ) found.push_back(t);
  }
  return found;
}

}  // namespace

TEST_CASE("tile triangle lists are the brute-force lists, on few tiles and on many", "[bake][raster][tiles]") {
  // 6.4 m tiles: a 20 m level covers 4 x 4 tiles (each tile tests every triangle, and one pass
  // lists every tile at once), a 60 m one 10 x 10 (the bucket index); both must list exactly
  // the triangles whose box reaches the tile. The 20,000-triangle levels are prepared on two
  // threads, where the lists or the index are made on the second one while Embree builds.
  std::mt19937 rng(11);
  for (const auto& [extentM, triangles, buildThreads] : {std::tuple{20.0f, 3000, 1}, std::tuple{60.0f, 3000, 1},
                                                         std::tuple{20.0f, 20000, 2}, std::tuple{60.0f, 20000, 2}}) {
    const nav::bake::InputMesh mesh = triangleSoup(rng, extentM, triangles);
    nav::BakeConfig config;
    config.tileSizeCells = 64;
    auto level = nav::bake::RasterLevel::create(mesh, config, buildThreads);
    REQUIRE(level.ok());
    const auto grid = nav::bake::tileGridFor(mesh, config);
    // All lists at once only where there is no index: the 4 x 4 level.
    const auto everyTile = level.value()->trianglesOfEveryTile(grid);
    REQUIRE(everyTile.has_value() == (grid.tilesX * grid.tilesZ <= 16));
    size_t listed = 0;
    for (int32_t z = 0; z < grid.tilesZ; ++z) {
      for (int32_t x = 0; x < grid.tilesX; ++x) {
        const auto rect = level.value()->tileRect(x, z);
        const std::vector<uint32_t> expected = bruteForceTileTriangles(mesh, config, rect);
        INFO("extent " << extentM << ", " << triangles << " triangles, tile " << x << ", " << z);
        CHECK(level.value()->trianglesInTile(rect) == expected);
        CHECK(level.value()->triangleCountBound(rect) >= expected.size());
        if (everyTile) CHECK((*everyTile)[static_cast<size_t>(x + z * grid.tilesX)] == expected);
        listed += expected.size();
      }
    }
    CHECK(listed > size_t(triangles));  // tiles overlap by their borders
  }
}

namespace {

/// Rasterizes `scene` with no erosion and no ledge filter, so the raw floor coverage is visible.
nav::test::RasterizedScene rasterizeRawCoverage(const SceneBuilder& scene) {
  auto config = nav::test::singleTileConfig();
  config.agentRadiusM = 0;
  config.filterLedgeSpans = false;
  return rasterize(scene.mesh(), config);
}

}  // namespace

TEST_CASE("cells a floor only partly covers still get its span (edge sub-samples)", "[bake][raster][edges]") {
  // The floor ends at x = 5.04: the centre ray of cell [5.0, 5.1) misses it, the sub-sample at
  // the middle of its -x side does not.
  SceneBuilder scene;
  scene.floor(0, 0, 5.04f, 10, 0);
  const auto r = rasterizeRawCoverage(scene);
  CHECK(r.walkable(4.95f, 0, 5));
  CHECK(r.walkable(5.02f, 0, 5));
  CHECK_FALSE(r.walkable(5.15f, 0, 5));
}

TEST_CASE("a diagonal floor edge covers the cells whose side middle it reaches, and no cell beyond",
          "[bake][raster][edges]") {
  // The floor's edge is the line x + z = 10.08. Cell [5.0, 5.1) x [5.0, 5.1): its centre (10.1)
  // is off the floor, its -x and -z neighbours' centres (10.0) are on it, and the middle of its
  // -x side (5.005, 5.05: 10.055) is on it too. Cell [5.1, 5.2) x [5.0, 5.1) starts at 10.1:
  // the floor does not reach it at all.
  SceneBuilder scene;
  scene.triangle({0, 0, 0}, {0, 0, 10.08f}, {10.08f, 0, 0});
  const auto r = rasterizeRawCoverage(scene);
  CHECK(r.walkable(4.95f, 0, 5.05f));
  CHECK(r.walkable(5.05f, 0, 5.05f));
  CHECK_FALSE(r.walkable(5.15f, 0, 5.05f));
  CHECK_FALSE(r.walkable(5.15f, 0, 5.15f));
}

TEST_CASE("small islands lose their region, larger ones keep it", "[bake][raster][regions]") {
  SceneBuilder scene;
  scene.floor(0, 0, 20, 10, 0);
  scene.box({3, -0.2f, 3}, {4.6f, 1.0f, 4.6f});  // 0.6 m square once eroded: 36 cells < 64
  scene.box({10, -0.2f, 3}, {13, 1.0f, 6});      // 2 m square once eroded: 400 cells
  const auto r = rasterize(scene.mesh());
  REQUIRE(r.walkable(3.8f, 1.0f, 3.8f));
  CHECK(r.regionAt(3.8f, 1.0f, 3.8f) == nav::bake::kNoRegion);
  CHECK(r.regionAt(11.5f, 1.0f, 4.5f) != nav::bake::kNoRegion);
  CHECK(r.regionAt(16, 0, 5) != nav::bake::kNoRegion);
}

TEST_CASE("RasterLevel::create rejects malformed meshes", "[bake][raster][errors]") {
  SceneBuilder scene;
  scene.floor(0, 0, 10, 10, 0);
  auto nanVertex = scene.mesh();
  nanVertex.verts[1].y = std::nanf("");
  CHECK_FALSE(nav::bake::RasterLevel::create(nanVertex, nav::BakeConfig{}).ok());
  auto badIndex = scene.mesh();
  badIndex.indices[2] = 99;
  CHECK_FALSE(nav::bake::RasterLevel::create(badIndex, nav::BakeConfig{}).ok());
  auto missingAreas = scene.mesh();
  missingAreas.triAreas.pop_back();
  CHECK_FALSE(nav::bake::RasterLevel::create(missingAreas, nav::BakeConfig{}).ok());
  auto staleBounds = scene.mesh();
  staleBounds.bounds.max.x = 5;
  CHECK_FALSE(nav::bake::RasterLevel::create(staleBounds, nav::BakeConfig{}).ok());
  nav::BakeConfig badConfig;
  badConfig.cellSizeM = -1;
  CHECK_FALSE(nav::bake::RasterLevel::create(scene.mesh(), badConfig).ok());
  CHECK(nav::bake::RasterLevel::create(scene.mesh(), nav::BakeConfig{}).ok());
}

namespace {

/// True when two compact heightfields hold the same cells, spans, links, distances and regions.
bool sameCompactField(const nav::bake::CompactHeightfield& a, const nav::bake::CompactHeightfield& b) {
  if (a.cells.size() != b.cells.size() || a.spans.size() != b.spans.size()) return false;
  for (size_t c = 0; c < a.cells.size(); ++c) {
    if (a.cells[c].firstSpan != b.cells[c].firstSpan || a.cells[c].spanCount != b.cells[c].spanCount) return false;
  }
  for (size_t s = 0; s < a.spans.size(); ++s) {
    if (a.spans[s].floorY != b.spans[s].floorY || a.spans[s].clearance != b.spans[s].clearance ||
        a.spans[s].neighbourLayer != b.spans[s].neighbourLayer) {
      return false;
    }
  }
  return a.areas == b.areas && a.distances == b.distances && a.regions == b.regions && a.linkedSpans == b.linkedSpans &&
         a.maxDistance == b.maxDistance && a.regionCount == b.regionCount;
}

/// True when two contour sets hold the same outlines, vertex for vertex.
bool sameContours(const nav::bake::ContourSet& a, const nav::bake::ContourSet& b) {
  if (a.contours.size() != b.contours.size()) return false;
  for (size_t i = 0; i < a.contours.size(); ++i) {
    const auto& va = a.contours[i].verts;
    const auto& vb = b.contours[i].verts;
    if (a.contours[i].region != b.contours[i].region || va.size() != vb.size()) return false;
    for (size_t k = 0; k < va.size(); ++k) {
      if (va[k].x != vb[k].x || va[k].y != vb[k].y || va[k].z != vb[k].z || va[k].flags != vb[k].flags) return false;
    }
  }
  return true;
}

}  // namespace

TEST_CASE("visiting only the cells that rays and walls reach gives the same tile as visiting all",
          "[bake][raster][tiles]") {
  // Rays are cast only in the cells where a ray triangle's box holds a sample point, and the
  // stages after the wall raster visit only the box of the columns that got a ray or a wall
  // piece. On tiles that the geometry covers in part (the level's edge tiles, a soup's corners)
  // that box is smaller than the tile; the heightfield and the contours must be those of rays
  // in every cell and a visit to every cell. The tiny floor triangles, many between the sample
  // points, check the first.
  SceneBuilder scene;
  scene.floor(0, 0, 30, 30, 0).box({10, 0, 4}, {11, 2.5f, 26}).box({15, -0.2f, 15}, {25, 0.4f, 25});
  scene.quad({20, 0, 0}, {20, 0, 10}, {28, 3, 10}, {28, 3, 0}, {0, 1, 0});
  std::mt19937 rng(3);
  const nav::bake::InputMesh soup = triangleSoup(rng, 12.0f, 400);
  const nav::bake::InputMesh tiny = tinyFloorTriangles(rng, 8.0f, 1500);
  int smallerBoxes = 0;
  for (const nav::bake::InputMesh* mesh : {&scene.mesh(), &soup, &tiny}) {
    nav::BakeConfig config;
    config.tileSizeCells = 64;
    auto level = nav::bake::RasterLevel::create(*mesh, config);
    REQUIRE(level.ok());
    const auto grid = nav::bake::tileGridFor(*mesh, config);
    for (int32_t z = 0; z < grid.tilesZ; ++z) {
      for (int32_t x = 0; x < grid.tilesX; ++x) {
        INFO("tile " << x << ", " << z);
        const auto rect = level.value()->tileRect(x, z);
        nav::bake::RasterTimings timings;
        auto boxed = level.value()->rasterizeTile(rect, timings);
        auto whole = level.value()->rasterizeTile(rect, timings, true);
        REQUIRE(boxed.ok());
        REQUIRE(whole.ok());
        REQUIRE(boxed.value().occupied.has_value());
        CHECK_FALSE(whole.value().occupied.has_value());
        const auto box = *boxed.value().occupied;
        if (box.empty() || (box.maxX - box.minX + 1) * (box.maxZ - box.minZ + 1) < boxed.value().width * boxed.value().depth) {
          ++smallerBoxes;
        }
        CHECK(sameCompactField(boxed.value(), whole.value()));
        std::vector<std::string> warnings;
        CHECK(sameContours(nav::bake::buildContours(boxed.value(), {}, warnings),
                           nav::bake::buildContours(whole.value(), {}, warnings)));
      }
    }
  }
  CHECK(smallerBoxes >= 4);
}
