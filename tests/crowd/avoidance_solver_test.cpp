// The avoidance solver call by call: cases whose answer follows from the geometry, the linear
// programs against a brute-force search, and degenerate input.

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "avoidance_solve.h"
#include "linear_program.h"
#include "nav/crowd/avoidance.h"
#include "steering.h"

namespace nav::crowd {
namespace {

constexpr float kDtS = 1.0f / 30.0f;

float speed(Vec2 v) { return std::hypot(v.x, v.z); }

TEST_CASE("a lone agent gets its preferred velocity, clamped to the max speed", "[crowd][avoidance]") {
  const AvoidanceAgent self{{3, -2}, {0.5f, 0}, 0.3f};
  CHECK(avoidanceVelocity(self, {}, {}, {1.0f, 0.5f}, {}, kDtS) == Vec2{1.0f, 0.5f});
  const Vec2 clamped = avoidanceVelocity(self, {}, {}, {3.0f, 4.0f}, {}, kDtS);  // max 1.5 m/s
  CHECK(clamped.x == Approx(0.9f));
  CHECK(clamped.z == Approx(1.2f));
  // A neighbour that cannot be reached within the time horizon changes nothing.
  const AvoidanceAgent far{{30, -2}, {1, 0}, 0.3f};
  CHECK(avoidanceVelocity(self, std::span(&far, 1), {}, {1.0f, 0.5f}, {}, kDtS) == Vec2{1.0f, 0.5f});
}

TEST_CASE("a pair on a collision course shares the evasion equally", "[crowd][avoidance]") {
  // Head-on, combined radius 1 m, 4 m apart, closing at 2 m/s, horizon 4 s: the relative
  // velocity (2, 0) lies in the cone of the velocity obstacle, whose leg has the outward normal
  // n = (-1, sqrt(15)) / 4. Each agent takes half of the change, so A's permitted half-plane is
  // dot(n, v) >= dot(n, vA + vB) / 2 = 0, and A's preferred (1, 0) moves to (1, 0) - dot(n, (1, 0)) n
  // = (15/16, sqrt(15)/16); B's is the mirror image. The new relative velocity then grazes the
  // cone's leg: neither more (both would do more than needed) nor less.
  const AvoidanceParams params{.timeHorizonS = 4.0f, .obstacleTimeHorizonS = 1.0f, .maxSpeedMps = 2.0f};
  const AvoidanceAgent a{{0, 0}, {1, 0}, 0.5f}, b{{4, 0}, {-1, 0}, 0.5f};
  const Vec2 va = avoidanceVelocity(a, std::span(&b, 1), {}, {1, 0}, params, kDtS);
  const Vec2 vb = avoidanceVelocity(b, std::span(&a, 1), {}, {-1, 0}, params, kDtS);
  const float root15 = std::sqrt(15.0f);
  CHECK(va.x == Approx(15.0f / 16.0f).margin(1e-6));
  CHECK(va.z == Approx(root15 / 16.0f).margin(1e-6));
  CHECK(vb.x == Approx(-va.x).margin(1e-6));
  CHECK(vb.z == Approx(-va.z).margin(1e-6));
  const float alongNormal = (-(va.x - vb.x) + root15 * (va.z - vb.z)) / 4.0f;
  CHECK(alongNormal == Approx(0.0f).margin(1e-6));
}

TEST_CASE("a pair with its own horizons avoids within the shorter and shares in proportion", "[crowd][avoidance]") {
  // Head-on, 3.5 m apart, closing at 2 m/s: they touch after 1.25 s. A's own horizon is 2 s and
  // B's 6 s (the solver's 8 s): the pair avoids within 2 s, A taking 2 / 8 of the change and B
  // 6 / 8. Together they change as much as a pair that both have 2 s (half each).
  const AvoidanceParams params{.timeHorizonS = 8.0f, .obstacleTimeHorizonS = 1.0f, .maxSpeedMps = 2.0f};
  const auto changes = [&](float ownA, float ownB) {
    const AvoidanceAgent a{{0, 0}, {1, 0}, 0.5f, ownA}, b{{3.5f, 0}, {-1, 0}, 0.5f, ownB};
    const Vec2 va = avoidanceVelocity(a, std::span(&b, 1), {}, {1, 0}, params, kDtS);
    const Vec2 vb = avoidanceVelocity(b, std::span(&a, 1), {}, {-1, 0}, params, kDtS);
    return std::pair{speed({va.x - 1, va.z}), speed({vb.x + 1, vb.z})};
  };
  const auto [changeA, changeB] = changes(2.0f, 6.0f);
  const auto [equalA, equalB] = changes(2.0f, 2.0f);
  CHECK(changeA > 0.01f);
  CHECK(changeA / changeB == Approx(1.0f / 3.0f).epsilon(1e-4));
  CHECK(changeA + changeB == Approx(equalA + equalB).epsilon(1e-4));
  CHECK(equalA == Approx(equalB).epsilon(1e-6));
  // The default (infinity) and an own horizon above the solver's are the solver's: half each.
  const auto [defaultA, defaultB] = changes(INFINITY, INFINITY);
  CHECK(defaultA == changes(8.0f, 20.0f).first);
  CHECK(defaultA == defaultB);
}

TEST_CASE("an agent walking to its target shortens its own horizon on the last metres", "[crowd][avoidance]") {
  // The crowd's rule (steering.h): within 2 m of path, 2 s x path left / 2 m, at least a quarter.
  using detail::avoidanceHorizonS;
  CHECK(avoidanceHorizonS(true, 5.0f, 2.0f, 2.0f, 0.25f) == 2.0f);
  CHECK(avoidanceHorizonS(true, 1.0f, 2.0f, 2.0f, 0.25f) == 1.0f);
  CHECK(avoidanceHorizonS(true, 0.1f, 2.0f, 2.0f, 0.25f) == 0.5f);
  CHECK(avoidanceHorizonS(false, 0.1f, 2.0f, 2.0f, 0.25f) == 2.0f);  // arrived, idle: the crowd's horizon
  CHECK(avoidanceHorizonS(true, std::numeric_limits<float>::quiet_NaN(), 2.0f, 2.0f, 0.25f) == 2.0f);
}

TEST_CASE("overlapping agents separate within one tick", "[crowd][avoidance]") {
  // 1 cm of overlap: each moves 5 mm away in one tick of 1/30 s (0.15 m/s).
  const AvoidanceAgent a{{0, 0}, {0, 0}, 0.3f}, b{{0.59f, 0}, {0, 0}, 0.3f};
  const Vec2 va = avoidanceVelocity(a, std::span(&b, 1), {}, {}, {}, kDtS);
  const Vec2 vb = avoidanceVelocity(b, std::span(&a, 1), {}, {}, {}, kDtS);
  CHECK(va.x == Approx(-0.15f).margin(1e-5));
  CHECK(vb.x == Approx(0.15f).margin(1e-5));
  const float gapAfterM = (b.positionM.x + vb.x * kDtS) - (a.positionM.x + va.x * kDtS);
  CHECK(gapAfterM >= 0.6f - 1e-5f);
}

TEST_CASE("an obstacle segment limits the approach and lets the agent slide", "[crowd][avoidance]") {
  // 0.5 m from the wall with radius 0.3 m: the approach may close the 0.2 m left within the
  // obstacle horizon (0.5 s), 0.4 m/s, and the motion along the wall stays free.
  const AvoidanceSegment wall{{-1, 1}, {1, 1}};
  const AvoidanceAgent self{{0, 0.5f}, {0, 0}, 0.3f};
  const Vec2 straight = avoidanceVelocity(self, {}, std::span(&wall, 1), {0, 1.4f}, {}, kDtS);
  CHECK(straight.x == Approx(0.0f).margin(1e-6));
  CHECK(straight.z == Approx(0.4f));
  const Vec2 oblique = avoidanceVelocity(self, {}, std::span(&wall, 1), {1, 1}, {}, kDtS);
  CHECK(oblique.x == Approx(1.0f));
  CHECK(oblique.z == Approx(0.4f));
  // Overlapping it (centre 0.1 m away): pushed back out, at most at the max speed.
  const AvoidanceAgent overlapping{{0, 0.9f}, {0, 0}, 0.3f};
  const Vec2 out = avoidanceVelocity(overlapping, {}, std::span(&wall, 1), {0, 1}, {}, kDtS);
  CHECK(out.x == Approx(0.0f).margin(1e-6));
  CHECK(out.z == Approx(-1.5f));
}

TEST_CASE("when agents leave no permitted velocity, segments still hold", "[crowd][avoidance]") {
  // Squeezed between overlapping neighbours closing in from the left, the right and (fastest)
  // from behind, with a wall just ahead: no velocity satisfies the neighbours. The one behind is
  // violated most, so the least-violation velocity goes towards the wall exactly as fast as the
  // wall's half-plane permits, (0.35 - 0.3) / 0.5 s; were the wall soft too, it would give way.
  const AvoidanceAgent self{{0, 0}, {0, 0}, 0.3f};
  const std::vector<AvoidanceAgent> neighbours{
      {{-0.55f, 0}, {1, 0}, 0.3f}, {{0.55f, 0}, {-1, 0}, 0.3f}, {{0, -0.55f}, {0, 2}, 0.3f}};
  const AvoidanceSegment wall{{-2, 0.35f}, {2, 0.35f}};
  const detail::AvoidanceSolution solution =
      detail::solveAvoidance(self, neighbours, std::span(&wall, 1), {0, 1}, {}, kDtS);
  CHECK(solution.solved == detail::AvoidanceCase::AgentsRelaxed);
  CHECK(solution.velocityMps.z == Approx(0.1f).margin(1e-5));
}

TEST_CASE("an agent wedged between two segments stays between them", "[crowd][avoidance]") {
  // Walls 0.4 m apart, radius 0.3 m: each wall pushes it out at the max speed, the other way.
  const std::vector<AvoidanceSegment> walls{{{-2, 0.2f}, {2, 0.2f}}, {{-2, -0.2f}, {2, -0.2f}}};
  const AvoidanceAgent self{{0, 0}, {0, 0}, 0.3f};
  const detail::AvoidanceSolution solution = detail::solveAvoidance(self, {}, walls, {1, 0.5f}, {}, kDtS);
  CHECK(solution.solved == detail::AvoidanceCase::EverythingRelaxed);
  CHECK(solution.velocityMps.z == Approx(0.0f).margin(1e-6));
}

/// The largest violation of `planes` at v.
double worstViolation(const std::vector<detail::HalfPlane>& planes, detail::Vec2d v) {
  double worst = -1e30;
  for (const detail::HalfPlane& plane : planes) worst = std::max(worst, plane.offsetMps - detail::dot(plane.normal, v));
  return worst;
}

TEST_CASE("the linear programs agree with a brute-force search", "[crowd][avoidance][lp]") {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  const double maxSpeedMps = 2;
  int infeasibleCount = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<detail::HalfPlane> planes;
    for (int i = 0; i < 3 + trial % 6; ++i) {
      const double angle = unit(random) * 3.14159265358979;
      planes.push_back({{std::cos(angle), std::sin(angle)}, unit(random) * 1.2 + 0.2});
    }
    const detail::Vec2d target{2 * unit(random), 2 * unit(random)};
    // The brute force: a 121 x 121 grid over the disc.
    double bestWorst = 1e30, bestDistance = 1e30;
    for (int i = -60; i <= 60; ++i) {
      for (int j = -60; j <= 60; ++j) {
        const detail::Vec2d v{i * maxSpeedMps / 60, j * maxSpeedMps / 60};
        if (detail::lengthSq(v) > maxSpeedMps * maxSpeedMps) continue;
        const double worst = worstViolation(planes, v);
        bestWorst = std::min(bestWorst, worst);
        if (worst <= 0) bestDistance = std::min(bestDistance, std::sqrt(detail::lengthSq(v - target)));
      }
    }
    detail::Vec2d v;
    const size_t failed = detail::solvePlanar(planes, maxSpeedMps, target, detail::PlanarGoal::ClosestToTarget, v);
    CAPTURE(trial);
    if (failed == planes.size()) {
      CHECK(worstViolation(planes, v) <= 1e-9);
      CHECK(std::sqrt(detail::lengthSq(v - target)) <= bestDistance + 1e-9);
      continue;
    }
    ++infeasibleCount;
    CHECK(bestWorst > -0.05);  // the grid finds no clearly feasible point either
    std::vector<detail::HalfPlane> scratch;
    detail::solveLeastViolation(planes, 0, failed, maxSpeedMps, v, scratch);
    CHECK(detail::lengthSq(v) <= maxSpeedMps * maxSpeedMps * (1 + 1e-9));
    CHECK(worstViolation(planes, v) <= bestWorst + 1e-9);
  }
  CHECK(infeasibleCount > 20);
}

TEST_CASE("degenerate input gives finite velocities as documented", "[crowd][avoidance]") {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const AvoidanceAgent self{{0, 0}, {1, 0}, 0.3f};
  const AvoidanceAgent near{{1, 0}, {-1, 0}, 0.3f};
  const AvoidanceParams params;
  const auto solve = [&](const AvoidanceAgent& agent, std::vector<AvoidanceAgent> neighbours,
                         std::vector<AvoidanceSegment> segments, Vec2 preferred, const AvoidanceParams& p, float dtS) {
    const Vec2 v = avoidanceVelocity(agent, neighbours, segments, preferred, p, dtS);
    REQUIRE(std::isfinite(v.x));
    REQUIRE(std::isfinite(v.z));
    if (std::isfinite(p.maxSpeedMps)) CHECK(speed(v) <= std::max(p.maxSpeedMps, 0.0f) * (1 + 1e-6f));
    return v;
  };
  SECTION("unusable self, preferred velocity or parameters: zero") {
    CHECK(solve({{nan, 0}, {}, 0.3f}, {near}, {}, {1, 0}, params, kDtS) == Vec2{});
    CHECK(solve({{0, 0}, {inf, 0}, 0.3f}, {near}, {}, {1, 0}, params, kDtS) == Vec2{});
    CHECK(solve({{0, 0}, {}, nan}, {near}, {}, {1, 0}, params, kDtS) == Vec2{});
    CHECK(solve(self, {near}, {}, {nan, 1}, params, kDtS) == Vec2{});
    CHECK(solve(self, {near}, {}, {1, 0}, {.timeHorizonS = nan}, kDtS) == Vec2{});
    CHECK(solve(self, {near}, {}, {1, 0}, {.obstacleTimeHorizonS = inf}, kDtS) == Vec2{});
    CHECK(solve(self, {near}, {}, {1, 0}, {.maxSpeedMps = 0}, kDtS) == Vec2{});
    CHECK(solve(self, {near}, {}, {1, 0}, {.maxSpeedMps = -1}, kDtS) == Vec2{});
  }
  SECTION("unusable neighbours and segments are left out") {
    const Vec2 without = solve(self, {near}, {}, {1, 0}, params, kDtS);
    CHECK(solve(self, {near, {{nan, 1}, {}, 0.3f}, {{2, 0}, {0, inf}, 0.3f}, {{0.5f, 0}, {}, inf}}, {}, {1, 0}, params,
                kDtS) == without);
    CHECK(solve(self, {near}, {{{nan, 0}, {1, 1}}, {{0.2f, 0}, {0, inf}}}, {1, 0}, params, kDtS) == without);
    // An own horizon that is NaN, zero or negative is the solver's.
    for (float ownS : {nan, 0.0f, -1.0f}) {
      CHECK(solve({self.positionM, self.velocityMps, self.radiusM, ownS},
                  {{near.positionM, near.velocityMps, 0.3f, ownS}}, {}, {1, 0}, params, kDtS) == without);
    }
  }
  SECTION("zero and negative radii, coincident agents, zero-length segments") {
    solve({{0, 0}, {1, 0}, 0}, {{{1, 0}, {-1, 0}, 0}}, {}, {1, 0}, params, kDtS);
    solve({{0, 0}, {1, 0}, -1}, {{{1, 0}, {-1, 0}, -1}}, {}, {1, 0}, params, kDtS);
    CHECK(solve({{0, 0}, {}, 0}, {{{0, 0}, {}, 0}}, {}, {1, 0}, params, kDtS) == Vec2{1, 0});  // points: no constraint
    // Exact copies cannot be told apart: both are pushed along +x.
    CHECK(solve(self, {self}, {}, {0, 0}, params, kDtS).x > 0);
    const Vec2 apart = solve(self, {{{0, 0}, {-1, 0}, 0.3f}}, {}, {0, 0}, params, kDtS);
    CHECK(apart.x > 0);  // same place, different velocities: away from the other's velocity
    solve(self, {}, {{{0.1f, 0}, {0.1f, 0}}, {{0, 0}, {0, 0}}, {{-1, 0}, {1, 0}}}, {1, 0}, params, kDtS);
  }
  SECTION("zero, negative and non-finite ticks and horizons") {
    for (float dtS : {0.0f, -1.0f, nan, inf, 1e-30f}) {
      solve(self, {{{0.3f, 0}, {-1, 0}, 0.3f}}, {{{-1, 0.2f}, {1, 0.2f}}}, {1, 0}, params, dtS);
    }
    solve(self, {near}, {{{-1, 0.2f}, {1, 0.2f}}}, {1, 0}, {.timeHorizonS = 0, .obstacleTimeHorizonS = -1}, kDtS);
  }
  SECTION("huge finite values") {
    const float big = 1e38f;
    solve({{big, -big}, {big, big}, big}, {{{-big, big}, {-big, -big}, big}}, {{{-big, -big}, {big, big}}}, {big, big},
          {.timeHorizonS = big, .obstacleTimeHorizonS = 1e-30f, .maxSpeedMps = big}, 1e-30f);
    solve(self, {{{1e-30f, 0}, {}, 1e-30f}}, {}, {1, 0}, params, kDtS);
  }
}

}  // namespace
}  // namespace nav::crowd
