/// @file agent_params.cpp
/// AgentParams presets and validation, and the crowd enums' names.

#include <cmath>

#include "nav/crowd/crowd.h"

namespace nav::crowd {
namespace {

bool inRange(float value, float lowExclusive, float highInclusive) {
  return std::isfinite(value) && value > lowExclusive && value <= highInclusive;
}
bool inClosedRange(float value, float low, float high) { return std::isfinite(value) && value >= low && value <= high; }

bool filterValid(const runtime::QueryFilter& filter) {
  if (!(filter.closedDoorCostM >= 0)) return false;
  for (float cost : filter.areaCost) {
    if (!std::isfinite(cost) || cost <= 0) return false;
  }
  return true;
}

}  // namespace

AgentParams humanoidAgent() noexcept { return AgentParams{}; }

AgentParams vehicleAgent() noexcept {
  AgentParams params;
  params.radiusM = 1.0f;
  params.heightM = 1.6f;
  params.maxSpeedMps = 4.0f;
  params.maxAccelerationMps2 = 3.0f;
  params.maxTurnRateDegPerS = 90.0f;
  params.slowDownDistanceM = 4.0f;
  params.pickNextWaypointDistanceM = 1.5f;
  return params;
}

CrowdStatus validateAgentParams(const AgentParams& params) noexcept {
  const bool valid = inRange(params.radiusM, 0, 10) && inRange(params.heightM, 0, 20) &&
                     inRange(params.maxSpeedMps, 0, 50) && inRange(params.maxAccelerationMps2, 0, 1000) &&
                     inRange(params.maxTurnRateDegPerS, 0, 36000) && inRange(params.repathIntervalS, 0, 3600) &&
                     inClosedRange(params.slowDownDistanceM, 0, 1000) &&
                     inClosedRange(params.pickNextWaypointDistanceM, 0, 100) && filterValid(params.filter);
  return valid ? CrowdStatus::Ok : CrowdStatus::InvalidParams;
}

const char* toString(CrowdStatus status) noexcept {
  switch (status) {
    case CrowdStatus::Ok:
      return "ok";
    case CrowdStatus::InvalidInput:
      return "invalid_input";
    case CrowdStatus::InvalidParams:
      return "invalid_params";
    case CrowdStatus::StaleId:
      return "stale_id";
    case CrowdStatus::NotOnMesh:
      return "not_on_mesh";
  }
  return "unknown";
}

const char* toString(AgentState state) noexcept {
  switch (state) {
    case AgentState::Idle:
      return "idle";
    case AgentState::WaitingForPath:
      return "waiting_for_path";
    case AgentState::Moving:
      return "moving";
    case AgentState::Waiting:
      return "waiting";
    case AgentState::Arrived:
      return "arrived";
  }
  return "unknown";
}

}  // namespace nav::crowd
