#pragma once
/// @file crowd.h
/// Crowd: agents that walk a NavMesh. Each agent follows the straight path of its corridor,
/// avoids its neighbours and the walls near it with avoidanceVelocity(), and moves along the
/// mesh surface, routing round packed areas (DensityParams, density_field.h). docs/crowd.md
/// explains the agent model, the update passes and the density re-routing.
///
/// Units: metres, seconds, metres per second, degrees per second for turn rates. +Y is up.
///
/// Threading: a Crowd is driven from one thread. Every member function, including the readers
/// (agent(), agentCount()), must be called from that thread or be otherwise serialised with
/// update(); what agent() returns is a copy, valid between ticks. update() runs its passes on
/// the crowd's own pool of CrowdConfig::threads threads (the caller's among them) and returns
/// when they are done. Paths are planned inline in those passes, or asynchronously on a
/// QueryService given at construction: a request submitted at one tick is applied at the start of
/// the next. The NavMesh may be changed (tiles swapped) from other threads at any time: the
/// crowd's NavQuerys read snapshots as NavQuery does, and corridors with stale refs are planned
/// again. Deterministic: the same calls with the same arguments give bit-identical agent states,
/// whatever the thread count and the service's worker count (unless
/// CrowdConfig::deterministicPaths is off), as long as the mesh is changed only between updates.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "nav/crowd/avoidance.h"
#include "nav/crowd/density_field.h"
#include "nav/format/geometry.h"
#include "nav/runtime/nav_mesh.h"
#include "nav/runtime/poly_ref.h"
#include "nav/runtime/query_filter.h"
#include "nav/runtime/query_service.h"

