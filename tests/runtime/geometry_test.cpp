/// @file geometry_test.cpp
/// The point queries' meaning, pinned down for the speed work on them: detail-mesh heights
/// (either triangle winding, boundary points), findNearestPoly against a brute-force search over
/// every polygon (floors above each other, many polygons beside the point), and the straight
/// path's clamping of its end points (a nearest-polygon point is kept as it is, any other point
/// is clamped onto its own polygon).

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "core_fixtures.h"

using nav::Aabb;
using nav::DetailTri;
using nav::TileData;
using nav::Vec3;
using nav::runtime::NavMesh;
using nav::runtime::NavQuery;
using nav::runtime::NearestPoly;
using nav::runtime::PathCorner;
using nav::runtime::PolyPoint;
using nav::runtime::PolyRef;
using nav::runtime::QueryStatus;
using nav::test::GridSpec;

namespace {

/// One 2 m cell whose detail mesh is a pyramid: centre raised 1 m, a detail vertex on the -z edge
/// raised 0.4 m; triangles listed with both windings.
TileData pyramidTile() {
  GridSpec spec;
  spec.cells = 1;
  spec.cellM = 2.0f;
  spec.withBvTree = false;
  TileData tile = nav::test::makeGridTile(spec);
  tile.detailVerts.push_back({1.0f, 1.0f, 1.0f});  // index 4: the apex
  tile.detailVerts.push_back({1.0f, 0.4f, 0.0f});  // index 5: on edge 0 -> 1
  for (const Vec3& v : tile.detailVerts) tile.bounds.expand(v);
  tile.detailMeshes.push_back({0, 0, 2, 5});
  tile.detailTris = {
      DetailTri{{0, 5, 4}, 1},  // counter-clockwise in (x, z)
      DetailTri{{4, 1, 5}, 2},  // clockwise
      DetailTri{{1, 2, 4}, 1},
      DetailTri{{4, 3, 2}, 2},  // clockwise
      DetailTri{{3, 0, 4}, 1},
  };
  return tile;
}

/// The distance findNearestPoly minimises, from what closestPointOnPoly says about one polygon.
double nearestMeasure(const PolyPoint& p, const Vec3& center, float climbM) {
  const double dx = p.point.x - center.x, dy = p.point.y - center.y, dz = p.point.z - center.z;
  if (!p.overPoly) return dx * dx + dy * dy + dz * dz;
  const double above = std::max(0.0, std::fabs(dy) - climbM);
  return above * above;
}

/// Brute force: the least nearestMeasure over every polygon whose box overlaps center +- extents.
double bruteNearest(NavQuery& query, const TileData& tile, const NavMesh& mesh, const Vec3& center, const Vec3& extents) {
  const auto snapshot = mesh.snapshot();
  double best = std::numeric_limits<double>::infinity();
  for (uint32_t p = 0; p < tile.polys.size(); ++p) {
    Aabb box;
    for (int v = 0; v < tile.polys[p].vertCount; ++v) box.expand(tile.verts[tile.polys[p].verts[v]]);
    if (box.min.x > center.x + extents.x || box.max.x < center.x - extents.x || box.min.y > center.y + extents.y ||
        box.max.y < center.y - extents.y || box.min.z > center.z + extents.z || box.max.z < center.z - extents.z) {
      continue;
    }
    const PolyRef ref = snapshot->polyRef({tile.x, tile.z, tile.layer}, p);
    best = std::min(best, nearestMeasure(query.closestPointOnPoly(ref, center), center, mesh.params().linkClimbM));
  }
  return best;
}

}  // namespace

