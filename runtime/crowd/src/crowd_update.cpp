/// @file crowd_update.cpp
/// Crowd::update: paths at the tick boundary (crowd_paths.cpp; the density field and density
/// re-paths, density_repath.cpp), pass 1 (every agent's desired
/// and avoidance velocity from the state at the start of the tick, nothing moves), pass 2 (moves
/// along the surface and corridor fix-up), then the overlap projection (separation.cpp). Passes
/// 1 and 2 run on the crowd's pool, an agent at a time, each agent writing only its own slot.

#include <algorithm>
#include <cmath>

#include "boundary.h"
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
/// Cell of the neighbour grid, metres: about the spacing of the tenth neighbour in a dense crowd,
/// so that the ring search (AgentGrid::query) stops after a ring or two.
constexpr float kGridCellM = 1.5f;
/// An agent pushed this far from its target after arriving walks back, metres.
constexpr float kArrivedDriftM = 0.3f;

float length(Vec2 v) { return std::sqrt(v.x * v.x + v.z * v.z); }
Vec2 xz(const Vec3& v) { return {v.x, v.z}; }

}  // namespace

CrowdStatus Crowd::update(float dtS) {
  if (!std::isfinite(dtS) || dtS <= 0 || dtS > 1.0f) return CrowdStatus::InvalidInput;
  stats_ = {};
  impl_->applyPaths(stats_);
  impl_->rebuildDensity();
  impl_->planPaths(dtS, stats_);
  impl_->rebuildGrid();
  impl_->forEachAgent([&](CrowdAgent& agent, uint32_t slot, WorkerScratch& scratch) {
    impl_->steer(agent, scratch, dtS);
    impl_->avoid(slot, scratch, dtS);
  });
  impl_->forEachAgent([&](CrowdAgent& agent, uint32_t, WorkerScratch& scratch) { impl_->move(agent, scratch, dtS); });
  impl_->separate(stats_);
  return CrowdStatus::Ok;
}

void Crowd::Impl::rebuildGrid() {
  positions.resize(agents.size());
  velocities.resize(agents.size());
  present.resize(agents.size());
  for (size_t i = 0; i < agents.size(); ++i) {
    positions[i] = xz(agents[i].feetM);
    velocities[i] = agents[i].velocityMps;
    present[i] = agents[i].alive ? 1 : 0;
  }
  grid.build(positions, present, kGridCellM);
}

void Crowd::Impl::steer(CrowdAgent& agent, WorkerScratch& scratch, float dtS) {
  agent.desiredMps = {};
  const bool following = agent.state == AgentState::Moving || agent.state == AgentState::Waiting;
  if (!agent.hasTarget || !following || agent.corridor.empty()) {
    agent.desiredMps = detail::limitVelocity(agent.velocityMps, {}, agent.params, dtS, agent.headingRad);
    return;
  }
  std::vector<runtime::PathCorner>& corners = scratch.corners;
  corners.resize(kCornerWindow);
  const runtime::StraightPathResult straight = scratch.query.findStraightPath(
      agent.feetM, agent.targetM, agent.corridor, std::span<runtime::PathCorner>(corners));
  const size_t count = runtime::hasResult(straight.status) ? straight.cornerCount : 0;
  detail::SteerTarget target =
      detail::pickCorner(std::span(corners.data(), count), xz(agent.feetM), agent.params.pickNextWaypointDistanceM,
                         agent.params.radiusM + kCornerMarginM);
  if (straight.cornersNeeded > count) target.remainingM = 1e9f;
  if (target.valid && target.remainingM <= config.arrivalDistanceM) {
    agent.state = agent.pathPartial ? AgentState::Waiting : AgentState::Arrived;
    agent.velocityMps = {};
    if (!agent.pathPartial) agent.corridor.resize(1);
    return;
  }
  const Vec2 wanted = detail::desiredVelocity(target, xz(agent.feetM), agent.params, dtS);
  agent.desiredMps = detail::limitVelocity(agent.velocityMps, wanted, agent.params, dtS, agent.headingRad);
}

void Crowd::Impl::avoid(uint32_t index, WorkerScratch& scratch, float dtS) {
  CrowdAgent& agent = agents[index];
  const Vec2 positionM = positions[index];
  std::vector<AvoidanceAgent>& neighbours = scratch.neighbours;
  std::vector<AvoidanceSegment>& segments = scratch.segments;
  grid.query(positionM, config.neighbourRangeM, index, config.maxNeighbours, scratch.neighbourIndices,
             scratch.gridScratch);
  neighbours.clear();
  for (uint32_t j : scratch.neighbourIndices) {
    neighbours.push_back({positions[j], velocities[j], agents[j].params.radiusM});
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
  if (const runtime::Snapshot* snapshot = scratch.query.snapshot()) {
    detail::collectWallSegments(*snapshot, std::span(seeds, seedCount), positionM, wallRangeM, segments,
                                scratch.visitedPolys);
  }
  const AvoidanceAgent self{positionM, agent.velocityMps, agent.params.radiusM};
  agent.chosenMps = avoidanceVelocity(self, neighbours, segments, agent.desiredMps, params, dtS);
}

void Crowd::Impl::move(CrowdAgent& agent, WorkerScratch& scratch, float dtS) {
  runtime::NavQuery& workerQuery = scratch.query;
  const Vec3 startM = agent.feetM;
  const Vec3 goalM{startM.x + agent.chosenMps.x * dtS, startM.y, startM.z + agent.chosenMps.z * dtS};
  const detail::SurfacePosition moved =
      detail::moveOnSurface(workerQuery, agent.params.filter, agent.poly, startM, goalM, scratch.crossed);
  if (!moved.ok) {
    refindOnMesh(workerQuery, agent.params.filter, agent.feetM, agent.poly);
    agent.velocityMps = {};
    return;
  }
  agent.feetM = moved.pointM;
  agent.poly = moved.poly;
  agent.velocityMps = {(agent.feetM.x - startM.x) / dtS, (agent.feetM.z - startM.z) / dtS};
  fixCorridor(agent);
  if (agent.state == AgentState::Moving || agent.state == AgentState::Waiting) {
    const bool wantsToMove = length(agent.desiredMps) > 0.05f * agent.params.maxSpeedMps;
    const bool blocked = wantsToMove && length(agent.velocityMps) < 0.05f * agent.params.maxSpeedMps;
    if (!agent.pathPartial || wantsToMove) agent.state = blocked ? AgentState::Waiting : AgentState::Moving;
  }
  if (agent.state == AgentState::Arrived && length({agent.feetM.x - agent.targetM.x, agent.feetM.z - agent.targetM.z}) >
                                                std::max(kArrivedDriftM, agent.params.radiusM)) {
    agent.state = AgentState::Moving;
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
