/// @file crowd.cpp
/// Crowd: adding, removing and targeting agents, and reading them (see crowd.h). The update
/// passes are in crowd_update.cpp.

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <thread>

#include "crowd_impl.h"

namespace nav::crowd {
namespace {

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

/// Vertical half extent of the feet search: less than a storey, so a pivot finds its own floor.
float feetSearchHalfHeightM(const AgentParams& params) { return std::min(params.heightM * 0.5f, 1.0f); }

/// The box in which a target is put on the mesh.
constexpr Vec3 kTargetHalfExtentsM{2.0f, 4.0f, 2.0f};
/// Most threads a crowd's pool starts.
constexpr uint32_t kMaxThreads = 64;

uint32_t resolveThreads(uint32_t threads) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  return std::min(threads, kMaxThreads);
}

/// A base for the service agent ids of each new crowd, so that crowds sharing a service never
/// supersede each other's requests.
uint64_t nextServiceIdBase() {
  static std::atomic<uint64_t> crowds{0};
  return (crowds.fetch_add(1) + 1) << 32;
}

}  // namespace

CrowdAgent* Crowd::Impl::find(AgentId id) {
  if (id.index >= agents.size()) return nullptr;
  CrowdAgent& agent = agents[id.index];
  return agent.alive && agent.generation == id.generation ? &agent : nullptr;
}

const CrowdAgent* Crowd::Impl::find(AgentId id) const { return const_cast<Impl*>(this)->find(id); }

Crowd::Impl::Impl(const runtime::NavMesh& mesh, const CrowdConfig& crowdConfig, runtime::QueryService* service)
    : query(mesh), config(crowdConfig), paths(service), serviceIdBase(nextServiceIdBase()),
      pool(resolveThreads(crowdConfig.threads)), density(crowdConfig.density.cellSizeM) {
  for (uint32_t worker = 0; worker < pool.threadCount(); ++worker)
    workers.push_back(std::make_unique<WorkerScratch>(mesh, worker));
}

Crowd::Crowd(const runtime::NavMesh& mesh, const CrowdConfig& config)
    : impl_(std::make_unique<Impl>(mesh, config, nullptr)) {}

Crowd::Crowd(runtime::QueryService& paths, const runtime::NavMesh& mesh, const CrowdConfig& config)
    : impl_(std::make_unique<Impl>(mesh, config, &paths)) {}

Crowd::~Crowd() {
  for (CrowdAgent& agent : impl_->agents) impl_->dropPending(agent);
}

uint32_t Crowd::threadCount() const noexcept { return impl_->pool.threadCount(); }

bool Crowd::pathsOnService() const noexcept { return impl_->paths != nullptr; }

AddAgentResult Crowd::addAgent(const Vec3& pivotM, float pivotHeightAboveFeetM, const AgentParams& params) {
  AddAgentResult result;
  if (!finite(pivotM) || !std::isfinite(pivotHeightAboveFeetM) || pivotHeightAboveFeetM < 0) return result;
  if (validateAgentParams(params) != CrowdStatus::Ok) {
    result.status = CrowdStatus::InvalidParams;
    return result;
  }
  const Vec3 feetGuessM{pivotM.x, pivotM.y - pivotHeightAboveFeetM, pivotM.z};
  const float horizontalM = std::max(params.radiusM, 0.5f);
  const Vec3 halfExtentsM{horizontalM, feetSearchHalfHeightM(params), horizontalM};
  runtime::QueryFilter feetFilter = params.filter;  // the feet stand on open polygons only
  feetFilter.closedDoorCostM = std::numeric_limits<float>::infinity();
  const runtime::NearestPoly nearest = impl_->query.findNearestPoly(feetGuessM, halfExtentsM, feetFilter);
  if (nearest.status != runtime::QueryStatus::Ok) {
    result.status =
        nearest.status == runtime::QueryStatus::InvalidInput ? CrowdStatus::InvalidInput : CrowdStatus::NotOnMesh;
    return result;
  }
  uint32_t index = static_cast<uint32_t>(impl_->agents.size());
  if (!impl_->freeSlots.empty()) {
    index = impl_->freeSlots.back();
    impl_->freeSlots.pop_back();
  } else {
    impl_->agents.emplace_back();
  }
  CrowdAgent& agent = impl_->agents[index];
  const uint32_t generation = agent.generation + 1 == 0 ? 1 : agent.generation + 1;
  agent = CrowdAgent{};
  agent.alive = true;
  agent.generation = generation;
  agent.params = params;
  impl_->setFilters(agent);
  agent.poly = nearest.ref;
  agent.feetM = nearest.point;
  ++impl_->liveCount;
  result.status = CrowdStatus::Ok;
  result.id = {index, generation};
  return result;
}

