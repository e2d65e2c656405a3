/// @file crowd_routes.cpp
/// Routes (Crowd::setRoute): at each tick boundary an agent whose path to its current waypoint
/// has become shorter than max(pickNextWaypointDistanceM, radiusM), or that arrived at it, is
/// pointed at the next waypoint; its path is planned in the same tick's path step.

#include <algorithm>

#include "crowd_impl.h"

namespace nav::crowd {

void aimAt(CrowdAgent& agent, const Vec3& pointM, runtime::PolyRef poly) {
  agent.hasTarget = true;
  ++agent.targetSerial;
  agent.cornersStale = true;
  agent.targetM = pointM;
  agent.targetPoly = poly;
  agent.needsPath = true;
}

void Crowd::Impl::advanceRoutes() {
  for (const uint32_t slot : liveSlots) {
    CrowdAgent& agent = agents[slot];
    if (!agent.hasTarget || agent.routeNext >= agent.route.size()) continue;
    const bool walking = agent.state == AgentState::Moving || agent.state == AgentState::Waiting;
    const float passM = std::max(agent.params.pickNextWaypointDistanceM, agent.params.radiusM);
    if (agent.state != AgentState::Arrived && !(walking && agent.remainingM <= passM)) continue;
    const RoutePoint& next = agent.route[agent.routeNext++];
    aimAt(agent, next.pointM, next.poly);
    agent.remainingM = 1e9f;
    if (agent.state == AgentState::Arrived) agent.state = AgentState::Moving;
  }
}

}  // namespace nav::crowd
