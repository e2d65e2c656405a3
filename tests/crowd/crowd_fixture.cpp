/// @file crowd_fixture.cpp
/// The Crowd tests' runner (see crowd_fixture.h).

#include "crowd_fixture.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cmath>

#include "nav/crowd/crowd_metrics.h"

namespace nav::crowd::test {

CrowdRunner::CrowdRunner(Crowd& crowd, const runtime::NavMesh& mesh, const nav::test::GridLevel* level,
                         std::vector<AgentId> ids)
    : crowd_(crowd), query_(mesh), level_(level), ids_(std::move(ids)) {
  report_.arrivalTicks.assign(ids_.size(), -1);
}

void CrowdRunner::step() {
  REQUIRE(crowd_.update(kDtS) == CrowdStatus::Ok);
  ++report_.ticks;
  measure();
}

void CrowdRunner::measure() {
  std::vector<AgentView> views;
  for (AgentId id : ids_) views.push_back(crowd_.agent(id).view);
  report_.maxPairPenetrationM = std::max(report_.maxPairPenetrationM, measureOverlaps(views, 0.0f).maxPenetrationM);
  for (size_t i = 0; i < views.size(); ++i) {
    const AgentView& a = views[i];
    report_.maxOffMeshM = std::max(report_.maxOffMeshM, offMeshDistanceM(query_, a.feetM));
    if (level_ != nullptr) {
      const int cx = static_cast<int>(std::floor(a.feetM.x / level_->cellM));
      const int cz = static_cast<int>(std::floor(a.feetM.z / level_->cellM));
      if (!level_->walkable(cx, cz)) ++report_.wallCellVisits;
    }
    if (a.state == AgentState::Arrived && report_.arrivalTicks[i] < 0) report_.arrivalTicks[i] = report_.ticks;
  }
  if (std::all_of(report_.arrivalTicks.begin(), report_.arrivalTicks.end(), [](int t) { return t >= 0; })) {
    report_.lastArrivalTick = *std::max_element(report_.arrivalTicks.begin(), report_.arrivalTicks.end());
  }
}

bool CrowdRunner::allArrived() const {
  return std::all_of(ids_.begin(), ids_.end(),
                     [&](AgentId id) { return crowd_.agent(id).view.state == AgentState::Arrived; });
}

const CrowdReport& CrowdRunner::runUntilArrived(int maxTicks) {
  while (!allArrived() && report_.ticks < maxTicks) step();
  return report_;
}

std::vector<uint32_t> crowdBits(const Crowd& crowd, const std::vector<AgentId>& ids) {
  std::vector<uint32_t> bits;
  for (AgentId id : ids) {
    const AgentView view = crowd.agent(id).view;
    for (float value :
         {view.feetM.x, view.feetM.y, view.feetM.z, view.velocityMps.x, view.velocityMps.z, view.headingRad}) {
      bits.push_back(std::bit_cast<uint32_t>(value));
    }
  }
  return bits;
}

AgentId addAt(Crowd& crowd, const Vec3& feetM, const AgentParams& params) {
  const AddAgentResult added = crowd.addAgent(feetM, 0.0f, params);
  REQUIRE(added.status == CrowdStatus::Ok);
  return added.id;
}

}  // namespace nav::crowd::test
