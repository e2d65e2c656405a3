/// @file core_bad_input_test.cpp
/// Bad queries return a status and never write past the caller's buffers: NaN/Inf, far points,
/// empty meshes, null refs, broken corridors, too-small buffers (checked with guard elements).
/// Broken internal invariants are NAV_ASSERTs instead: their handler is tested here with the
/// checks compiled in (NAV_ENABLE_ASSERTS), whatever the build type.

#define NAV_ENABLE_ASSERTS

#include <catch2/catch.hpp>

#include <cstring>
#include <limits>

#include "nav/format/assert.h"

#include "core_fixtures.h"

using namespace nav;
using namespace nav::runtime;
using nav::test::GridSpec;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

/// What the recording assert handler saw.
struct FailedAssert {
  int calls = 0;
  const char* expression = nullptr;
  const char* file = nullptr;
  int line = 0;
};
FailedAssert gFailedAssert;

void recordAssert(const char* expression, const char* file, int line) {
  gFailedAssert = {gFailedAssert.calls + 1, expression, file, line};
}

/// A 10 x 10 open tile and refs at two far corners.
struct OpenTile {
  NavMesh mesh{nav::test::gridParams(GridSpec{})};
  NavQuery query{mesh};
  NearestPoly a, b;
  OpenTile() {
    GridSpec spec;
    spec.cells = 10;
    REQUIRE(mesh.addTile(nav::test::makeGridTile(spec)).ok());
    a = query.findNearestPoly({0.5f, 0, 0.5f}, {});
    b = query.findNearestPoly({9.5f, 0, 9.5f}, {});
    REQUIRE(a.status == QueryStatus::Ok);
    REQUIRE(b.status == QueryStatus::Ok);
  }
};

const PolyRef kGuardRef{0xdeadbeefcafef00dull};

}  // namespace

TEST_CASE("NaN, Inf and bad extents are InvalidInput", "[runtime][core][badinput]") {
  OpenTile t;
  for (const Vec3 bad : {Vec3{kNaN, 0, 0}, Vec3{0, kInf, 0}, Vec3{0, 0, -kInf}}) {
    CHECK(t.query.findNearestPoly(bad, {}).status == QueryStatus::InvalidInput);
    CHECK(t.query.closestPointOnPoly(t.a.ref, bad).status == QueryStatus::InvalidInput);
    CHECK(t.query.getPolyHeight(t.a.ref, bad).status == QueryStatus::InvalidInput);
    std::vector<PolyRef> corridor;
    CHECK(t.query.findPath(t.a.ref, t.b.ref, bad, t.b.point, {}, corridor).status == QueryStatus::InvalidInput);
    CHECK(t.query.findPath(t.a.ref, t.b.ref, t.a.point, bad, {}, corridor).status == QueryStatus::InvalidInput);
    std::vector<PathCorner> corners;
    const std::vector<PolyRef> one{t.a.ref};
    CHECK(t.query.findStraightPath(bad, t.a.point, one, corners).status == QueryStatus::InvalidInput);
    CHECK(t.query.raycast(t.a.ref, t.a.point, bad, {}).status == QueryStatus::InvalidInput);
    uint64_t rng = 1;
    CHECK(t.query.findRandomPointAround(t.a.ref, bad, 1.0f, {}, rng).status == QueryStatus::InvalidInput);
  }
  CHECK(t.query.findNearestPoly({1, 0, 1}, {-1, 1, 1}, {}).status == QueryStatus::InvalidInput);
  CHECK(t.query.findNearestPoly({1, 0, 1}, {kNaN, 1, 1}, {}).status == QueryStatus::InvalidInput);
  uint64_t rng = 1;
  CHECK(t.query.findRandomPointAround(t.a.ref, t.a.point, -1.0f, {}, rng).status == QueryStatus::InvalidInput);
  QueryFilter zeroCost;
  zeroCost.setAreaCost(kAreaGround, 0.0f);
  std::vector<PolyRef> corridor;
  CHECK(t.query.findPath(t.a.ref, t.b.ref, t.a.point, t.b.point, zeroCost, corridor).status == QueryStatus::InvalidInput);
}

TEST_CASE("far points, empty meshes and null refs", "[runtime][core][badinput]") {
  OpenTile t;
  CHECK(t.query.findNearestPoly({500, 0, 500}, {}).status == QueryStatus::NotFound);
  CHECK(t.query.findNearestPoly({5, 50, 5}, {}).status == QueryStatus::NotFound);
  CHECK(t.query.findNearestPoly({1e30f, 0, 1e30f}, {1e30f, 1e30f, 1e30f}, {}).status == QueryStatus::Ok);
  CHECK(t.query.findNearestPoly({1e12f, 0, -1e12f}, {}).status == QueryStatus::NotFound);
  CHECK(t.query.findNearestPoly({3e38f, 0, 3e38f}, {1e38f, 1, 1e38f}, {}).status == QueryStatus::NotFound);  // max overflows to inf
  std::vector<PolyRef> corridor;
  CHECK(t.query.findPath(PolyRef{}, t.b.ref, t.a.point, t.b.point, {}, corridor).status == QueryStatus::InvalidInput);
  CHECK(t.query.findPath(t.a.ref, PolyRef{~0ull}, t.a.point, t.b.point, {}, corridor).status != QueryStatus::Ok);
  CHECK(t.query.raycast(PolyRef{}, t.a.point, t.b.point, {}).status == QueryStatus::InvalidInput);
  std::vector<PathCorner> corners;
  CHECK(t.query.findStraightPath(t.a.point, t.b.point, std::vector<PolyRef>{}, corners).status == QueryStatus::InvalidInput);
  // A "corridor" of two polygons that are not adjacent.
  const std::vector<PolyRef> broken{t.a.ref, t.b.ref};
  CHECK(t.query.findStraightPath(t.a.point, t.b.point, broken, corners).status == QueryStatus::InvalidInput);

  NavMesh empty;
  NavQuery query(empty);
  CHECK(query.findNearestPoly({0, 0, 0}, {}).status == QueryStatus::NotFound);
  uint64_t rng = 5;
  CHECK(query.findRandomPoint({}, rng).status == QueryStatus::NotFound);
  CHECK(query.findPath(t.a.ref, t.b.ref, t.a.point, t.b.point, {}, corridor).status != QueryStatus::Ok);
  CHECK(empty.removeTile(0, 0, 0).ok() == false);
}

