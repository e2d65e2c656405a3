/// @file crowd_paths.cpp
/// The Crowd's paths at the tick boundary: responses of the QueryService applied in slot order,
/// then every agent decides whether a path is due (its first, a refresh after repathIntervalS,
/// a corridor gone stale or left) and plans it inline on its pass thread or submits it to the
/// service, whose response is applied at the start of the next tick.

#include <algorithm>

#include "crowd_impl.h"

namespace nav::crowd {
namespace {

/// The box in which the service puts an agent's feet and target on the mesh (both lie on it).
constexpr Vec3 kRequestHalfExtentsM{0.5f, 1.0f, 0.5f};

bool corridorValid(runtime::NavQuery& query, const std::vector<runtime::PolyRef>& corridor) {
  return std::all_of(corridor.begin(), corridor.end(), [&](runtime::PolyRef ref) { return query.isValid(ref); });
}

/// The agent takes a planned corridor (or, without one, waits).
void takePath(CrowdAgent& agent, bool hasCorridor, bool complete) {
  agent.needsPath = false;
  agent.cornersStale = true;
  agent.wallsStale = true;
  agent.sinceRepathS = 0;
  if (!hasCorridor) {
    agent.corridor.clear();
    agent.state = AgentState::Waiting;
    return;
  }
  agent.pathPartial = !complete;
  if (agent.state != AgentState::Arrived) agent.state = AgentState::Moving;
}

}  // namespace

bool refindOnMesh(runtime::NavQuery& query, const runtime::QueryFilter& filter, Vec3& pointM, runtime::PolyRef& poly) {
  const runtime::NearestPoly nearest = query.findNearestPoly(pointM, {1.0f, 1.0f, 1.0f}, filter);
  if (nearest.status != runtime::QueryStatus::Ok) return false;
  pointM = nearest.point;
  poly = nearest.ref;
  return true;
}

void Crowd::Impl::applyPaths(CrowdStats& stats) {
  for (CrowdAgent& agent : agents) {
    if (!agent.pending) continue;
    if (!config.deterministicPaths &&
        agent.pending->response.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
      continue;
    }
    runtime::PathResponse response = agent.pending->response.get();
    const bool current = agent.alive && agent.hasTarget && agent.pending->targetSerial == agent.targetSerial;
    const std::shared_ptr<const runtime::PolyCostOverlay> requestCosts = std::move(agent.pending->densityCosts);
    agent.pending.reset();
    if (!current) continue;
    if (response.cancelled()) {
      agent.needsPath = true;
      continue;
    }
    ++stats.pathsApplied;
    if (requestCosts) {  // a density re-path: only when cheaper (density_repath.cpp)
      if (response.found() && takeDensityPath(agent, response.corridor, query, requestCosts.get())) {
        agent.pathPartial = !response.complete();
        ++stats.densityPathsTaken;
      }
      continue;
    }
    const bool hasCorridor = response.found() && !response.corridor.empty();
    const bool complete = response.complete();
    if (hasCorridor) agent.corridor = std::move(response.corridor);
    takePath(agent, hasCorridor, complete);
    fixCorridor(agent);
  }
}

void Crowd::Impl::planPaths(float dtS, CrowdStats& stats) {
  for (auto& scratch : workers) scratch->pathsPlanned = scratch->densityRepaths = scratch->densityPathsTaken = 0;
  forEachAgent([&](CrowdAgent& agent, uint32_t slot, WorkerScratch& scratch) {
    decidePath(agent, scratch, dtS);
    decideDensityPath(agent, slot, scratch, dtS);
    if (agent.wantsPath && paths == nullptr) planInline(agent, scratch);
    if (agent.wantsDensityPath && paths == nullptr) densityRepathInline(agent, scratch);
  });
  for (auto& scratch : workers) {
    stats.pathsPlanned += scratch->pathsPlanned;
    stats.densityRepaths += scratch->densityRepaths;
    stats.densityPathsTaken += scratch->densityPathsTaken;
  }
  if (paths == nullptr) return;
  for (uint32_t slot = 0; slot < agents.size(); ++slot) {
    CrowdAgent& agent = agents[slot];
    if (agent.alive && agent.wantsPath) submitPath(agent, slot, stats);
    if (agent.alive && agent.wantsDensityPath) submitDensityPath(agent, slot, stats);
    if (agent.pending) ++stats.pathsPending;
  }
}

void Crowd::Impl::decidePath(CrowdAgent& agent, WorkerScratch& scratch, float dtS) {
  agent.wantsPath = false;
  runtime::NavQuery& q = scratch.query;
  if (!q.isValid(agent.poly)) refindOnMesh(q, agent.moveFilter, agent.feetM, agent.poly);
  if (!agent.hasTarget) return;
  agent.sinceRepathS += dtS;
  if (!q.isValid(agent.targetPoly) && !refindOnMesh(q, agent.moveFilter, agent.targetM, agent.targetPoly)) return;
  if (agent.pending && agent.pending->targetSerial == agent.targetSerial) return;  // in flight (fast mode)
  const bool due = agent.state != AgentState::Arrived && agent.sinceRepathS >= agent.params.repathIntervalS;
  agent.wantsPath = agent.needsPath || due || !corridorValid(q, agent.corridor);
}

void Crowd::Impl::planInline(CrowdAgent& agent, WorkerScratch& scratch) {
  const runtime::PathResult path = scratch.query.findPath(agent.poly, agent.targetPoly, agent.feetM, agent.targetM,
                                                          agent.planFilter, agent.corridor, pathOptions());
  ++scratch.pathsPlanned;
  takePath(agent, runtime::hasResult(path.status), path.complete());
}

void Crowd::Impl::submitPath(CrowdAgent& agent, uint32_t slot, CrowdStats& stats) {
  runtime::PathRequest request;
  request.agentId = serviceIdBase + slot + 1;
  request.start = agent.feetM;
  request.end = agent.targetM;
  request.halfExtents = kRequestHalfExtentsM;
  request.filter = agent.planFilter;
  request.modifiers.funnel = false;    // the crowd follows the corridor's straight path itself
  request.costOverlay = densityCosts;  // null with density off
  dropPending(agent);
  runtime::PendingPath submitted = paths->submit(request);
  agent.pending = PendingPathRequest{submitted.ticket, std::move(submitted.response), agent.targetSerial, nullptr};
  agent.needsPath = false;
  agent.sinceRepathS = 0;
  ++stats.pathsRequested;
}

void Crowd::Impl::dropPending(CrowdAgent& agent) {
  if (!agent.pending) return;
  if (paths != nullptr) paths->cancel(agent.pending->ticket);
  agent.pending.reset();
}

}  // namespace nav::crowd
