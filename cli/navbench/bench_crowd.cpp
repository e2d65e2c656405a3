/// @file bench_crowd.cpp
/// `navbench crowd LEVEL.nav --scenario convergence|opposing|crossing|random --agents N [--ticks T]
/// [--dt S] [--threads K] [--paths inline|service] [--seed S] [--no-density] [--engine navbake|detour]
/// [--level LEVEL.glb]
/// [--replay-out FILE.json] [--json]`: runs a crowd scenario (crowd_scenarios.h) for T ticks,
/// times every update() and measures after every tick the pair overlaps, the distance from the
/// mesh, arrivals and path latency. The navbake engine (the Crowd) runs here; `--engine detour`
/// runs the same trips in DetourCrowd (detour_crowd.h). The report is crowd_report.h's.

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "commands.h"
#include "crowd_report.h"
#include "crowd_scenarios.h"
#include "detour_crowd.h"
#include "latency_stats.h"
#include "nav/crowd/crowd.h"
#include "nav/crowd/crowd_metrics.h"
#include "nav/format/container.h"
#include "nav/runtime/nav_mesh.h"
#include "nav/runtime/nav_query.h"

namespace nav::cli {

namespace {

constexpr const char* kTool = "navbench";
constexpr int kMaxAgents = 20000;  ///< more discs of 0.3 m than the plaza can hold

/// One agent's bookkeeping across ticks.
struct AgentTrack {
  crowd::AgentId id;
  Vec3 goalM;                ///< its current target
  int tripStartTick = 0;     ///< tick count when its current target was set
  bool planned = false;      ///< its current target's path was planned
  bool everPlanned = false;  ///< any path was planned for it
  bool tripArrived = false;  ///< it reached its current target
  bool tripNear = false;     ///< it came within its radius of its current target
};

/// The navbake engine's path counters, turned into `repaths` at the end.
struct PlanCounts {
  uint64_t pathsPlanned = 0;
  uint64_t firstPlans = 0;
};

/// Adds the agents of `trips` and sends each to its goal; an error names the agent that failed.
Result<std::vector<AgentTrack>> placeAgents(crowd::Crowd& crowd, const std::vector<CrowdTrip>& trips) {
  std::vector<AgentTrack> tracks;
  for (size_t i = 0; i < trips.size(); ++i) {
    const crowd::AddAgentResult added = crowd.addAgent(trips[i].startM, 0.0f, crowd::humanoidAgent());
    const crowd::CrowdStatus target =
        added.status == crowd::CrowdStatus::Ok ? crowd.setTarget(added.id, trips[i].goalM) : added.status;
    if (target != crowd::CrowdStatus::Ok) {
      return makeError(ErrorKind::InvalidInput,
                       "agent " + std::to_string(i) + " cannot be placed (" + crowd::toString(target) + ")");
    }
    tracks.push_back({added.id, trips[i].goalM});
  }
  return tracks;
}

/// Path latency and arrival bookkeeping of one agent after a tick; random scenarios get a new goal.
void trackAgent(AgentTrack& track, const crowd::AgentView& view, int tick, double dtS, CrowdRunStats& stats,
                PlanCounts& plans, crowd::Crowd& crowd, ScenarioRandom* newGoals, runtime::NavQuery& query) {
  if (!track.planned && view.state != crowd::AgentState::WaitingForPath) {
    track.planned = track.everPlanned = true;
    ++plans.firstPlans;
    stats.pathLatencyTicksMax = std::max(stats.pathLatencyTicksMax, tick - track.tripStartTick);
  }
  if (!track.tripNear && withinRadius(view.feetM, track.goalM, view.params.radiusM)) {
    track.tripNear = true;
    ++stats.tripsWithinRadius;
  }
  if (!track.planned || track.tripArrived || view.state != crowd::AgentState::Arrived) return;
  track.tripArrived = true;
  stats.arrivalTimesS.push_back(static_cast<double>(tick - track.tripStartTick) * dtS);
  if (newGoals == nullptr) return;
  const Result<Vec3> goal = randomPointOnMesh(*newGoals, query);
  if (!goal.ok() || crowd.setTarget(track.id, goal.value()) != crowd::CrowdStatus::Ok) return;
  track = {track.id, goal.value(), tick, false, true, false, false};
}

/// The views of `tracks` after a tick, measured into `stats`.
std::vector<crowd::AgentView> measureTick(crowd::Crowd& crowd, std::vector<AgentTrack>& tracks, int tick, double dtS,
                                          CrowdRunStats& stats, PlanCounts& plans, ScenarioRandom* newGoals,
                                          runtime::NavQuery& query) {
  std::vector<crowd::AgentView> views;
  views.reserve(tracks.size());
  for (AgentTrack& track : tracks) {
    views.push_back(crowd.agent(track.id).view);
    trackAgent(track, views.back(), tick, dtS, stats, plans, crowd, newGoals, query);
    stats.maxOffMeshM = std::max(stats.maxOffMeshM, crowd::offMeshDistanceM(query, views.back().feetM));
  }
  measureOverlapsInto(views, stats);
  return views;
}

/// Runs the trips in the navbake Crowd on `mesh`; the replay file is opened once the agents
/// are placed, so a failed placement writes nothing.
Result<CrowdRunResult> runNavbakeCrowd(const BenchCrowdOptions& options, runtime::NavMesh& mesh,
                                       runtime::NavQuery& query, const std::vector<CrowdTrip>& trips,
                                       ScenarioRandom& random) {
  crowd::CrowdConfig config;
  config.density.enabled = !options.noDensity;
  config.threads = static_cast<uint32_t>(options.threads);
  config.deterministicPaths = !options.fastPaths;
  std::unique_ptr<runtime::QueryService> service;
  if (options.paths == "service") {
    const int workers = options.pathThreads > 0 ? options.pathThreads : options.threads;
    service =
        std::make_unique<runtime::QueryService>(mesh, runtime::QueryServiceConfig{static_cast<uint32_t>(workers)});
  }
  std::unique_ptr<crowd::Crowd> owned =
      service ? std::make_unique<crowd::Crowd>(*service, mesh, config) : std::make_unique<crowd::Crowd>(mesh, config);
  crowd::Crowd& crowd = *owned;
  Result<std::vector<AgentTrack>> placed = placeAgents(crowd, trips);
  if (!placed.ok()) return makeError(ErrorKind::InvalidInput, options.path + ": " + placed.error().message);
  std::vector<AgentTrack>& tracks = placed.value();
  ReplayWriter replay;
  if (!options.replayPath.empty() && !replay.open(options.replayPath, options)) {
    return makeError(ErrorKind::Io, options.replayPath + ": cannot be written");
  }
  CrowdRunResult run;
  PlanCounts plans;
  run.stats.tickMs.reserve(static_cast<size_t>(options.ticks));
  ScenarioRandom* newGoals = options.scenario == "random" ? &random : nullptr;
  for (int tick = 1; tick <= options.ticks; ++tick) {
    const auto start = std::chrono::steady_clock::now();
    crowd.update(static_cast<float>(options.dtS));
    run.stats.tickMs.push_back(microsecondsBetween(start, std::chrono::steady_clock::now()) / 1000.0);
    const crowd::CrowdStats& tickStats = crowd.lastStats();
    plans.pathsPlanned += tickStats.pathsPlanned + tickStats.pathsRequested - tickStats.densityRepaths;
    run.stats.densityRepaths += tickStats.densityRepaths;
    run.last = measureTick(crowd, tracks, tick, options.dtS, run.stats, plans, newGoals, query);
    replay.frame(run.last);
  }
  if (!replay.close()) return makeError(ErrorKind::Io, options.replayPath + ": write failed");
  run.stats.repaths = plans.pathsPlanned - std::min(plans.pathsPlanned, plans.firstPlans);
  run.stats.agentsWithoutPath = static_cast<uint64_t>(
      std::count_if(tracks.begin(), tracks.end(), [](const AgentTrack& t) { return !t.everPlanned; }));
  return run;
}

/// The option errors CLI11's checks cannot express; nullopt when the options are usable.
std::optional<Error> optionsError(const BenchCrowdOptions& options) {
  if (!(options.dtS >= 0.001 && options.dtS <= 1.0)) {  // CLI::Range lets NaN through
    return makeError(ErrorKind::InvalidInput, "--dt: must be in [0.001, 1] seconds");
  }
  if (options.engine == "detour" && options.levelPath.empty()) {
    return makeError(ErrorKind::InvalidInput, "--engine detour needs --level LEVEL.glb (the level's geometry)");
  }
  if (options.engine == "detour" && !detourCrowdAvailable()) {
    return makeError(ErrorKind::InvalidInput,
                     "--engine detour: navbench was built without Recast/Detour (install librecast-dev and rebuild)");
  }
  return std::nullopt;
}

int runBenchCrowd(BenchCrowdOptions options) {
  if (std::optional<Error> error = optionsError(options)) return fail(kTool, *error);
  if (options.threads == 0) options.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  Result<NavFile> file = readNavFile(options.path);
  if (!file.ok()) return fail(kTool, file.error());
  Result<std::unique_ptr<runtime::NavMesh>> mesh = runtime::NavMesh::fromNavFile(file.value());
  if (!mesh.ok()) return fail(kTool, mesh.error());
  runtime::NavQuery query(*mesh.value());
  ScenarioRandom random(options.seed);
  const float radiusM = crowd::humanoidAgent().radiusM;
  Result<std::vector<CrowdTrip>> trips = scenarioTrips(options.scenario, options.agents, radiusM, random, query);
  if (!trips.ok()) return fail(kTool, makeError(ErrorKind::InvalidInput, options.path + ": " + trips.error().message));
  Result<CrowdRunResult> run = options.engine == "detour"
                                   ? runDetourCrowd(options, file.value().header.config, trips.value(), random, query)
                                   : runNavbakeCrowd(options, *mesh.value(), query, trips.value(), random);
  if (!run.ok()) return fail(kTool, run.error());

  const nlohmann::ordered_json out = crowdResultJson(options, run.value());
  if (options.json) {
    std::cout << out.dump(2) << '\n';
  } else {
    std::cout << crowdSummaryLine(options, out) << '\n';
  }
  return kExitOk;
}

}  // namespace

Subcommand addBenchCrowd(CLI::App& app) {
  auto options = std::make_shared<BenchCrowdOptions>();
  CLI::App* sub = app.add_subcommand("crowd", "run a crowd scenario on a .nav and time its ticks");
  sub->add_option("LEVEL", options->path, ".nav file of the level (the plaza sample)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--scenario", options->scenario, "convergence, opposing, crossing or random")
      ->required()
      ->check(CLI::IsMember(kCrowdScenarios));
  sub->add_option("--agents", options->agents, "number of agents")->required()->check(CLI::Range(1, kMaxAgents));
  sub->add_option("--ticks", options->ticks, "ticks to run (default 600)")->check(CLI::Range(1, 1000000));
  sub->add_option("--dt", options->dtS, "tick, seconds (default 1/30)")->check(CLI::Range(0.001, 1.0));
  sub->add_option("--threads", options->threads,
                  "threads of the crowd's passes and of the path service (default: cores)")
      ->check(CLI::Range(0, 64));
  sub->add_option("--paths", options->paths,
                  "inline (default: planned in the crowd's passes) or service (a QueryService)")
      ->check(CLI::IsMember({"inline", "service"}));
  sub->add_option("--path-threads", options->pathThreads,
                  "with --paths service: the service's worker threads (default: as --threads; 1 = synchronous)")
      ->check(CLI::Range(0, 64));
  sub->add_flag("--fast-paths", options->fastPaths,
                "with --paths service: apply each response at the first tick it is ready (update never waits; "
                "not deterministic)");
  sub->add_option("--seed", options->seed, "seed of the random scenario (default 1)");
  sub->add_flag("--no-density", options->noDensity, "no density re-routing (CrowdConfig::density.enabled off)");
  sub->add_option("--engine", options->engine, "navbake (default) or detour (DetourCrowd on Recast's navmesh)")
      ->check(CLI::IsMember(kCrowdEngines));
  sub->add_option("--level", options->levelPath, "the level's geometry (.glb), needed by --engine detour")
      ->check(CLI::ExistingFile);
  sub->add_option("--replay-out", options->replayPath, "write every agent's position, heading and state per tick");
  sub->add_flag("--json", options->json, "print the results as one JSON object on stdout");
  return Subcommand{sub, [options] { return runBenchCrowd(*options); }};
}

}  // namespace nav::cli