TEST_CASE("too-small buffers report BufferTooSmall and keep the prefix, no overflow", "[runtime][core][badinput]") {
  OpenTile t;
  std::vector<PolyRef> full;
  REQUIRE(t.query.findPath(t.a.ref, t.b.ref, t.a.point, t.b.point, {}, full).status == QueryStatus::Ok);
  REQUIRE(full.size() > 4);

  std::vector<PolyRef> corridor(4, kGuardRef);
  const PathResult small = t.query.findPath(t.a.ref, t.b.ref, t.a.point, t.b.point, {},
                                            std::span<PolyRef>(corridor.data(), 3));
  CHECK(small.status == QueryStatus::BufferTooSmall);
  CHECK(small.complete());
  CHECK(small.polyCount == 3);
  CHECK(small.polysNeeded == full.size());
  CHECK(corridor[0] == full[0]);
  CHECK(corridor[2] == full[2]);
  CHECK(corridor[3] == kGuardRef);

  // Straight path around a wall, into a buffer of 2 corners (+ a guard).
  GridSpec walled;
  walled.cells = 10;
  walled.walkable = [](int i, int j) { return i == 0 || i == 9 || j == 9; };  // a U: down, across, up
  NavMesh mesh(nav::test::gridParams(walled));
  REQUIRE(mesh.addTile(nav::test::makeGridTile(walled)).ok());
  NavQuery query(mesh);
  const NearestPoly s = query.findNearestPoly({0.5f, 0, 0.5f}, {});
  const NearestPoly e = query.findNearestPoly({9.5f, 0, 0.5f}, {});
  std::vector<PolyRef> path;
  REQUIRE(query.findPath(s.ref, e.ref, s.point, e.point, {}, path).status == QueryStatus::Ok);
  std::vector<PathCorner> allCorners;
  REQUIRE(query.findStraightPath(s.point, e.point, path, allCorners).status == QueryStatus::Ok);
  REQUIRE(allCorners.size() == 4);
  PathCorner guard;
  guard.pos = {123, 456, 789};
  std::vector<PathCorner> corners(3, guard);
  const StraightPathResult straight = query.findStraightPath(s.point, e.point, path, std::span<PathCorner>(corners.data(), 2));
  CHECK(straight.status == QueryStatus::BufferTooSmall);
  CHECK(straight.cornerCount == 2);
  CHECK(straight.cornersNeeded == 4);
  CHECK(corners[1].pos == allCorners[1].pos);
  CHECK(corners[2].pos == guard.pos);

  std::vector<PolyRef> crossed(3, kGuardRef);
  const RaycastResult ray = t.query.raycast(t.a.ref, t.a.point, {9.5f, 0, 0.5f}, {}, std::span<PolyRef>(crossed.data(), 2));
  CHECK(ray.status == QueryStatus::BufferTooSmall);
  CHECK_FALSE(ray.hit);
  CHECK(ray.polyCount == 2);
  CHECK(ray.polysNeeded == 10);
  CHECK(crossed[2] == kGuardRef);
}

TEST_CASE("status names", "[runtime][core]") {
  CHECK(std::string(toString(QueryStatus::Ok)) == "ok");
  CHECK(std::string(toString(QueryStatus::StaleRef)) == "stale_ref");
  CHECK(std::string(toString(QueryStatus::BufferTooSmall)) == "buffer_too_small");
  CHECK(std::string(toString(QueryStatus::Cancelled)) == "cancelled");
  CHECK(std::string(toString(PartialReason::NodeBudget)) == "node_budget");
  CHECK(std::string(toString(PartialReason::Unreachable)) == "unreachable");
  CHECK(hasResult(QueryStatus::Partial));
  CHECK_FALSE(hasResult(QueryStatus::NoPath));
  CHECK_FALSE(hasResult(QueryStatus::Cancelled));
}

TEST_CASE("a failed NAV_ASSERT calls the handler with the expression, file and line", "[runtime][core][assert]") {
  gFailedAssert = {};
  const AssertHandler previous = setAssertHandler(&recordAssert);
  int evaluations = 0;
  NAV_ASSERT(++evaluations == 1);  // holds: no call
  CHECK(gFailedAssert.calls == 0);
  const int failingLine = __LINE__ + 1;
  NAV_ASSERT(++evaluations == 5);
  CHECK(evaluations == 2);  // each condition evaluated once
  setAssertHandler(previous);
  REQUIRE(gFailedAssert.calls == 1);
  CHECK(std::strcmp(gFailedAssert.expression, "++evaluations == 5") == 0);
  CHECK(std::strstr(gFailedAssert.file, "core_bad_input_test.cpp") != nullptr);
  CHECK(gFailedAssert.line == failingLine);
  CHECK(setAssertHandler(nullptr) == previous);  // null restores the default, which stays in place
  CHECK(setAssertHandler(nullptr) == previous);
}
