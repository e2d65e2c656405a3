#pragma once
/// @file crowd_impl.h
/// The Crowd's state: agent slots, the per-thread scratch of the passes (a NavQuery each), the
/// pass pool, and the path requests in flight on a QueryService.
/// Threading: owned by one Crowd. The passes run on `pool`: an agent's step writes only that
/// agent's slot and reads the other agents through the arrays rebuildGrid() filled, so the
/// result does not depend on which thread ran which agent.

#include <cstdint>
#include <future>
#include <memory>
#include <optional>
#include <vector>

#include "agent_grid.h"
#include "nav/crowd/avoidance.h"
#include "nav/crowd/crowd.h"
#include "nav/crowd/density_field.h"
#include "nav/runtime/nav_query.h"
#include "nav/runtime/query_service.h"
#include "task_pool.h"

namespace nav::crowd {

/// A path request of one agent in flight on the QueryService.
struct PendingPathRequest {
  runtime::PathTicket ticket;
  std::future<runtime::PathResponse> response;
  uint32_t targetSerial = 0;  // the agent's targetSerial when it was submitted
  /// A density re-path: taken only when cheaper than the agent's corridor under these costs.
  std::shared_ptr<const runtime::PolyCostOverlay> densityCosts;
};

/// A waypoint of a route (Crowd::setRoute), on the mesh.
struct RoutePoint {
  Vec3 pointM;
  runtime::PolyRef poly;
};

/// One agent slot.
struct CrowdAgent {
  bool alive = false;
  uint32_t generation = 0;  // of the slot; bumped by every add into it
  AgentParams params;
  runtime::QueryFilter moveFilter;  // params.filter with closed doors as walls: moves, nearest points
  runtime::QueryFilter planFilter;  // params.filter planning through closed doors at the wait cost
  runtime::PolyRef poly;            // under the feet
  Vec3 feetM;
  Vec2 velocityMps;
  float headingRad = 0;
  AgentState state = AgentState::Idle;
  bool hasTarget = false;
  uint32_t targetSerial = 0;  // bumped by setTarget and clearTarget: older requests are dropped
  Vec3 targetM;               // on the mesh
  runtime::PolyRef targetPoly;
  std::vector<RoutePoint> route;           // setRoute's waypoints; the target is route[routeNext - 1]
  size_t routeNext = 0;                    // the waypoint after the current target (route.size(): none left)
  std::vector<runtime::PolyRef> corridor;  // corridor[0] is the agent's polygon once planned
  bool pathPartial = false;
  bool needsPath = false;
  bool wantsPath = false;  // planning decided this tick: a path is due
  float sinceRepathS = 0;
  float sinceDensityRepathS = 0;  // since its last density re-path (or its first path)
  float sensedDensityPerM2 = 0;   // what it sensed at the last tick it sensed
  uint32_t densityRepaths = 0;
  bool wantsDensityPath = false;              // planning decided this tick: a density re-path is due
  std::optional<PendingPathRequest> pending;  // on the QueryService
  // The straight path's corners after the agent's position (the start corner dropped), planned
  // on `cornersPoly`; planned again when stale, when the agent is on another polygon, and every
  // kCornerRefreshTicks ticks (staggered by slot).
  std::vector<runtime::PathCorner> corners;
  runtime::PolyRef cornersPoly;
  bool cornersStale = true;
  bool cornersTruncated = false;  // the straight path had more corners than the window
  bool doorAhead = false;         // the corridor crosses a closed door: the corners end at its face
  bool atClosedDoor = false;      // stands at that face, waiting for the door to open
  float remainingM = 1e9f;        // path length to the target at the last tick's steering, metres
  // The wall edges within the avoidance range + kWallMarginM of wallsCenterM, searched from
  // `wallsPoly`; searched again when stale, on another polygon, farther than the margin, and
  // every kWallRefreshTicks ticks (staggered by slot).
  std::vector<AvoidanceSegment> walls;
  Vec2 wallsCenterM;
  runtime::PolyRef wallsPoly;
  bool wallsStale = true;
  // The slots of the neighbour candidates (AgentGrid::query, crowd_update.cpp), searched again
  // every kNeighbourRefreshTicks ticks (staggered by slot) or when stale (a new agent).
  std::vector<uint32_t> neighbourSlots;
  bool neighboursStale = true;
  Vec3 arrivedAtM;                // where it stood when it arrived: the drift is measured from here
  bool arrivedByContact = false;  // Arrived short of the target, resting on agents stopped there
  bool mayRest = false;           // pass 2: walking and slowed, so tested for resting on a pack
  Vec2 desiredMps;                // pass 1's result: path following with the limits
  Vec2 chosenMps;                 // pass 1's result: after avoidance
};

/// What one thread of the passes works with.
struct WorkerScratch {
  WorkerScratch(const runtime::NavMesh& mesh, uint32_t workerIndex) : query(mesh), index(workerIndex) {}
  runtime::NavQuery query;
  uint32_t index = 0;  // of the worker in the pool
  std::vector<runtime::PathCorner> corners;
  std::vector<runtime::PolyRef> crossed;
  detail::AgentGrid::Scratch gridScratch;
  std::vector<AvoidanceAgent> neighbours;
  std::vector<AvoidanceSegment> segments;
  std::vector<runtime::PolyRef> visitedPolys;               // wall search scratch
  uint32_t pathsPlanned = 0;                                // findPath calls of this tick
  uint32_t densityRepaths = 0;                              // density re-paths of this tick
  uint32_t densityPathsTaken = 0;                           // of those, taken
  std::vector<runtime::PolyRef> densityCorridor;            // a density re-path's corridor
  std::vector<std::pair<uint32_t, uint32_t>> overlapPairs;  // separation: pairs (i < j) found
  float deepestOverlapM = 0;                                // separation: deepest overlap seen
};

struct Crowd::Impl {
  Impl(const runtime::NavMesh& mesh, const CrowdConfig& crowdConfig, runtime::QueryService* service);

