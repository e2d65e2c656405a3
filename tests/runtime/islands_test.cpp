/// @file islands_test.cpp
/// A snapshot's islands must be exactly the connected components of its polygons (a flood fill
/// over the neighbour codes and cross-tile links says which), follow every swap, and let
/// findPath end a partial path without searching the start's whole island only when the
/// filter accepts all of that island.

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <vector>

#include "core_fixtures.h"
#include "islands.h"
#include "snapshot_data.h"

using namespace nav;
using namespace nav::runtime;
using nav::test::GridSpec;

namespace {

/// A flat 8 x 8 tile at grid column x whose cells in column `gapColumn` (-1: none) are missing.
GridSpec tileWithGap(int32_t x, int gapColumn) {
  GridSpec spec = nav::test::gridSpecAt(x);
  spec.walkable = [gapColumn](int i, int) { return i != gapColumn; };
  return spec;
}

/// Island id of every polygon by a flood fill over neighbour codes and cross-tile links, keyed
/// by ref; ids are arbitrary, only their equality counts.
std::map<PolyRef, int> floodFill(const Snapshot& snapshot) {
  std::vector<PolyRef> all;
  for (const TileKey& key : snapshot.tileKeys()) {
    for (uint32_t p = 0; p < snapshot.tileAt(key)->polys.size(); ++p) all.push_back(snapshot.polyRef(key, p));
  }
  std::map<PolyRef, int> island;
  int next = 0;
  for (const PolyRef seed : all) {
    if (island.count(seed) != 0) continue;
    std::vector<PolyRef> stack{seed};
    island[seed] = next;
    while (!stack.empty()) {
      const PolyRef ref = stack.back();
      stack.pop_back();
      std::vector<PolyRef> neighbours;
      const auto [tile, poly] = snapshot.polyOf(ref);
      for (int e = 0; e < poly->vertCount; ++e) {
        const uint16_t code = poly->neighbours[e];
        if (code == kEdgeWall || isPortal(code)) continue;
        neighbours.push_back(encodePolyRef(saltOf(ref), slotOf(ref), code - 1u));
      }
      for (const detail::CrossLink& link : detail::dataOf(snapshot).crossLinksOf(ref))
        neighbours.push_back(link.target);
      for (const PolyRef n : neighbours) {
        if (island.emplace(n, next).second) stack.push_back(n);
      }
    }
    ++next;
  }
  return island;
}

/// Checks the snapshot's island table against the flood fill (same island exactly when joined;
/// every polygon listed once, under its own island) and returns its island count.
uint32_t checkIslands(const Snapshot& snapshot) {
  const detail::IslandTable* table = detail::dataOf(snapshot).islands();
  REQUIRE(table != nullptr);
  const std::map<PolyRef, int> expected = floodFill(snapshot);
  for (const auto& [a, islandA] : expected) {
    for (const auto& [b, islandB] : expected) {
      CHECK((table->islandOf(snapshot, a) == table->islandOf(snapshot, b)) == (islandA == islandB));
    }
  }
  std::map<PolyRef, int> listed;
  for (uint32_t island = 0; island < table->islandCount(); ++island) {
    detail::forEachIslandPoly(snapshot, *table, island, [&](PolyRef ref, const Aabb&) {
      ++listed[ref];
      CHECK(table->islandOf(snapshot, ref) == island);
    });
  }
  CHECK(listed.size() == expected.size());
  for (const auto& [ref, times] : listed) CHECK(times == 1);
  return table->islandCount();
}

/// Number of polygons of island `island`.
size_t islandSize(const Snapshot& snapshot, uint32_t island) {
  size_t size = 0;
  detail::forEachIslandPoly(snapshot, *detail::dataOf(snapshot).islands(), island,
                            [&](PolyRef, const Aabb&) { ++size; });
  return size;
}

/// Nearest polygon + A* from a to b with `filter`.
PathResult pathBetween(NavQuery& query, const Vec3& a, const Vec3& b, const QueryFilter& filter,
                       std::vector<PolyRef>& corridor) {
  const NearestPoly start = query.findNearestPoly(a, {});
  const NearestPoly end = query.findNearestPoly(b, {});
  REQUIRE(start.status == QueryStatus::Ok);
  REQUIRE(end.status == QueryStatus::Ok);
  return query.findPath(start.ref, end.ref, start.point, end.point, filter, corridor);
}

/// The x of the west side of the corridor's last cell (grid cells are 1 m squares).
float lastCellMinX(NavQuery& query, const std::vector<PolyRef>& corridor) {
  REQUIRE_FALSE(corridor.empty());
  const auto [tile, poly] = query.snapshot()->polyOf(corridor.back());
  REQUIRE(poly != nullptr);
  float minX = tile->verts[poly->verts[0]].x;
  for (int v = 1; v < poly->vertCount; ++v) minX = std::min(minX, tile->verts[poly->verts[v]].x);
  return minX;
}

}  // namespace

