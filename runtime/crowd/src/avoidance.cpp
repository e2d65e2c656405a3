/// @file avoidance.cpp
/// avoidanceVelocity(): the ORCA half-planes of the obstacle segments (hard) and of the
/// neighbours (soft), then the planar linear program, and the least-violation program when it
/// has no solution (van den Berg et al., "Reciprocal n-Body Collision Avoidance").

#include "nav/crowd/avoidance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "avoidance_solve.h"
#include "half_planes.h"
#include "linear_program.h"

namespace nav::crowd {
namespace detail {
namespace {

/// The shortest time horizon, seconds: shorter or non-positive horizons are raised to it.
constexpr double kMinHorizonS = 1e-3;
/// The largest keep-right bias used: larger ones are lowered to it (1 would always take the right leg).
constexpr double kMaxKeepRightBias = 0.9;

bool isUsable(const AvoidanceAgent& agent) {
  return isFinite(agent.positionM) && isFinite(agent.velocityMps) && std::isfinite(agent.radiusM);
}

bool isUsable(const AvoidanceParams& params) {
  return std::isfinite(params.timeHorizonS) && std::isfinite(params.obstacleTimeHorizonS) &&
         std::isfinite(params.maxSpeedMps) && params.maxSpeedMps > 0;
}

double horizonS(float valueS) { return std::max(static_cast<double>(valueS), kMinHorizonS); }

/// The half-planes in priority order: obstacle segments, then neighbours. `tierEnds` receives
/// where each of the two groups ends.
void buildHalfPlanes(const AvoidanceAgent& self, std::span<const AvoidanceAgent> neighbours,
                     std::span<const AvoidanceSegment> obstacles, const AvoidanceParams& params, float dtS,
                     std::vector<HalfPlane>& planes, std::array<size_t, 2>& tierEnds) {
  const double agentHorizonS = horizonS(params.timeHorizonS);
  const double obstacleHorizonS = horizonS(params.obstacleTimeHorizonS);
  HalfPlane plane;
  for (const AvoidanceSegment& segment : obstacles) {
    const double separationS = separationTimeS(dtS, obstacleHorizonS);
    if (obstacleHalfPlane(self, segment, obstacleHorizonS, separationS, params.maxSpeedMps, plane)) {
      planes.push_back(plane);
    }
  }
  tierEnds[0] = planes.size();
  const double separationS = separationTimeS(dtS, agentHorizonS);
  const double keepRightBias = std::isnan(params.keepRightBias)
                                   ? 0.0
                                   : std::clamp(static_cast<double>(params.keepRightBias), 0.0, kMaxKeepRightBias);
  for (const AvoidanceAgent& other : neighbours) {
    if (!isUsable(other)) continue;
    if (agentHalfPlane(self, other, agentHorizonS, separationS, plane, keepRightBias) != PairState::Unconstrained) {
      planes.push_back(plane);
    }
  }
  tierEnds[1] = planes.size();
}

/// Moves every one of `planes` back by their largest violation at `velocity`, so that `velocity`
/// satisfies all of them (exactly, whatever the rounding): the later tiers keep that violation.
void relaxBy(std::span<HalfPlane> planes, Vec2d velocity) {
  double worstMps = 0;
  for (const HalfPlane& plane : planes) worstMps = std::max(worstMps, plane.offsetMps - dot(plane.normal, velocity));
  for (HalfPlane& plane : planes) plane.offsetMps = std::min(plane.offsetMps - worstMps, dot(plane.normal, velocity));
}

/// Solves tier by tier (segments, then neighbours): the closest velocity to `preferred` within
/// the planes of this tier and those before; when they have no common point, the least largest
/// violation of this tier's planes with those before held, and this tier's planes are moved by
/// it. Returns the first tier that had to be relaxed (2: none).
size_t solveTiers(std::vector<HalfPlane>& planes, const std::array<size_t, 2>& tierEnds, double maxSpeedMps,
                  Vec2d preferred, Vec2d& velocity) {
  size_t firstRelaxed = tierEnds.size();
  std::vector<HalfPlane> scratch;
  size_t hardCount = 0;
  for (size_t tier = 0; tier < tierEnds.size(); ++tier) {
    const std::span<HalfPlane> active(planes.data(), tierEnds[tier]);
    const size_t failed = solvePlanar(active, maxSpeedMps, preferred, PlanarGoal::ClosestToTarget, velocity);
    if (failed < active.size()) {
      firstRelaxed = std::min(firstRelaxed, tier);
      solveLeastViolation(active, hardCount, failed, maxSpeedMps, velocity, scratch);
      relaxBy(active.subspan(hardCount), velocity);
    }
    hardCount = tierEnds[tier];
  }
  return firstRelaxed;
}

/// The float velocity, kept within the speed limit that rounding to float may overshoot.
Vec2 toFloatVelocity(Vec2d velocity, double maxSpeedMps) {
  const double speed = std::sqrt(lengthSq(velocity));
  if (!(speed <= maxSpeedMps))
    velocity = speed > 0 && std::isfinite(speed) ? velocity * (maxSpeedMps / speed) : Vec2d{};
  Vec2 result{static_cast<float>(velocity.x), static_cast<float>(velocity.z)};
  return isFinite(result) ? result : Vec2{};
}

}  // namespace

AvoidanceSolution solveAvoidance(const AvoidanceAgent& self, std::span<const AvoidanceAgent> neighbours,
                                 std::span<const AvoidanceSegment> obstacles, Vec2 preferredVelocityMps,
                                 const AvoidanceParams& params, float dtS) {
  if (!isUsable(self) || !isFinite(preferredVelocityMps) || !isUsable(params)) return {};
  std::vector<HalfPlane> planes;
  planes.reserve(obstacles.size() + neighbours.size());
  std::array<size_t, 2> tierEnds{};
  buildHalfPlanes(self, neighbours, obstacles, params, dtS, planes, tierEnds);
  const double maxSpeedMps = params.maxSpeedMps;
  Vec2d velocity;
  const size_t firstRelaxed = solveTiers(planes, tierEnds, maxSpeedMps, toDouble(preferredVelocityMps), velocity);
  const AvoidanceCase solved = firstRelaxed == 0   ? AvoidanceCase::EverythingRelaxed
                               : firstRelaxed == 1 ? AvoidanceCase::AgentsRelaxed
                                                   : AvoidanceCase::Feasible;
  return {toFloatVelocity(velocity, maxSpeedMps), solved};
}

}  // namespace detail

Vec2 avoidanceVelocity(const AvoidanceAgent& self, std::span<const AvoidanceAgent> neighbours,
                       std::span<const AvoidanceSegment> obstacles, Vec2 preferredVelocityMps,
                       const AvoidanceParams& params, float dtS) {
  return detail::solveAvoidance(self, neighbours, obstacles, preferredVelocityMps, params, dtS).velocityMps;
}

}  // namespace nav::crowd
