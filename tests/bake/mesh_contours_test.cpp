/// @file mesh_contours_test.cpp
/// Contour stage: tracing, simplification, holes.

#include <catch2/catch.hpp>

#include <algorithm>

#include "contours.h"
#include "poly_mesh.h"
#include "mesh_support.h"

namespace {

using nav::bake::buildContours;
using nav::bake::ContourParams;
using nav::bake::contourSignedArea2;

TEST_CASE("contours of a square region are a square of four corners", "[bake][mesh][contours]") {
  nav::test::FieldSpec spec;
  // A 12 x 12 walkable square inside the tile, nothing else.
  spec.walkable = [](int32_t gx, int32_t gz) { return gx >= 10 && gx < 22 && gz >= 8 && gz < 20; };
  const auto chf = nav::test::makeHeightfield(spec);
  std::vector<std::string> warnings;
  const auto set = buildContours(chf, ContourParams{1.3f, 0}, warnings);
  REQUIRE(set.contours.size() == 1);
  const auto& verts = set.contours[0].verts;
  REQUIRE(verts.size() == 4);
  // Corners in heightfield cells: global cell + border.
  const int32_t b = spec.borderCells;
  std::vector<std::pair<int32_t, int32_t>> corners;
  for (const auto& v : verts) corners.push_back({v.x - b, v.z - b});
  std::sort(corners.begin(), corners.end());
  CHECK(corners == std::vector<std::pair<int32_t, int32_t>>{{10, 8}, {10, 20}, {22, 8}, {22, 20}});
  CHECK(contourSignedArea2(verts) == -2 * 12 * 12);  // counter-clockwise seen from above
  CHECK(warnings.empty());
}

TEST_CASE("long wall edges are split at maxEdgeLength", "[bake][mesh][contours]") {
  nav::test::FieldSpec spec;
  spec.walkable = [](int32_t gx, int32_t gz) { return gx >= 4 && gx < 28 && gz >= 4 && gz < 28; };
  const auto chf = nav::test::makeHeightfield(spec);
  std::vector<std::string> warnings;
  const auto set = buildContours(chf, ContourParams{1.3f, 8}, warnings);
  REQUIRE(set.contours.size() == 1);
  const auto& verts = set.contours[0].verts;
  CHECK(verts.size() >= 12);  // 24-cell sides split until no piece is longer than 8 cells
  for (size_t i = 0; i < verts.size(); ++i) {
    const auto& a = verts[i];
    const auto& c = verts[(i + 1) % verts.size()];
    CHECK((c.x - a.x) * (c.x - a.x) + (c.z - a.z) * (c.z - a.z) <= 64);
  }
}

TEST_CASE("a hole contour is bridged into its region's outline", "[bake][mesh][contours]") {
  nav::test::FieldSpec spec;
  // The whole tile walkable except an 8 x 8 hole in the middle: one region with a hole.
  spec.walkable = [](int32_t gx, int32_t gz) { return !(gx >= 12 && gx < 20 && gz >= 12 && gz < 20); };
  const auto chf = nav::test::makeHeightfield(spec);
  std::vector<std::string> warnings;
  const auto set = buildContours(chf, ContourParams{1.3f, 0}, warnings);
  REQUIRE(set.contours.size() == 1);
  CHECK(set.holesMerged == 1);
  // Outline area minus hole area, as one polygon (the bridge adds no area).
  CHECK(contourSignedArea2(set.contours[0].verts) == -2 * (32 * 32 - 8 * 8));
  CHECK(warnings.empty());
}

TEST_CASE("several holes in one region are all bridged into its outline", "[bake][mesh][contours]") {
  nav::test::FieldSpec spec;
  auto inHole = [](int32_t gx, int32_t gz) {
    return (gx >= 6 && gx < 10 && gz >= 6 && gz < 12) || (gx >= 16 && gx < 20 && gz >= 14 && gz < 18) ||
           (gx >= 8 && gx < 26 && gz >= 22 && gz < 25);
  };
  spec.walkable = [&](int32_t gx, int32_t gz) { return !inHole(gx, gz); };
  const auto chf = nav::test::makeHeightfield(spec);
  std::vector<std::string> warnings;
  const auto set = buildContours(chf, ContourParams{1.3f, 0}, warnings);
  REQUIRE(set.contours.size() == 1);
  CHECK(set.holesMerged == 3);
  CHECK(contourSignedArea2(set.contours[0].verts) == -2 * (32 * 32 - 24 - 16 - 54));
  CHECK(warnings.empty());
}

TEST_CASE("contours keep the vertices where the area changes", "[bake][mesh][contours]") {
  nav::test::FieldSpec spec;
  // Ground on the left, area 2 ("water") on the right of a staircase line: two regions.
  spec.area = [](int32_t gx, int32_t gz) { return uint8_t(gx >= 12 + gz / 4 ? 2 : nav::kAreaGround); };
  const auto chf = nav::test::makeHeightfield(spec);
  std::vector<std::string> warnings;
  const auto set = buildContours(chf, ContourParams{1.3f, 0}, warnings);
  REQUIRE(set.contours.size() == 2);
  CHECK(set.contours[0].area != set.contours[1].area);
  // Both contours keep the two ends of the area border (where it meets the tile's edges), and
  // each has an edge flagged as an area border.
  const int32_t b = spec.borderCells;
  for (const auto& c : set.contours) {
    auto has = [&](int32_t x, int32_t z) {
      return std::any_of(c.verts.begin(), c.verts.end(), [&](const auto& v) { return v.x == x + b && v.z == z + b; });
    };
    CHECK(has(12, 0));
    CHECK(has(19, 32));
    CHECK(std::any_of(c.verts.begin(), c.verts.end(),
                      [](const auto& v) { return (v.flags & nav::bake::kContourAreaBorder) != 0; }));
  }
}

TEST_CASE("a thin strip that simplifies to a segment still becomes a CCW polygon", "[bake][mesh][contours]") {
  for (int32_t row : {5, 20}) {
    nav::test::FieldSpec spec;
    // One cell wide: every raw vertex is within the error of the segment between its ends.
    spec.walkable = [row](int32_t gx, int32_t gz) { return gz == row && gx >= 4 && gx < 24; };
    const auto chf = nav::test::makeHeightfield(spec);
    std::vector<std::string> warnings;
    const auto set = buildContours(chf, ContourParams{1.3f, 0}, warnings);
    REQUIRE(set.contours.size() == 1);
    CHECK(set.contours[0].verts.size() >= 3);
    CHECK(contourSignedArea2(set.contours[0].verts) < 0);
    CHECK(warnings.empty());
    // And the polygon stage keeps it.
    std::vector<std::string> polyWarnings;
    const auto mesh = nav::bake::buildPolyMesh(set, chf, 6, polyWarnings);
    CHECK(!mesh.polys.empty());
    CHECK(polyWarnings.empty());
  }
}

TEST_CASE("border regions get no contour and vertices on the tile line stay on it", "[bake][mesh][contours]") {
  nav::test::FieldSpec spec;  // a fully walkable tile: one interior region touching all four border strips
  const auto chf = nav::test::makeHeightfield(spec);
  std::vector<std::string> warnings;
  const auto set = buildContours(chf, ContourParams{1.3f, 0}, warnings);
  REQUIRE(set.contours.size() == 1);
  CHECK(set.contours[0].region == 1);
  const int32_t lo = spec.borderCells, hi = spec.borderCells + spec.tileSizeCells;
  for (const auto& v : set.contours[0].verts) {
    CHECK((v.x == lo || v.x == hi || v.z == lo || v.z == hi));
  }
}

}  // namespace
