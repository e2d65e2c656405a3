/// @file crowd_update.cpp
/// Crowd::update: path planning at the tick boundary, pass 1 (every agent's desired and
/// avoidance velocity from the state at the start of the tick, nothing moves), pass 2 (moves
/// along the surface and corridor fix-up, in agent order), then the overlap projection.

#include <algorithm>
#include <cmath>

#include "boundary.h"
#include "crowd_arrival.h"
#include "crowd_impl.h"
#include "steering.h"
#include "surface_move.h"

namespace nav::crowd {
namespace {

/// Corners of the straight path looked at each tick.
constexpr size_t kCornerWindow = 8;
/// Corridor polygons (after the agent's own) that seed the wall search.
constexpr size_t kWallSeedPolys = 4;
/// How much farther than its radius an agent keeps from the wall vertex a path turns round, metres.
constexpr float kCornerMarginM = 0.1f;
/// How much closer than its radius an agent may come to a wall, metres: two agents whose
/// diameters add up to a corridor's width can pass each other in it.
constexpr float kWallToleranceM = 0.02f;
/// An agent pushed this far from where it arrived walks back, metres.
constexpr float kArrivedDriftM = 0.3f;
/// A slowed agent that rests on agents stopped at its target with gaps of at most this has
/// arrived as near as it can (crowd_arrival.h), metres.
constexpr float kArrivalContactGapM = 0.05f;
/// Of its max speed, the speed below which an agent is tested for resting on agents arrived.
constexpr float kRestingSpeedFraction = 0.25f;
/// An agent arrived that way walks on when no such agent is this close any more, metres of gap.
constexpr float kArrivalReleaseGapM = 0.2f;

float length(Vec2 v) { return std::sqrt(v.x * v.x + v.z * v.z); }
Vec2 xz(const Vec3& v) { return {v.x, v.z}; }

bool corridorValid(runtime::NavQuery& query, const std::vector<runtime::PolyRef>& corridor) {
  return std::all_of(corridor.begin(), corridor.end(), [&](runtime::PolyRef ref) { return query.isValid(ref); });
}

/// Puts a point whose polygon went stale (a tile swap) back on the mesh.
bool refind(runtime::NavQuery& query, const runtime::QueryFilter& filter, Vec3& pointM, runtime::PolyRef& poly) {
  const runtime::NearestPoly nearest = query.findNearestPoly(pointM, {1.0f, 1.0f, 1.0f}, filter);
  if (nearest.status != runtime::QueryStatus::Ok) return false;
  pointM = nearest.point;
  poly = nearest.ref;
  return true;
}

}  // namespace

CrowdStatus Crowd::update(float dtS) {
  if (!std::isfinite(dtS) || dtS <= 0 || dtS > 1.0f) return CrowdStatus::InvalidInput;
  stats_ = {};
  runtime::SnapshotHold hold(impl_->query);
  impl_->planPaths(dtS, stats_);
  impl_->rebuildGrid();
  for (CrowdAgent& agent : impl_->agents) {
    if (agent.alive) impl_->steer(agent, dtS);
  }
  for (uint32_t i = 0; i < impl_->agents.size(); ++i) {
    if (impl_->agents[i].alive) impl_->avoid(i, dtS);
  }
  for (CrowdAgent& agent : impl_->agents) {
    if (agent.alive) impl_->move(agent, dtS);
  }
  impl_->separate(stats_);
  return CrowdStatus::Ok;
}

void Crowd::Impl::planPaths(float dtS, CrowdStats& stats) {
  for (CrowdAgent& agent : agents) {
    if (!agent.alive) continue;
    if (!query.isValid(agent.poly)) refind(query, agent.params.filter, agent.feetM, agent.poly);
    if (!agent.hasTarget) continue;
    agent.sinceRepathS += dtS;
    if (!query.isValid(agent.targetPoly) && !refind(query, agent.params.filter, agent.targetM, agent.targetPoly)) {
      continue;
    }
    const bool due = agent.state != AgentState::Arrived && agent.sinceRepathS >= agent.params.repathIntervalS;
    if (!agent.needsPath && !due && corridorValid(query, agent.corridor)) continue;
    const runtime::PathResult path =
        query.findPath(agent.poly, agent.targetPoly, agent.feetM, agent.targetM, agent.params.filter, agent.corridor);
    ++stats.pathsPlanned;
    agent.needsPath = false;
    agent.sinceRepathS = 0;
    if (!runtime::hasResult(path.status)) {
      agent.corridor.clear();
      agent.state = AgentState::Waiting;
      continue;
    }
    agent.pathPartial = !path.complete();
    if (agent.state != AgentState::Arrived) agent.state = AgentState::Moving;
  }
}

void Crowd::Impl::rebuildGrid() {
  positions.resize(agents.size());
  present.resize(agents.size());
  for (size_t i = 0; i < agents.size(); ++i) {
    positions[i] = xz(agents[i].feetM);
    present[i] = agents[i].alive ? 1 : 0;
  }
  grid.build(positions, present, std::max(config.neighbourRangeM, 0.5f));
}

void Crowd::Impl::steer(CrowdAgent& agent, float dtS) {
  agent.desiredMps = {};
  const bool following = agent.state == AgentState::Moving || agent.state == AgentState::Waiting;
  if (!agent.hasTarget || !following || agent.corridor.empty()) {
    agent.desiredMps = detail::limitVelocity(agent.velocityMps, {}, agent.params, dtS, agent.headingRad);
    return;
  }
  corners.resize(kCornerWindow);
  const runtime::StraightPathResult straight =
      query.findStraightPath(agent.feetM, agent.targetM, agent.corridor, std::span<runtime::PathCorner>(corners));
  const size_t count = runtime::hasResult(straight.status) ? straight.cornerCount : 0;
  detail::SteerTarget target =
      detail::pickCorner(std::span(corners.data(), count), xz(agent.feetM), agent.params.pickNextWaypointDistanceM,
                         agent.params.radiusM + kCornerMarginM);
  if (straight.cornersNeeded > count) target.remainingM = 1e9f;
  if (target.valid && target.remainingM <= config.arrivalDistanceM) {
    agent.state = agent.pathPartial ? AgentState::Waiting : AgentState::Arrived;
    agent.arrivedAtM = agent.targetM;
    agent.arrivedByContact = false;
    agent.velocityMps = {};
    if (!agent.pathPartial) agent.corridor.resize(1);
    return;
  }
  const Vec2 wanted = detail::desiredVelocity(target, xz(agent.feetM), agent.params, dtS);
  agent.desiredMps = detail::limitVelocity(agent.velocityMps, wanted, agent.params, dtS, agent.headingRad);
}

void Crowd::Impl::avoid(uint32_t index, float dtS) {
  CrowdAgent& agent = agents[index];
  const Vec2 positionM = xz(agent.feetM);
  grid.query(positionM, config.neighbourRangeM, index, config.maxNeighbours, neighbourIndices);
  neighbours.clear();
  for (uint32_t j : neighbourIndices) {
    neighbours.push_back({positions[j], agents[j].velocityMps, agents[j].params.radiusM});
  }
  segments.clear();
  runtime::PolyRef seeds[1 + kWallSeedPolys];
  size_t seedCount = 0;
  seeds[seedCount++] = agent.poly;
  for (size_t k = 0; k < agent.corridor.size() && seedCount < std::size(seeds); ++k)
    seeds[seedCount++] = agent.corridor[k];
  AvoidanceParams params = config.avoidance;
  params.maxSpeedMps = agent.params.maxSpeedMps;
  const float wallRangeM =
      agent.params.radiusM * 2 + agent.params.maxSpeedMps * std::max(params.obstacleTimeHorizonS, dtS);
  if (const runtime::Snapshot* snapshot = query.snapshot()) {
    detail::collectWallSegments(*snapshot, std::span(seeds, seedCount), positionM, wallRangeM, segments);
    detail::moveSegmentsAway(segments, positionM, kWallToleranceM);
  }
  const AvoidanceAgent self{positionM, agent.velocityMps, agent.params.radiusM};
  agent.chosenMps = avoidanceVelocity(self, neighbours, segments, agent.desiredMps, params, dtS);
}

void Crowd::Impl::move(CrowdAgent& agent, float dtS) {
  const Vec3 startM = agent.feetM;
  const Vec3 goalM{startM.x + agent.chosenMps.x * dtS, startM.y, startM.z + agent.chosenMps.z * dtS};
  const detail::SurfacePosition moved =
      detail::moveOnSurface(query, agent.params.filter, agent.poly, startM, goalM, crossed);
  if (!moved.ok) {
    refind(query, agent.params.filter, agent.feetM, agent.poly);
    agent.velocityMps = {};
    return;
  }
  agent.feetM = moved.pointM;
  agent.poly = moved.poly;
  agent.velocityMps = {(agent.feetM.x - startM.x) / dtS, (agent.feetM.z - startM.z) / dtS};
  fixCorridor(agent);
  const bool walking = agent.state == AgentState::Moving || agent.state == AgentState::Waiting;
  if (walking) {
    const bool wantsToMove = length(agent.desiredMps) > 0.05f * agent.params.maxSpeedMps;
    const bool blocked = wantsToMove && length(agent.velocityMps) < 0.05f * agent.params.maxSpeedMps;
    if (!agent.pathPartial || wantsToMove) agent.state = blocked ? AgentState::Waiting : AgentState::Moving;
  }
  // Only a slowed agent can rest on others (and the neighbour search is left out for the rest).
  updateCrowdedArrival(agent, walking && length(agent.velocityMps) < kRestingSpeedFraction * agent.params.maxSpeedMps);
  if (agent.state == AgentState::Arrived &&
      length({agent.feetM.x - agent.arrivedAtM.x, agent.feetM.z - agent.arrivedAtM.z}) >
          std::max(kArrivedDriftM, agent.params.radiusM)) {
    agent.state = AgentState::Moving;
    agent.arrivedByContact = false;
    agent.needsPath = true;
  }
}

void Crowd::Impl::updateCrowdedArrival(CrowdAgent& agent, bool wantsToWalk) {
  const auto index = static_cast<uint32_t>(&agent - agents.data());
  if (wantsToWalk && !agent.pathPartial &&
      detail::restsOnArrivedAtTarget(agents, index, grid, kArrivalContactGapM, neighbourIndices)) {
    agent.state = AgentState::Arrived;
    agent.arrivedAtM = agent.feetM;
    agent.arrivedByContact = true;
    agent.velocityMps = {};
    agent.corridor.resize(1);
  } else if (agent.state == AgentState::Arrived && agent.arrivedByContact &&
             !detail::restsOnArrivedAtTarget(agents, index, grid, kArrivalReleaseGapM, neighbourIndices)) {
    agent.state = AgentState::Moving;  // those in front left: it walks on to the target
    agent.arrivedByContact = false;
    agent.needsPath = true;
  }
}

void Crowd::Impl::fixCorridor(CrowdAgent& agent) {
  if (agent.corridor.empty()) return;
  const auto it = std::find(agent.corridor.begin(), agent.corridor.end(), agent.poly);
  if (it == agent.corridor.end()) {
    agent.needsPath = true;  // it left the corridor: planned again at the next tick
    return;
  }
  agent.corridor.erase(agent.corridor.begin(), it);
}

}  // namespace nav::crowd