TEST_CASE("surface height comes from detail triangles of either winding", "[runtime][geometry][height]") {
  const TileData tile = pyramidTile();
  NavMesh mesh(nav::test::gridParams(GridSpec{.cells = 1, .cellM = 2.0f}));
  REQUIRE(mesh.addTile(tile).ok());
  NavQuery query(mesh);
  const PolyRef ref = mesh.snapshot()->polyRef({0, 0, 0}, 0);
  // Counter-clockwise triangle 3-0-4 (x < z < 2 - x): height 1 - |x - 1|.
  CHECK(query.getPolyHeight(ref, {0.5f, 0, 1.0f}).heightM == Approx(0.5f));
  // Clockwise triangle 4-3-2 (z > 1): height 1 - |z - 1|.
  CHECK(query.getPolyHeight(ref, {1.0f, 0, 1.5f}).heightM == Approx(0.5f));
  CHECK(query.getPolyHeight(ref, {1.2f, 0, 1.7f}).heightM == Approx(0.3f));
  // Clockwise triangle 4-1-5 (x > 1, z < x, z < 1): plane through (1,1,1), (2,0,0), (1,0.4,0).
  CHECK(query.getPolyHeight(ref, {1.5f, 0, 0.25f}).heightM == Approx(0.35f));
  // The apex, shared by every triangle, and a point on the shared edge 4-1.
  CHECK(query.getPolyHeight(ref, {1.0f, 0, 1.0f}).heightM == Approx(1.0f));
  CHECK(query.getPolyHeight(ref, {1.5f, 0, 0.5f}).heightM == Approx(0.5f));
  // A point beside the polygon: the closest boundary point at the detail height of the edge
  // (0.4 at the edge's detail vertex, where the polygon's own edge is at 0).
  const PolyPoint beside = query.closestPointOnPoly(ref, {1.0f, 0.0f, -1.0f});
  CHECK_FALSE(beside.overPoly);
  CHECK(beside.point.x == Approx(1.0f));
  CHECK(beside.point.z == Approx(0.0f).margin(1e-6));
  CHECK(beside.point.y == Approx(0.4f));
}

TEST_CASE("surface height on a large detail sub-mesh: every point finds its own triangle",
          "[runtime][geometry][height]") {
  // One 4 m polygon over a 6 x 6 grid of detail cells, 72 triangles (half of them clockwise),
  // interior heights scattered; the polygon's own corners at 0.
  constexpr int kCells = 6;
  constexpr float kCellM = 4.0f / kCells;
  GridSpec spec;
  spec.cells = 1;
  spec.cellM = 4.0f;
  spec.withBvTree = false;
  TileData tile = nav::test::makeGridTile(spec);
  auto heightAt = [](int i, int j) {
    const bool corner = (i == 0 || i == kCells) && (j == 0 || j == kCells);
    return corner ? 0.0f : 0.1f * static_cast<float>((i * 7 + j * 3) % 5);
  };
  std::vector<uint8_t> indexOf((kCells + 1) * (kCells + 1));
  for (int j = 0; j <= kCells; ++j) {
    for (int i = 0; i <= kCells; ++i) {
      uint8_t& index = indexOf[j * (kCells + 1) + i];
      if (i == 0 && j == 0) index = 0;  // the polygon's corners, in its own order
      else if (i == kCells && j == 0) index = 1;
      else if (i == kCells && j == kCells) index = 2;
      else if (i == 0 && j == kCells) index = 3;
      else {
        index = static_cast<uint8_t>(4 + tile.detailVerts.size());
        tile.detailVerts.push_back({static_cast<float>(i) * kCellM, heightAt(i, j), static_cast<float>(j) * kCellM});
        tile.bounds.expand(tile.detailVerts.back());
      }
    }
  }
  auto at = [&](int i, int j) { return indexOf[j * (kCells + 1) + i]; };
  for (int j = 0; j < kCells; ++j) {
    for (int i = 0; i < kCells; ++i) {  // split along (i, j) - (i + 1, j + 1)
      tile.detailTris.push_back(DetailTri{{at(i, j), at(i + 1, j), at(i + 1, j + 1)}, 0});
      tile.detailTris.push_back(DetailTri{{at(i, j), at(i, j + 1), at(i + 1, j + 1)}, 0});  // clockwise
    }
  }
  tile.detailMeshes.push_back({0, 0, static_cast<uint16_t>(tile.detailVerts.size()),
                               static_cast<uint16_t>(tile.detailTris.size())});
  NavMesh mesh(nav::test::gridParams(spec));
  REQUIRE(mesh.addTile(tile).ok());
  NavQuery query(mesh);
  const PolyRef ref = mesh.snapshot()->polyRef({0, 0, 0}, 0);
  // The piecewise-linear surface, from the grid directly.
  auto expected = [&](float x, float z) {
    const int i = std::min(kCells - 1, static_cast<int>(x / kCellM)), j = std::min(kCells - 1, static_cast<int>(z / kCellM));
    const float u = x / kCellM - static_cast<float>(i), v = z / kCellM - static_cast<float>(j);
    const float h00 = heightAt(i, j), h10 = heightAt(i + 1, j), h01 = heightAt(i, j + 1), h11 = heightAt(i + 1, j + 1);
    return u >= v ? h00 + u * (h10 - h00) + v * (h11 - h10) : h00 + v * (h01 - h00) + u * (h11 - h01);
  };
  int checked = 0;
  for (int k = 0; k <= 60; ++k) {
    for (int m = 0; m <= 60; ++m) {  // steps of 1/15 cell: grid vertices, edges and diagonals included
      const float x = static_cast<float>(k) * 4.0f / 60.0f, z = static_cast<float>(m) * 4.0f / 60.0f;
      const nav::runtime::PolyHeight h = query.getPolyHeight(ref, {x, 0, z});
      REQUIRE(h.status == QueryStatus::Ok);
      CHECK(h.heightM == Approx(expected(x, z)).margin(1e-5));
      ++checked;
    }
  }
  CHECK(checked == 61 * 61);
}

