/// @file optimal_level_test.cpp
/// PathOptions::optimal on baked levels: never longer than the default path (A* + funnel, XZ
/// length) on the plaza sample and on the five ../shared levels' Detour reference pairs, where
/// it is also measured against Detour's lengths (skipped when ../shared is absent), and its statuses: the start
/// polygon, another island, the node budget, non-uniform costs (the default search runs), bad input.

#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "core_fixtures.h"
#include "nav/bake/bake.h"
#include "nav/bake/import.h"
#include "nav/runtime/path_request.h"
#include "sample_bake.h"
#include "test_paths.h"

using namespace nav;
using namespace nav::runtime;

namespace {

/// `path` baked in memory with `config` (tests/sample_bake.h), loaded into a mesh.
std::unique_ptr<NavMesh> bakeMesh(const std::filesystem::path& path, const BakeConfig& config) {
  Result<std::unique_ptr<NavMesh>> mesh = NavMesh::fromNavFile(nav::test::bakeLevelNavFile(path, config));
  REQUIRE(mesh.ok());
  return std::move(mesh).value();
}

/// The plaza sample baked once for every test case here.
const NavMesh& plaza() {
  static const std::unique_ptr<NavMesh> mesh = bakeMesh(nav::test::samplePath("plaza.glb"), BakeConfig{});
  return *mesh;
}

/// An optimal query from a to b: nearest polygons, findPath with optimal, findStraightPath.
nav::test::PathQueryResult queryOptimal(NavQuery& query, const Vec3& a, const Vec3& b, const QueryFilter& filter = {}) {
  nav::test::PathQueryResult out;
  const NearestPoly start = query.findNearestPoly(a, filter);
  const NearestPoly end = query.findNearestPoly(b, filter);
  out.nearestStart = start.status;
  out.nearestEnd = end.status;
  if (start.status != QueryStatus::Ok || end.status != QueryStatus::Ok) return out;
  PathOptions options;
  options.optimal = true;
  out.path = query.findPath(start.ref, end.ref, start.point, end.point, filter, out.corridor, options);
  if (!hasResult(out.path.status)) return out;
  out.straight = query.findStraightPath(start.point, end.point, out.corridor, out.corners);
  out.lengthM = nav::test::pathLength(out.corners);
  return out;
}

/// The XZ length of a straight path (what the optimal search minimises).
double lengthXZ(const std::vector<PathCorner>& corners) {
  double m = 0;
  for (size_t i = 1; i < corners.size(); ++i) {
    m += std::hypot(corners[i].pos.x - corners[i - 1].pos.x, corners[i].pos.z - corners[i - 1].pos.z);
  }
  return m;
}

/// The value at fraction q (0..1) of sorted `values`.
double quantile(const std::vector<double>& values, double q) {
  return values.empty()
             ? 0
             : values[std::min(values.size() - 1, static_cast<size_t>(q * static_cast<double>(values.size())))];
}

/// Random points on `mesh` (seeded).
std::vector<Vec3> randomPoints(NavQuery& query, int count, uint64_t seed) {
  std::vector<Vec3> points;
  for (int i = 0; i < count; ++i) {
    const RandomPoint p = query.findRandomPoint({}, seed);
    REQUIRE(p.status == QueryStatus::Ok);
    points.push_back(p.point);
  }
  return points;
}

}  // namespace

TEST_CASE("optimal: never longer than the default path on the plaza", "[runtime][optimal][level]") {
  NavQuery query(plaza());
  const std::vector<Vec3> points = randomPoints(query, 300, 7);
  int complete = 0, shorter = 0;
  for (size_t i = 0; i + 1 < points.size(); i += 2) {
    const auto normal = nav::test::queryPath(query, points[i], points[i + 1]);
    const auto best = queryOptimal(query, points[i], points[i + 1]);
    REQUIRE(best.nearestStart == QueryStatus::Ok);
    CHECK(best.path.optimal);
    CHECK(best.path.complete() == normal.path.complete());
    CHECK(best.straight.status == QueryStatus::Ok);
    if (!normal.path.complete() || !best.path.complete()) continue;
    ++complete;
    INFO("pair " << i << ": optimal " << best.lengthM << " default " << normal.lengthM);
    CHECK(lengthXZ(best.corners) <= lengthXZ(normal.corners) * 1.0001 + 1e-4);
    if (best.lengthM < normal.lengthM - 1e-3f) ++shorter;
  }
  WARN("plaza: optimal shorter than the default on " << shorter << " of " << complete << " complete pairs");
  CHECK(complete > 100);
}

