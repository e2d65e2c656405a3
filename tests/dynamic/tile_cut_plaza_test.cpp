/// @file tile_cut_plaza_test.cpp
/// cutTile on tiles of the baked plaza (samples/levels/plaza.glb, default config, baked in
/// memory once per process): a box cut out of open ground in one tile and one across a tile
/// border pass validation and NavMesh::prepareTile; with the cut tiles swapped in, findPath
/// leads round the box (no straight-path segment crosses it) and findNearestPoly finds nothing
/// inside it; 500 seeded random footprints over baked tiles (pillars included) always give
/// tiles that pass every check.

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <vector>

#include "nav/dynamic/tile_cut.h"
#include "nav/format/container.h"
#include "nav/runtime/nav_mesh.h"
#include "nav/runtime/nav_query.h"
#include "sample_bake.h"
#include "tile_cut_checks.h"

namespace {

using namespace nav;
using dynamic::CutParams;
using dynamic::Footprint;

/// plaza.glb baked with the default config, once per test process.
const NavFile& plazaFile() {
  static const NavFile file = nav::test::bakeSampleNavFile("plaza.glb");
  return file;
}

/// A baked tile with the params that cut it.
struct PlazaTile {
  TileData tile;
  CutParams params;
  int winding = 1;  ///< the sign of the baked polygons' XZ area
};

PlazaTile loadTile(int32_t tx, int32_t tz) {
  const NavFile& file = plazaFile();
  const int64_t index = file.findTile(tx, tz, 0);
  REQUIRE(index >= 0);
  Result<TileData> tile = file.loadTile(size_t(index));
  REQUIRE(tile.ok());
  PlazaTile out;
  out.tile = std::move(tile).value();
  REQUIRE(!out.tile.polys.empty());
  out.params = dynamic::cutParamsFor(file.header.grid, tx, tz, file.header.config.maxVertsPerPoly);
  out.winding = nav::test::twiceAreaXZ(out.tile, out.tile.polys[0]) > 0 ? 1 : -1;
  return out;
}

/// The grid cell (tile) holding world (x, z).
std::pair<int32_t, int32_t> tileOf(float x, float z) {
  const TileGrid& grid = plazaFile().header.grid;
  return {int32_t(std::floor((x - grid.originX) / grid.tileSizeM)),
          int32_t(std::floor((z - grid.originZ) / grid.tileSizeM))};
}

/// Cuts `footprints` out of tile (tx, tz), checks the result and returns it.
TileData cutChecked(int32_t tx, int32_t tz, const std::vector<Footprint>& footprints) {
  const PlazaTile baked = loadTile(tx, tz);
  Result<TileData> cut = dynamic::cutTile(baked.tile, footprints, baked.params);
  REQUIRE(cut.ok());
  CHECK(nav::test::cutTileProblem(cut.value(), footprints, baked.params, baked.winding) == "");
  CHECK(runtime::NavMesh::prepareTile(cut.value()).ok());
  return std::move(cut).value();
}

/// Finds the straight path a -> b on `mesh` and checks that no segment crosses `footprint`.
void checkPathRound(const runtime::NavMesh& mesh, const Vec3& a, const Vec3& b, const Footprint& footprint) {
  runtime::NavQuery query(mesh);
  const runtime::QueryFilter filter;
  const runtime::NearestPoly start = query.findNearestPoly(a, filter);
  const runtime::NearestPoly end = query.findNearestPoly(b, filter);
  REQUIRE(start.status == runtime::QueryStatus::Ok);
  REQUIRE(end.status == runtime::QueryStatus::Ok);
  std::vector<runtime::PolyRef> corridor;
  const runtime::PathResult path = query.findPath(start.ref, end.ref, start.point, end.point, filter, corridor);
  REQUIRE(path.status == runtime::QueryStatus::Ok);
  REQUIRE(path.complete());
  std::vector<runtime::PathCorner> corners;
  REQUIRE(query.findStraightPath(start.point, end.point, corridor, corners).status == runtime::QueryStatus::Ok);
  REQUIRE(corners.size() >= 3);  // it has to turn round the box
  for (size_t i = 0; i + 1 < corners.size(); ++i) {
    INFO("segment " << i << " (" << corners[i].pos.x << ", " << corners[i].pos.z << ") -> (" << corners[i + 1].pos.x
                    << ", " << corners[i + 1].pos.z << ")");
    CHECK_FALSE(nav::test::segmentCrossesOutline(footprint.outline, corners[i].pos, corners[i + 1].pos, 0.01));
  }
  // Nothing is found inside the box.
  const runtime::NearestPoly inside = query.findNearestPoly(
      Vec3{0.5f * (a.x + b.x), 0.5f * (a.y + b.y), 0.5f * (a.z + b.z)}, Vec3{0.2f, 1.0f, 0.2f}, filter);
  if (inside.status == runtime::QueryStatus::Ok)
    CHECK_FALSE(nav::test::insideOutline(footprint.outline, inside.point, 0.01));
}

std::unique_ptr<runtime::NavMesh> plazaMesh() {
  Result<std::unique_ptr<runtime::NavMesh>> mesh = runtime::NavMesh::fromNavFile(plazaFile());
  REQUIRE(mesh.ok());
  return std::move(mesh).value();
}

/// A small deterministic generator (splitmix64), the same on every platform.
struct Random {
  uint64_t state;
  uint64_t next() {
    uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  float uniform(float lo, float hi) { return lo + (hi - lo) * float(next() >> 11) * float(1.0 / 9007199254740992.0); }
};

/// A random convex footprint: 3 .. 12 points on a turned ellipse.
Footprint randomFootprint(Random& random, const CutParams& params) {
  Footprint f;
  const int n = 3 + int(random.next() % 10);
  const float cx = random.uniform(params.tileMinX - 2, params.tileMinX + params.tileSizeM + 2);
  const float cz = random.uniform(params.tileMinZ - 2, params.tileMinZ + params.tileSizeM + 2);
  const float rx = random.uniform(0.05f, 5), rz = random.uniform(0.05f, 5), turn = random.uniform(0, 3.14159f);
  for (int i = 0; i < n; ++i) {
    const float angle = 6.2831853f * float(i) / float(n) + random.uniform(0, 0.3f);
    const float ex = rx * std::cos(angle), ez = rz * std::sin(angle);
    f.outline.push_back(
        Vec3{cx + ex * std::cos(turn) - ez * std::sin(turn), 0, cz + ex * std::sin(turn) + ez * std::cos(turn)});
  }
  const bool above = random.next() % 8 == 0;
  f.minYM = above ? 1.0f : -1.0f;
  f.maxYM = above ? 3.0f : 2.0f;
  return f;
}

}  // namespace

TEST_CASE("cutTile on the plaza: a box on open ground sends paths round it", "[dynamic][cut][plaza]") {
  const TileGrid& grid = plazaFile().header.grid;
  const auto [tx, tz] = tileOf(7, 7);  // open ground between the centre and the pillar circle
  const float cx = grid.originX + (float(tx) + 0.5f) * grid.tileSizeM,
              cz = grid.originZ + (float(tz) + 0.5f) * grid.tileSizeM;
  const Footprint box = nav::test::boxFootprint(cx, cz, 1.5f, 1.5f, 0.3f, -1, 2);
  const PlazaTile baked = loadTile(tx, tz);
  const TileData cut = cutChecked(tx, tz, {box});
  CHECK(walkableAreaXZ(cut) == Approx(walkableAreaXZ(baked.tile) - 9).margin(1e-3));
  std::unique_ptr<runtime::NavMesh> mesh = plazaMesh();
  REQUIRE(mesh->replaceTile(cut).ok());
  checkPathRound(*mesh, Vec3{cx - 4, 0, cz}, Vec3{cx + 4, 0, cz}, box);
}

TEST_CASE("cutTile on the plaza: a box across a tile border, cut from both tiles", "[dynamic][cut][plaza]") {
  const TileGrid& grid = plazaFile().header.grid;
  const auto [tx, tz] = tileOf(7, 7);
  const float borderX = grid.originX + float(tx + 1) * grid.tileSizeM;
  const float cz = grid.originZ + (float(tz) + 0.5f) * grid.tileSizeM;
  const Footprint box = nav::test::boxFootprint(borderX, cz, 1.5f, 1.5f, 0, -1, 2);
  std::unique_ptr<runtime::NavMesh> mesh = plazaMesh();
  REQUIRE(mesh->replaceTile(cutChecked(tx, tz, {box})).ok());
  REQUIRE(mesh->replaceTile(cutChecked(tx + 1, tz, {box})).ok());
  checkPathRound(*mesh, Vec3{borderX, 0, cz - 4}, Vec3{borderX, 0, cz + 4}, box);
}

namespace {

/// One random case: 1 .. maxFootprints footprints, a polygon size limit, and one more footprint
/// to cut the result with again.
struct FuzzCase {
  std::vector<Footprint> footprints;
  CutParams params;
  std::vector<Footprint> more;
};

FuzzCase drawCase(Random& random, const PlazaTile& tile, int maxFootprints = 3) {
  FuzzCase c;
  const int count = 1 + int(random.next() % uint64_t(maxFootprints));
  for (int k = 0; k < count; ++k) c.footprints.push_back(randomFootprint(random, tile.params));
  c.params = tile.params;
  c.params.maxVertsPerPoly = 3 + int(random.next() % 6);
  c.more.push_back(randomFootprint(random, tile.params));
  return c;
}

/// Open ground, a pillar's tile, and a corner tile with the perimeter wall.
std::vector<PlazaTile> fuzzTiles() {
  std::vector<PlazaTile> tiles;
  for (const auto& [tx, tz] : {tileOf(7, 7), tileOf(30, 0), tileOf(-45, -45)}) tiles.push_back(loadTile(tx, tz));
  return tiles;
}

/// Cuts the case, checks the result, cuts it again and checks that (many T-junctions, collinear
/// vertices, slivers' neighbours).
void runCase(const PlazaTile& tile, const FuzzCase& c) {
  Result<TileData> cut = dynamic::cutTile(tile.tile, c.footprints, c.params);
  REQUIRE(cut.ok());
  REQUIRE(nav::test::cutTileProblem(cut.value(), c.footprints, c.params, tile.winding) == "");
  REQUIRE(runtime::NavMesh::prepareTile(cut.value()).ok());
  CHECK(walkableAreaXZ(cut.value()) <= walkableAreaXZ(tile.tile) + 1e-3);
  Result<TileData> again = dynamic::cutTile(cut.value(), c.more, c.params);
  REQUIRE(again.ok());
  REQUIRE(nav::test::cutTileProblem(again.value(), c.more, c.params, tile.winding) == "");
  REQUIRE(runtime::NavMesh::prepareTile(again.value()).ok());
}

}  // namespace

TEST_CASE("cutTile on the plaza: 500 random footprints always give valid tiles", "[dynamic][cut][plaza][fuzz]") {
  const std::vector<PlazaTile> tiles = fuzzTiles();
  Random random{20251224};
  for (int run = 0; run < 500; ++run) {
    const PlazaTile& tile = tiles[size_t(run) % tiles.size()];
    const FuzzCase c = drawCase(random, tile);
    INFO("run " << run << ", maxVertsPerPoly " << c.params.maxVertsPerPoly);
    runCase(tile, c);
  }
}

TEST_CASE("cutTile on the plaza: the random cases that once failed", "[dynamic][cut][plaza][fuzz]") {
  struct Replay {
    uint64_t seed;
    int run;
    int maxFootprints;
  };
  // Seed 99, run 3533: the second cut left a sliver triangle whose corner lies within the splice
  // tolerance of its neighbour's shared edge; splicing it in made that neighbour overlap the
  // sliver, and splitting the dented polygon gave an inside-out piece. Seed 17, run 12388 (up to
  // 6 footprints): a footprint edge crossed two edges 0.05 mm apart near their common corner;
  // welding the two crossings (then 0.05 mm apart at most) moved one off its edge and dented a
  // polygon by 0.1 mm.
  const std::vector<PlazaTile> tiles = fuzzTiles();
  for (const Replay& replay : {Replay{99, 3533, 3}, Replay{17, 12388, 6}}) {
    Random random{replay.seed};
    for (int run = 0; run <= replay.run; ++run) {
      const PlazaTile& tile = tiles[size_t(run) % tiles.size()];
      const FuzzCase c = drawCase(random, tile, replay.maxFootprints);
      if (run < replay.run) continue;
      INFO("seed " << replay.seed << ", run " << run);
      runCase(tile, c);
    }
  }
}
