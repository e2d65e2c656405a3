#pragma once
/// @file steering.h
/// Path following for one agent: the preferred velocity towards the next straight-path corner,
/// with the slow-down near the final target and the acceleration and turn-rate limits. Pure
/// functions; threading: safe from any thread.

#include <span>

#include "nav/crowd/avoidance.h"
#include "nav/crowd/crowd.h"
#include "nav/runtime/nav_query.h"

namespace nav::crowd::detail {

/// Where an agent steers to.
struct SteerTarget {
  Vec2 cornerM{};        ///< the corner it heads for, XZ
  float remainingM = 0;  ///< path length from the agent to the path's end, metres
  bool valid = false;    ///< false when the corners are empty
};

/// The first corner of `corners` (a straight path from the agent at `positionM`) farther than
/// pickNextWaypointDistanceM, or the path's end, and the length left to the end. A corner where
/// the path turns (round a wall's vertex) is moved `clearanceM` out of the turn, along the
/// bisector, so that a disc of radius below clearanceM can reach it.
SteerTarget pickCorner(std::span<const runtime::PathCorner> corners, Vec2 positionM, float pickNextWaypointDistanceM,
                       float clearanceM);

/// The velocity the agent wants: towards target.cornerM at its max speed, slowed linearly within
/// slowDownDistanceM of the path's end and to what reaches the end within one tick.
Vec2 desiredVelocity(const SteerTarget& target, Vec2 positionM, const AgentParams& params, float dtS);

/// The agent's own avoidance horizon (AvoidanceAgent::timeHorizonS) for a crowd horizon of
/// `crowdHorizonS`: walking to its target with less than `nearTargetM` of path left, the crowd
/// horizon times the path left / nearTargetM, at least `minFraction` of it; else the crowd
/// horizon. An agent about to stop at its target then looks less far ahead and takes a smaller
/// share of each pair's avoidance, so that those walking on past it cannot push it beyond.
float avoidanceHorizonS(bool walkingToTarget, float remainingM, float crowdHorizonS, float nearTargetM,
                        float minFraction);

/// Limits the change from `currentMps` to `desiredMps`: the heading turns at most
/// maxTurnRateDegPerS * dtS towards the desired direction (`headingRad` is updated), the speed
/// changes at most maxAccelerationMps2 * dtS and is scaled down while the heading is far from
/// the desired direction. The result points along the new heading.
Vec2 limitVelocity(Vec2 currentMps, Vec2 desiredMps, const AgentParams& params, float dtS, float& headingRad);

}  // namespace nav::crowd::detail
