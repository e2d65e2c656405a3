/// @file raster_solid_test.cpp
/// The conservative wall raster (rasterizeSteepTriangles) on single triangles in a small field
/// of 0.5 m cells and 0.25 m cell heights: which columns get a piece, and the piece's y-range.

#include <catch2/catch.hpp>

#include <map>
#include <random>
#include <utility>
#include <vector>

#include "raster_stages.h"

using nav::Vec3;
using nav::bake::ColumnSpan;
using nav::bake::SolidHeightfield;

namespace {

/// A 6 x 4 cell field (3 m x 2 m) at the world origin.
SolidHeightfield smallField() {
  SolidHeightfield field;
  field.width = 6;
  field.depth = 4;
  field.cellSizeM = 0.5f;
  field.cellHeightM = 0.25f;
  return field;
}

/// Rasterizes one steep triangle; returns its pieces by (cx, cz) as (minY, maxY).
std::map<std::pair<int, int>, std::pair<int, int>> rasterizeOne(const SolidHeightfield& field, Vec3 a, Vec3 b, Vec3 c) {
  nav::bake::InputMesh mesh;
  mesh.verts = {a, b, c};
  mesh.indices = {0, 1, 2};
  std::vector<nav::bake::TriangleInfo> info(1);
  info[0].steep = true;
  const std::vector<uint32_t> ids{0};
  std::vector<ColumnSpan> pieces;
  nav::bake::rasterizeSteepTriangles(mesh, ids, info, field, pieces);
  std::map<std::pair<int, int>, std::pair<int, int>> byCell;
  for (const ColumnSpan& piece : pieces) {
    const std::pair<int, int> cell{static_cast<int>(piece.column) % field.width, static_cast<int>(piece.column) / field.width};
    REQUIRE(byCell.count(cell) == 0);  // one piece per column and triangle
    byCell[cell] = {piece.span.minY, piece.span.maxY};
  }
  return byCell;
}

}  // namespace

TEST_CASE("wall raster: a vertex exactly on a cell edge still reaches the cell beyond", "[bake][raster][walls]") {
  // Row 0 only; x from 1.2 to 2.0, where 2.0 is the edge between columns 3 and 4.
  const auto pieces = rasterizeOne(smallField(), {1.2f, 0, 0.1f}, {2.0f, 0.5f, 0.1f}, {1.2f, 1.0f, 0.4f});
  REQUIRE(pieces.size() == 3);
  CHECK(pieces.count({2, 0}) == 1);
  CHECK(pieces.count({3, 0}) == 1);
  REQUIRE(pieces.count({4, 0}) == 1);
  CHECK(pieces.at({4, 0}) == std::pair<int, int>{2, 3});  // just the vertex at y 0.5: one cell height
}

TEST_CASE("wall raster: each column gets the y-range of its own part of the triangle", "[bake][raster][walls]") {
  // A vertical wall along x at z = 0.75 (row 1), rising from y 0 at x 0.25 to y 2 at x 2.25.
  const auto pieces = rasterizeOne(smallField(), {0.25f, 0, 0.75f}, {2.25f, 2.0f, 0.75f}, {2.25f, 0, 0.75f});
  REQUIRE(pieces.size() == 5);  // columns 0 .. 4 of row 1
  for (int cx = 0; cx <= 4; ++cx) REQUIRE(pieces.count({cx, 1}) == 1);
  CHECK(pieces.at({0, 1}) == std::pair<int, int>{0, 1});  // x 0.25 .. 0.5: top at y 0.25
  CHECK(pieces.at({2, 1}) == std::pair<int, int>{0, 5});  // x 1.0 .. 1.5: top at y 1.25
  CHECK(pieces.at({4, 1}) == std::pair<int, int>{0, 8});  // x 2.0 .. 2.25: top at y 2.0
}

TEST_CASE("wall raster: a triangle reaching past the field is clipped to it", "[bake][raster][walls]") {
  // The plane y = x + 1 from x = -1 to x = 4, in row 0; the field covers x 0 .. 3.
  const auto pieces = rasterizeOne(smallField(), {-1, 0, 0.1f}, {4, 5, 0.1f}, {-1, 0, 0.4f});
  REQUIRE(pieces.size() == 6);  // columns 0 .. 5, nothing outside
  for (int cx = 0; cx < 6; ++cx) REQUIRE(pieces.count({cx, 0}) == 1);
  CHECK(pieces.at({0, 0}).first >= 3);   // y 1 .. 1.5 over x 0 .. 0.5, not the vertex at y 0
  CHECK(pieces.at({0, 0}).second <= 7);
  CHECK(pieces.at({5, 0}).first >= 13);  // y 3.5 .. 4 over x 2.5 .. 3, not the vertex at y 5
  CHECK(pieces.at({5, 0}).second <= 17);
}

