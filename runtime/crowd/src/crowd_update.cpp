/// @file crowd_update.cpp
/// Crowd::update: paths at the tick boundary (crowd_paths.cpp; the density field and density
/// re-paths, density_repath.cpp), pass 1 (every agent's desired
/// and avoidance velocity from the state at the start of the tick, nothing moves), pass 2 (moves
/// along the surface and corridor fix-up), then the overlap projection (separation.cpp). Passes
/// 1 and 2 run on the crowd's pool, an agent at a time, each agent writing only its own slot.

#include <algorithm>
#include <cmath>

#include "boundary.h"
#include "crowd_arrival.h"
#include "crowd_impl.h"
#include "steering.h"
#include "surface_move.h"
#include "vec2_math.h"

namespace nav::crowd {
namespace {

/// Corners of the straight path looked at each tick.
constexpr size_t kCornerWindow = 8;
/// Ticks an agent's straight path is kept while it stays on one polygon (the refreshes of the
/// agents are spread over these ticks by slot).
constexpr uint64_t kCornerRefreshTicks = 4;
/// Within this path length of its target an agent's corners are planned every tick (where it
/// slows down and threads between agents standing at their targets), metres.
constexpr float kFinalApproachM = 3.0f;
/// Corridor polygons (after the agent's own) that seed the wall search.
constexpr size_t kWallSeedPolys = 4;
/// The wall search reaches this much farther than the avoidance needs, and its segments serve
/// while the agent stays within it of where they were searched (and on the same polygon), metres.
constexpr float kWallMarginM = 0.5f;
/// Ticks an agent's neighbour candidates are kept (staggered by slot). The candidates are the
/// maxNeighbours + kSpareNeighbours nearest within neighbourRangeM + kNeighbourMarginM; every
/// tick the maxNeighbours nearest of them within neighbourRangeM are avoided, at their current
/// positions and velocities.
constexpr uint64_t kNeighbourRefreshTicks = 4;
constexpr uint32_t kSpareNeighbours = 8;
constexpr float kNeighbourMarginM = 1.0f;
/// Ticks the wall segments are kept at most (staggered by slot).
constexpr uint64_t kWallRefreshTicks = 4;
/// How much farther than its radius an agent keeps from the wall vertex a path turns round, metres.
constexpr float kCornerMarginM = 0.1f;
/// How much closer than its radius an agent may come to a wall, metres: two agents whose
/// diameters add up to a corridor's width can pass each other in it.
constexpr float kWallToleranceM = 0.02f;
/// An arrived agent steps aside for a blocked agent (Waiting) whose way it stands in, within this
/// gap, metres; at this fraction of its max speed. It walks back once it has drifted
/// kArrivedDriftM from where it arrived.
constexpr float kMakeWayGapM = 0.1f;
constexpr float kMakeWaySpeedFraction = 0.35f;
/// Targets closer than this count as one (a pack converging on it), metres.
constexpr float kSameTargetForWayM = 1.0f;
/// An agent pushed this far from where it arrived walks back, metres.
constexpr float kArrivedDriftM = 0.3f;
/// A slowed agent that rests on agents stopped at its target with gaps of at most this has
/// arrived as near as it can (crowd_arrival.h), metres.
constexpr float kArrivalContactGapM = 0.05f;
/// Of its max speed, the speed below which an agent is tested for resting on agents arrived.
constexpr float kRestingSpeedFraction = 0.25f;
/// An agent arrived that way walks on when no such agent is this close any more, metres of gap.
constexpr float kArrivalReleaseGapM = 0.2f;
/// Within this path length of its target an agent's avoidance horizon shortens with the path
/// left (steering.h, avoidanceHorizonS), to at least kMinHorizonFraction of the crowd's, metres.
constexpr float kNearTargetM = 2.0f;
constexpr float kMinHorizonFraction = 0.25f;

}  // namespace

CrowdStatus Crowd::update(float dtS) {
  if (!std::isfinite(dtS) || dtS <= 0 || dtS > 1.0f) return CrowdStatus::InvalidInput;
  stats_ = {};
  impl_->collectLiveSlots();
  impl_->noticeAreaChanges();
  impl_->advanceRoutes();
  impl_->applyPaths(stats_);
  impl_->rebuildDensity();
  impl_->planPaths(dtS, stats_);
  impl_->rebuildGrid();
  impl_->forEachAgent([&](CrowdAgent& agent, uint32_t slot, WorkerScratch& scratch) {
    impl_->steer(agent, slot, scratch, dtS);
    impl_->avoid(slot, scratch, dtS);
  });
  impl_->forEachAgent([&](CrowdAgent& agent, uint32_t, WorkerScratch& scratch) { impl_->move(agent, scratch, dtS); });
  impl_->settleArrivals();
  impl_->separate(stats_);
  ++impl_->tick;
  return CrowdStatus::Ok;
}

void Crowd::Impl::collectLiveSlots() {
  liveSlots.clear();
  for (uint32_t i = 0; i < agents.size(); ++i) {
    if (agents[i].alive) liveSlots.push_back(i);
  }
}

void Crowd::Impl::rebuildGrid() {
  positions.resize(agents.size());
  velocities.resize(agents.size());
  blockedWants.resize(agents.size());
  present.resize(agents.size());
  horizons.resize(agents.size());
  for (size_t i = 0; i < agents.size(); ++i) {
    positions[i] = xz(agents[i].feetM);
    velocities[i] = agents[i].velocityMps;
    blockedWants[i] = agents[i].state == AgentState::Waiting ? agents[i].desiredMps : Vec2{};
    present[i] = agents[i].alive ? 1 : 0;
    horizons[i] = ownHorizonS(agents[i]);
  }
  grid.build(positions, present, config.maxNeighbours, config.neighbourRangeM);
}

float Crowd::Impl::ownHorizonS(const CrowdAgent& agent) const {
  const bool walking = agent.state == AgentState::Moving || agent.state == AgentState::Waiting;
  return detail::avoidanceHorizonS(agent.hasTarget && walking, agent.remainingM, config.avoidance.timeHorizonS,
                                   kNearTargetM, kMinHorizonFraction);
}

void Crowd::Impl::refreshCorners(CrowdAgent& agent, uint32_t slot, WorkerScratch& scratch) {
  const bool due = (tick + slot) % kCornerRefreshTicks == 0 || agent.remainingM < kFinalApproachM;
  if (!agent.cornersStale && !due && agent.cornersPoly == agent.poly) return;
  std::vector<runtime::PathCorner>& found = scratch.corners;
  found.resize(kCornerWindow);
  // Up to a closed door only: the corners then end at its face (the point of the last open
  // polygon nearest the target).
  const size_t walkable = walkablePrefix(scratch.query, agent.moveFilter, agent.corridor);
  agent.doorAhead = walkable < agent.corridor.size();
  const std::span<const runtime::PolyRef> open(agent.corridor.data(), std::max<size_t>(walkable, 1));
  const runtime::StraightPathResult straight =
      scratch.query.findStraightPath(agent.feetM, agent.targetM, open, std::span<runtime::PathCorner>(found));
  const size_t count = runtime::hasResult(straight.status) ? straight.cornerCount : 0;
  const size_t first = count > 1 && (found[0].flags & runtime::kCornerStart) != 0 ? 1 : 0;  // keep a lone corner
  agent.corners.assign(found.begin() + static_cast<std::ptrdiff_t>(first),
                       found.begin() + static_cast<std::ptrdiff_t>(std::max(count, first)));
  agent.cornersTruncated = straight.cornersNeeded > count;
  agent.cornersPoly = agent.poly;
  agent.cornersStale = false;
}

Vec2 Crowd::Impl::makeWay(const CrowdAgent& agent, uint32_t slot) const {
  const Vec2 selfM = positions[slot];
  for (uint32_t j : agent.neighbourSlots) {
    const Vec2 wantsMps = blockedWants[j];
    const float wantsSpeedMps = length(wantsMps);
    if (!present[j] || wantsSpeedMps <= 1e-3f) continue;  // not blocked, or not wanting to move
    // Agents bound for the same point settle against each other instead (crowd_arrival.h); the
    // targets are written between ticks only, so reading another agent's is safe here.
    const Vec3& theirTargetM = agents[j].targetM;
    if (length({theirTargetM.x - agent.targetM.x, theirTargetM.z - agent.targetM.z}) < kSameTargetForWayM) continue;
    const Vec2 toSelf{selfM.x - positions[j].x, selfM.z - positions[j].z};
    const float gapM = length(toSelf) - agent.params.radiusM - agents[j].params.radiusM;
    const Vec2 way{wantsMps.x / wantsSpeedMps, wantsMps.z / wantsSpeedMps};
    if (gapM > kMakeWayGapM || toSelf.x * way.x + toSelf.z * way.z <= 0) continue;  // not in its way
    // Step off its line, to the side this agent already stands on (its right when exactly on it).
    const float side = way.x * toSelf.z - way.z * toSelf.x;
    const Vec2 off = side >= 0 ? Vec2{-way.z, way.x} : Vec2{way.z, -way.x};
    const float speedMps = kMakeWaySpeedFraction * agent.params.maxSpeedMps;
    return {off.x * speedMps, off.z * speedMps};
  }
  return {};
}

void Crowd::Impl::steer(CrowdAgent& agent, uint32_t slot, WorkerScratch& scratch, float dtS) {
  agent.desiredMps = {};
  const bool following = agent.state == AgentState::Moving || agent.state == AgentState::Waiting;
  if (!agent.hasTarget || !following || agent.corridor.empty()) {
    const Vec2 aside = agent.state == AgentState::Arrived ? makeWay(agent, slot) : Vec2{};
    agent.desiredMps = detail::limitVelocity(agent.velocityMps, aside, agent.params, dtS, agent.headingRad);
    return;
  }
  refreshCorners(agent, slot, scratch);
  detail::SteerTarget target = detail::pickCorner(
      agent.corners, xz(agent.feetM), agent.params.pickNextWaypointDistanceM, agent.params.radiusM + kCornerMarginM);
  if (agent.cornersTruncated) target.remainingM = 1e9f;
  agent.remainingM = target.valid ? target.remainingM : 1e9f;
  agent.atClosedDoor = agent.doorAhead && target.valid && target.remainingM <= agent.params.radiusM;
  if (agent.atClosedDoor) {  // at the face of a closed door: wait for it to open
    agent.state = AgentState::Waiting;
    agent.velocityMps = {};
    return;
  }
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

void Crowd::Impl::refreshWalls(CrowdAgent& agent, uint32_t slot, WorkerScratch& scratch, float rangeM) {
  const Vec2 positionM = xz(agent.feetM);
  const float movedM = length({positionM.x - agent.wallsCenterM.x, positionM.z - agent.wallsCenterM.z});
  const bool due = (tick + slot) % kWallRefreshTicks == 0;
  if (!agent.wallsStale && !due && agent.wallsPoly == agent.poly && movedM <= kWallMarginM) return;
  runtime::PolyRef seeds[1 + kWallSeedPolys];
  size_t seedCount = 0;
  seeds[seedCount++] = agent.poly;
  for (size_t k = 0; k < agent.corridor.size() && seedCount < std::size(seeds); ++k)
    seeds[seedCount++] = agent.corridor[k];
  agent.walls.clear();
  scratch.query.isValid(agent.poly);  // pins the snapshot of this chunk if nothing did yet
  if (const runtime::Snapshot* snapshot = scratch.query.snapshot()) {
    detail::collectWallSegments(*snapshot, std::span(seeds, seedCount), positionM, rangeM + kWallMarginM, agent.walls,
                                scratch.visitedPolys);
  }
  agent.wallsCenterM = positionM;
  agent.wallsPoly = agent.poly;
  agent.wallsStale = false;
}

void Crowd::Impl::nearestNeighbours(const CrowdAgent& agent, Vec2 positionM, WorkerScratch& scratch) const {
  detail::AgentGrid::Scratch& nearest = scratch.gridScratch;
  nearest.clear();
  for (uint32_t j : agent.neighbourSlots) {
    if (!present[j]) continue;
    const float distanceM = length({positions[j].x - positionM.x, positions[j].z - positionM.z});
    if (distanceM <= config.neighbourRangeM) nearest.emplace_back(distanceM, j);
  }
  std::sort(nearest.begin(), nearest.end());
  if (nearest.size() > config.maxNeighbours) nearest.resize(config.maxNeighbours);
}

void Crowd::Impl::avoid(uint32_t index, WorkerScratch& scratch, float dtS) {
  CrowdAgent& agent = agents[index];
  const uint32_t slot = index;
  const Vec2 positionM = positions[index];
  std::vector<AvoidanceAgent>& neighbours = scratch.neighbours;
  std::vector<AvoidanceSegment>& segments = scratch.segments;
  if (agent.neighboursStale || (tick + slot) % kNeighbourRefreshTicks == 0) {
    grid.query(positionM, config.neighbourRangeM + kNeighbourMarginM, index, config.maxNeighbours + kSpareNeighbours,
               agent.neighbourSlots, scratch.gridScratch);
    agent.neighboursStale = false;
  }
  nearestNeighbours(agent, positionM, scratch);
  neighbours.clear();
  for (const auto& [distanceM, j] : scratch.gridScratch) {
    neighbours.push_back({positions[j], velocities[j], agents[j].params.radiusM, horizons[j]});
  }
  AvoidanceParams params = config.avoidance;
  params.maxSpeedMps = agent.params.maxSpeedMps;
  const float wallRangeM =
      agent.params.radiusM * 2 + agent.params.maxSpeedMps * std::max(params.obstacleTimeHorizonS, dtS);
  refreshWalls(agent, slot, scratch, wallRangeM);
  segments.clear();
  for (const AvoidanceSegment& wall : agent.walls) {
    if (detail::distanceToSegmentM(positionM, wall.aM, wall.bM) <= wallRangeM) segments.push_back(wall);
  }
  detail::moveSegmentsAway(segments, positionM, kWallToleranceM);
  const AvoidanceAgent self{positionM, agent.velocityMps, agent.params.radiusM, horizons[index]};
  agent.chosenMps = avoidanceVelocity(self, neighbours, segments, agent.desiredMps, params, dtS);
}

void Crowd::Impl::move(CrowdAgent& agent, WorkerScratch& scratch, float dtS) {
  runtime::NavQuery& workerQuery = scratch.query;
  const Vec3 startM = agent.feetM;
  const Vec3 goalM{startM.x + agent.chosenMps.x * dtS, startM.y, startM.z + agent.chosenMps.z * dtS};
  const detail::SurfacePosition moved =
      detail::moveOnSurface(workerQuery, agent.moveFilter, agent.poly, startM, goalM, scratch.crossed);
  if (!moved.ok) {
    refindOnMesh(workerQuery, agent.moveFilter, agent.feetM, agent.poly);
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
    if (agent.atClosedDoor) agent.state = AgentState::Waiting;
  }
  // Only a slowed agent can rest on others (and the neighbour search is left out for the rest).
  agent.mayRest = walking && length(agent.velocityMps) < kRestingSpeedFraction * agent.params.maxSpeedMps;
}

void Crowd::Impl::settleArrivals() {
  for (CrowdAgent& agent : agents) {
    if (!agent.alive) continue;
    updateCrowdedArrival(agent, agent.mayRest);
    if (agent.state == AgentState::Arrived &&
        length({agent.feetM.x - agent.arrivedAtM.x, agent.feetM.z - agent.arrivedAtM.z}) >
            std::max(kArrivedDriftM, agent.params.radiusM)) {
      agent.state = AgentState::Moving;
      agent.arrivedByContact = false;
      agent.needsPath = true;
    }
  }
}

void Crowd::Impl::updateCrowdedArrival(CrowdAgent& agent, bool wantsToWalk) {
  const auto index = static_cast<uint32_t>(&agent - agents.data());
  if (wantsToWalk && !agent.pathPartial &&
      detail::restsOnArrivedAtTarget(agents, index, grid, kArrivalContactGapM, arrivalCandidates,
                                     workers[0]->gridScratch)) {
    agent.state = AgentState::Arrived;
    agent.arrivedAtM = agent.feetM;
    agent.arrivedByContact = true;
    agent.velocityMps = {};
    agent.corridor.resize(1);
  } else if (agent.state == AgentState::Arrived && agent.arrivedByContact &&
             !detail::restsOnArrivedAtTarget(agents, index, grid, kArrivalReleaseGapM, arrivalCandidates,
                                             workers[0]->gridScratch)) {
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
