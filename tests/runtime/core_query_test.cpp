/// @file core_query_test.cpp
/// Runtime core queries on hand-made tiles: nearest polygon, A* optimality and partial paths,
/// filters and area costs, straight path corners, raycast, random points, heights.

#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "core_fixtures.h"

using namespace nav;
using namespace nav::runtime;
using nav::test::GridSpec;

namespace {

/// A mesh of 2 x 2 open tiles of 8 x 8 one-metre cells (16 m x 16 m).
std::unique_ptr<NavMesh> openGrid2x2() {
  GridSpec spec;
  auto mesh = std::make_unique<NavMesh>(nav::test::gridParams(spec));
  for (int z = 0; z < 2; ++z) {
    for (int x = 0; x < 2; ++x) {
      spec.tileX = x;
      spec.tileZ = z;
      REQUIRE(mesh->addTile(nav::test::makeGridTile(spec)).ok());
    }
  }
  return mesh;
}

/// One 10 x 10 tile where only an L is walkable: the row band j < 2 and the column band i < 2.
GridSpec lCorridorSpec() {
  GridSpec spec;
  spec.cells = 10;
  spec.walkable = [](int i, int j) { return i < 2 || j < 2; };
  return spec;
}

std::unique_ptr<NavMesh> meshOf(const GridSpec& spec) {
  auto mesh = std::make_unique<NavMesh>(nav::test::gridParams(spec));
  REQUIRE(mesh->addTile(nav::test::makeGridTile(spec)).ok());
  return mesh;
}

bool corridorUsesArea(const Snapshot& snapshot, const std::vector<PolyRef>& corridor, uint8_t area) {
  for (const PolyRef ref : corridor) {
    if (snapshot.polyOf(ref).second->area == area) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("nearest polygon is the one under the point, with its height", "[runtime][core][nearest]") {
  GridSpec spec;
  spec.height = [](float x, float) { return 0.25f * x; };  // a ramp along x
  auto mesh = meshOf(spec);
  NavQuery query(*mesh);
  const NearestPoly nearest = query.findNearestPoly({3.5f, 2.0f, 5.5f}, {});
  REQUIRE(nearest.status == QueryStatus::Ok);
  CHECK(nearest.overPoly);
  CHECK(nearest.point.x == Approx(3.5f));
  CHECK(nearest.point.z == Approx(5.5f));
  CHECK(nearest.point.y == Approx(0.875f));
  const auto [tile, poly] = query.snapshot()->polyOf(nearest.ref);
  REQUIRE(poly != nullptr);
  CHECK(tile->verts[poly->verts[0]].x == Approx(3.0f));
  CHECK(tile->verts[poly->verts[0]].z == Approx(5.0f));
  // Beside the mesh (1 m off its edge) the closest boundary point is returned.
  const NearestPoly beside = query.findNearestPoly({-1.0f, 0.0f, 2.5f}, {});
  REQUIRE(beside.status == QueryStatus::Ok);
  CHECK_FALSE(beside.overPoly);
  CHECK(beside.point.x == Approx(0.0f).margin(1e-5));
}

TEST_CASE("BV tree search and the linear scan agree", "[runtime][core][nearest]") {
  GridSpec withTree;
  withTree.walkable = [](int i, int j) { return (i * 7 + j * 3) % 5 != 0; };
  GridSpec withoutTree = withTree;
  withoutTree.withBvTree = false;
  auto meshTree = meshOf(withTree);
  auto meshScan = meshOf(withoutTree);
  REQUIRE_FALSE(meshTree->snapshot()->tileAt({0, 0, 0})->bvTree.empty());
  NavQuery queryTree(*meshTree), queryScan(*meshScan);
  uint64_t rng = 7;
  int found = 0;
  for (int k = 0; k < 500; ++k) {
    rng = rng * 6364136223846793005ull + 1442695040888963407ull;
    const Vec3 p{static_cast<float>(rng >> 40) / 16777216.0f * 10 - 1, 0.5f,
                 static_cast<float>((rng >> 16) & 0xffffff) / 16777216.0f * 10 - 1};
    const NearestPoly a = queryTree.findNearestPoly(p, {0.7f, 1.0f, 0.7f}, {});
    const NearestPoly b = queryScan.findNearestPoly(p, {0.7f, 1.0f, 0.7f}, {});
    REQUIRE(a.status == b.status);
    if (a.status != QueryStatus::Ok) continue;
    ++found;
    CHECK(std::hypot(a.point.x - b.point.x, a.point.y - b.point.y, a.point.z - b.point.z) < 1e-5f);
  }
  CHECK(found > 300);
}

TEST_CASE("A* across 2x2 tiles finds the straight-line path", "[runtime][core][path]") {
  auto mesh = openGrid2x2();
  NavQuery query(*mesh);
  const auto result = nav::test::queryPath(query, {0.5f, 0, 0.5f}, {15.5f, 0, 15.5f});
  REQUIRE(result.path.status == QueryStatus::Ok);
  CHECK(result.path.complete());
  CHECK(result.path.nodesTouched == 0);  // the straight segment stays on the mesh: no search needed
  REQUIRE(result.straight.status == QueryStatus::Ok);
  REQUIRE(result.corners.size() == 2);
  CHECK(result.corners.front().flags == kCornerStart);
  CHECK(result.corners.back().flags == kCornerEnd);
  CHECK(result.lengthM == Approx(15.0f * std::sqrt(2.0f)).epsilon(1e-4));
  // The corridor crosses from tile (0,0) to tile (1,1): cross-tile links were followed.
  std::set<int32_t> tilesX;
  for (const PolyRef ref : result.corridor) tilesX.insert(query.snapshot()->polyOf(ref).first->x);
  CHECK(tilesX.size() == 2);
}

TEST_CASE("straight path turns exactly at the inner corner of an L corridor", "[runtime][core][straight]") {
  GridSpec narrow;  // one cell wide: the corridor is unique, so the funnel alone decides the corners
  narrow.cells = 10;
  narrow.walkable = [](int i, int j) { return i == 0 || j == 0; };
  auto mesh = meshOf(narrow);
  NavQuery query(*mesh);
  const auto result = nav::test::queryPath(query, {9.5f, 0, 0.5f}, {0.5f, 0, 9.5f});
  REQUIRE(result.path.status == QueryStatus::Ok);
  REQUIRE(result.corners.size() == 3);
  CHECK(result.corners[1].pos.x == Approx(1.0f));
  CHECK(result.corners[1].pos.z == Approx(1.0f));
  CHECK(result.corners[1].flags == 0);
  // The corner's polygon is the corridor polygon the path enters there: the corner cell (0, 0)
  // or the first cell of the vertical arm (0, 1).
  const auto [tile, poly] = query.snapshot()->polyOf(result.corners[1].poly);
  REQUIRE(poly != nullptr);
  CHECK(tile->verts[poly->verts[0]].x == Approx(0.0f));
  // Known shortest path: start -> inner corner -> end.
  const float shortest = 2 * std::hypot(8.5f, 0.5f);
  CHECK(result.lengthM == Approx(shortest).epsilon(1e-5));

  // In the two-cell-wide L the inner corner is (2, 2); midpoint A* may pick a staircase corridor
  // with one extra corner at a cell corner, never a shorter (wall-crossing) path.
  auto wide = meshOf(lCorridorSpec());
  NavQuery wideQuery(*wide);
  const auto wideResult = nav::test::queryPath(wideQuery, {9.5f, 0, 0.5f}, {0.5f, 0, 9.5f});
  REQUIRE(wideResult.path.status == QueryStatus::Ok);
  const float wideShortest = 2 * std::hypot(7.5f, 1.5f);
  CHECK(wideResult.lengthM >= wideShortest * (1 - 1e-5f));
  CHECK(wideResult.lengthM <= wideShortest * 1.05f);
  bool innerCorner = false;
  for (const PathCorner& c : wideResult.corners) innerCorner |= c.pos.x == Approx(2.0f) && c.pos.z == Approx(2.0f);
  CHECK(innerCorner);
}

TEST_CASE("shortest path through a gap in a wall", "[runtime][core][path]") {
  GridSpec spec;
  spec.cells = 12;
  spec.walkable = [](int i, int j) { return i != 6 || j == 10; };  // wall at x in [6,7], gap at z in [10,11]
  auto mesh = meshOf(spec);
  NavQuery query(*mesh);
  const auto result = nav::test::queryPath(query, {1.5f, 0, 1.5f}, {11.5f, 0, 1.5f});
  REQUIRE(result.path.status == QueryStatus::Ok);
  // Shortest: start -> (6, 10) -> (7, 10) -> end. A* over polygons with portal-midpoint costs
  // (Detour's metric) picks the cheapest corridor by that metric: on a grid of square cells the
  // corridor is a 45-degree staircase, so the funnelled path may be a few per cent longer than
  // the Euclidean shortest, but never shorter (that would cross the wall) and it must use the gap.
  const float shortest = std::hypot(4.5f, 8.5f) + 1.0f + std::hypot(4.5f, 8.5f);
  CHECK(result.lengthM >= shortest * (1 - 1e-5f));
  CHECK(result.lengthM <= shortest * 1.05f);
  bool turnsAtGap = false;
  for (const PathCorner& c : result.corners) turnsAtGap |= c.pos.x == Approx(6.0f) && c.pos.z == Approx(10.0f);
  CHECK(turnsAtGap);
}

TEST_CASE("unreachable goal gives a partial path to the closest reachable polygon", "[runtime][core][path]") {
  GridSpec spec;
  spec.cells = 10;
  spec.walkable = [](int i, int) { return i != 5; };  // two islands
  auto mesh = meshOf(spec);
  NavQuery query(*mesh);
  const auto result = nav::test::queryPath(query, {1.5f, 0, 1.5f}, {8.5f, 0, 7.5f});
  REQUIRE(result.path.status == QueryStatus::Partial);
  CHECK(result.path.partialReason == PartialReason::Unreachable);
  CHECK_FALSE(result.path.complete());
  const auto [tile, last] = query.snapshot()->polyOf(result.corridor.back());
  REQUIRE(last != nullptr);
  CHECK(tile->verts[last->verts[0]].x == Approx(4.0f));  // the cell beside the gap, row of the goal
  CHECK(tile->verts[last->verts[0]].z == Approx(7.0f));
  REQUIRE(result.straight.status == QueryStatus::Ok);
  CHECK(result.corners.back().pos.x == Approx(5.0f));
  CHECK(result.corners.back().pos.z == Approx(7.5f));
  // The goal lies on the other island: the partial path's end was found by scanning the start's
  // island, and the search ran only towards it, not through all 50 of its polygons.
  CHECK(result.path.nodesTouched < 50);
}

TEST_CASE("a straight segment over an area dearer than the cheapest usable one is searched, and kept when it costs no more",
          "[runtime][core][path]") {
  auto mesh = openGrid2x2();
  NavQuery query(*mesh);
  QueryFilter filter;
  filter.setAreaCost(kAreaGround, 2.0f);  // every other area (none on this mesh) still costs 1
  const auto result = nav::test::queryPath(query, {0.5f, 0, 0.5f}, {15.5f, 0, 15.5f}, filter);
  REQUIRE(result.path.status == QueryStatus::Ok);
  CHECK(result.path.nodesTouched > 0);  // a cheaper area could have made a detour cheaper: A* ran
  REQUIRE(result.corners.size() == 2);   // and the straight corridor won
  CHECK(result.lengthM == Approx(15.0f * std::sqrt(2.0f)).epsilon(1e-4));
}

TEST_CASE("node budget stops the search and reports Partial", "[runtime][core][path]") {
  // A wall across the tile with a gap at its far end: no straight way, so A* must search.
  GridSpec spec;
  spec.cells = 16;
  spec.walkable = [](int i, int j) { return i != 8 || j >= 14; };
  auto mesh = meshOf(spec);
  NavQuery query(*mesh);
  const NearestPoly a = query.findNearestPoly({0.5f, 0, 0.5f}, {});
  const NearestPoly b = query.findNearestPoly({15.5f, 0, 0.5f}, {});
  std::vector<PolyRef> corridor;
  PathOptions options;
  options.maxNodes = 10;
  const PathResult budget = query.findPath(a.ref, b.ref, a.point, b.point, {}, corridor, options);
  CHECK(budget.status == QueryStatus::Partial);
  CHECK(budget.partialReason == PartialReason::NodeBudget);
  CHECK(budget.budgetHit());
  CHECK_FALSE(budget.complete());
  CHECK(budget.nodesTouched <= 10);
  const PathResult full = query.findPath(a.ref, b.ref, a.point, b.point, {}, corridor);
  CHECK(full.status == QueryStatus::Ok);
  CHECK(full.partialReason == PartialReason::None);
  CHECK_FALSE(full.budgetHit());
  CHECK(full.nodesTouched > 10);
}

TEST_CASE("a long path needs no node limit", "[runtime][core][path]") {
  GridSpec spec;
  spec.cells = 64;
  spec.cellM = 0.5f;
  // A serpentine: walls on every other column with alternating gaps: thousands of nodes.
  spec.walkable = [](int i, int j) { return i % 2 == 0 || (i % 4 == 1 ? j == 63 : j == 0); };
  auto mesh = meshOf(spec);
  NavQuery query(*mesh);
  const auto result = nav::test::queryPath(query, {0.25f, 0, 0.25f}, {31.75f, 0, 0.25f});
  REQUIRE(result.path.status == QueryStatus::Ok);
  CHECK(result.corridor.size() > 1000);
  CHECK(result.lengthM > 32 * 29.0f);
}

TEST_CASE("an excluded area is avoided by one filter and used by another", "[runtime][core][filter]") {
  constexpr uint8_t kWater = 3;
  GridSpec spec;
  spec.cells = 10;
  spec.area = [](int i, int j) { return i == 5 && j < 9 ? kWater : kAreaGround; };
  auto mesh = meshOf(spec);
  NavQuery query(*mesh);
  const Vec3 a{0.5f, 0, 4.5f}, b{9.5f, 0, 4.5f};
  const auto through = nav::test::queryPath(query, a, b);
  REQUIRE(through.path.status == QueryStatus::Ok);
  CHECK(corridorUsesArea(*query.snapshot(), through.corridor, kWater));
  CHECK(through.lengthM == Approx(9.0f).epsilon(1e-4));

  QueryFilter dry;
  dry.excludeArea(kWater);
  const auto around = nav::test::queryPath(query, a, b, dry);
  REQUIRE(around.path.status == QueryStatus::Ok);
  CHECK_FALSE(corridorUsesArea(*query.snapshot(), around.corridor, kWater));
  const float shortestAround = std::hypot(4.5f, 4.5f) + 1.0f + std::hypot(3.5f, 4.5f);  // via the gap at z = 9
  CHECK(around.lengthM >= shortestAround * (1 - 1e-5f));
  CHECK(around.lengthM <= shortestAround * 1.05f);

  // Including only ground (mask) also avoids it.
  QueryFilter groundOnly;
  groundOnly.includeAreaMask = 1ull << kAreaGround;
  const auto masked = nav::test::queryPath(query, a, b, groundOnly);
  REQUIRE(masked.path.status == QueryStatus::Ok);
  CHECK_FALSE(corridorUsesArea(*query.snapshot(), masked.corridor, kWater));
}

TEST_CASE("area cost multipliers change the route", "[runtime][core][filter]") {
  constexpr uint8_t kMud = 4;
  GridSpec spec;
  spec.cells = 10;
  spec.area = [](int i, int j) { return i >= 3 && i <= 6 && j < 9 ? kMud : kAreaGround; };
  auto mesh = meshOf(spec);
  NavQuery query(*mesh);
  const Vec3 a{0.5f, 0, 4.5f}, b{9.5f, 0, 4.5f};
  QueryFilter cheap;
  cheap.setAreaCost(kMud, 1.2f);
  const auto straight = nav::test::queryPath(query, a, b, cheap);
  REQUIRE(straight.path.status == QueryStatus::Ok);
  CHECK(corridorUsesArea(*query.snapshot(), straight.corridor, kMud));
  QueryFilter expensive;
  expensive.setAreaCost(kMud, 10.0f);
  const auto detour = nav::test::queryPath(query, a, b, expensive);
  REQUIRE(detour.path.status == QueryStatus::Ok);
  CHECK_FALSE(corridorUsesArea(*query.snapshot(), detour.corridor, kMud));
  CHECK(detour.lengthM > straight.lengthM + 2.0f);
}

TEST_CASE("polygon flags filter", "[runtime][core][filter]") {
  auto mesh = openGrid2x2();
  NavQuery query(*mesh);
  QueryFilter noWalk;
  noWalk.excludeFlags = kPolyFlagWalk;
  CHECK(query.findNearestPoly({1, 0, 1}, noWalk).status == QueryStatus::NotFound);
  QueryFilter needsBit2;
  needsBit2.includeFlags = 4;
  CHECK(query.findNearestPoly({1, 0, 1}, needsBit2).status == QueryStatus::NotFound);
}

TEST_CASE("raycast hits the wall with its normal and misses along the corridor", "[runtime][core][raycast]") {
  auto mesh = meshOf(lCorridorSpec());
  NavQuery query(*mesh);
  const NearestPoly start = query.findNearestPoly({9.5f, 0, 0.5f}, {});
  REQUIRE(start.status == QueryStatus::Ok);
  std::vector<PolyRef> crossed;
  const RaycastResult hit = query.raycast(start.ref, start.point, {9.5f, 0, 9.5f}, {}, crossed);
  REQUIRE(hit.status == QueryStatus::Ok);
  CHECK(hit.hit);
  CHECK(hit.t == Approx(1.5f / 9.0f));
  CHECK(hit.hitPoint.z == Approx(2.0f));
  CHECK(hit.hitNormal.x == Approx(0.0f).margin(1e-6));
  CHECK(hit.hitNormal.z == Approx(-1.0f));
  CHECK(crossed.size() == 2);

  const RaycastResult miss = query.raycast(start.ref, start.point, {0.5f, 0, 0.5f}, {}, crossed);
  REQUIRE(miss.status == QueryStatus::Ok);
  CHECK_FALSE(miss.hit);
  CHECK(miss.t == 1.0f);
  CHECK(crossed.size() == 10);
  CHECK(miss.lastPoly == query.findNearestPoly({0.5f, 0, 0.5f}, {}).ref);

  // Diagonal into the outer wall: hit at x = 10 with normal -x.
  const NearestPoly inner = query.findNearestPoly({8.5f, 0, 0.5f}, {});
  const RaycastResult diagonal = query.raycast(inner.ref, inner.point, {12.5f, 0, 1.5f}, {});
  CHECK(diagonal.hit);
  CHECK(diagonal.hitPoint.x == Approx(10.0f));
  CHECK(diagonal.hitNormal.x == Approx(-1.0f));
}

TEST_CASE("raycast stops at a polygon the filter excludes", "[runtime][core][raycast]") {
  constexpr uint8_t kLava = 5;
  GridSpec spec;
  spec.area = [](int i, int) { return i == 4 ? kLava : kAreaGround; };
  auto mesh = meshOf(spec);
  NavQuery query(*mesh);
  const NearestPoly start = query.findNearestPoly({0.5f, 0, 3.5f}, {});
  QueryFilter filter;
  filter.excludeArea(kLava);
  const RaycastResult r = query.raycast(start.ref, start.point, {7.5f, 0, 3.5f}, filter);
  CHECK(r.hit);
  CHECK(r.hitPoint.x == Approx(4.0f));
  CHECK_FALSE(query.raycast(start.ref, start.point, {7.5f, 0, 3.5f}, {}).hit);
}

TEST_CASE("random points are reproducible, on the mesh and area-weighted", "[runtime][core][random]") {
  auto mesh = meshOf(lCorridorSpec());
  NavQuery query(*mesh);
  uint64_t a = 42, b = 42, c = 43;
  const RandomPoint pa = query.findRandomPoint({}, a);
  const RandomPoint pb = query.findRandomPoint({}, b);
  const RandomPoint pc = query.findRandomPoint({}, c);
  REQUIRE(pa.status == QueryStatus::Ok);
  CHECK(pa.point == pb.point);
  CHECK(pa.ref == pb.ref);
  CHECK_FALSE(pa.point == pc.point);
  uint64_t rng = 1;
  int inVerticalBar = 0;
  constexpr int kSamples = 4000;
  for (int k = 0; k < kSamples; ++k) {
    const RandomPoint p = query.findRandomPoint({}, rng);
    REQUIRE(p.status == QueryStatus::Ok);
    const NearestPoly under = query.findNearestPoly(p.point, {0.01f, 0.01f, 0.01f}, {});
    REQUIRE(under.status == QueryStatus::Ok);
    REQUIRE(under.overPoly);
    REQUIRE(query.getPolyHeight(p.ref, p.point).status == QueryStatus::Ok);
    if (p.point.z >= 2.0f) ++inVerticalBar;
  }
  // The L holds 36 cells: 16 with z >= 2 (area fraction 16/36 = 0.444).
  CHECK(static_cast<double>(inVerticalBar) / kSamples == Approx(16.0 / 36.0).margin(0.03));
}

TEST_CASE("random point around a centre stays within the radius and connected", "[runtime][core][random]") {
  GridSpec spec;
  spec.cells = 10;
  spec.walkable = [](int i, int) { return i != 5; };  // two islands
  auto mesh = meshOf(spec);
  NavQuery query(*mesh);
  const NearestPoly start = query.findNearestPoly({4.5f, 0, 4.5f}, {});
  uint64_t rng = 99;
  for (int k = 0; k < 500; ++k) {
    const RandomPoint p = query.findRandomPointAround(start.ref, start.point, 2.5f, {}, rng);
    REQUIRE(p.status == QueryStatus::Ok);
    REQUIRE(std::hypot(p.point.x - 4.5f, p.point.z - 4.5f) <= 2.5f + 1e-4f);
    REQUIRE(p.point.x <= 5.0f);  // never on the other island
  }
  uint64_t again = 99, first = 99;
  CHECK(query.findRandomPointAround(start.ref, start.point, 2.5f, {}, again).point ==
        query.findRandomPointAround(start.ref, start.point, 2.5f, {}, first).point);
}

TEST_CASE("polygon height follows the detail mesh", "[runtime][core][height]") {
  GridSpec spec;
  spec.cells = 1;
  spec.cellM = 2.0f;
  spec.withBvTree = false;
  TileData tile = nav::test::makeGridTile(spec);
  // A detail vertex raised 1 m in the centre; four triangles fan around it.
  tile.detailVerts.push_back({1.0f, 1.0f, 1.0f});
  tile.bounds.expand(tile.detailVerts.back());
  tile.detailMeshes.push_back({0, 0, 1, 4});
  for (uint8_t e = 0; e < 4; ++e) tile.detailTris.push_back({{e, static_cast<uint8_t>((e + 1) % 4), 4}, 1});
  NavMesh mesh(nav::test::gridParams(spec));
  REQUIRE(mesh.addTile(tile).ok());
  NavQuery query(mesh);
  const PolyRef ref = mesh.snapshot()->polyRef({0, 0, 0}, 0);
  CHECK(query.getPolyHeight(ref, {1.0f, 0, 1.0f}).heightM == Approx(1.0f));
  CHECK(query.getPolyHeight(ref, {0.5f, 0, 1.0f}).heightM == Approx(0.5f));
  CHECK(query.getPolyHeight(ref, {3.0f, 0, 1.0f}).status == QueryStatus::NotFound);
  const PolyPoint closest = query.closestPointOnPoly(ref, {1.0f, 5.0f, 1.5f});
  CHECK(closest.overPoly);
  CHECK(closest.point.y == Approx(0.5f));
}

TEST_CASE("open ground gives a straight path even where midpoint A* would zigzag", "[runtime][core][path]") {
  GridSpec spec;
  spec.cells = 10;
  auto mesh = meshOf(spec);
  NavQuery query(*mesh);
  const auto result = nav::test::queryPath(query, {0.5f, 0, 0.5f}, {9.5f, 0, 3.5f});
  REQUIRE(result.path.status == QueryStatus::Ok);
  CHECK(result.corners.size() == 2);
  CHECK(result.lengthM == Approx(std::hypot(9.0f, 3.0f)).epsilon(1e-5));
  // The corridor is the polygons the segment crosses, in order, from start to end polygon.
  CHECK(result.corridor.front() == query.findNearestPoly({0.5f, 0, 0.5f}, {}).ref);
  CHECK(result.corridor.back() == query.findNearestPoly({9.5f, 0, 3.5f}, {}).ref);
}

namespace {

/// Four convex polygons around a hole (x in [3, 7], z in [-0.5, 0.1]), y = 0:
/// A (x 0..3) and D (x 7..10) span z -1 .. 2.1; B (above the hole) joins them through wide
/// portals z 0.1 .. 2.1, C (below it) through narrow ones z -1 .. -0.5.
TileData holeWithTwoWays() {
  TileData tile;
  auto vertex = [&](float x, float z) {
    tile.verts.push_back({x, 0, z});
    tile.bounds.expand(tile.verts.back());
    return static_cast<uint16_t>(tile.verts.size() - 1);
  };
  const uint16_t a0 = vertex(0, -1), a1 = vertex(0, 2.1f);
  const uint16_t west0 = vertex(3, -1), west1 = vertex(3, -0.5f), west2 = vertex(3, 0.1f), west3 = vertex(3, 2.1f);
  const uint16_t east0 = vertex(7, -1), east1 = vertex(7, -0.5f), east2 = vertex(7, 0.1f), east3 = vertex(7, 2.1f);
  const uint16_t d0 = vertex(10, -1), d1 = vertex(10, 2.1f);
  auto poly = [&](std::initializer_list<std::pair<uint16_t, uint16_t>> edges) {  // (vertex, neighbour code)
    Poly& p = tile.polys.emplace_back();
    for (const auto& [v, code] : edges) {
      p.verts[p.vertCount] = v;
      p.neighbours[p.vertCount++] = code;
    }
  };
  const uint16_t toA = edgeToPoly(0), toB = edgeToPoly(1), toC = edgeToPoly(2), toD = edgeToPoly(3);
  // Counter-clockwise in (x, z); edge i runs verts[i] -> verts[i + 1].
  poly({{a0, kEdgeWall}, {west0, toC}, {west1, kEdgeWall}, {west2, toB}, {west3, kEdgeWall}, {a1, kEdgeWall}});  // A
  poly({{west2, kEdgeWall}, {east2, toD}, {east3, kEdgeWall}, {west3, toA}});                                    // B
  poly({{west0, kEdgeWall}, {east0, toD}, {east1, kEdgeWall}, {west1, toA}});                                    // C
  poly({{east0, kEdgeWall}, {d0, kEdgeWall}, {d1, kEdgeWall}, {east3, toB}, {east2, kEdgeWall}, {east1, toC}});  // D
  return tile;
}

}  // namespace

TEST_CASE("A* entry points find the shorter way past a hole where portal midpoints do not",
          "[runtime][core][path][entry]") {
  // The line start -> end is blocked by the hole, so no straight shortcut applies. The way over
  // B is shorter (it grazes the hole's top at z = 0.1), but B's portals are wide: costed at their
  // midpoints (z = 1.1) it looks longer than the way under C (midpoints z = -0.75), so midpoint
  // A* takes C. Entry points where the line to the goal crosses each portal cost B truthfully.
  GridSpec spec;
  spec.cells = 16;
  NavMesh mesh(nav::test::gridParams(spec));
  REQUIRE(mesh.addTile(holeWithTwoWays()).ok());
  NavQuery query(mesh);
  const Vec3 start{1, 0, 0}, end{9, 0, 0};
  const auto result = nav::test::queryPath(query, start, end);
  REQUIRE(result.path.status == QueryStatus::Ok);
  REQUIRE(result.corridor.size() == 3);
  CHECK(polyIndexOf(result.corridor[1]) == 1);  // B
  const float overB = 2 * std::hypot(2.0f, 0.1f) + 4;   // start -> (3, 0.1) -> (7, 0.1) -> end
  const float underC = 2 * std::hypot(2.0f, 0.5f) + 4;  // start -> (3, -0.5) -> (7, -0.5) -> end
  CHECK(result.lengthM == Approx(overB).margin(1e-3));
  CHECK(result.lengthM < underC - 0.1f);
}

TEST_CASE("raycast leaves a polygon through the collinear edge that holds the crossing", "[runtime][core][raycast]") {
  // A's side x = 3 is three collinear edges: portal to C, the hole's wall, portal to B. The ray
  // along z = 0 meets that side inside the wall piece and must stop there (not pass into C,
  // the first edge on the same line).
  GridSpec spec;
  spec.cells = 16;
  NavMesh mesh(nav::test::gridParams(spec));
  REQUIRE(mesh.addTile(holeWithTwoWays()).ok());
  NavQuery query(mesh);
  const NearestPoly start = query.findNearestPoly({1, 0, 0}, {});
  REQUIRE(start.status == QueryStatus::Ok);
  const RaycastResult blocked = query.raycast(start.ref, {1, 0, 0}, {9, 0, 0}, {});
  REQUIRE(blocked.status == QueryStatus::Ok);
  CHECK(blocked.hit);
  CHECK(blocked.t == Approx(0.25f));
  CHECK(polyIndexOf(blocked.lastPoly) == 0);
  const RaycastResult over = query.raycast(start.ref, {1, 0, 1}, {9, 0, 1}, {});  // through B
  CHECK_FALSE(over.hit);
  CHECK(polyIndexOf(over.lastPoly) == 3);
}