TEST_CASE("optimal: against the default and Detour on the shared levels", "[runtime][optimal][detour]") {
  const auto shared = nav::test::sharedDir();
  if (!shared) {
    WARN("skipped: ../shared absent");
    return;
  }
  for (const std::string level : {"dungeon", "nav_test", "undulating", "ctf_inyard", "oa_dm5"}) {
    std::ifstream in(*shared / "reference" / (level + "_recastdemo.json"));
    REQUIRE(in.good());
    const nlohmann::json reference = nlohmann::json::parse(in);
    const auto mesh = bakeMesh(*shared / "levels" / (level + ".glb"), recastDemoPreset());
    NavQuery query(*mesh);
    std::vector<double> ratios, againstDefault;
    int compared = 0, within = 0;
    for (const auto& q : reference["queries"]) {
      const Vec3 a{q[0].get<float>(), q[1].get<float>(), q[2].get<float>()};
      const Vec3 b{q[3].get<float>(), q[4].get<float>(), q[5].get<float>()};
      if (!q[6].get<bool>()) continue;
      const double theirs = q[7].get<double>();
      const auto ours = queryOptimal(query, a, b);
      if (!(ours.path.status == QueryStatus::Ok && ours.path.complete())) continue;
      const auto normal = nav::test::queryPath(query, a, b);
      CHECK(ours.path.optimal);
      INFO(level << " pair " << a.x << "," << a.y << "," << a.z << " -> " << b.x << "," << b.y << "," << b.z
                 << ": optimal " << ours.lengthM << " Detour " << theirs << " default " << normal.lengthM
                 << " XZ: optimal " << lengthXZ(ours.corners) << " default " << lengthXZ(normal.corners));
      if (normal.path.complete()) CHECK(lengthXZ(ours.corners) <= lengthXZ(normal.corners) * 1.0001 + 1e-4);
      ++compared;
      within += ours.lengthM <= theirs * 1.001 + 1e-3 ? 1 : 0;
      if (theirs > 0.5) ratios.push_back(ours.lengthM / theirs);
      if (normal.path.complete() && normal.lengthM > 0.5f) againstDefault.push_back(ours.lengthM / normal.lengthM);
    }
    std::sort(ratios.begin(), ratios.end());
    std::sort(againstDefault.begin(), againstDefault.end());
    WARN(level << ": optimal <= Detour x 1.001 on " << within << "/" << compared << "; optimal / Detour median "
               << quantile(ratios, 0.5) << " p95 " << quantile(ratios, 0.95) << " worst "
               << (ratios.empty() ? 0 : ratios.back()) << " best " << (ratios.empty() ? 0 : ratios.front())
               << "; optimal / default median " << quantile(againstDefault, 0.5) << " min "
               << (againstDefault.empty() ? 0 : againstDefault.front()));
    CHECK(compared > 0);
    // Optimal on our mesh (optimal_grid_test, optimal_baked_test), but our mesh is not Detour's:
    // its walls lie a little further in on some levels (dungeon: 1576.9 m2 walkable against
    // Detour's 1585.3), so some of Detour's paths are shorter. Measured, not required per pair.
    CHECK(quantile(ratios, 0.5) <= 1.001);
  }
}

