/// @file c_crowd.cpp
/// The C API's crowd: config and agent parameters, agents by generational id, update, readers.

#include <cmath>
#include <limits>
#include <vector>

#include "c_api_support.h"

using nav::capi::allFinite;
using nav::capi::fail;
using nav::capi::guarded;
using nav::capi::nullArgument;
using nav::capi::succeed;
using nav::crowd::AgentId;
using nav::crowd::CrowdStatus;

namespace {

// The C id of an agent: index low, generation high (0 = none).
// The crowd's id of a C id.

// The nav_status of a crowd call, with a message naming `function` unless Ok.
nav_status crowdStatus(const char* function, CrowdStatus status) noexcept {
  switch (status) {
    case CrowdStatus::Ok:
      return succeed();
    case CrowdStatus::StaleId:
      return fail(NAV_STALE, function, "the agent id names no live agent");
    case CrowdStatus::NotOnMesh:
      return fail(NAV_NOT_FOUND, function, "no polygon near the point");
    case CrowdStatus::InvalidParams:
      return fail(NAV_INVALID_INPUT, function, "an agent parameter is out of range (see nav_agent_params)");
    case CrowdStatus::InvalidInput:
      break;
  }
  return fail(NAV_INVALID_INPUT, function, "a point or dt_s is not finite or out of range");
}

nav_crowd_config defaultConfig() noexcept {
  const nav::crowd::CrowdConfig cpp;
  nav_crowd_config config{};
  config.size = sizeof(nav_crowd_config);
  config.threads = cpp.threads;
  config.max_neighbours = cpp.maxNeighbours;
  config.neighbour_range_m = cpp.neighbourRangeM;
  config.arrival_distance_m = cpp.arrivalDistanceM;
  config.door_wait_cost_m = cpp.doorWaitCostM;
  config.density_enabled = cpp.density.enabled ? 1 : 0;
  return config;
}

nav_agent_params defaultParams() noexcept {
  const nav::crowd::AgentParams cpp = nav::crowd::humanoidAgent();
  nav_agent_params params{};
  params.size = sizeof(nav_agent_params);
  params.radius_m = cpp.radiusM;
  params.height_m = cpp.heightM;
  params.max_speed_mps = cpp.maxSpeedMps;
  params.max_acceleration_mps2 = cpp.maxAccelerationMps2;
  params.max_turn_rate_deg_per_s = cpp.maxTurnRateDegPerS;
  params.repath_interval_s = cpp.repathIntervalS;
  params.slow_down_distance_m = cpp.slowDownDistanceM;
  params.pick_next_waypoint_distance_m = cpp.pickNextWaypointDistanceM;
  params.include_area_mask = cpp.filter.includeAreaMask;
  params.exclude_area_mask = cpp.filter.excludeAreaMask;
  return params;
}

// The crowd's CrowdConfig for a resolved C config (NAV_INVALID_INPUT for a value out of range).
nav_status toCrowdConfig(const nav_crowd_config& in, nav::crowd::CrowdConfig& out) noexcept {
  if (!(in.neighbour_range_m > 0) || !std::isfinite(in.neighbour_range_m) || !(in.arrival_distance_m >= 0) ||
      !std::isfinite(in.arrival_distance_m) || !(in.door_wait_cost_m >= 0)) {
    return fail(NAV_INVALID_INPUT,
                "nav_crowd_create: neighbour_range_m must be > 0, arrival_distance_m >= 0 and door_wait_cost_m >= 0");
  }
  out.threads = in.threads;
  out.maxNeighbours = in.max_neighbours;
  out.neighbourRangeM = in.neighbour_range_m;
  out.arrivalDistanceM = in.arrival_distance_m;
  out.doorWaitCostM = in.door_wait_cost_m;
  out.density.enabled = in.density_enabled != 0;
  return NAV_OK;
}

nav::crowd::AgentParams toAgentParams(const nav_agent_params& in) noexcept {
  nav::crowd::AgentParams out = nav::crowd::humanoidAgent();
  out.radiusM = in.radius_m;
  out.heightM = in.height_m;
  out.maxSpeedMps = in.max_speed_mps;
  out.maxAccelerationMps2 = in.max_acceleration_mps2;
  out.maxTurnRateDegPerS = in.max_turn_rate_deg_per_s;
  out.repathIntervalS = in.repath_interval_s;
  out.slowDownDistanceM = in.slow_down_distance_m;
  out.pickNextWaypointDistanceM = in.pick_next_waypoint_distance_m;
  out.filter.includeAreaMask = in.include_area_mask;
  out.filter.excludeAreaMask = in.exclude_area_mask;
  return out;
}

// One agent's view, or NAV_STALE.
nav_status viewOf(const char* function, const nav_crowd& crowd, nav_agent_id id, nav::crowd::AgentView& view) {
  const nav::crowd::AgentResult agent = crowd.crowd.agent(nav::capi::unpackId<AgentId>(id));
  if (agent.status != CrowdStatus::Ok) return crowdStatus(function, agent.status);
  view = agent.view;
  return NAV_OK;
}

}  // namespace

