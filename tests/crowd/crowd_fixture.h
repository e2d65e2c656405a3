#pragma once
/// @file crowd_fixture.h
/// Helpers for the Crowd tests: grid levels (tests/runtime/service_fixture.h), a runner that
/// ticks a crowd and measures after every tick how deep any pair overlaps, how far any agent is
/// from the mesh surface and whether one stands in a wall cell, and bit dumps for determinism.

#include <cstdint>
#include <memory>
#include <vector>

#include "nav/crowd/crowd.h"
#include "nav/runtime/nav_query.h"
#include "service_fixture.h"

namespace nav::crowd::test {

/// The tick of the Crowd tests, seconds.
inline constexpr float kDtS = 1.0f / 30.0f;

/// What a run measured.
struct CrowdReport {
  int ticks = 0;                  ///< ticks run
  float maxPairPenetrationM = 0;  ///< deepest pair overlap at the end of any tick, metres
  float maxOffMeshM = 0;          ///< farthest feet point from the mesh surface, metres
  int wallCellVisits = 0;         ///< agent-ticks whose feet were in a wall cell of the level
  int lastArrivalTick = -1;       ///< the tick when the last agent first became Arrived
  std::vector<int> arrivalTicks;  ///< per agent (in the order of `ids`), -1 = never
};

/// Ticks `crowd` and measures (the level tells wall cells apart; the mesh is the level's).
class CrowdRunner {
 public:
  /// A runner over `crowd`, whose agents `ids` walk `level` built into `mesh`.
  CrowdRunner(Crowd& crowd, const runtime::NavMesh& mesh, const nav::test::GridLevel* level, std::vector<AgentId> ids);
  /// One tick and its measurements.
  void step();
  /// Ticks until every agent is Arrived or `maxTicks` ran.
  const CrowdReport& runUntilArrived(int maxTicks);
  /// The measurements so far.
  const CrowdReport& report() const { return report_; }
  /// True when every agent is Arrived now.
  bool allArrived() const;

 private:
  void measure();
  Crowd& crowd_;
  runtime::NavQuery query_;
  const nav::test::GridLevel* level_;
  std::vector<AgentId> ids_;
  CrowdReport report_;
};

/// The feet points' and velocities' bits of `ids` in order.
std::vector<uint32_t> crowdBits(const Crowd& crowd, const std::vector<AgentId>& ids);

/// Adds an agent with its feet at `feetM` (pivot = feet), REQUIREs success.
AgentId addAt(Crowd& crowd, const Vec3& feetM, const AgentParams& params = humanoidAgent());

}  // namespace nav::crowd::test