  runtime::NavQuery query;  // the caller's thread: addAgent, setTarget
  CrowdConfig config;
  runtime::QueryService* paths = nullptr;  // null: paths are planned inline, in the passes
  uint64_t serviceIdBase = 0;              // service agent ids: serviceIdBase + slot + 1
  std::vector<CrowdAgent> agents;
  std::vector<uint32_t> freeSlots;  // removed slots, reused last removed first
  size_t liveCount = 0;
  uint64_t tick = 0;  // update() calls that ran
  detail::TaskPool pool;
  std::vector<std::unique_ptr<WorkerScratch>> workers;  // one a pool thread
  detail::AgentGrid grid;
  DensityField density;                                          // rebuilt every tick while enabled
  std::shared_ptr<const runtime::PolyCostOverlay> densityCosts;  // its overlay (null: none)
  std::vector<DensityAgent> densityAgents;                       // by slot (dead: NaN feet)
  // The agents as the current pass reads them (rebuildGrid), by slot.
  std::vector<Vec2> positions;
  std::vector<Vec2> velocities;
  std::vector<Vec2> blockedWants;           // the desired velocity of the last tick of agents Waiting, else zero
  std::vector<float> horizons;              // AvoidanceAgent::timeHorizonS at the start of the tick
  std::vector<uint8_t> present;             // 1 for a live slot
  std::vector<uint32_t> liveSlots;          // live slots in order: what the passes iterate
  std::vector<uint32_t> arrivalCandidates;  // settleArrivals scratch
  std::vector<std::pair<uint32_t, uint32_t>> overlapPairs;  // separation: all workers' pairs
  runtime::AreaState areaState;                             // of the mesh at the last tick (crowd_doors.cpp)

  /// The live agent `id` names, or null.
  CrowdAgent* find(AgentId id);
  const CrowdAgent* find(AgentId id) const;
  /// Lists the live slots for the passes (agents are added and removed between updates only).
  void collectLiveSlots();
  /// Runs fn(agent, slot, scratch) for every slot collectLiveSlots() listed, on the pool.
  template <class Fn>
  void forEachAgent(Fn&& fn);

