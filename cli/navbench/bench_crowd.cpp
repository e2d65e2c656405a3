/// @file bench_crowd.cpp
/// `navbench crowd LEVEL.nav --scenario convergence|opposing|crossing|random --agents N [--ticks T]
/// [--dt S] [--threads K] [--paths inline|service] [--seed S] [--no-density] [--replay-out FILE.json]
/// [--json]`: runs a
/// Crowd scenario (crowd_scenarios.h) for T ticks, times every update() and measures after every
/// tick the pair overlaps, the distance from the mesh, arrivals and path latency. JSON (a
/// contract: keys may be added, never renamed or dropped; docs/crowd.md, "navbench crowd").

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <thread>

#include "commands.h"
#include "crowd_scenarios.h"
#include "latency_stats.h"
#include "nav/crowd/crowd.h"
#include "nav/crowd/crowd_metrics.h"
#include "nav/format/container.h"
#include "nav/runtime/nav_mesh.h"
#include "nav/runtime/nav_query.h"

namespace nav::cli {

namespace {

constexpr const char* kTool = "navbench";
constexpr float kOverlapThresholdM = 0.02f;  ///< a (pair, tick) deeper than this counts as an overlap
constexpr int kMaxAgents = 20000;            ///< more discs of 0.3 m than the plaza can hold

struct BenchCrowdOptions {
  std::string path;
  std::string scenario;
  int agents = 0;
  int ticks = 600;
  double dtS = 1.0 / 30.0;
  int threads = 0;               ///< 0 = the machine's cores
  std::string paths = "inline";  ///< "inline": planned in the crowd's passes; "service": on a QueryService
  uint64_t seed = 1;
  bool noDensity = false;
  std::string replayPath;
  bool json = false;
};

/// One agent's bookkeeping across ticks.
struct AgentTrack {
  crowd::AgentId id;
  int tripStartTick = 0;     ///< tick count when its current target was set
  bool planned = false;      ///< its current target's path was planned
  bool everPlanned = false;  ///< any path was planned for it
  bool tripArrived = false;  ///< it reached its current target
};

/// What a run measured.
struct CrowdRunStats {
  std::vector<double> tickMs;
  std::vector<double> arrivalTimesS;
  uint64_t overlaps = 0;
  float maxPenetrationM = 0;
  float maxOffMeshM = 0;
  int pathLatencyTicksMax = 0;
  uint64_t pathsPlanned = 0;  // not counting the density re-paths
  uint64_t firstPlans = 0;
  uint64_t densityRepaths = 0;  // CrowdStats::densityRepaths over the ticks
};

/// Streams the replay file: one frame a tick, each agent as [x, y, z, heading_rad, state].
class ReplayWriter {
 public:
  ~ReplayWriter() { close(); }
  bool open(const std::string& path, const BenchCrowdOptions& options) {
    file_ = std::fopen(path.c_str(), "w");
    if (file_ == nullptr) return false;
    std::fprintf(file_, "{\"scenario\": \"%s\", \"agents\": %d, \"ticks\": %d, \"dt\": %.9g,\n \"frames\": [",
                 options.scenario.c_str(), options.agents, options.ticks, options.dtS);
    return true;
  }
  void frame(const std::vector<crowd::AgentView>& views) {
    if (file_ == nullptr) return;
    std::fprintf(file_, "%s\n  [", frames_++ == 0 ? "" : ",");
    for (size_t i = 0; i < views.size(); ++i) {
      const crowd::AgentView& v = views[i];
      std::fprintf(file_, "%s[%.4f, %.4f, %.4f, %.4f, \"%s\"]", i == 0 ? "" : ", ", v.feetM.x, v.feetM.y, v.feetM.z,
                   v.headingRad, crowd::toString(v.state));
    }
    std::fputs("]", file_);
  }
  /// Finishes the file; false when a write failed.
  bool close() {
    if (file_ == nullptr) return true;
    std::fputs("\n ]\n}\n", file_);
    const bool ok = std::ferror(file_) == 0;
    const bool closed = std::fclose(file_) == 0;
    file_ = nullptr;
    return ok && closed;
  }

