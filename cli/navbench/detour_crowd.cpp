/// @file detour_crowd.cpp
/// DetourCrowd side by side with the navbake Crowd (see detour_crowd.h). The crowd is set up as
/// RecastDemo's crowd tool sets it up by default (its "high" obstacle-avoidance quality, turn
/// anticipation, visibility and topology optimisation, separation, a collision query range of
/// 12 radii), written against DetourCrowd's public API. What the bench reads from each
/// dtCrowdAgent after a tick, and how that maps to the navbake engine's fields, is in
/// docs/crowd.md, "navbench crowd --engine detour".

#include "detour_crowd.h"

#if NAV_HAVE_RECAST
#include <DetourCrowd.h>
#include <DetourNavMesh.h>
#include <DetourNavMeshQuery.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>

#include "latency_stats.h"
#include "nav/bake/import.h"
#include "recast_solo.h"
#endif

namespace nav::cli {

#if NAV_HAVE_RECAST

namespace {

constexpr int kAvoidanceQualityHigh = 3;         ///< the obstacle-avoidance slot the agents use
constexpr float kCollisionQueryRadii = 12.0f;    ///< collision query range, agent radii (RecastDemo's)
constexpr float kPathOptimizationRadii = 30.0f;  ///< visibility optimisation range, agent radii (RecastDemo's)
constexpr float kSeparationWeight = 2.0f;        ///< RecastDemo's default
constexpr int kQueryNodes = 2048;                ///< node pool of the bench's own query (snapping only)
constexpr float kSnapHalfExtentsM[3] = {0.5f, 2.0f, 0.5f};     ///< trip points to Detour's mesh, as the scenarios snap
constexpr float kOffMeshHalfExtentsM[3] = {1.0f, 1.0f, 1.0f};  ///< as crowd::offMeshDistanceM
constexpr float kMovingFraction = 0.05f;  ///< below this fraction of the max speed an agent is `waiting`

struct CrowdFree {
  void operator()(dtCrowd* crowd) const { dtFreeCrowd(crowd); }
};
struct QueryFree {
  void operator()(dtNavMeshQuery* query) const { dtFreeNavMeshQuery(query); }
};

/// Detour's side of a run: Recast's navmesh, the crowd on it and a query for snapping and for
/// the off-mesh distance.
struct DetourWorld {
  DetourNavMeshPtr navMesh;
  std::unique_ptr<dtCrowd, CrowdFree> crowd;
  std::unique_ptr<dtNavMeshQuery, QueryFree> query;
  dtQueryFilter filter;  ///< all polygons (include flags 0xffff), cost 1
  int64_t polygons = 0;  ///< polygons of Recast's mesh
};

/// One agent's bookkeeping across ticks.
struct DetourTrack {
  int index = -1;            ///< its dtCrowd slot
  Vec3 goalM;                ///< its current target on Detour's mesh
  int tripStartTick = 0;     ///< tick count when its current target was requested
  bool planned = false;      ///< its current target's request reached DT_CROWDAGENT_TARGET_VALID
  bool everPlanned = false;  ///< any request of it did
  bool tripArrived = false;  ///< it reached its current target
  bool tripNear = false;     ///< it came within its radius of its current target
  unsigned char lastTargetState = DT_CROWDAGENT_TARGET_NONE;  ///< targetState after the last tick
  float lastReplanTimeS = 0;                                  ///< targetReplanTime after the last tick
  float headingRad = 0;                                       ///< the direction of its last non-zero velocity
};

/// Counters over the run that go into the report.
struct DetourCounts {
  uint64_t moveRequests = 0;  ///< requestMoveTarget calls
  uint64_t replans = 0;       ///< replans DetourCrowd started itself
};

/// RecastDemo's four obstacle-avoidance qualities (low, medium, good, high) on top of the
/// crowd's defaults, in slots 0-3.
void setAvoidanceQualities(dtCrowd& crowd) {
  struct Quality {
    unsigned char divs, rings, depth;
  };
  constexpr Quality kQualities[] = {{5, 2, 1}, {5, 2, 2}, {7, 2, 3}, {7, 3, 3}};
  dtObstacleAvoidanceParams params = *crowd.getObstacleAvoidanceParams(0);
  for (int slot = 0; slot < 4; ++slot) {
    params.velBias = 0.5f;
    params.adaptiveDivs = kQualities[slot].divs;
    params.adaptiveRings = kQualities[slot].rings;
    params.adaptiveDepth = kQualities[slot].depth;
    crowd.setObstacleAvoidanceParams(slot, &params);
  }
}

/// The navbake engine's agent (humanoidAgent: radius, height, speed, acceleration) as DetourCrowd's.
dtCrowdAgentParams agentParams() {
  const crowd::AgentParams humanoid = crowd::humanoidAgent();
  dtCrowdAgentParams params{};
  params.radius = humanoid.radiusM;
  params.height = humanoid.heightM;
  params.maxAcceleration = humanoid.maxAccelerationMps2;
  params.maxSpeed = humanoid.maxSpeedMps;
  params.collisionQueryRange = kCollisionQueryRadii * humanoid.radiusM;
  params.pathOptimizationRange = kPathOptimizationRadii * humanoid.radiusM;
  params.separationWeight = kSeparationWeight;
  params.updateFlags = DT_CROWD_ANTICIPATE_TURNS | DT_CROWD_OPTIMIZE_VIS | DT_CROWD_OPTIMIZE_TOPO |
                       DT_CROWD_OBSTACLE_AVOIDANCE | DT_CROWD_SEPARATION;
  params.obstacleAvoidanceType = kAvoidanceQualityHigh;
  params.queryFilterType = 0;
  return params;
}

/// Recast's navmesh of the level, a crowd of `agents` on it and the bench's query.
Result<DetourWorld> buildWorld(const std::string& levelPath, const BakeConfig& config, int agents) {
  Result<bake::ImportedLevel> level = bake::importLevel(levelPath);
  if (!level.ok()) return makeError(ErrorKind::InvalidInput, level.error().message);
  DetourWorld world;
  RecastSoloResult solo;
  Result<DetourNavMeshPtr> navMesh = bakeRecastNavMesh(level.value().mesh, config, &solo);
  if (!navMesh.ok()) return makeError(ErrorKind::InvalidInput, levelPath + ": " + navMesh.error().message);
  world.navMesh = std::move(navMesh.value());
  world.polygons = solo.polygons;
  world.query.reset(dtAllocNavMeshQuery());
  if (!world.query || dtStatusFailed(world.query->init(world.navMesh.get(), kQueryNodes))) {
    return makeError(ErrorKind::Internal, "detour: dtNavMeshQuery::init failed");
  }
  world.crowd.reset(dtAllocCrowd());
  if (!world.crowd || !world.crowd->init(agents, crowd::humanoidAgent().radiusM, world.navMesh.get())) {
    return makeError(ErrorKind::Internal, "detour: dtCrowd::init failed");
  }
  setAvoidanceQualities(*world.crowd);
  return world;
}

/// The polygon of Detour's mesh nearest `pointM` and the nearest point on it; ref 0 when none is
/// within kSnapHalfExtentsM.
dtPolyRef snapToDetour(DetourWorld& world, const Vec3& pointM, float nearestM[3]) {
  const float centre[3] = {pointM.x, pointM.y, pointM.z};
  dtPolyRef ref = 0;
  world.query->findNearestPoly(centre, kSnapHalfExtentsM, &world.filter, &ref, nearestM);
  return ref;
}

/// Sends agent `track` to `goalM` (snapped to Detour's mesh) from tick `tick` on; false when
/// the goal has no Detour polygon near it.
bool requestGoal(DetourWorld& world, DetourTrack& track, const Vec3& goalM, int tick, DetourCounts& counts) {
  float goal[3];
  const dtPolyRef goalRef = snapToDetour(world, goalM, goal);
  if (goalRef == 0 || !world.crowd->requestMoveTarget(track.index, goalRef, goal)) return false;
  ++counts.moveRequests;
  track.goalM = {goal[0], goal[1], goal[2]};
  track.tripStartTick = tick;
  track.planned = track.tripArrived = track.tripNear = false;
  track.lastTargetState = world.crowd->getAgent(track.index)->targetState;
  track.lastReplanTimeS = world.crowd->getAgent(track.index)->targetReplanTime;
  return true;
}

/// Adds the agents of `trips` at their starts on Detour's mesh and sends each to its goal; an
/// error names the agent that failed.
Result<std::vector<DetourTrack>> placeAgents(DetourWorld& world, const std::vector<CrowdTrip>& trips,
                                             DetourCounts& counts) {
  const dtCrowdAgentParams params = agentParams();
  std::vector<DetourTrack> tracks;
  for (size_t i = 0; i < trips.size(); ++i) {
    float start[3];
    DetourTrack track;
    if (snapToDetour(world, trips[i].startM, start) != 0) track.index = world.crowd->addAgent(start, &params);
    const bool placed = track.index >= 0 && world.crowd->getAgent(track.index)->state != DT_CROWDAGENT_STATE_INVALID;
    if (!placed || !requestGoal(world, track, trips[i].goalM, 0, counts)) {
      return makeError(ErrorKind::InvalidInput, "agent " + std::to_string(i) +
                                                    " cannot be placed (no polygon of Detour's mesh near its "
                                                    "start or goal)");
    }
    tracks.push_back(track);
  }
  return tracks;
}

float distance2dM(const float* a, const float* b) { return std::hypot(a[0] - b[0], a[2] - b[2]); }

/// True when the agent's request is valid, its corridor ends at the target's polygon and it
/// stands within the navbake engine's arrival distance of the target (XZ).
bool atTarget(const dtCrowdAgent& agent) {
  return agent.targetState == DT_CROWDAGENT_TARGET_VALID && agent.corridor.getLastPoly() == agent.targetRef &&
         distance2dM(agent.npos, agent.targetPos) <= crowd::CrowdConfig{}.arrivalDistanceM;
}

/// The navbake engine's state names for a DetourCrowd agent (docs/crowd.md gives the mapping).
crowd::AgentState stateOf(const dtCrowdAgent& agent, const DetourTrack& track) {
  switch (agent.targetState) {
    case DT_CROWDAGENT_TARGET_REQUESTING:
    case DT_CROWDAGENT_TARGET_WAITING_FOR_QUEUE:
    case DT_CROWDAGENT_TARGET_WAITING_FOR_PATH:
      return crowd::AgentState::WaitingForPath;
    case DT_CROWDAGENT_TARGET_VALID:
      break;
    default:
      return crowd::AgentState::Idle;
  }
  const float walkBackM = std::max(0.3f, agent.params.radius);  // as the Crowd's Arrived state
  if (track.tripArrived && distance2dM(agent.npos, agent.targetPos) <= walkBackM) return crowd::AgentState::Arrived;
  const bool moving = std::hypot(agent.vel[0], agent.vel[2]) >= kMovingFraction * agent.params.maxSpeed;
  return moving ? crowd::AgentState::Moving : crowd::AgentState::Waiting;
}

/// The agent as the report and the replay file see it; updates the track's heading.
crowd::AgentView viewOf(const dtCrowdAgent& agent, DetourTrack& track) {
  if (std::hypot(agent.vel[0], agent.vel[2]) > 1e-3f) track.headingRad = std::atan2(agent.vel[2], agent.vel[0]);
  crowd::AgentView view;
  view.feetM = {agent.npos[0], agent.npos[1], agent.npos[2]};
  view.velocityMps = {agent.vel[0], agent.vel[2]};
  view.headingRad = track.headingRad;
  view.state = stateOf(agent, track);
  view.pathPartial = agent.targetState == DT_CROWDAGENT_TARGET_VALID && agent.corridor.getLastPoly() != agent.targetRef;
  view.params = crowd::humanoidAgent();
  return view;
}

/// Counts a replan DetourCrowd started itself during the last tick (requestMoveTargetReplan sets
/// targetReplan): a valid request that went back to planning, or one re-planned at once (its
/// targetReplanTime was reset to 0 while it stayed valid).
void countReplan(const dtCrowdAgent& agent, const DetourTrack& track, DetourCounts& counts) {
  if (!agent.targetReplan || track.lastTargetState != DT_CROWDAGENT_TARGET_VALID) return;
  const bool replanning = agent.targetState != DT_CROWDAGENT_TARGET_VALID;
  const bool replannedAtOnce =
      agent.targetState == DT_CROWDAGENT_TARGET_VALID && agent.targetReplanTime < track.lastReplanTimeS;
  if (replanning || replannedAtOnce) ++counts.replans;
}

/// Path latency, replans and arrival of one agent after a tick; true when it has just finished
/// its trip.
bool trackAgent(const dtCrowdAgent& agent, DetourTrack& track, int tick, double dtS, CrowdRunStats& stats,
                DetourCounts& counts) {
  countReplan(agent, track, counts);
  track.lastTargetState = agent.targetState;
  track.lastReplanTimeS = agent.targetReplanTime;
  if (!track.planned && agent.targetState == DT_CROWDAGENT_TARGET_VALID) {
    track.planned = track.everPlanned = true;
    stats.pathLatencyTicksMax = std::max(stats.pathLatencyTicksMax, tick - track.tripStartTick);
  }
  const Vec3 feetM{agent.npos[0], agent.npos[1], agent.npos[2]};
  if (!track.tripNear && withinRadius(feetM, track.goalM, agent.params.radius)) {
    track.tripNear = true;
    ++stats.tripsWithinRadius;
  }
  if (!track.planned || track.tripArrived || !atTarget(agent)) return false;
  track.tripArrived = true;
  stats.arrivalTimesS.push_back(static_cast<double>(tick - track.tripStartTick) * dtS);
  return true;
}

/// The distance from `feetM` to the nearest polygon surface of Detour's mesh within +-1 m on
/// each axis (crowd::offMeshDistanceM's definition), metres; 1e9 when none is that close.
float detourOffMeshM(DetourWorld& world, const Vec3& feetM) {
  const float centre[3] = {feetM.x, feetM.y, feetM.z};
  float nearest[3];
  dtPolyRef ref = 0;
  world.query->findNearestPoly(centre, kOffMeshHalfExtentsM, &world.filter, &ref, nearest);
  if (ref == 0) return 1e9f;
  return std::hypot(nearest[0] - feetM.x, nearest[1] - feetM.y, nearest[2] - feetM.z);
}

/// The views of `tracks` after a tick, measured into `stats`; in a random scenario an agent that
/// arrived gets a new goal (after its view was taken, as the navbake engine does).
std::vector<crowd::AgentView> measureTick(DetourWorld& world, std::vector<DetourTrack>& tracks, int tick, double dtS,
                                          CrowdRunStats& stats, DetourCounts& counts, ScenarioRandom* newGoals,
                                          runtime::NavQuery& navQuery) {
  std::vector<crowd::AgentView> views;
  views.reserve(tracks.size());
  for (DetourTrack& track : tracks) {
    const dtCrowdAgent& agent = *world.crowd->getAgent(track.index);
    const bool arrived = trackAgent(agent, track, tick, dtS, stats, counts);
    views.push_back(viewOf(agent, track));
    stats.maxOffMeshM = std::max(stats.maxOffMeshM, detourOffMeshM(world, views.back().feetM));
    if (!arrived || newGoals == nullptr) continue;
    const Result<Vec3> goal = randomPointOnMesh(*newGoals, navQuery);
    if (goal.ok()) requestGoal(world, track, goal.value(), tick, counts);
  }
  measureOverlapsInto(views, stats);
  return views;
}

}  // namespace

bool detourCrowdAvailable() { return true; }

Result<CrowdRunResult> runDetourCrowd(const BenchCrowdOptions& options, const BakeConfig& navConfig,
                                      const std::vector<CrowdTrip>& trips, ScenarioRandom& random,
                                      runtime::NavQuery& navQuery) {
  Result<DetourWorld> built = buildWorld(options.levelPath, navConfig, static_cast<int>(trips.size()));
  if (!built.ok()) return built.error();
  DetourWorld& world = built.value();
  DetourCounts counts;
  Result<std::vector<DetourTrack>> placed = placeAgents(world, trips, counts);
  if (!placed.ok()) return makeError(ErrorKind::InvalidInput, options.levelPath + ": " + placed.error().message);
  std::vector<DetourTrack>& tracks = placed.value();
  ReplayWriter replay;
  if (!options.replayPath.empty() && !replay.open(options.replayPath, options)) {
    return makeError(ErrorKind::Io, options.replayPath + ": cannot be written");
  }
  CrowdRunResult run;
  run.stats.tickMs.reserve(static_cast<size_t>(options.ticks));
  ScenarioRandom* newGoals = options.scenario == "random" ? &random : nullptr;
  const float dtS = static_cast<float>(options.dtS);
  for (int tick = 1; tick <= options.ticks; ++tick) {
    const auto start = std::chrono::steady_clock::now();
    world.crowd->update(dtS, nullptr);
    run.stats.tickMs.push_back(microsecondsBetween(start, std::chrono::steady_clock::now()) / 1000.0);
    run.last = measureTick(world, tracks, tick, options.dtS, run.stats, counts, newGoals, navQuery);
    replay.frame(run.last);
  }
  if (!replay.close()) return makeError(ErrorKind::Io, options.replayPath + ": write failed");
  run.stats.repaths = counts.replans;
  run.stats.agentsWithoutPath = static_cast<uint64_t>(
      std::count_if(tracks.begin(), tracks.end(), [](const DetourTrack& t) { return !t.everPlanned; }));
  run.stats.engineFields = {
      {"move_requests", counts.moveRequests}, {"detour_polygons", world.polygons}, {"off_mesh_measured_on", "detour"}};
  return run;
}

#else  // built without librecast-dev

bool detourCrowdAvailable() { return false; }

Result<CrowdRunResult> runDetourCrowd(const BenchCrowdOptions&, const BakeConfig&, const std::vector<CrowdTrip>&,
                                      ScenarioRandom&, runtime::NavQuery&) {
  return makeError(ErrorKind::InvalidInput,
                   "--engine detour: navbench was built without Recast/Detour (install librecast-dev and rebuild)");
}

#endif

}  // namespace nav::cli
