#pragma once
/// @file crowd_impl.h
/// The Crowd's state: agent slots, the crowd's NavQuery, and scratch buffers reused every tick.
/// Threading: owned by one Crowd, used from its thread only.

#include <cstdint>
#include <vector>

#include "agent_grid.h"
#include "nav/crowd/avoidance.h"
#include "nav/crowd/crowd.h"
#include "nav/runtime/nav_query.h"

namespace nav::crowd {

/// One agent slot.
struct CrowdAgent {
  bool alive = false;
  uint32_t generation = 0;  // of the slot; bumped by every add into it
  AgentParams params;
  runtime::PolyRef poly;  // under the feet
  Vec3 feetM;
  Vec2 velocityMps;
  float headingRad = 0;
  AgentState state = AgentState::Idle;
  bool hasTarget = false;
  Vec3 targetM;  // on the mesh
  runtime::PolyRef targetPoly;
  std::vector<runtime::PolyRef> corridor;  // corridor[0] is the agent's polygon once planned
  bool pathPartial = false;
  bool needsPath = false;
  float sinceRepathS = 0;
  Vec3 arrivedAtM;                // where it stood when it arrived: the drift is measured from here
  bool arrivedByContact = false;  // Arrived short of the target, resting on agents stopped there
  Vec2 desiredMps;                // pass 1's result: path following with the limits
  Vec2 chosenMps;                 // pass 1's result: after avoidance
};

struct Crowd::Impl {
  explicit Impl(const runtime::NavMesh& mesh, const CrowdConfig& crowdConfig) : query(mesh), config(crowdConfig) {}

  runtime::NavQuery query;
  CrowdConfig config;
  std::vector<CrowdAgent> agents;
  std::vector<uint32_t> freeSlots;  // removed slots, reused last removed first
  size_t liveCount = 0;
  detail::AgentGrid grid;
  // Scratch reused every tick.
  std::vector<runtime::PathCorner> corners;
  std::vector<runtime::PolyRef> crossed;
  std::vector<uint32_t> neighbourIndices;
  std::vector<AvoidanceAgent> neighbours;
  std::vector<AvoidanceSegment> segments;
  std::vector<Vec2> positions;
  std::vector<uint8_t> present;  // 1 for a live slot

  /// The live agent `id` names, or null.
  CrowdAgent* find(AgentId id);
  const CrowdAgent* find(AgentId id) const;

  // The update passes (crowd_update.cpp).
  void planPaths(float dtS, CrowdStats& stats);
  void steer(CrowdAgent& agent, float dtS);
  void avoid(uint32_t index, float dtS);
  void move(CrowdAgent& agent, float dtS);
  void fixCorridor(CrowdAgent& agent);
  void updateCrowdedArrival(CrowdAgent& agent, bool wantsToWalk);
  void rebuildGrid();
  // The overlap projection (separation.cpp).
  void separate(CrowdStats& stats);
};

}  // namespace nav::crowd