TEST_CASE("optimal: statuses of the start polygon, islands, the budget, costs and bad input", "[runtime][optimal]") {
  nav::test::GridSpec spec;
  spec.cells = 10;  // a wall column at x 5..6 with one door at z 4..5, and an island cell (9, 9)
  spec.walkable = [](int i, int j) { return (i != 5 || j == 4) && !(i == 8 && j == 9) && !(i == 9 && j == 8); };
  NavMesh mesh(nav::test::gridParams(spec));
  REQUIRE(mesh.addTile(nav::test::makeGridTile(spec)).ok());
  NavQuery query(mesh);
  PathOptions options;
  options.optimal = true;
  std::vector<PolyRef> corridor;
  auto nearest = [&](float x, float z) {
    const NearestPoly p = query.findNearestPoly({x, 0, z}, {});
    REQUIRE(p.status == QueryStatus::Ok);
    return p;
  };

  SECTION("start and end on one polygon: that polygon, the straight segment") {
    const NearestPoly a = nearest(0.2f, 0.2f), b = nearest(0.8f, 0.7f);
    REQUIRE(a.ref == b.ref);
    const PathResult path = query.findPath(a.ref, b.ref, a.point, b.point, {}, corridor, options);
    CHECK(path.status == QueryStatus::Ok);
    CHECK(path.optimal);
    CHECK(corridor == std::vector<PolyRef>{a.ref});
  }
  SECTION("through the door: the analytic length") {
    const NearestPoly a = nearest(0.5f, 0.5f), b = nearest(9.5f, 0.5f);
    const PathResult path = query.findPath(a.ref, b.ref, a.point, b.point, {}, corridor, options);
    REQUIRE(path.status == QueryStatus::Ok);
    std::vector<PathCorner> corners;
    REQUIRE(query.findStraightPath(a.point, b.point, corridor, corners).status == QueryStatus::Ok);
    // round the door's corners (5, 4) and (6, 4), shorter than the default path
    CHECK(nav::test::pathLength(corners) == Approx(std::hypot(4.5, 3.5) + 1 + std::hypot(3.5, 3.5)).epsilon(1e-5));
    CHECK(nav::test::pathLength(corners) < nav::test::queryPath(query, a.point, b.point).lengthM - 0.1f);
  }
  SECTION("an end on another island: partial, unreachable, ending nearest the goal") {
    const NearestPoly a = nearest(0.5f, 0.5f), b = nearest(9.5f, 9.5f);
    const PathResult path = query.findPath(a.ref, b.ref, a.point, b.point, {}, corridor, options);
    CHECK(path.status == QueryStatus::Partial);
    CHECK(path.partialReason == PartialReason::Unreachable);
    CHECK(path.optimal);
    REQUIRE(!corridor.empty());
    CHECK(corridor.front() == a.ref);
    std::vector<PolyRef> normal;
    query.findPath(a.ref, b.ref, a.point, b.point, {}, normal);
    CHECK(corridor.back() == normal.back());
  }
  SECTION("the node budget: partial, node budget") {
    const NearestPoly a = nearest(0.5f, 0.5f), b = nearest(9.5f, 0.5f);
    options.maxNodes = 5;
    const PathResult path = query.findPath(a.ref, b.ref, a.point, b.point, {}, corridor, options);
    CHECK(path.status == QueryStatus::Partial);
    CHECK(path.budgetHit());
    CHECK(path.nodesTouched <= 5);
    REQUIRE(!corridor.empty());
    CHECK(corridor.front() == a.ref);
  }
  SECTION("non-uniform area costs: the default search runs") {
    QueryFilter filter;
    filter.setAreaCost(kAreaGround, 1.0f).setAreaCost(5, 3.0f);
    const NearestPoly a = nearest(0.5f, 0.5f), b = nearest(9.5f, 0.5f);
    const PathResult path = query.findPath(a.ref, b.ref, a.point, b.point, filter, corridor, options);
    CHECK(path.status == QueryStatus::Ok);
    CHECK_FALSE(path.optimal);
    std::vector<PolyRef> normal;
    query.findPath(a.ref, b.ref, a.point, b.point, filter, normal);
    CHECK(corridor == normal);
    filter.excludeArea(5);  // the dearer area unusable: uniform again
    CHECK(query.findPath(a.ref, b.ref, a.point, b.point, filter, corridor, options).optimal);
  }
  SECTION("bad input: a NaN point, a null ref, a small buffer") {
    const NearestPoly a = nearest(0.5f, 0.5f), b = nearest(9.5f, 0.5f);
    const Vec3 nan{std::nanf(""), 0, 0};
    CHECK(query.findPath(a.ref, b.ref, nan, b.point, {}, corridor, options).status == QueryStatus::InvalidInput);
    CHECK(query.findPath(PolyRef{}, b.ref, a.point, b.point, {}, corridor, options).status ==
          QueryStatus::InvalidInput);
    PolyRef two[2];
    const PathResult small = query.findPath(a.ref, b.ref, a.point, b.point, {}, std::span<PolyRef>(two), options);
    CHECK(small.status == QueryStatus::BufferTooSmall);
    CHECK(small.polyCount == 2);
    CHECK(small.polysNeeded > 2);
  }
}

TEST_CASE("optimal: the path request pipeline and its modifiers take optimal paths", "[runtime][optimal]") {
  NavQuery query(plaza());
  const std::vector<Vec3> points = randomPoints(query, 40, 11);
  int shorterOrEqual = 0, complete = 0;
  for (size_t i = 0; i + 1 < points.size(); i += 2) {
    PathRequest request;
    request.start = points[i];
    request.end = points[i + 1];
    const PathResponse normal = runPathRequest(query, request);
    request.optimal = true;
    const PathResponse best = runPathRequest(query, request);
    CHECK(best.status == normal.status);
    if (best.status != QueryStatus::Ok) continue;
    ++complete;
    auto length = [](const std::vector<Vec3>& corners) {
      double m = 0;
      for (size_t k = 1; k < corners.size(); ++k)
        m += std::hypot(corners[k].x - corners[k - 1].x, corners[k].y - corners[k - 1].y,
                        corners[k].z - corners[k - 1].z);
      return m;
    };
    shorterOrEqual += length(best.points) <= length(normal.points) + 1e-3 ? 1 : 0;
    request.modifiers.smooth = SmoothQuality::Medium;  // the smoothing takes the optimal corridor too
    CHECK(runPathRequest(query, request).status == QueryStatus::Ok);
  }
  CHECK(complete > 5);
  CHECK(shorterOrEqual == complete);
}