 private:
  std::FILE* file_ = nullptr;
  int frames_ = 0;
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
    tracks.push_back({added.id});
  }
  return tracks;
}

/// Path latency and arrival bookkeeping of one agent after a tick; random scenarios get a new goal.
void trackAgent(AgentTrack& track, const crowd::AgentView& view, int tick, double dtS, CrowdRunStats& stats,
                crowd::Crowd& crowd, ScenarioRandom* newGoals, runtime::NavQuery& query) {
  if (!track.planned && view.state != crowd::AgentState::WaitingForPath) {
    track.planned = track.everPlanned = true;
    ++stats.firstPlans;
    stats.pathLatencyTicksMax = std::max(stats.pathLatencyTicksMax, tick - track.tripStartTick);
  }
  if (!track.planned || track.tripArrived || view.state != crowd::AgentState::Arrived) return;
  track.tripArrived = true;
  stats.arrivalTimesS.push_back(static_cast<double>(tick - track.tripStartTick) * dtS);
  if (newGoals == nullptr) return;
  const Result<Vec3> goal = randomPointOnMesh(*newGoals, query);
  if (!goal.ok() || crowd.setTarget(track.id, goal.value()) != crowd::CrowdStatus::Ok) return;
  track = {track.id, tick, false, true, false};
}

/// The views of `tracks` after a tick, measured into `stats`.
std::vector<crowd::AgentView> measureTick(crowd::Crowd& crowd, std::vector<AgentTrack>& tracks, int tick, double dtS,
                                          CrowdRunStats& stats, ScenarioRandom* newGoals, runtime::NavQuery& query) {
  std::vector<crowd::AgentView> views;
  views.reserve(tracks.size());
  for (AgentTrack& track : tracks) {
    views.push_back(crowd.agent(track.id).view);
    trackAgent(track, views.back(), tick, dtS, stats, crowd, newGoals, query);
    stats.maxOffMeshM = std::max(stats.maxOffMeshM, crowd::offMeshDistanceM(query, views.back().feetM));
  }
  const crowd::OverlapMeasure overlap = crowd::measureOverlaps(views, kOverlapThresholdM);
  stats.overlaps += overlap.pairsOverThreshold;
  stats.maxPenetrationM = std::max(stats.maxPenetrationM, overlap.maxPenetrationM);
  return views;
}

/// The radius round the origin that holds every disc of `views`, metres.
float settledRadiusM(const std::vector<crowd::AgentView>& views) {
  float radiusM = 0;
  for (const crowd::AgentView& v : views)
    radiusM = std::max(radiusM, std::hypot(v.feetM.x, v.feetM.z) + v.params.radiusM);
  return radiusM;
}

nlohmann::ordered_json resultJson(const BenchCrowdOptions& options, CrowdRunStats& stats,
                                  const std::vector<AgentTrack>& tracks, const std::vector<crowd::AgentView>& last) {
  const size_t withoutPath = static_cast<size_t>(
      std::count_if(tracks.begin(), tracks.end(), [](const AgentTrack& t) { return !t.everPlanned; }));
  const double maxTickMs = stats.tickMs.empty() ? 0 : *std::max_element(stats.tickMs.begin(), stats.tickMs.end());
  const double maxArrivalS =
      stats.arrivalTimesS.empty() ? 0 : *std::max_element(stats.arrivalTimesS.begin(), stats.arrivalTimesS.end());
  const size_t arrived = stats.arrivalTimesS.size();
  nlohmann::ordered_json out = {{"scenario", options.scenario},
                                {"agents", options.agents},
                                {"ticks", options.ticks},
                                {"threads", options.threads},
                                {"dt", options.dtS},
                                {"ms_per_tick_median", percentile(stats.tickMs, 0.5)},
                                {"ms_per_tick_p95", percentile(stats.tickMs, 0.95)},
                                {"ms_per_tick_max", maxTickMs},
                                {"arrived", arrived},
                                {"arrival_time_s_median", percentile(stats.arrivalTimesS, 0.5)},
                                {"arrival_time_s_max", maxArrivalS},
                                {"overlaps", stats.overlaps},
                                {"max_penetration_m", stats.maxPenetrationM},
                                {"max_off_mesh_m", stats.maxOffMeshM},
                                {"agents_without_path", withoutPath},
                                {"path_latency_ticks_max", stats.pathLatencyTicksMax},
                                {"repaths", stats.pathsPlanned - std::min(stats.pathsPlanned, stats.firstPlans)},
                                {"density_repaths", stats.densityRepaths},
                                {"settled_radius_m", nullptr},
                                {"threads_requested", options.threads},
                                {"density", !options.noDensity},
                                {"seed", options.seed},
                                {"paths", options.paths}};
  if (options.scenario == "convergence") out["settled_radius_m"] = settledRadiusM(last);
  return out;
}

int runBenchCrowd(BenchCrowdOptions options) {
  if (!(options.dtS >= 0.001 && options.dtS <= 1.0)) {  // CLI::Range lets NaN through
    return fail(kTool, makeError(ErrorKind::InvalidInput, "--dt: must be in [0.001, 1] seconds"));
  }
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
  crowd::CrowdConfig config;
  config.density.enabled = !options.noDensity;
  config.threads = static_cast<uint32_t>(options.threads);
  std::unique_ptr<runtime::QueryService> service;
  if (options.paths == "service") {
    service = std::make_unique<runtime::QueryService>(*mesh.value(), runtime::QueryServiceConfig{config.threads});
  }
  crowd::Crowd crowd = service ? crowd::Crowd(*service, *mesh.value(), config) : crowd::Crowd(*mesh.value(), config);
  Result<std::vector<AgentTrack>> placed = placeAgents(crowd, trips.value());
  if (!placed.ok())
    return fail(kTool, makeError(ErrorKind::InvalidInput, options.path + ": " + placed.error().message));
  std::vector<AgentTrack>& tracks = placed.value();

  ReplayWriter replay;
  if (!options.replayPath.empty() && !replay.open(options.replayPath, options)) {
    return fail(kTool, makeError(ErrorKind::Io, options.replayPath + ": cannot be written"));
  }
  CrowdRunStats stats;
  stats.tickMs.reserve(static_cast<size_t>(options.ticks));
  ScenarioRandom* newGoals = options.scenario == "random" ? &random : nullptr;
  std::vector<crowd::AgentView> views;
  for (int tick = 1; tick <= options.ticks; ++tick) {
    const auto start = std::chrono::steady_clock::now();
    crowd.update(static_cast<float>(options.dtS));
    stats.tickMs.push_back(microsecondsBetween(start, std::chrono::steady_clock::now()) / 1000.0);
    const crowd::CrowdStats& tickStats = crowd.lastStats();
    stats.pathsPlanned += tickStats.pathsPlanned + tickStats.pathsRequested - tickStats.densityRepaths;
    stats.densityRepaths += tickStats.densityRepaths;
    views = measureTick(crowd, tracks, tick, options.dtS, stats, newGoals, query);
    replay.frame(views);
  }
  if (!replay.close()) return fail(kTool, makeError(ErrorKind::Io, options.replayPath + ": write failed"));

  const nlohmann::ordered_json out = resultJson(options, stats, tracks, views);
  if (options.json) {
    std::cout << out.dump(2) << '\n';
  } else {
    std::printf(
        "%s, %d agents, %d ticks: %.3f ms/tick median, %.3f p95; %zu arrived; %llu overlaps (>2 cm), "
        "deepest %.3f m; farthest off the mesh %.3f m\n",
        options.scenario.c_str(), options.agents, options.ticks, out["ms_per_tick_median"].get<double>(),
        out["ms_per_tick_p95"].get<double>(), out["arrived"].get<size_t>(),
        static_cast<unsigned long long>(stats.overlaps), stats.maxPenetrationM, stats.maxOffMeshM);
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
  sub->add_option("--seed", options->seed, "seed of the random scenario (default 1)");
  sub->add_flag("--no-density", options->noDensity, "no density re-routing (CrowdConfig::density.enabled off)");
  sub->add_option("--replay-out", options->replayPath, "write every agent's position, heading and state per tick");
  sub->add_flag("--json", options->json, "print the results as one JSON object on stdout");
  return Subcommand{sub, [options] { return runBenchCrowd(*options); }};
}

}  // namespace nav::cli