TEST_CASE("islands are the connected components of the polygons, across tiles", "[runtime][islands]") {
  // Tile 0 is cut by its missing column 4: its west part is an island of its own, its east part
  // joins tiles 1 and 2 through their portals.
  NavMesh mesh{nav::test::gridParams(tileWithGap(0, 4))};
  REQUIRE(mesh.addTile(nav::test::makeGridTile(tileWithGap(0, 4))).ok());
  REQUIRE(mesh.addTile(nav::test::makeGridTile(tileWithGap(1, -1))).ok());
  GridSpec third = tileWithGap(2, -1);
  third.area = [](int i, int j) { return static_cast<uint8_t>(i == 6 && j == 6 ? 7 : kAreaGround); };
  REQUIRE(mesh.addTile(nav::test::makeGridTile(third)).ok());
  const auto snapshot = mesh.snapshot();
  CHECK(checkIslands(*snapshot) == 2);
  const detail::IslandTable& table = *detail::dataOf(*snapshot).islands();
  CHECK(islandSize(*snapshot, 0) == 4 * 8);  // tile 0's west part comes first
  CHECK(islandSize(*snapshot, 1) == 3 * 8 + 2 * 64);
  CHECK(detail::dataOf(*snapshot).slots()[0].tile->parts.count() == 2);  // tile 0 alone has two parts
  // One cell of tile 2 is area 7: the island it joins (through tile 1) says so, the other not.
  CHECK(table.summary[1].areaMask == ((1ull << kAreaGround) | (1ull << 7)));
  CHECK_FALSE(table.acceptsAll(1, ~(1ull << 7), 0xffff, 0));
  CHECK(table.summary[0].areaMask == 1ull << kAreaGround);
  CHECK(table.acceptsAll(0, ~(1ull << 7), 0xffff, 0));
  for (uint32_t island = 0; island < 2; ++island) {
    CHECK(table.summary[island].flagsAll == kPolyFlagWalk);
    CHECK(table.acceptsAll(island, ~0ull, 0xffff, 0));
    CHECK_FALSE(table.acceptsAll(island, ~(1ull << kAreaGround), 0xffff, 0));  // the filter drops its area
    CHECK_FALSE(table.acceptsAll(island, ~0ull, 0xffff, kPolyFlagWalk));     // or its flag
  }
}

TEST_CASE("islands follow every swap: removing the bridge tile splits them, putting it back joins them",
          "[runtime][islands]") {
  NavMesh mesh{nav::test::gridParams(tileWithGap(0, -1))};
  for (int32_t x = 0; x < 3; ++x) REQUIRE(mesh.addTile(nav::test::makeGridTile(tileWithGap(x, -1))).ok());
  NavQuery query{mesh};
  const Vec3 west{1.5f, 0, 3.5f}, east{22.5f, 0, 3.5f};
  std::vector<PolyRef> corridor;
  CHECK(checkIslands(*mesh.snapshot()) == 1);
  CHECK(pathBetween(query, west, east, {}, corridor).status == QueryStatus::Ok);

  const NearestPoly westPoly = query.findNearestPoly(west, {}), eastPoly = query.findNearestPoly(east, {});
  CHECK(query.areConnected(westPoly.ref, eastPoly.ref).connected);
  REQUIRE(mesh.removeTile(1, 0, 0).ok());
  CHECK(checkIslands(*mesh.snapshot()) == 2);
  const Connection apart = query.areConnected(westPoly.ref, eastPoly.ref);  // tiles 0 and 2 kept their refs
  CHECK(apart.status == QueryStatus::Ok);
  CHECK_FALSE(apart.connected);
  CHECK(query.areConnected(westPoly.ref, westPoly.ref).connected);
  CHECK(query.areConnected(westPoly.ref, PolyRef{}).status == QueryStatus::InvalidInput);
  const PathResult split = pathBetween(query, west, east, {}, corridor);
  CHECK(split.status == QueryStatus::Partial);
  CHECK(lastCellMinX(query, corridor) == Approx(7.0f));  // the cell at the cut, in the goal's row

  REQUIRE(mesh.addTile(nav::test::makeGridTile(tileWithGap(1, 3))).ok());  // back, cut by column 3
  CHECK(checkIslands(*mesh.snapshot()) == 2);
  CHECK(pathBetween(query, west, east, {}, corridor).status == QueryStatus::Partial);
  CHECK(lastCellMinX(query, corridor) == Approx(10.0f));  // column 2 of tile 1, west of the cut

  REQUIRE(mesh.replaceTile(nav::test::makeGridTile(tileWithGap(1, -1))).ok());
  CHECK(checkIslands(*mesh.snapshot()) == 1);
  CHECK(query.areConnected(westPoly.ref, eastPoly.ref).connected);
  const PathResult joined = pathBetween(query, west, east, {}, corridor);
  CHECK(joined.status == QueryStatus::Ok);
  CHECK(joined.complete());
}