namespace nav::crowd {

/// What a crowd call did.
enum class CrowdStatus : uint8_t {
  Ok = 0,         ///< done
  InvalidInput,   ///< a NaN or infinite point or dt, or a negative pivot height
  InvalidParams,  ///< an AgentParams field out of range (validateAgentParams)
  StaleId,        ///< the AgentId names no live agent (removed, or never issued)
  NotOnMesh,      ///< no polygon near the point (addAgent: the feet point; setTarget: the target)
};

/// A short lower-case name of `status` ("ok", "stale_id", ...), for logs.
const char* toString(CrowdStatus status) noexcept;

/// How an agent moves. Threading: plain data.
struct AgentParams {
  float radiusM = 0.3f;                    ///< disc radius, metres, (0, 10]
  float heightM = 1.8f;                    ///< standing height, metres, (0, 20]
  float maxSpeedMps = 1.4f;                ///< top speed, m/s, (0, 50]
  float maxAccelerationMps2 = 6.0f;        ///< most change of speed a second, m/s^2, (0, 1000]
  float maxTurnRateDegPerS = 720.0f;       ///< most change of heading a second, deg/s, (0, 36000]
  float repathIntervalS = 2.0f;            ///< seconds between path refreshes, (0, 3600]
  float slowDownDistanceM = 1.0f;          ///< decelerates within this of the final target, [0, 1000]
  float pickNextWaypointDistanceM = 0.3f;  ///< a corner this close is passed, metres, [0, 100]
  runtime::QueryFilter filter;             ///< polygons it may walk on, and their costs
};

/// A walking person: 0.3 m radius, 1.8 m tall, 1.4 m/s, turns quickly (the defaults).
AgentParams humanoidAgent() noexcept;
/// A small vehicle: 1 m radius, 1.6 m tall, 4 m/s, 3 m/s^2, turns at 90 deg/s, slows down within
/// 4 m of the target, passes corners within 1.5 m.
AgentParams vehicleAgent() noexcept;
/// Ok when every field is finite and inside the range its comment gives, else InvalidParams.
CrowdStatus validateAgentParams(const AgentParams& params) noexcept;

/// A generational handle to an agent: a removed agent's id is rejected (StaleId) even when its
/// slot holds a newer agent. Threading: a plain value.
struct AgentId {
  uint32_t index = 0;       ///< slot of the agent
  uint32_t generation = 0;  ///< generation of the slot when the agent was added (0 = null id)
  friend bool operator==(const AgentId&, const AgentId&) = default;
};

/// What an agent does.
enum class AgentState : uint8_t {
  Idle = 0,        ///< no target
  WaitingForPath,  ///< has a target, its path is planned at the next tick
  Moving,          ///< follows its path
  Waiting,         ///< has a path but cannot move (blocked), or stands at the end of a partial path
  Arrived,         ///< stands at its target
};

/// A short lower-case name of `state` ("idle", "moving", ...), for logs.
const char* toString(AgentState state) noexcept;

/// An agent as it is between ticks (a copy).
struct AgentView {
  Vec3 feetM;                           ///< feet point, on the mesh surface, metres
  Vec2 velocityMps;                     ///< velocity of the last tick (XZ), m/s
  float headingRad = 0;                 ///< facing, radians from +x towards +z
  AgentState state = AgentState::Idle;  ///< what it does
  bool pathPartial = false;             ///< its path ends short of the target (another island): it
                                        ///< walks as close as it can, then Waiting
  runtime::PolyRef poly;                ///< polygon under its feet
  AgentParams params;                   ///< its parameters
  float sensedDensityPerM2 = 0;         ///< the density it sensed at the last tick it sensed, agents/m^2
  uint32_t densityRepaths = 0;          ///< its density re-paths since it was added
  bool atClosedDoor = false;            ///< Waiting at the face of a closed door its path goes through
};

/// Result of addAgent.
struct AddAgentResult {
  CrowdStatus status = CrowdStatus::InvalidInput;  ///< Ok, InvalidInput, InvalidParams, NotOnMesh
  AgentId id;                                      ///< the new agent (null unless Ok)
};

/// Result of Crowd::agent.
struct AgentResult {
  CrowdStatus status = CrowdStatus::StaleId;  ///< Ok or StaleId
  AgentView view;                             ///< the agent (default unless Ok)
};

/// Density-aware re-routing (docs/crowd.md, "Density"): each tick the crowd rebuilds a
/// DensityField from the agents' feet; an agent following a path senses the density round itself
/// and round a point lookaheadPolys corridor polygons ahead, and above thresholdPerM2 plans a
/// path whose A* cost adds costWeight x density per metre, which it takes only when it costs
/// less than what is left of its own corridor under the same costs. Every other plan of the crowd
/// uses the same costs while enabled. A field out of its range (NaN included) turns the part it
/// drives off: no sensing for a radius or threshold that is not positive and finite, no extra
/// cost for a weight that is not. Threading: plain data.
struct DensityParams {
  bool enabled = true;           ///< sense density and route round packed areas
  float sensingRadiusM = 2.0f;   ///< radius of the sensing circles, metres, (0, 100]
  uint32_t lookaheadPolys = 10;  ///< the lookahead point: centre of the corridor polygon this many ahead (or the last)
  float thresholdPerM2 = 1.0f;   ///< sensed density above which a re-path is planned, agents/m^2
  float costWeight = 1.0f;       ///< extra cost per metre per agent/m^2 of a polygon's density
  float minRepathIntervalS = 1.0f;  ///< least time between two density re-paths of one agent, seconds
  float cellSizeM = 1.0f;           ///< side of the density field's sensing cells, metres (>= 0.1)
  /// A polygon of less area than a disc of this radius costs the density round its centre within
  /// it, not its own agents / area (so a small polygon with one agent is no crowd), metres.
  float smoothingRadiusM = 1.0f;
};

/// Crowd-wide settings. Threading: plain data.
struct CrowdConfig {
  /// The solver's horizons and pass-right bias (its maxSpeedMps is each agent's own).
  AvoidanceParams avoidance{.keepRightBias = 0.5f};
  uint32_t maxNeighbours = 10;         ///< neighbours an agent avoids, nearest first
  float neighbourRangeM = 4.0f;        ///< farthest neighbour, centre to centre, metres
  float separationSlackM = 0.02f;      ///< pairs overlapping by more are pushed apart after moving
  uint32_t separationIterations = 16;  ///< passes of the pairwise projection a tick
  float arrivalDistanceM = 0.05f;      ///< an agent this close to its target has arrived, metres
  uint32_t threads = 0;                ///< threads of the passes, the caller's included: 0 = one a core
  /// Paths on a QueryService: true, a request submitted at one tick is applied at the start of
  /// the next, update() waiting for it if need be (deterministic); false, a response is applied at
  /// the first tick that finds it ready (update() never waits; the timing decides the result).
  bool deterministicPaths = true;
  DensityParams density;  ///< density-aware re-routing
  /// What waiting at a closed door costs an agent's plan, metres (QueryFilter::closedDoorCostM):
  /// a way round that is longer by less than this is taken; otherwise the agent walks to the
  /// door, waits there (state Waiting) and walks on when it opens. Infinity: closed doors are walls
  /// (the path ends before the door, and a re-path after the door opens goes through it).
  float doorWaitCostM = 30.0f;
};

/// Counters of the last update(), for tests and tuning.
struct CrowdStats {
  uint32_t pathsPlanned = 0;       ///< paths planned inline (findPath calls), density re-paths included
  uint32_t pathsRequested = 0;     ///< path requests submitted to the QueryService, density re-paths included
  uint32_t pathsApplied = 0;       ///< QueryService responses applied to agents
  uint32_t pathsPending = 0;       ///< requests still in flight when update() returned
  uint32_t densityRepaths = 0;     ///< paths planned or requested because an agent sensed density above the threshold
  uint32_t densityPathsTaken = 0;  ///< density re-paths cheaper than the agent's corridor (taken)
  uint32_t separatedPairs = 0;     ///< pair projections applied
  float maxOverlapBeforeSeparationM = 0;  ///< deepest pair overlap after moving, before separating
};

/// Agents on one NavMesh (which must outlive the crowd).
class Crowd {
 public:
  /// A crowd on `mesh` whose paths are planned inline, in update()'s passes.
  explicit Crowd(const runtime::NavMesh& mesh, const CrowdConfig& config = {});
  /// A crowd on `mesh` whose paths are planned on `paths` (a service over the same mesh, which
  /// must outlive the crowd); requests carry agent ids, so a newer request of an agent supersedes
  /// its pending one.
  Crowd(runtime::QueryService& paths, const runtime::NavMesh& mesh, const CrowdConfig& config = {});
  ~Crowd();
  Crowd(const Crowd&) = delete;
  Crowd& operator=(const Crowd&) = delete;

