#pragma once
/// @file crowd_arrival.h
/// Arrival at a crowded target (internal to nav::crowd): only one agent can stand on a target
/// that many share, so an agent held up by agents stopped (Arrived or Waiting) with its target,
/// standing between it and the target, has arrived as near as it can and stops pushing.

#include <cstdint>
#include <span>
#include <vector>

#include "agent_grid.h"
#include "crowd_impl.h"

namespace nav::crowd::detail {

/// True when `agents[index]` rests on agents Arrived or Waiting with (nearly) the same target
/// that touch it (gap at most `contactGapM`) ahead of it: two within 60 degrees of the way to the
/// target on either side (too close together for the agent to pass between them), or one within
/// 15 degrees of it that is Waiting or arrived on the target itself (not by contact). `grid` holds the positions at the
/// start of the tick; the contact test uses the agents' current feet points. `scratch` receives the grid's candidates.
bool restsOnArrivedAtTarget(std::span<const CrowdAgent> agents, uint32_t index, const AgentGrid& grid,
                            float contactGapM, std::vector<uint32_t>& scratch, AgentGrid::Scratch& gridScratch);

}  // namespace nav::crowd::detail