  // The update passes (crowd_update.cpp, crowd_paths.cpp).
  void applyPaths(CrowdStats& stats);
  void planPaths(float dtS, CrowdStats& stats);
  void decidePath(CrowdAgent& agent, WorkerScratch& scratch, float dtS);
  void planInline(CrowdAgent& agent, WorkerScratch& scratch);
  void submitPath(CrowdAgent& agent, uint32_t slot, CrowdStats& stats);
  void dropPending(CrowdAgent& agent);
  void steer(CrowdAgent& agent, uint32_t slot, WorkerScratch& scratch, float dtS);
  Vec2 makeWay(const CrowdAgent& agent, uint32_t slot) const;
  /// The agent's own avoidance horizon (AvoidanceAgent::timeHorizonS), from the last tick's steering.
  float ownHorizonS(const CrowdAgent& agent) const;
  void refreshCorners(CrowdAgent& agent, uint32_t slot, WorkerScratch& scratch);
  void refreshWalls(CrowdAgent& agent, uint32_t slot, WorkerScratch& scratch, float rangeM);
  void avoid(uint32_t index, WorkerScratch& scratch, float dtS);
  void nearestNeighbours(const CrowdAgent& agent, Vec2 positionM, WorkerScratch& scratch) const;
  void move(CrowdAgent& agent, WorkerScratch& scratch, float dtS);
  void fixCorridor(CrowdAgent& agent);
  void updateCrowdedArrival(CrowdAgent& agent, bool wantsToWalk);
  void settleArrivals();
  void rebuildGrid();
  // Density-aware re-routing (density_repath.cpp).
  void rebuildDensity();
  runtime::PathOptions pathOptions() const;
  void decideDensityPath(CrowdAgent& agent, uint32_t slot, WorkerScratch& scratch, float dtS);
  void densityRepathInline(CrowdAgent& agent, WorkerScratch& scratch);
  void submitDensityPath(CrowdAgent& agent, uint32_t slot, CrowdStats& stats);
  bool takeDensityPath(CrowdAgent& agent, std::vector<runtime::PolyRef>& corridor, runtime::NavQuery& query,
                       const runtime::PolyCostOverlay* costs);
  // Routes (crowd_routes.cpp).
  void advanceRoutes();
  // Doors and area changes (crowd_doors.cpp).
  void noticeAreaChanges();
  void setFilters(CrowdAgent& agent) const;
  // The overlap projection (separation.cpp).
  void separate(CrowdStats& stats);
  void findOverlaps(uint32_t i, WorkerScratch& scratch);
  bool pushApart(uint32_t i, uint32_t j, WorkerScratch& scratch);
};

/// Points the agent at a new target on the mesh (planned at the next tick); the state is the caller's.
void aimAt(CrowdAgent& agent, const Vec3& pointM, runtime::PolyRef poly);

/// Puts a point whose polygon went stale (a tile swap) back on the mesh (false: none near).
bool refindOnMesh(runtime::NavQuery& query, const runtime::QueryFilter& filter, Vec3& pointM, runtime::PolyRef& poly);

/// How many polygons at the start of `corridor` the agent may walk now: up to the first one a
/// closed door (or an area switched off) takes away under `moveFilter`, in the query's snapshot.
size_t walkablePrefix(runtime::NavQuery& query, const runtime::QueryFilter& moveFilter,
                      std::span<const runtime::PolyRef> corridor);

/// Agents a chunk of a pass holds.
inline constexpr uint32_t kAgentsPerChunk = 32;

template <class Fn>
void Crowd::Impl::forEachAgent(Fn&& fn) {
  pool.run(static_cast<uint32_t>(liveSlots.size()), kAgentsPerChunk,
           [&](uint32_t begin, uint32_t end, uint32_t worker) {
             WorkerScratch& scratch = *workers[worker];
             runtime::SnapshotHold hold(scratch.query);
             for (uint32_t k = begin; k < end; ++k) fn(agents[liveSlots[k]], liveSlots[k], scratch);
           });
}

}  // namespace nav::crowd