  /// Adds an agent whose pivot (e.g. the character's centre) is `pivotHeightAboveFeetM` above its
  /// feet: the feet point is the pivot moved down by that height and then put on the nearest
  /// polygon searched within +-min(heightM / 2, 1 m) vertically (so a pivot maps to its own floor
  /// of a building) and +-max(radiusM, 0.5 m) horizontally.
  AddAgentResult addAgent(const Vec3& pivotM, float pivotHeightAboveFeetM, const AgentParams& params);
  /// Removes the agent; its id (and every copy of it) becomes stale.
  CrowdStatus removeAgent(AgentId id);
  /// Sends the agent to `targetM` (put on the nearest polygon within 2 m x 4 m x 2 m); its path is
  /// planned at the next update(). NotOnMesh when no polygon is near the target.
  CrowdStatus setTarget(AgentId id, const Vec3& targetM);
  /// Sends the agent along `waypointsM` in order, each put on the mesh like a target (e.g. the
  /// nodes of a PointGraph path): it walks to each and goes on to the next once its path to it is
  /// shorter than max(pickNextWaypointDistanceM, radiusM), and arrives at the last. InvalidInput
  /// for an empty route or a non-finite point, NotOnMesh when a waypoint has no polygon near;
  /// nothing changes then. setTarget and clearTarget drop the route.
  CrowdStatus setRoute(AgentId id, std::span<const Vec3> waypointsM);
  /// Drops the agent's target and path; it stops (velocity 0) and is Idle.
  CrowdStatus clearTarget(AgentId id);
  /// Gives the agent another query filter (restricted areas, area costs, its closed-door cost):
  /// an agent with a target plans again at the next update(). InvalidParams (nothing changed)
  /// for a filter addAgent would reject.
  CrowdStatus setFilter(AgentId id, const runtime::QueryFilter& filter);
  /// Advances every agent by `dtS` seconds (InvalidInput, and nothing moves, when dtS is not
  /// finite or not in (0, 1]).
  CrowdStatus update(float dtS);

  /// A copy of the agent's state.
  AgentResult agent(AgentId id) const;
  /// Number of live agents.
  size_t agentCount() const noexcept;
  /// The live agents' ids, in slot order.
  std::vector<AgentId> agentIds() const;
  /// Counters of the last update().
  const CrowdStats& lastStats() const noexcept { return stats_; }
  /// Threads update() runs its passes on, the caller's included (CrowdConfig::threads resolved).
  uint32_t threadCount() const noexcept;
  /// True when paths are planned on a QueryService.
  bool pathsOnService() const noexcept;
  /// The density field of the last update() (empty before the first, or with density off).
  const DensityField& densityField() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  CrowdStats stats_;
};

}  // namespace nav::crowd