extern "C" {

nav_status nav_crowd_config_defaults(nav_crowd_config* config) {
  if (config == nullptr) return nullArgument("nav_crowd_config_defaults", "config");
  *config = defaultConfig();
  return succeed();
}

nav_status nav_agent_params_defaults(nav_agent_params* params) {
  if (params == nullptr) return nullArgument("nav_agent_params_defaults", "params");
  *params = defaultParams();
  return succeed();
}

nav_status nav_crowd_create(const nav_mesh* mesh, const nav_crowd_config* config, nav_crowd** out) {
  constexpr const char* kFunction = "nav_crowd_create";
  if (out == nullptr) return nullArgument(kFunction, "out");
  *out = nullptr;
  if (mesh == nullptr) return nullArgument(kFunction, "mesh");
  nav_crowd_config resolved = defaultConfig();
  if (config != nullptr) {
    if (const nav_status status = nav::capi::readSized(kFunction, *config, resolved); status != NAV_OK) return status;
  }
  nav::crowd::CrowdConfig cpp;
  if (const nav_status status = toCrowdConfig(resolved, cpp); status != NAV_OK) return status;
  return guarded(kFunction, [&] {
    *out = new nav_crowd(mesh->mesh, cpp);
    return succeed();
  });
}

void nav_crowd_free(nav_crowd* crowd) {
  try {
    delete crowd;
  } catch (...) {  // the crowd's destructor joins its threads; nothing may escape
  }
}

nav_status nav_crowd_add_agent(nav_crowd* crowd, const float pivot[3], float pivot_height,
                               const nav_agent_params* params, nav_agent_id* out) {
  constexpr const char* kFunction = "nav_crowd_add_agent";
  if (out == nullptr) return nullArgument(kFunction, "out");
  *out = 0;
  if (crowd == nullptr) return nullArgument(kFunction, "crowd");
  if (pivot == nullptr) return nullArgument(kFunction, "pivot");
  if (!allFinite(pivot, 3) || !std::isfinite(pivot_height) || pivot_height < 0) {
    return fail(NAV_INVALID_INPUT, kFunction, "pivot must be finite and pivot_height finite and >= 0");
  }
  nav_agent_params resolved = defaultParams();
  if (params != nullptr) {
    if (const nav_status status = nav::capi::readSized(kFunction, *params, resolved); status != NAV_OK) return status;
  }
  return guarded(kFunction, [&] {
    const nav::crowd::AddAgentResult added =
        crowd->crowd.addAgent({pivot[0], pivot[1], pivot[2]}, pivot_height, toAgentParams(resolved));
    if (added.status == CrowdStatus::Ok) *out = nav::capi::packId(added.id);
    return crowdStatus(kFunction, added.status);
  });
}

nav_status nav_crowd_remove_agent(nav_crowd* crowd, nav_agent_id id) {
  if (crowd == nullptr) return nullArgument("nav_crowd_remove_agent", "crowd");
  return guarded("nav_crowd_remove_agent", [&] {
    return crowdStatus("nav_crowd_remove_agent", crowd->crowd.removeAgent(nav::capi::unpackId<AgentId>(id)));
  });
}

nav_status nav_crowd_set_target(nav_crowd* crowd, nav_agent_id id, const float target[3]) {
  constexpr const char* kFunction = "nav_crowd_set_target";
  if (crowd == nullptr) return nullArgument(kFunction, "crowd");
  if (target == nullptr) return nullArgument(kFunction, "target");
  if (!allFinite(target, 3)) return fail(NAV_INVALID_INPUT, kFunction, "target must be finite");
  return guarded(kFunction, [&] {
    return crowdStatus(kFunction,
                       crowd->crowd.setTarget(nav::capi::unpackId<AgentId>(id), {target[0], target[1], target[2]}));
  });
}

nav_status nav_crowd_clear_target(nav_crowd* crowd, nav_agent_id id) {
  if (crowd == nullptr) return nullArgument("nav_crowd_clear_target", "crowd");
  return guarded("nav_crowd_clear_target", [&] {
    return crowdStatus("nav_crowd_clear_target", crowd->crowd.clearTarget(nav::capi::unpackId<AgentId>(id)));
  });
}

nav_status nav_crowd_update(nav_crowd* crowd, float dt_s) {
  if (crowd == nullptr) return nullArgument("nav_crowd_update", "crowd");
  if (!std::isfinite(dt_s) || dt_s <= 0 || dt_s > 1)
    return fail(NAV_INVALID_INPUT, "nav_crowd_update: dt_s must be in (0, 1]");
  return guarded("nav_crowd_update", [&] { return crowdStatus("nav_crowd_update", crowd->crowd.update(dt_s)); });
}

nav_status nav_crowd_agent_count(const nav_crowd* crowd, size_t* count) {
  if (crowd == nullptr) return nullArgument("nav_crowd_agent_count", "crowd");
  if (count == nullptr) return nullArgument("nav_crowd_agent_count", "count");
  *count = crowd->crowd.agentCount();
  return succeed();
}

nav_status nav_crowd_read_agent_ids(const nav_crowd* crowd, nav_agent_id* ids, size_t max_agents, size_t* count) {
  constexpr const char* kFunction = "nav_crowd_read_agent_ids";
  if (crowd == nullptr) return nullArgument(kFunction, "crowd");
  if (count == nullptr) return nullArgument(kFunction, "count");
  *count = 0;
  if (ids == nullptr && max_agents > 0) return nullArgument(kFunction, "ids (with max_agents > 0)");
  return guarded(kFunction, [&] {
    const std::vector<AgentId> live = crowd->crowd.agentIds();
    *count = live.size();
    for (size_t i = 0; i < live.size() && i < max_agents; ++i) ids[i] = nav::capi::packId(live[i]);
    if (live.size() > max_agents) return fail(NAV_BUFFER_TOO_SMALL, kFunction, "ids is too small: *count are needed");
    return succeed();
  });
}

nav_status nav_crowd_read_agents(const nav_crowd* crowd, float* positions_xyz, float* velocities_xz, uint8_t* states,
                                 size_t max_agents, size_t* count) {
  constexpr const char* kFunction = "nav_crowd_read_agents";
  if (crowd == nullptr) return nullArgument(kFunction, "crowd");
  if (count == nullptr) return nullArgument(kFunction, "count");
  *count = 0;
  if (max_agents > 0) {
    if (positions_xyz == nullptr) return nullArgument(kFunction, "positions_xyz (with max_agents > 0)");
    if (velocities_xz == nullptr) return nullArgument(kFunction, "velocities_xz (with max_agents > 0)");
    if (states == nullptr) return nullArgument(kFunction, "states (with max_agents > 0)");
  }
  return guarded(kFunction, [&] {
    const std::vector<AgentId> live = crowd->crowd.agentIds();
    *count = live.size();
    for (size_t i = 0; i < live.size() && i < max_agents; ++i) {
      const nav::crowd::AgentView view = crowd->crowd.agent(live[i]).view;
      positions_xyz[3 * i + 0] = view.feetM.x;
      positions_xyz[3 * i + 1] = view.feetM.y;
      positions_xyz[3 * i + 2] = view.feetM.z;
      velocities_xz[2 * i + 0] = view.velocityMps.x;
      velocities_xz[2 * i + 1] = view.velocityMps.z;
      states[i] = static_cast<uint8_t>(view.state);
    }
    if (live.size() > max_agents)
      return fail(NAV_BUFFER_TOO_SMALL, kFunction, "the arrays are too small: *count agents are needed");
    return succeed();
  });
}

nav_status nav_crowd_agent_state(const nav_crowd* crowd, nav_agent_id id, uint8_t* state) {
  if (crowd == nullptr) return nullArgument("nav_crowd_agent_state", "crowd");
  if (state == nullptr) return nullArgument("nav_crowd_agent_state", "state");
  return guarded("nav_crowd_agent_state", [&] {
    nav::crowd::AgentView view;
    if (const nav_status status = viewOf("nav_crowd_agent_state", *crowd, id, view); status != NAV_OK) return status;
    *state = static_cast<uint8_t>(view.state);
    return succeed();
  });
}

nav_status nav_crowd_agent_position(const nav_crowd* crowd, nav_agent_id id, float position_xyz[3],
                                    float velocity_xz[2]) {
  constexpr const char* kFunction = "nav_crowd_agent_position";
  if (crowd == nullptr) return nullArgument(kFunction, "crowd");
  if (position_xyz == nullptr) return nullArgument(kFunction, "position_xyz");
  if (velocity_xz == nullptr) return nullArgument(kFunction, "velocity_xz");
  return guarded(kFunction, [&] {
    nav::crowd::AgentView view;
    if (const nav_status status = viewOf(kFunction, *crowd, id, view); status != NAV_OK) return status;
    position_xyz[0] = view.feetM.x;
    position_xyz[1] = view.feetM.y;
    position_xyz[2] = view.feetM.z;
    velocity_xz[0] = view.velocityMps.x;
    velocity_xz[1] = view.velocityMps.z;
    return succeed();
  });
}

}  // extern "C"
