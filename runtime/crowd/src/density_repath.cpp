/// @file density_repath.cpp
/// Density-aware re-routing of the Crowd (docs/crowd.md, "Density"), after the density-based
/// crowd coordination of the seed paper: a density field rebuilt each tick from the agents' feet,
/// sensing round each path-following agent and round a lookahead point on its corridor, a re-path
/// whose A* cost adds weight x density per metre when the sensed density passes a threshold, and
/// the path comparison: the new corridor replaces the agent's only when it costs less than what is
/// left of the agent's corridor, both costed with the same overlay (NavQuery::pathCost).

#include <algorithm>
#include <cmath>
#include <limits>

#include "crowd_impl.h"

namespace nav::crowd {
namespace {

Vec2 xz(const Vec3& v) { return {v.x, v.z}; }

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

bool Crowd::Impl::densityRepathDue(CrowdAgent& agent, uint32_t slot, float dtS) {
  const DensityParams& params = config.density;
  agent.sinceDensityRepathS += dtS;
  if (!params.enabled || !followsPath(agent) || agent.sinceDensityRepathS < params.minRepathIntervalS) return false;
  const runtime::Snapshot* snapshot = query.snapshot();
  if (snapshot == nullptr) return false;
  float sensed = density.densityAroundPerM2(xz(agent.feetM), params.sensingRadiusM, slot);
  const size_t ahead = std::min<size_t>(params.lookaheadPolys, agent.corridor.size() - 1);
  const runtime::PolyRef lookahead = agent.corridor[ahead];
  Vec2 centreM;
  if (polyCentre(*snapshot, lookahead, centreM)) {
    sensed = std::max(sensed, density.densityAroundPerM2(centreM, params.sensingRadiusM, slot));
  }
  agent.sensedDensityPerM2 = sensed;
  return std::isfinite(params.thresholdPerM2) && params.thresholdPerM2 > 0 && sensed > params.thresholdPerM2;
}

void Crowd::Impl::densityRepath(CrowdAgent& agent, CrowdStats& stats) {
  agent.sinceDensityRepathS = 0;
  ++agent.densityRepaths;
  ++stats.densityRepaths;
  ++stats.pathsPlanned;
  const runtime::PathResult path = query.findPath(agent.poly, agent.targetPoly, agent.feetM, agent.targetM,
                                                  agent.params.filter, densityCorridor, pathOptions());
  if (!runtime::hasResult(path.status) || densityCorridor.empty()) return;
  const runtime::PolyCostOverlay* costs = densityCosts.get();
  const runtime::PathCostResult fresh =
      query.pathCost(densityCorridor, agent.feetM, agent.targetM, agent.params.filter, costs);
  const runtime::PathCostResult current =
      query.pathCost(agent.corridor, agent.feetM, agent.targetM, agent.params.filter, costs);
  const bool cheaper = fresh.status == runtime::QueryStatus::Ok &&
                       (current.status != runtime::QueryStatus::Ok || fresh.cost < current.cost);
  if (!cheaper) return;
  agent.corridor.swap(densityCorridor);
  agent.pathPartial = !path.complete();
  ++stats.densityPathsTaken;
}

}  // namespace nav::crowd
