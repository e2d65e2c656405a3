/// @file search_test.cpp
/// The A* inner loop reads a polygon's internal neighbours from detail::MeshTile's compact
/// InternalLinks (built when a tile is added) instead of the neighbour codes: they must say the
/// same. A partial path must end at the reachable polygon whose closest point lies nearest the
/// goal in 3D, however the search prunes its candidates.

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "core_fixtures.h"
#include "snapshot_data.h"

using namespace nav;
using namespace nav::runtime;
using nav::test::GridSpec;

namespace {

/// An 8 x 8 tile at grid column x with a hole of missing cells (walls inside the tile) and a
/// slope (so heights differ); its tile-boundary edges are portals.
GridSpec holedTile(int32_t x) {
  GridSpec spec;
  spec.tileX = x;
  spec.walkable = [](int i, int j) { return !(i >= 3 && i <= 4 && j >= 2 && j <= 5); };
  spec.height = [](float px, float pz) { return 0.1f * px + 0.05f * pz; };
  return spec;
}

/// The internal links a polygon's neighbour codes give, in edge order.
std::vector<detail::InternalLink> linksFromCodes(const Poly& poly, bool& hasPortal) {
  std::vector<detail::InternalLink> links;
  hasPortal = false;
  for (int e = 0; e < poly.vertCount; ++e) {
    const uint16_t code = poly.neighbours[e];
    if (isPortal(code)) hasPortal = true;
    if (code == kEdgeWall || isPortal(code)) continue;
    links.push_back({static_cast<uint16_t>(code - 1u), poly.verts[e], poly.verts[(e + 1) % poly.vertCount],
                     static_cast<uint8_t>(e)});
  }
  return links;
}

float distSq(const Vec3& a, const Vec3& b) {
  const float dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  return dx * dx + dy * dy + dz * dz;
}

}  // namespace

TEST_CASE("a tile's internal links list exactly its neighbour codes' internal neighbours, in edge order",
          "[runtime][search][links]") {
  NavMesh mesh{nav::test::gridParams(holedTile(0))};
  REQUIRE(mesh.addTile(nav::test::makeGridTile(holedTile(0))).ok());
  REQUIRE(mesh.addTile(nav::test::makeGridTile(holedTile(1))).ok());
  const auto snapshot = mesh.snapshot();
  size_t tilesSeen = 0, walls = 0, portals = 0;
  for (const detail::SlotEntry& entry : detail::dataOf(*snapshot).slots()) {
    if (entry.tile == nullptr) continue;
    ++tilesSeen;
    const detail::MeshTile& tile = *entry.tile;
    REQUIRE(tile.polyLinks.size() == tile.data.polys.size());
    for (size_t p = 0; p < tile.data.polys.size(); ++p) {
      bool hasPortal = false;
      const std::vector<detail::InternalLink> expected = linksFromCodes(tile.data.polys[p], hasPortal);
      const detail::PolyLinks& links = tile.polyLinks[p];
      CHECK(links.hasPortal == hasPortal);
      REQUIRE(links.count == expected.size());
      REQUIRE(links.first + links.count <= tile.internalLinks.size());
      for (size_t k = 0; k < expected.size(); ++k) {
        const detail::InternalLink& got = tile.internalLinks[links.first + k];
        CHECK(got.poly == expected[k].poly);
        CHECK(got.vertA == expected[k].vertA);
        CHECK(got.vertB == expected[k].vertB);
        CHECK(got.edge == expected[k].edge);
      }
      portals += hasPortal ? 1 : 0;
      walls += static_cast<size_t>(tile.data.polys[p].vertCount) - expected.size() - (hasPortal ? 1 : 0);
    }
  }
  CHECK(tilesSeen == 2);
  CHECK(walls > 0);    // the hole's edges are walls: left out of the links
  CHECK(portals > 0);  // the tiles' shared boundary
}

TEST_CASE("a partial path ends at the reachable polygon whose closest point lies nearest the goal in 3D",
          "[runtime][search][partial]") {
  // Two islands in one tile: cells with j < 4 (south) and j > 4 (north), row 4 missing; a slope
  // makes the heights differ, and goals float at several heights above the north island.
  GridSpec spec;
  spec.walkable = [](int, int j) { return j != 4; };
  spec.height = [](float px, float pz) { return 0.3f * px - 0.2f * pz; };
  NavMesh mesh{nav::test::gridParams(spec)};
  REQUIRE(mesh.addTile(nav::test::makeGridTile(spec)).ok());
  NavQuery query{mesh};
  const NearestPoly start = query.findNearestPoly({1.5f, 0.45f - 0.3f, 1.5f}, {});
  REQUIRE(start.status == QueryStatus::Ok);
  // Every south polygon is reachable from the start (no budget): the rule's candidates.
  const auto snapshot = mesh.snapshot();
  const TileKey key = snapshot->tileKeys().at(0);
  const TileData* tile = snapshot->tileAt(key);
  REQUIRE(tile != nullptr);
  std::vector<PolyRef> south;
  for (uint32_t p = 0; p < tile->polys.size(); ++p) {
    const Vec3& v = tile->verts[tile->polys[p].verts[0]];
    if (v.z < 4.0f) south.push_back(snapshot->polyRef(key, p));
  }
  REQUIRE(south.size() == 32);
  int partials = 0;
  for (const float gx : {0.37f, 2.61f, 5.13f, 7.77f}) {
    for (const float gz : {5.29f, 6.43f, 7.91f}) {
      for (const float lift : {0.0f, 1.7f, 6.0f}) {
        const Vec3 onSurface{gx, 0.3f * gx - 0.2f * gz, gz};
        const NearestPoly end = query.findNearestPoly(onSurface, {});
        REQUIRE(end.status == QueryStatus::Ok);
        const Vec3 goal{gx, end.point.y + lift, gz};
        std::vector<PolyRef> corridor;
        const PathResult result = query.findPath(start.ref, end.ref, start.point, goal, {}, corridor);
        REQUIRE(result.status == QueryStatus::Partial);
        REQUIRE_FALSE(corridor.empty());
        ++partials;
        float bestSq = std::numeric_limits<float>::max();
        for (const PolyRef ref : south) {
          const PolyPoint point = query.closestPointOnPoly(ref, goal);
          REQUIRE(point.status == QueryStatus::Ok);
          bestSq = std::min(bestSq, distSq(point.point, goal));
        }
        const PolyPoint last = query.closestPointOnPoly(corridor.back(), goal);
        REQUIRE(last.status == QueryStatus::Ok);
        INFO("goal " << goal.x << ", " << goal.y << ", " << goal.z);
        CHECK(std::sqrt(distSq(last.point, goal)) == Approx(std::sqrt(bestSq)).margin(1e-5));
      }
    }
  }
  CHECK(partials == 36);
}