CrowdStatus Crowd::removeAgent(AgentId id) {
  CrowdAgent* agent = impl_->find(id);
  if (agent == nullptr) return CrowdStatus::StaleId;
  agent->alive = false;
  agent->corridor.clear();
  impl_->dropPending(*agent);
  impl_->freeSlots.push_back(id.index);
  --impl_->liveCount;
  return CrowdStatus::Ok;
}

CrowdStatus Crowd::setTarget(AgentId id, const Vec3& targetM) {
  CrowdAgent* agent = impl_->find(id);
  if (agent == nullptr) return CrowdStatus::StaleId;
  if (!finite(targetM)) return CrowdStatus::InvalidInput;
  const runtime::NearestPoly nearest = impl_->query.findNearestPoly(targetM, kTargetHalfExtentsM, agent->planFilter);
  if (nearest.status != runtime::QueryStatus::Ok) return CrowdStatus::NotOnMesh;
  agent->route.clear();
  agent->routeNext = 0;
  aimAt(*agent, nearest.point, nearest.ref);
  agent->state = AgentState::WaitingForPath;
  return CrowdStatus::Ok;
}

CrowdStatus Crowd::setRoute(AgentId id, std::span<const Vec3> waypointsM) {
  CrowdAgent* agent = impl_->find(id);
  if (agent == nullptr) return CrowdStatus::StaleId;
  if (waypointsM.empty() || !std::all_of(waypointsM.begin(), waypointsM.end(), finite))
    return CrowdStatus::InvalidInput;
  std::vector<RoutePoint> route;
  route.reserve(waypointsM.size());
  for (const Vec3& waypointM : waypointsM) {
    const runtime::NearestPoly nearest =
        impl_->query.findNearestPoly(waypointM, kTargetHalfExtentsM, agent->planFilter);
    if (nearest.status != runtime::QueryStatus::Ok) return CrowdStatus::NotOnMesh;
    route.push_back({nearest.point, nearest.ref});
  }
  agent->route = std::move(route);
  agent->routeNext = 1;
  aimAt(*agent, agent->route[0].pointM, agent->route[0].poly);
  agent->state = AgentState::WaitingForPath;
  return CrowdStatus::Ok;
}

CrowdStatus Crowd::setFilter(AgentId id, const runtime::QueryFilter& filter) {
  CrowdAgent* agent = impl_->find(id);
  if (agent == nullptr) return CrowdStatus::StaleId;
  AgentParams params = agent->params;
  params.filter = filter;
  if (validateAgentParams(params) != CrowdStatus::Ok) return CrowdStatus::InvalidParams;
  agent->params = params;
  impl_->setFilters(*agent);
  agent->cornersStale = true;
  if (agent->hasTarget) agent->needsPath = true;
  return CrowdStatus::Ok;
}

CrowdStatus Crowd::clearTarget(AgentId id) {
  CrowdAgent* agent = impl_->find(id);
  if (agent == nullptr) return CrowdStatus::StaleId;
  agent->hasTarget = false;
  agent->route.clear();
  agent->routeNext = 0;
  ++agent->targetSerial;
  impl_->dropPending(*agent);
  agent->needsPath = false;
  agent->pathPartial = false;
  agent->corridor.clear();
  agent->velocityMps = {};
  agent->desiredMps = {};
  agent->chosenMps = {};
  agent->state = AgentState::Idle;
  return CrowdStatus::Ok;
}

AgentResult Crowd::agent(AgentId id) const {
  AgentResult result;
  const CrowdAgent* agent = impl_->find(id);
  if (agent == nullptr) return result;
  result.status = CrowdStatus::Ok;
  result.view = {agent->feetM,       agent->velocityMps, agent->headingRad, agent->state,
                 agent->pathPartial, agent->poly,        agent->params};
  result.view.sensedDensityPerM2 = agent->sensedDensityPerM2;
  result.view.densityRepaths = agent->densityRepaths;
  result.view.atClosedDoor = agent->atClosedDoor;
  return result;
}

size_t Crowd::agentCount() const noexcept { return impl_->liveCount; }

std::vector<AgentId> Crowd::agentIds() const {
  std::vector<AgentId> ids;
  for (uint32_t i = 0; i < impl_->agents.size(); ++i) {
    if (impl_->agents[i].alive) ids.push_back({i, impl_->agents[i].generation});
  }
  return ids;
}

}  // namespace nav::crowd
