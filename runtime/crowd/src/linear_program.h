#pragma once
/// @file linear_program.h
/// The two linear programs of ORCA (internal to nav::crowd; the tests include it):
/// - solvePlanar: the velocity within a disc and a set of half-planes closest to a target
///   velocity (or furthest along a direction), by the incremental algorithm: half-planes are
///   added one by one, and when the current optimum leaves a new one, the new optimum lies on
///   its boundary line, a 1D program over the earlier half-planes and the disc.
/// - solveLeastViolation: when the half-planes have no common point in the disc, the velocity
///   that minimises the largest violation of the soft half-planes while the hard ones hold
///   (a 3D program in velocity and violation, solved as a sequence of planar ones).

#include <cstddef>
#include <span>
#include <vector>

#include "half_planes.h"

namespace nav::crowd::detail {

/// What solvePlanar optimises.
enum class PlanarGoal {
  ClosestToTarget,   ///< the point closest to `target`
  FurthestAlongUnit  ///< the point with the largest dot(target, v); `target` has unit length
};

/// Solves the planar program over `planes` and the disc |v| <= maxSpeedMps, adding the planes in
/// order. Returns planes.size() with the optimum in `velocity`, or the index of the first plane
/// that made it infeasible, with `velocity` left at the optimum over the planes before it.
size_t solvePlanar(std::span<const HalfPlane> planes, double maxSpeedMps, Vec2d target, PlanarGoal goal,
                   Vec2d& velocity);

/// Starting from `velocity`, the optimum over planes [0, firstFailed) (all satisfied by it),
/// minimises the largest violation of the planes [hardCount, size) while the planes
/// [0, hardCount) hold, within the disc |v| <= maxSpeedMps. `scratch` holds the projected planes
/// (its contents are overwritten; passed in so repeated calls reuse its memory).
void solveLeastViolation(std::span<const HalfPlane> planes, size_t hardCount, size_t firstFailed, double maxSpeedMps,
                         Vec2d& velocity, std::vector<HalfPlane>& scratch);

}  // namespace nav::crowd::detail
