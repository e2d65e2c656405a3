/// @file straight_path_corridor_test.cpp
/// findStraightPath trusts a corridor without checking each ref again only when it is exactly the
/// corridor findPath just wrote from the same snapshot: an edited corridor, or the same corridor
/// after a tile swap, is still checked.

#include <catch2/catch.hpp>

#include "core_fixtures.h"

using namespace nav;
using namespace nav::runtime;
using nav::test::GridSpec;

namespace {

/// Two 8 x 8 tiles side by side and a corridor from the first into the second.
struct TwoTiles {
  NavMesh mesh{nav::test::gridParams(nav::test::gridSpecAt(0))};
  NavQuery query{mesh};
  NearestPoly a, b;
  std::vector<PolyRef> corridor;
  TwoTiles() {
    REQUIRE(mesh.addTile(nav::test::makeGridTile(nav::test::gridSpecAt(0))).ok());
    REQUIRE(mesh.addTile(nav::test::makeGridTile(nav::test::gridSpecAt(1))).ok());
    a = query.findNearestPoly({1.5f, 0, 1.5f}, {});
    b = query.findNearestPoly({12.5f, 0, 5.5f}, {});
    REQUIRE(query.findPath(a.ref, b.ref, a.point, b.point, {}, corridor).status == QueryStatus::Ok);
    REQUIRE(corridor.size() > 2);
  }
};

}  // namespace

TEST_CASE("the corridor findPath just wrote gives the same straight path as a copy checked ref by ref",
          "[runtime][straight_path][corridor]") {
  TwoTiles t;
  std::vector<PathCorner> trusted, checked;
  REQUIRE(t.query.findStraightPath(t.a.point, t.b.point, t.corridor, trusted).status == QueryStatus::Ok);
  // A corridor one polygon shorter is not the one findPath wrote: checked, and still valid.
  const std::vector<PolyRef> prefix(t.corridor.begin(), t.corridor.end() - 1);
  CHECK(t.query.findStraightPath(t.a.point, t.b.point, prefix, checked).status == QueryStatus::Ok);
  REQUIRE(t.query.findStraightPath(t.a.point, t.b.point, t.corridor, checked).status == QueryStatus::Ok);
  REQUIRE(trusted.size() == checked.size());
  for (size_t i = 0; i < trusted.size(); ++i) CHECK(trusted[i].poly == checked[i].poly);
}

TEST_CASE("an edited corridor is checked again", "[runtime][straight_path][corridor]") {
  TwoTiles t;
  std::vector<PolyRef> edited = t.corridor;
  edited[1] = PolyRef{edited[1].value ^ (uint64_t{1} << 40)};  // another slot or salt: not a valid ref
  std::vector<PathCorner> corners;
  const QueryStatus status = t.query.findStraightPath(t.a.point, t.b.point, edited, corners).status;
  CHECK((status == QueryStatus::InvalidInput || status == QueryStatus::StaleRef));
}

TEST_CASE("the last corridor is checked again after a tile swap", "[runtime][straight_path][corridor]") {
  TwoTiles t;
  REQUIRE(t.mesh.replaceTile(nav::test::makeGridTile(nav::test::gridSpecAt(1))).ok());
  std::vector<PathCorner> corners;
  CHECK(t.query.findStraightPath(t.a.point, t.b.point, t.corridor, corners).status == QueryStatus::StaleRef);
}