TEST_CASE("wall raster: a row starting exactly on a cell edge also marks the cell before it", "[bake][raster][walls]") {
  // Edge A-B crosses the row edge z = 0.5 at exactly x = 1.0, the edge between columns 1 and 2;
  // that point is row 1's lowest x, while row 0 reaches further left (to x = 0.5).
  const auto pieces = rasterizeOne(smallField(), {0.5f, 0, 0.25f}, {1.5f, 1.0f, 0.75f}, {2.5f, 0.5f, 0.75f});
  REQUIRE(pieces.count({1, 1}) == 1);
  CHECK(pieces.at({1, 1}) == std::pair<int, int>{2, 3});  // the single point at y 0.5
  CHECK(pieces.count({2, 1}) == 1);
}

TEST_CASE("wall raster: dropping redundant pieces leaves every merged column unchanged", "[bake][raster][walls][merge]") {
  // Many random steep triangles over the small field, rasterized in one call (which drops a piece
  // inside its column's previous one, or replaces that one) and one triangle per call (which
  // keeps every piece). With the same random ray spans (any area, tops within and beyond climb of
  // the pieces) in each column, both must merge to the same spans.
  const SolidHeightfield field = smallField();
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> x(-0.2f, 3.2f), z(-0.2f, 2.2f), y(0.0f, 2.0f), offset(-0.6f, 0.6f);
  nav::bake::InputMesh mesh;
  for (int t = 0; t < 300; ++t) {
    const Vec3 a{x(rng), y(rng), z(rng)};
    // Mostly near-vertical walls: the second and third vertex stay close to the first in XZ.
    mesh.verts.push_back(a);
    mesh.verts.push_back({a.x + offset(rng), y(rng), a.z + offset(rng) * 0.2f});
    mesh.verts.push_back({a.x + offset(rng) * 0.2f, y(rng), a.z + offset(rng)});
    for (uint32_t k = 0; k < 3; ++k) mesh.indices.push_back(static_cast<uint32_t>(3 * t) + k);
  }
  std::vector<nav::bake::TriangleInfo> info(300);
  for (auto& triangle : info) triangle.steep = true;
  std::vector<uint32_t> ids(300);
  for (uint32_t t = 0; t < 300; ++t) ids[t] = t;

  std::vector<ColumnSpan> together;
  nav::bake::rasterizeSteepTriangles(mesh, ids, info, field, together);
  std::vector<ColumnSpan> separately;
  for (const uint32_t t : ids) {
    const uint32_t one[] = {t};
    nav::bake::rasterizeSteepTriangles(mesh, one, info, field, separately);
  }
  REQUIRE(4 * together.size() < 3 * separately.size());  // the case is not vacuous

  const size_t cells = static_cast<size_t>(field.width * field.depth);
  std::uniform_int_distribution<int32_t> base(-2, 8), thick(1, 6);
  std::uniform_int_distribution<int> area(0, 3), rays(0, 4);
  for (int trial = 0; trial < 20; ++trial) {
    for (size_t column = 0; column < cells; ++column) {
      std::vector<nav::bake::SolidSpan> withRays;
      for (int r = rays(rng); r > 0; --r) {
        nav::bake::SolidSpan span;
        span.minY = base(rng);
        span.maxY = span.minY + thick(rng);
        span.area = static_cast<uint8_t>(area(rng));
        withRays.push_back(span);
      }
      std::vector<nav::bake::SolidSpan> kept = withRays, all = withRays;
      for (const ColumnSpan& piece : together) {
        if (piece.column == column) kept.push_back(piece.span);
      }
      for (const ColumnSpan& piece : separately) {
        if (piece.column == column) all.push_back(piece.span);
      }
      nav::bake::mergeColumnSpans(kept, 2);
      nav::bake::mergeColumnSpans(all, 2);
      INFO("trial " << trial << " column " << column);
      REQUIRE(kept.size() == all.size());
      for (size_t i = 0; i < kept.size(); ++i) {
        CHECK(kept[i].minY == all[i].minY);
        CHECK(kept[i].maxY == all[i].maxY);
        CHECK(kept[i].area == all[i].area);
      }
    }
  }
}
