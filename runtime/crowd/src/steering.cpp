/// @file steering.cpp
/// Path following for one agent (see steering.h).

#include "steering.h"
#include "vec2_math.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace nav::crowd::detail {
namespace {

Vec2 sub(Vec2 a, Vec2 b) { return {a.x - b.x, a.z - b.z}; }

/// `angleRad` wrapped into (-pi, pi].
float wrapAngle(float angleRad) {
  constexpr float kPi = std::numbers::pi_v<float>;
  float wrapped = std::fmod(angleRad + kPi, 2 * kPi);
  if (wrapped < 0) wrapped += 2 * kPi;
  return wrapped - kPi;
}

Vec2 normalized(Vec2 v) {
  const float l = length(v);
  return l > 1e-6f ? Vec2{v.x / l, v.z / l} : Vec2{};
}

/// `corner` moved clearanceM out of the turn from `before` through it to `after`.
Vec2 outOfTurn(Vec2 before, Vec2 corner, Vec2 after, float clearanceM) {
  const Vec2 in = normalized(sub(corner, before)), out = normalized(sub(after, corner));
  const Vec2 away = normalized(sub(in, out));
  return {corner.x + away.x * clearanceM, corner.z + away.z * clearanceM};
}

bool isLast(std::span<const runtime::PathCorner> corners, size_t i) {
  return i + 1 == corners.size() || (corners[i].flags & runtime::kCornerEnd) != 0;
}

}  // namespace

SteerTarget pickCorner(std::span<const runtime::PathCorner> corners, Vec2 positionM, float pickNextWaypointDistanceM,
                       float clearanceM) {
  SteerTarget target;
  Vec2 previous = positionM;
  for (size_t i = 0; i < corners.size(); ++i) {
    const Vec2 point{corners[i].pos.x, corners[i].pos.z};
    target.remainingM += length(sub(point, previous));
    const bool last = isLast(corners, i);
    const bool start = (corners[i].flags & runtime::kCornerStart) != 0;
    const Vec2 steerPoint =
        last || start ? point : outOfTurn(previous, point, {corners[i + 1].pos.x, corners[i + 1].pos.z}, clearanceM);
    previous = point;
    if (!target.valid && (last || length(sub(steerPoint, positionM)) > pickNextWaypointDistanceM)) {
      target.cornerM = steerPoint;
      target.valid = true;
    }
    if (last) break;
  }
  return target;
}

Vec2 desiredVelocity(const SteerTarget& target, Vec2 positionM, const AgentParams& params, float dtS) {
  if (!target.valid) return {};
  const Vec2 toCorner = sub(target.cornerM, positionM);
  const float cornerM = length(toCorner);
  if (cornerM <= 1e-6f) return {};
  float speedMps = params.maxSpeedMps;
  if (params.slowDownDistanceM > 0 && target.remainingM < params.slowDownDistanceM) {
    speedMps *= std::max(std::sqrt(target.remainingM / params.slowDownDistanceM), 0.05f);
  }
  speedMps = std::min(speedMps, target.remainingM / dtS);
  return {toCorner.x / cornerM * speedMps, toCorner.z / cornerM * speedMps};
}

float avoidanceHorizonS(bool walkingToTarget, float remainingM, float crowdHorizonS, float nearTargetM,
                        float minFraction) {
  if (!walkingToTarget || !(remainingM < nearTargetM)) return crowdHorizonS;
  return crowdHorizonS * std::max(remainingM / nearTargetM, minFraction);
}

Vec2 limitVelocity(Vec2 currentMps, Vec2 desiredMps, const AgentParams& params, float dtS, float& headingRad) {
  const float desiredSpeedMps = length(desiredMps);
  const float wantedRad = std::atan2(desiredMps.z, desiredMps.x);
  if (desiredSpeedMps > 1e-4f) {
    const float maxTurnRad = params.maxTurnRateDegPerS * std::numbers::pi_v<float> / 180.0f * dtS;
    const float deltaRad = wrapAngle(wantedRad - headingRad);
    headingRad = wrapAngle(headingRad + std::clamp(deltaRad, -maxTurnRad, maxTurnRad));
  }
  const float alignment = std::max(std::cos(wrapAngle(wantedRad - headingRad)), 0.0f);
  const float targetSpeedMps = desiredSpeedMps > 1e-4f ? desiredSpeedMps * alignment : 0.0f;
  const float maxChangeMps = params.maxAccelerationMps2 * dtS;
  const float speedMps =
      std::clamp(targetSpeedMps, length(currentMps) - maxChangeMps, length(currentMps) + maxChangeMps);
  const float clampedMps = std::clamp(speedMps, 0.0f, params.maxSpeedMps);
  return {std::cos(headingRad) * clampedMps, std::sin(headingRad) * clampedMps};
}

}  // namespace nav::crowd::detail
