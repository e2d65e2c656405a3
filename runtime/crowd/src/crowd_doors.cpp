/// @file crowd_doors.cpp
/// The crowd at doors and runtime area changes. An agent plans through a closed door at
/// CrowdConfig::doorWaitCostM (so a detour shorter than that wins), walks to the door's face
/// (its corners end where its corridor meets the first closed polygon), waits there, and walks on
/// when the door opens. When the mesh's area state changes (a door closes, an area is switched
/// off) every agent with a target plans again, so that it may take a cheaper way round.

#include <cmath>
#include <limits>

#include "crowd_impl.h"

namespace nav::crowd {

size_t walkablePrefix(runtime::NavQuery& query, const runtime::QueryFilter& moveFilter,
                      std::span<const runtime::PolyRef> corridor) {
  if (corridor.empty()) return 0;
  query.isValid(corridor.front());  // pins the current snapshot
  const runtime::Snapshot* snapshot = query.snapshot();
  if (snapshot == nullptr) return corridor.size();
  const runtime::AreaState& state = snapshot->areaState();
  if (state.closedDoorMask == 0 && state.disabledAreaMask == 0) return corridor.size();
  const uint64_t closed = state.closedDoorMask | state.disabledAreaMask | moveFilter.excludeAreaMask;
  for (size_t i = 0; i < corridor.size(); ++i) {
    const Poly* poly = snapshot->polyOf(corridor[i]).second;
    if (poly != nullptr && poly->area < kAreaCount && ((closed >> poly->area) & 1u) != 0) return i;
  }
  return corridor.size();
}

void Crowd::Impl::setFilters(CrowdAgent& agent) const {
  agent.moveFilter = agent.params.filter;
  agent.moveFilter.closedDoorCostM = std::numeric_limits<float>::infinity();
  agent.planFilter = agent.params.filter;
  agent.planFilter.closedDoorCostM =
      std::fmin(agent.params.filter.closedDoorCostM, std::fmax(config.doorWaitCostM, 0.0f));
}

void Crowd::Impl::noticeAreaChanges() {
  query.isValid(runtime::PolyRef{});  // pins the current snapshot
  const runtime::Snapshot* snapshot = query.snapshot();
  if (snapshot == nullptr || snapshot->areaState() == areaState) return;
  areaState = snapshot->areaState();
  for (const uint32_t slot : liveSlots) {
    CrowdAgent& agent = agents[slot];
    agent.cornersStale = true;
    if (agent.hasTarget && agent.state != AgentState::Arrived) agent.needsPath = true;
  }
}

}  // namespace nav::crowd
