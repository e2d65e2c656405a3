/// @file half_planes.cpp
/// ORCA half-planes, after van den Berg et al., "Reciprocal n-Body Collision Avoidance"
/// (section 4): the velocity obstacle of a neighbour within a time horizon is a cone truncated
/// by a disc; the smallest change u of the relative velocity that leaves it gives a half-plane
/// through v + u / 2 (each agent takes half). Any line that supports the velocity obstacle would
/// do as well for the pair's safety: with a keep-right bias the right-hand leg is taken unless the
/// relative velocity is well to the other side. An obstacle segment gives the half-plane that
/// keeps the agent on its side of the line tangent to the segment at the closest point.

#include "half_planes.h"

#include <algorithm>
#include <utility>

namespace nav::crowd::detail {
namespace {

/// The smallest angle between the truncating disc's normal and the pair's axis, radians.
constexpr double kMinCutoffTurnRad = 0.05;
constexpr double kCosMinCutoffTurn = 0.99875026039496624;   ///< cos(kMinCutoffTurnRad)
constexpr double kSinMinCutoffTurn = 0.049979169270678331;  ///< sin(kMinCutoffTurnRad)
/// The shortest own horizon of an agent, seconds (as the solver's horizons).
constexpr double kMinOwnHorizonS = 1e-3;

/// A unit vector along `a`, or `fallback` when `a` is zero.
Vec2d unitOr(Vec2d a, Vec2d fallback) {
  const double length = std::sqrt(lengthSq(a));
  return length > 0 ? a * (1.0 / length) : fallback;
}

/// The outward normal of the cone's leg nearest to `w` and the signed distance of `relVelocity`
/// inside the cone (the part of u along the normal). The cone's apex is the origin, its axis
/// `relPosition` (not zero, and no shorter than radius), its half-angle asin(radius / |relPosition|).
/// The leg that makes each agent keep to its right is taken exactly on the axis, and while `w`
/// lies less than asin(keepRightBias) to the other side of it.
std::pair<Vec2d, double> nearestLeg(Vec2d relPosition, Vec2d relVelocity, Vec2d w, double radius,
                                    double keepRightBias) {
  const double distSq = lengthSq(relPosition);
  const double leg = std::sqrt(distSq - radius * radius);
  const Vec2d p = relPosition;
  Vec2d normal;
  if (det(p, w) >= -keepRightBias * std::sqrt(distSq * lengthSq(w))) {
    const Vec2d direction = Vec2d{p.x * leg - p.z * radius, p.x * radius + p.z * leg} * (1.0 / distSq);
    normal = {-direction.z, direction.x};
  } else {
    const Vec2d direction = Vec2d{p.x * leg + p.z * radius, -p.x * radius + p.z * leg} * (1.0 / distSq);
    normal = {direction.z, -direction.x};
  }
  return {normal, -dot(relVelocity, normal)};
}

/// The outward normal of the disc (centre `centre`, radius `radius`) at the point nearest to
/// `relVelocity`, and the signed distance of `relVelocity` inside it. `away` is the normal
/// when `relVelocity` is the centre.
std::pair<Vec2d, double> nearestOnDisc(Vec2d relVelocity, Vec2d centre, double radius, Vec2d away) {
  const Vec2d w = relVelocity - centre;
  const Vec2d normal = unitOr(w, away);
  return {normal, radius - std::sqrt(lengthSq(w))};
}

/// Like nearestOnDisc() for the truncating disc of the cone (centre relPosition / horizon),
/// with the symmetry breaker: the normal is turned at least kMinCutoffTurnRad away from the
/// axis (to the side each agent keeps to its right, exactly on it), still on the disc's arc
/// between the legs. Without it two agents exactly head-on only slow down to a standstill.
/// Without trigonometry: the least turn is min(kMinCutoffTurnRad, half the arc's half-angle
/// acos(radius / |relPosition|)), taken as a cosine and sine (half-angle formulas; the smaller
/// angle has the larger cosine); `w` turned at least that far from the axis gives the normal
/// itself, else the axis is turned by the least turn towards `w`'s side (clockwise when `w` lies
/// on the axis or is zero).
std::pair<Vec2d, double> nearestOnCutoff(Vec2d relPosition, Vec2d w, double radius, double horizonS) {
  const Vec2d back = unitOr(relPosition * -1.0, Vec2d{1, 0});
  const double cosArc = std::min(radius / std::sqrt(lengthSq(relPosition)), 1.0);
  double cosLeast = std::sqrt(0.5 * (1 + cosArc));
  double sinLeast = std::sqrt(std::max(0.0, 0.5 * (1 - cosArc)));
  if (cosLeast < kCosMinCutoffTurn) {
    cosLeast = kCosMinCutoffTurn;
    sinLeast = kSinMinCutoffTurn;
  }
  const double wLength = std::sqrt(lengthSq(w));
  Vec2d normal;
  if (wLength > 0 && dot(back, w) <= cosLeast * wLength) {
    normal = w * (1.0 / wLength);
  } else {
    const double s = det(back, w) > 0 ? sinLeast : -sinLeast;
    normal = {back.x * cosLeast - back.z * s, back.x * s + back.z * cosLeast};
  }
  return {normal, radius / horizonS - dot(w, normal)};
}

/// The agent's own time horizon (AvoidanceAgent::timeHorizonS) within [1 ms, maxHorizonS]
/// (maxHorizonS is at least 1 ms).
double ownHorizonS(const AvoidanceAgent& agent, double maxHorizonS) {
  const double ownS = agent.timeHorizonS;
  return ownS > 0 ? std::clamp(ownS, std::min(kMinOwnHorizonS, maxHorizonS), maxHorizonS) : maxHorizonS;  // NaN: false
}

}  // namespace

double separationTimeS(float dtS, double fallbackS) {
  return std::isfinite(dtS) && dtS > 0 ? static_cast<double>(dtS) : fallbackS;
}

PairState agentHalfPlane(const AvoidanceAgent& self, const AvoidanceAgent& other, double maxHorizonS,
                         double separationS, HalfPlane& out, double keepRightBias) {
  const double selfHorizonS = ownHorizonS(self, maxHorizonS), otherHorizonS = ownHorizonS(other, maxHorizonS);
  const double horizonS = std::min(selfHorizonS, otherHorizonS);
  const Vec2d relPosition = toDouble(other.positionM) - toDouble(self.positionM);
  const Vec2d relVelocity = toDouble(self.velocityMps) - toDouble(other.velocityMps);
  const double radius = static_cast<double>(std::max(self.radiusM, 0.0f)) + std::max(other.radiusM, 0.0f);
  const double distSq = lengthSq(relPosition);
  if (distSq == 0 && radius == 0) return PairState::Unconstrained;
  std::pair<Vec2d, double> boundary;
  const bool overlapping = distSq < radius * radius;
  if (overlapping) {
    // Overlapping: leave the disc of relative velocities that still overlap after separationS.
    const Vec2d away = unitOr(relPosition * -1.0, Vec2d{1, 0});
    boundary = nearestOnDisc(relVelocity, relPosition * (1.0 / separationS), radius / separationS, away);
  } else {
    const Vec2d w = relVelocity - relPosition * (1.0 / horizonS);
    const double wAlongAxis = dot(w, relPosition);
    if (wAlongAxis < 0 && wAlongAxis * wAlongAxis > radius * radius * lengthSq(w)) {
      boundary = nearestOnCutoff(relPosition, w, radius, horizonS);
    } else {
      boundary = nearestLeg(relPosition, relVelocity, w, radius, keepRightBias);
    }
  }
  const auto [normal, insideMps] = boundary;
  out = {normal, dot(normal, toDouble(self.velocityMps)) + selfHorizonS / (selfHorizonS + otherHorizonS) * insideMps};
  return overlapping ? PairState::Overlapping : PairState::Apart;
}

bool obstacleHalfPlane(const AvoidanceAgent& self, const AvoidanceSegment& segment, double horizonS, double separationS,
                       double maxSpeedMps, HalfPlane& out) {
  if (!isFinite(segment.aM) || !isFinite(segment.bM)) return false;
  const Vec2d a = toDouble(segment.aM), b = toDouble(segment.bM), p = toDouble(self.positionM);
  const Vec2d along = b - a;
  const double alongSq = lengthSq(along);
  const double t = alongSq > 0 ? std::clamp(dot(p - a, along) / alongSq, 0.0, 1.0) : 0.0;
  const Vec2d fromClosest = p - (a + along * t);
  const double distance = std::sqrt(lengthSq(fromClosest));
  const double radius = std::max(self.radiusM, 0.0f);
  // A centre on the segment is pushed to its left side (seen from above, walking from aM to
  // bM), or along +x for a segment of no length.
  const Vec2d left = unitOr(Vec2d{along.z, -along.x}, Vec2d{1, 0});
  const Vec2d normal = distance > 0 ? fromClosest * (1.0 / distance) : left;
  if (distance >= radius) {
    const double approachMps = (distance - radius) / horizonS;  // the fastest safe approach
    if (approachMps >= maxSpeedMps) return false;
    out = {normal, -approachMps};
  } else {
    out = {normal, std::min((radius - distance) / separationS, maxSpeedMps)};
  }
  return true;
}

}  // namespace nav::crowd::detail