TEST_CASE("nearest polygon: the one nearest in 3D, whether the point lies over it or beside it",
          "[runtime][geometry][nearest]") {
  // Upper floor U (y 2.5) over x 0..2, lower floor L (y 0) beside it over x 2.2..4; both orders.
  for (const bool upperFirst : {true, false}) {
    TileData tile;
    auto square = [&](float x0, float x1, float y) {
      const auto base = static_cast<uint16_t>(tile.verts.size());
      for (const Vec3& v : {Vec3{x0, y, 0}, Vec3{x1, y, 0}, Vec3{x1, y, 2}, Vec3{x0, y, 2}}) {
        tile.verts.push_back(v);
        tile.bounds.expand(v);
      }
      nav::Poly poly;
      poly.vertCount = 4;
      for (uint16_t i = 0; i < 4; ++i) poly.verts[i] = static_cast<uint16_t>(base + i);
      tile.polys.push_back(poly);
    };
    if (upperFirst) square(0, 2, 2.5f);
    square(2.2f, 4, 0);
    if (!upperFirst) square(0, 2, 2.5f);
    const uint32_t upper = upperFirst ? 0 : 1, lower = 1 - upper;
    NavMesh mesh;
    REQUIRE(mesh.addTile(tile).ok());
    NavQuery query(mesh);
    const auto snapshot = mesh.snapshot();
    // Under the upper floor's edge, 0.3 m from the lower floor in XZ: the lower floor is nearer.
    const NearestPoly low = query.findNearestPoly({1.9f, 0.1f, 1.0f}, {});
    REQUIRE(low.status == QueryStatus::Ok);
    CHECK(low.ref == snapshot->polyRef({0, 0, 0}, lower));
    CHECK_FALSE(low.overPoly);
    CHECK(low.point.x == Approx(2.2f));
    CHECK(low.point.y == Approx(0.0f).margin(1e-6));
    // On the upper floor at the same XZ: the upper floor.
    const NearestPoly high = query.findNearestPoly({1.9f, 2.4f, 1.0f}, {});
    REQUIRE(high.status == QueryStatus::Ok);
    CHECK(high.ref == snapshot->polyRef({0, 0, 0}, upper));
    CHECK(high.overPoly);
    CHECK(high.point.y == Approx(2.5f));
  }
}