TEST_CASE("a filter that drops part of the start's island: the partial path ends where the search can reach",
          "[runtime][islands][partial]") {
  // Two islands (column 5 missing); column 3 of the west island is area 7.
  GridSpec spec;
  spec.cells = 10;
  spec.walkable = [](int i, int) { return i != 5; };
  spec.area = [](int i, int) { return static_cast<uint8_t>(i == 3 ? 7 : kAreaGround); };
  NavMesh mesh{nav::test::gridParams(spec)};
  REQUIRE(mesh.addTile(nav::test::makeGridTile(spec)).ok());
  NavQuery query{mesh};
  const Vec3 start{1.5f, 0, 1.5f}, goal{8.5f, 0, 7.5f};
  std::vector<PolyRef> corridor;

  // Every area allowed: the island's closest polygon to the goal is the cell beside the gap, and
  // the search runs only towards it.
  const PathResult open = pathBetween(query, start, goal, {}, corridor);
  CHECK(open.status == QueryStatus::Partial);
  CHECK(lastCellMinX(query, corridor) == Approx(4.0f));
  CHECK(open.nodesTouched < 50);

  // Area 7 excluded: column 3 splits the island, so only a search knows what is reachable. It
  // visits all 30 cells west of column 3 and ends in column 2, never across column 3.
  QueryFilter noSeven;
  noSeven.excludeArea(7);
  const PathResult cut = pathBetween(query, start, goal, noSeven, corridor);
  CHECK(cut.status == QueryStatus::Partial);
  CHECK(cut.nodesTouched == 30);
  CHECK(lastCellMinX(query, corridor) == Approx(2.0f));
  for (const PolyRef ref : corridor) CHECK(query.snapshot()->polyOf(ref).second->area != 7);
}

TEST_CASE("a partial path between islands ends at the start island's nearest polygon, whichever tile part holds it",
          "[runtime][islands][partial]") {
  // The start island: three sloped tiles in row 0 (three parts). The goal island: tile (1, 1)
  // without its row j = 0, so nothing links it to row 0.
  auto sloped = [](int32_t x, int32_t z) {
    GridSpec spec = nav::test::gridSpecAt(x, z);
    spec.height = [](float px, float pz) { return 0.15f * px - 0.1f * pz; };
    if (z == 1) spec.walkable = [](int, int j) { return j != 0; };
    return spec;
  };
  NavMesh mesh{nav::test::gridParams(sloped(0, 0))};
  for (int32_t x = 0; x < 3; ++x) REQUIRE(mesh.addTile(nav::test::makeGridTile(sloped(x, 0))).ok());
  REQUIRE(mesh.addTile(nav::test::makeGridTile(sloped(1, 1))).ok());
  const auto snapshot = mesh.snapshot();
  REQUIRE(checkIslands(*snapshot) == 2);
  std::vector<PolyRef> startIsland;
  for (int32_t x = 0; x < 3; ++x) {
    const TileKey key{x, 0, 0};
    for (uint32_t p = 0; p < snapshot->tileAt(key)->polys.size(); ++p) startIsland.push_back(snapshot->polyRef(key, p));
  }
  NavQuery query{mesh};
  const NearestPoly start = query.findNearestPoly({12.5f, 0.15f * 12.5f - 0.35f, 3.5f}, {});
  REQUIRE(start.status == QueryStatus::Ok);
  int partials = 0;
  for (const float gx : {8.2f, 9.9f, 12.4f, 15.3f}) {
    for (const float gz : {9.3f, 11.7f, 15.6f}) {
      for (const float lift : {0.0f, 2.5f, 9.0f}) {
        const NearestPoly end = query.findNearestPoly({gx, 0.15f * gx - 0.1f * gz, gz}, {});
        REQUIRE(end.status == QueryStatus::Ok);
        const Vec3 goal{gx, end.point.y + lift, gz};
        std::vector<PolyRef> corridor;
        const PathResult result = query.findPath(start.ref, end.ref, start.point, goal, {}, corridor);
        REQUIRE(result.status == QueryStatus::Partial);
        ++partials;
        float bestSq = INFINITY;
        for (const PolyRef ref : startIsland) {
          const PolyPoint point = query.closestPointOnPoly(ref, goal);
          const float dx = point.point.x - goal.x, dy = point.point.y - goal.y, dz = point.point.z - goal.z;
          bestSq = std::min(bestSq, dx * dx + dy * dy + dz * dz);
        }
        const PolyPoint last = query.closestPointOnPoly(corridor.back(), goal);
        const float dx = last.point.x - goal.x, dy = last.point.y - goal.y, dz = last.point.z - goal.z;
        INFO("goal " << goal.x << ", " << goal.y << ", " << goal.z);
        CHECK(std::sqrt(dx * dx + dy * dy + dz * dz) == Approx(std::sqrt(bestSq)).margin(1e-5));
      }
    }
  }
  CHECK(partials == 36);
}
