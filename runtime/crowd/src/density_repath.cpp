/// @file density_repath.cpp
/// Density-aware re-routing of the Crowd (docs/crowd.md, "Density"), after the density-based
/// crowd coordination of the seed paper: a density field rebuilt each tick from the agents' feet,
/// sensing round each path-following agent and round a lookahead point on its corridor, a re-path
/// whose A* cost adds weight x density per metre when the sensed density passes a threshold, and
/// the path comparison: the new corridor replaces the agent's only when it costs less than what is
/// left of the agent's corridor, both costed with the same overlay (NavQuery::pathCost). Inline,
/// the decision and the re-path run on the pass threads (each agent writes only its own slot);
/// on a QueryService the re-path is a request carrying the tick's overlay, superseding the
/// agent's pending density request, and compared when its response is applied.

#include <algorithm>
#include <cmath>
#include <limits>

#include "crowd_impl.h"
#include "vec2_math.h"

namespace nav::crowd {
namespace {

/// Ticks between an agent's density sensings (staggered by slot): a tenth of a second or so at
/// 30 ticks a second, quick against minRepathIntervalS.
constexpr uint64_t kSenseTicks = 4;

/// The XZ centre (vertex mean) of polygon `ref`; false when the snapshot does not hold it.
bool polyCentre(const runtime::Snapshot& snapshot, runtime::PolyRef ref, Vec2& centreM) {
  const auto [tile, poly] = snapshot.polyOf(ref);
  if (tile == nullptr || poly->vertCount == 0) return false;
  float x = 0, z = 0;
  for (int i = 0; i < poly->vertCount; ++i) {
    x += tile->verts[poly->verts[i]].x;
    z += tile->verts[poly->verts[i]].z;
  }
  centreM = {x / static_cast<float>(poly->vertCount), z / static_cast<float>(poly->vertCount)};
  return true;
}

/// True for an agent that follows a path (moving, or blocked while it wants to move).
bool followsPath(const CrowdAgent& agent) {
  return agent.hasTarget && !agent.corridor.empty() &&
         (agent.state == AgentState::Moving || agent.state == AgentState::Waiting);
}

}  // namespace

const DensityField& Crowd::densityField() const noexcept { return impl_->density; }

void Crowd::Impl::rebuildDensity() {
  densityCosts.reset();
  if (!config.density.enabled) return;
  query.isValid({});  // pins the current snapshot, which the field reads
  const runtime::Snapshot* snapshot = query.snapshot();
  if (snapshot == nullptr) return;
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  densityAgents.resize(agents.size());
  for (size_t i = 0; i < agents.size(); ++i) {
    const CrowdAgent& agent = agents[i];
    densityAgents[i] = agent.alive ? DensityAgent{agent.feetM, agent.poly} : DensityAgent{{kNaN, kNaN, kNaN}, {}};
  }
  density.rebuild(*snapshot, densityAgents);
  densityCosts = density.costOverlay(config.density.costWeight, config.density.smoothingRadiusM);
}

runtime::PathOptions Crowd::Impl::pathOptions() const {
  runtime::PathOptions options;
  options.costOverlay = densityCosts.get();
  return options;
}

void Crowd::Impl::decideDensityPath(CrowdAgent& agent, uint32_t slot, WorkerScratch& scratch, float dtS) {
  const DensityParams& params = config.density;
  agent.wantsDensityPath = false;
  agent.sinceDensityRepathS += dtS;
  if (!densityCosts || agent.wantsPath || !followsPath(agent) ||
      agent.sinceDensityRepathS < params.minRepathIntervalS) {
    return;
  }
  if (agent.pending && !agent.pending->densityCosts) return;  // an ordinary plan is in flight
  if ((tick + slot) % kSenseTicks != 0) return;
  const runtime::Snapshot* snapshot = scratch.query.snapshot();
  if (snapshot == nullptr) return;
  float sensed = density.densityAroundPerM2(xz(agent.feetM), params.sensingRadiusM, slot);
  const size_t ahead = std::min<size_t>(params.lookaheadPolys, agent.corridor.size() - 1);
  Vec2 centreM;
  if (polyCentre(*snapshot, agent.corridor[ahead], centreM)) {
    sensed = std::max(sensed, density.densityAroundPerM2(centreM, params.sensingRadiusM, slot));
  }
  agent.sensedDensityPerM2 = sensed;
  if (!(std::isfinite(params.thresholdPerM2) && params.thresholdPerM2 > 0 && sensed > params.thresholdPerM2)) return;
  // A crowd round the target itself cannot be walked round (a convergence on one point): the
  // agent re-paths only for crowds on the way.
  agent.wantsDensityPath =
      density.densityAroundPerM2(xz(agent.targetM), params.sensingRadiusM, slot) <= params.thresholdPerM2;
}

bool Crowd::Impl::takeDensityPath(CrowdAgent& agent, std::vector<runtime::PolyRef>& corridor, runtime::NavQuery& q,
                                  const runtime::PolyCostOverlay* costs) {
  // The agent may have walked on since the path was asked for: compare from its polygon on.
  const auto from = std::find(corridor.begin(), corridor.end(), agent.poly);
  if (from == corridor.end()) return false;
  corridor.erase(corridor.begin(), from);
  const runtime::PathCostResult fresh = q.pathCost(corridor, agent.feetM, agent.targetM, agent.planFilter, costs);
  const runtime::PathCostResult current =
      q.pathCost(agent.corridor, agent.feetM, agent.targetM, agent.planFilter, costs);
  const bool cheaper = fresh.status == runtime::QueryStatus::Ok &&
                       (current.status != runtime::QueryStatus::Ok || fresh.cost < current.cost);
  if (cheaper) agent.corridor.swap(corridor);
  return cheaper;
}

void Crowd::Impl::densityRepathInline(CrowdAgent& agent, WorkerScratch& scratch) {
  agent.sinceDensityRepathS = 0;
  ++agent.densityRepaths;
  ++scratch.densityRepaths;
  ++scratch.pathsPlanned;
  const runtime::PathResult path = scratch.query.findPath(agent.poly, agent.targetPoly, agent.feetM, agent.targetM,
                                                          agent.planFilter, scratch.densityCorridor, pathOptions());
  if (!runtime::hasResult(path.status) || scratch.densityCorridor.empty()) return;
  if (!takeDensityPath(agent, scratch.densityCorridor, scratch.query, densityCosts.get())) return;
  agent.pathPartial = !path.complete();
  ++scratch.densityPathsTaken;
}

void Crowd::Impl::submitDensityPath(CrowdAgent& agent, uint32_t slot, CrowdStats& stats) {
  // submitPath supersedes the agent's pending density request (the service cancels it); an
  // ordinary refresh stays as due as it was.
  const float sinceRepathS = agent.sinceRepathS;
  const bool needsPath = agent.needsPath;
  submitPath(agent, slot, stats);
  agent.sinceRepathS = sinceRepathS;
  agent.needsPath = needsPath;
  if (agent.pending) agent.pending->densityCosts = densityCosts;
  agent.sinceDensityRepathS = 0;
  ++agent.densityRepaths;
  ++stats.densityRepaths;
}

}  // namespace nav::crowd
