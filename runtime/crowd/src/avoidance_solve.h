#pragma once
/// @file avoidance_solve.h
/// avoidanceVelocity() with what the tests also want to know (internal to nav::crowd).

#include "nav/crowd/avoidance.h"

namespace nav::crowd::detail {

/// How the solver found its velocity.
enum class AvoidanceCase {
  Feasible,           ///< every half-plane holds: the closest velocity to the preferred one
  AgentsRelaxed,      ///< the neighbours' half-planes were relaxed (least largest violation)
  EverythingRelaxed,  ///< even the obstacle segments' half-planes could not all hold
  InvalidInput        ///< self, the preferred velocity or the parameters were not usable
};

/// A velocity and how it was found.
struct AvoidanceSolution {
  Vec2 velocityMps;                                    ///< what avoidanceVelocity() returns
  AvoidanceCase solved = AvoidanceCase::InvalidInput;  ///< which program gave it
};

/// avoidanceVelocity(), telling which case it was.
AvoidanceSolution solveAvoidance(const AvoidanceAgent& self, std::span<const AvoidanceAgent> neighbours,
                                 std::span<const AvoidanceSegment> obstacles, Vec2 preferredVelocityMps,
                                 const AvoidanceParams& params, float dtS);

}  // namespace nav::crowd::detail
