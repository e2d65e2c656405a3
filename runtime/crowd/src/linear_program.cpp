/// @file linear_program.cpp
/// The incremental (Seidel-style, in the given order) planar linear program and the
/// least-violation program ORCA falls back to in dense crowds, after van den Berg et al.,
/// "Reciprocal n-Body Collision Avoidance", section 5. See linear_program.h.

#include "linear_program.h"

#include <algorithm>
#include <cmath>

namespace nav::crowd::detail {
namespace {

/// Below this, a plane's normal counts as parallel to a boundary line.
constexpr double kParallel = 1e-12;
/// Below this length, the difference of two normals counts as zero (parallel planes).
constexpr double kSameNormal = 1e-9;

/// The closest point of the disc |v| <= radius to `target`.
Vec2d clampToDisc(Vec2d target, double radius) {
  const double length = std::sqrt(lengthSq(target));
  return length > radius ? target * (radius / length) : target;
}

/// The range [lowest, highest] of t for which point + t * direction is in the plane, narrowed
/// in place; false when it becomes empty.
bool narrowToPlane(const HalfPlane& plane, Vec2d point, Vec2d direction, double& lowest, double& highest) {
  const double rate = dot(plane.normal, direction);
  const double needed = plane.offsetMps - dot(plane.normal, point);
  if (std::fabs(rate) <= kParallel) return needed <= kParallel;
  const double t = needed / rate;
  if (rate > 0) {
    lowest = std::max(lowest, t);
  } else {
    highest = std::min(highest, t);
  }
  return lowest <= highest;
}

/// The optimum on the boundary line of planes[i] within the disc and planes [0, i), or false
/// when that part of the line is empty.
bool solveOnLine(std::span<const HalfPlane> planes, size_t i, double maxSpeedMps, Vec2d target, PlanarGoal goal,
                 Vec2d& velocity) {
  const HalfPlane& plane = planes[i];
  const Vec2d point = plane.normal * plane.offsetMps;  // the line's point closest to the origin
  const Vec2d direction{-plane.normal.z, plane.normal.x};
  const double halfChordSq = maxSpeedMps * maxSpeedMps - plane.offsetMps * plane.offsetMps;
  if (halfChordSq < 0) return false;
  double lowest = -std::sqrt(halfChordSq), highest = -lowest;
  for (size_t j = 0; j < i; ++j) {
    if (!narrowToPlane(planes[j], point, direction, lowest, highest)) return false;
  }
  double t = 0;
  if (goal == PlanarGoal::FurthestAlongUnit) {
    t = dot(target, direction) > 0 ? highest : lowest;
  } else {
    t = std::clamp(dot(target - point, direction), lowest, highest);
  }
  velocity = point + direction * t;
  return true;
}

}  // namespace

size_t solvePlanar(std::span<const HalfPlane> planes, double maxSpeedMps, Vec2d target, PlanarGoal goal,
                   Vec2d& velocity) {
  velocity = goal == PlanarGoal::FurthestAlongUnit ? target * maxSpeedMps : clampToDisc(target, maxSpeedMps);
  for (size_t i = 0; i < planes.size(); ++i) {
    if (dot(planes[i].normal, velocity) >= planes[i].offsetMps) continue;
    Vec2d onLine = velocity;
    if (!solveOnLine(planes, i, maxSpeedMps, target, goal, onLine)) return i;
    velocity = onLine;
  }
  return planes.size();
}

void solveLeastViolation(std::span<const HalfPlane> planes, size_t hardCount, size_t firstFailed, double maxSpeedMps,
                         Vec2d& velocity, std::vector<HalfPlane>& scratch) {
  double worstViolationMps = 0;
  for (size_t i = std::max(firstFailed, hardCount); i < planes.size(); ++i) {
    const HalfPlane& plane = planes[i];
    if (plane.offsetMps - dot(plane.normal, velocity) <= worstViolationMps) continue;
    // The new optimum violates plane i by exactly the worst violation: a soft plane j < i then
    // holds with the same violation where dot(n_j - n_i, v) >= b_j - b_i, and the violation
    // b_i - dot(n_i, v) is smallest furthest along n_i.
    scratch.assign(planes.begin(), planes.begin() + static_cast<std::ptrdiff_t>(hardCount));
    for (size_t j = hardCount; j < i; ++j) {
      const Vec2d normal = planes[j].normal - plane.normal;
      const double length = std::sqrt(lengthSq(normal));
      if (length <= kSameNormal) continue;
      scratch.push_back({normal * (1.0 / length), (planes[j].offsetMps - plane.offsetMps) / length});
    }
    Vec2d candidate = velocity;
    // Infeasible only by rounding (the current velocity satisfies every projected plane): then
    // the current velocity stays.
    if (solvePlanar(scratch, maxSpeedMps, plane.normal, PlanarGoal::FurthestAlongUnit, candidate) == scratch.size()) {
      velocity = candidate;
    }
    worstViolationMps = plane.offsetMps - dot(plane.normal, velocity);
  }
}

}  // namespace nav::crowd::detail