TEST_CASE("nearest polygon matches a brute-force search, also beside many polygons",
          "[runtime][geometry][nearest]") {
  // 0.25 m cells on rolling ground with a round hole of radius 1 m at (4, 4): a point in the
  // hole has dozens of polygons beside it and none under it.
  GridSpec spec;
  spec.cells = 32;
  spec.cellM = 0.25f;
  spec.walkable = [](int i, int j) {
    const float x = (static_cast<float>(i) + 0.5f) * 0.25f, z = (static_cast<float>(j) + 0.5f) * 0.25f;
    return std::hypot(x - 4.0f, z - 4.0f) > 1.0f;
  };
  spec.height = [](float x, float z) { return 0.3f * std::sin(x) + 0.2f * std::cos(1.3f * z); };
  const TileData tile = nav::test::makeGridTile(spec);
  NavMesh mesh(nav::test::gridParams(spec));
  REQUIRE(mesh.addTile(tile).ok());
  NavQuery query(mesh);
  const Vec3 extents = nav::runtime::kDefaultHalfExtents;
  int checked = 0;
  for (float x = 2.6f; x <= 5.4f; x += 0.35f) {
    for (float z = 2.55f; z <= 5.4f; z += 0.4f) {
      for (const float y : {-0.6f, 0.1f, 0.9f}) {
        const Vec3 center{x, y, z};
        const NearestPoly found = query.findNearestPoly(center, extents, {});
        REQUIRE(found.status == QueryStatus::Ok);
        const PolyPoint onFound = query.closestPointOnPoly(found.ref, center);
        CHECK(onFound.point.y == Approx(found.point.y).margin(1e-5));
        CHECK(nearestMeasure(onFound, center, mesh.params().linkClimbM) ==
              Approx(bruteNearest(query, tile, mesh, center, extents)).margin(1e-9));
        ++checked;
      }
    }
  }
  CHECK(checked > 150);
}

TEST_CASE("straight path keeps a nearest-polygon point and clamps any other end point onto its polygon",
          "[runtime][geometry][straight]") {
  GridSpec spec;
  spec.cells = 8;
  spec.height = [](float x, float z) { return 0.1f * x + 0.05f * z; };
  NavMesh mesh(nav::test::gridParams(spec));
  REQUIRE(mesh.addTile(nav::test::makeGridTile(spec)).ok());
  NavQuery query(mesh);
  const NearestPoly from = query.findNearestPoly({0.5f, 3.0f, 0.5f}, {});
  const NearestPoly to = query.findNearestPoly({6.5f, 3.0f, 3.5f}, {});
  REQUIRE(from.status == QueryStatus::Ok);
  REQUIRE(to.status == QueryStatus::Ok);
  REQUIRE(from.overPoly);
  CHECK(from.point.y == Approx(0.075f));
  std::vector<PolyRef> corridor;
  REQUIRE(query.findPath(from.ref, to.ref, from.point, to.point, {}, corridor).status == QueryStatus::Ok);
  std::vector<PathCorner> corners;
  REQUIRE(query.findStraightPath(from.point, to.point, corridor, corners).status == QueryStatus::Ok);
  REQUIRE(corners.size() == 2);
  CHECK(corners.front().pos == from.point);
  CHECK(corners.back().pos == to.point);
  // The same XZ, 1 m higher: clamped down onto the surface.
  const Vec3 above{from.point.x, from.point.y + 1.0f, from.point.z};
  REQUIRE(query.findStraightPath(above, to.point, corridor, corners).status == QueryStatus::Ok);
  CHECK(corners.front().pos.y == Approx(from.point.y));
  // The nearest point of the first polygon given as the start of a corridor that begins one
  // polygon further on: clamped onto that polygon's boundary, not kept.
  const std::vector<PolyRef> shorter(corridor.begin() + 1, corridor.end());
  REQUIRE_FALSE(shorter.empty());
  query.findNearestPoly(from.point, {});  // remembered again, for from.ref
  REQUIRE(query.findStraightPath(from.point, to.point, shorter, corners).status == QueryStatus::Ok);
  const PolyPoint onSecond = query.closestPointOnPoly(shorter.front(), from.point);
  REQUIRE_FALSE(onSecond.overPoly);
  CHECK(corners.front().pos == onSecond.point);
  CHECK_FALSE(corners.front().pos == from.point);
}
