/// @file bench_obstacles.cpp
/// `navbench obstacles LEVEL.nav [--obstacles N] [--hz H] [--seconds S] [--threads K]
/// [--size M] [--amplitude A] [--period P] [--seed SEED] [--realtime] [--json]`: N boxes (M m cubes, 1 m by
/// default: the paper's cubes) placed deterministically on open walkable ground spread over the
/// level, each swinging along x or z alternately (amplitude A m, period P s); simulated time
/// advances in frames of 1/H s for S s (back to back; --realtime: each frame on its wall-clock
/// boundary), each frame moves every box and calls ObstacleWorld::update (updateIntervalS =
/// 1/H: one apply a frame), timed in wall time and in the driving thread's CPU time (the
/// difference is time the thread waited for a core). Meanwhile K threads
/// run path queries between random walkable points (seeded), each checked against the
/// footprints of the snapshot version it ran on (obstacle_run.cpp, obstacle_scenario.cpp).
/// JSON (a contract: keys may be added, never renamed or dropped; docs/benchmarks.md):
/// {"obstacles", "updates", "update_ms_median", "update_ms_p99", "tiles_rebuilt", "queries",
/// "failed_queries", "paths_through_obstacles"} plus "update_ms_max", "update_cpu_ms_median", "update_cpu_ms_p99",
/// "publishes", "hz", "seconds", "threads", "size_m", "realtime", "memory_bytes_per_obstacle", "tiles_held",
/// "memory_record_bytes", "memory_original_tile_bytes", "memory_cut_tile_bytes" (ObstacleMemory after the last update).
/// A bad argument or file: one line naming the problem, exit 2.

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "commands.h"
#include "latency_stats.h"
#include "nav/dynamic/obstacle_world.h"
#include "nav/format/container.h"
#include "obstacle_run.h"

namespace nav::cli {

namespace {

constexpr const char* kTool = "navbench";

struct BenchObstaclesOptions {
  std::string path;
  int obstacles = 8;
  double hz = 60;
  double seconds = 10;
  int threads = 1;
  float sizeM = 1.0f;
  float amplitudeM = 2.0f;
  float periodS = 2.0f;
  uint64_t seed = 1;
  bool realtime = false;
  bool json = false;
};

/// Any failure before the run is the input's fault here (a file that does not load, a level
/// without room): exit 2 with the message.
int badInput(const std::string& message) { return fail(kTool, makeError(ErrorKind::InvalidInput, message)); }

nlohmann::json report(ObstacleRunResult& run, const BenchObstaclesOptions& options) {
  return {{"obstacles", run.obstacles},
          {"updates", run.updates},
          {"update_ms_median", percentile(run.updateMs, 0.5)},
          {"update_ms_p99", percentile(run.updateMs, 0.99)},
          {"update_ms_max", percentile(run.updateMs, 1.0)},
          {"update_cpu_ms_median", percentile(run.updateCpuMs, 0.5)},
          {"update_cpu_ms_p99", percentile(run.updateCpuMs, 0.99)},
          {"tiles_rebuilt", run.tilesRebuilt},
          {"publishes", run.publishes},
          {"queries", run.queries},
          {"failed_queries", run.failedQueries},
          {"paths_through_obstacles", run.pathsThroughObstacles},
          {"memory_bytes_per_obstacle", run.memory.bytesPerObstacle()},
          {"tiles_held", run.memory.tilesHeld},
          {"memory_record_bytes", run.memory.recordBytes},
          {"memory_original_tile_bytes", run.memory.originalTileBytes},
          {"memory_cut_tile_bytes", run.memory.cutTileBytes},
          {"hz", options.hz},
          {"seconds", options.seconds},
          {"threads", options.threads},
          {"size_m", options.sizeM},
          {"realtime", options.realtime}};
}

int runBenchObstacles(const BenchObstaclesOptions& options) {
  for (const auto& [name, value] : {std::pair<const char*, double>{"--hz", options.hz},
                                    {"--seconds", options.seconds},
                                    {"--size", options.sizeM},
                                    {"--amplitude", options.amplitudeM},
                                    {"--period", options.periodS}}) {
    if (!std::isfinite(value)) return badInput(std::string(name) + ": not a finite number");
  }
  Result<NavFile> file = readNavFile(options.path);
  if (!file.ok()) return badInput(file.error().message);
  Result<std::unique_ptr<runtime::NavMesh>> mesh = runtime::NavMesh::fromNavFile(file.value());
  if (!mesh.ok()) return badInput(options.path + ": " + mesh.error().message);
  dynamic::ObstacleConfig config = dynamic::ObstacleConfig::fromHeader(file.value().header);
  config.updateIntervalS = 1.0 / options.hz;
  dynamic::ObstacleWorld world(*mesh.value(), config);
  runtime::NavQuery query(*mesh.value());
  PlacementParams placement;
  placement.count = options.obstacles;
  placement.halfExtentsM = {options.sizeM * 0.5f, options.sizeM * 0.5f, options.sizeM * 0.5f};
  placement.agentRadiusM = config.agentRadiusM;
  placement.amplitudeM = options.amplitudeM;
  placement.periodS = options.periodS;
  Result<std::vector<ObstacleSwing>> swings = placeObstacles(*mesh.value(), query, placement);
  if (!swings.ok()) return badInput(options.path + ": " + swings.error().message);
  ObstacleRunParams params;
  params.hz = options.hz;
  params.seconds = options.seconds;
  params.threads = options.threads;
  params.seed = options.seed;
  params.realtime = options.realtime;
  params.halfExtentsM = placement.halfExtentsM;
  std::vector<dynamic::ObstacleId> ids;
  ObstacleRunResult run = runObstacles(*mesh.value(), world, swings.value(), params, ids);
  if (!run.status.ok()) return fail(kTool, run.status.error());
  const nlohmann::json out = report(run, options);
  if (options.json) {
    std::cout << out.dump(2) << '\n';
    return kExitOk;
  }
  std::printf(
      "%d obstacles, %d updates: %.3f ms median, %.3f ms p99 a update, %llu tiles rebuilt; %llu queries, "
      "%llu failed, %llu through an obstacle; %.0f bytes an obstacle\n",
      run.obstacles, run.updates, out["update_ms_median"].get<double>(), out["update_ms_p99"].get<double>(),
      static_cast<unsigned long long>(run.tilesRebuilt), static_cast<unsigned long long>(run.queries),
      static_cast<unsigned long long>(run.failedQueries), static_cast<unsigned long long>(run.pathsThroughObstacles),
      run.memory.bytesPerObstacle());
  return kExitOk;
}

}  // namespace

Subcommand addBenchObstacles(CLI::App& app) {
  auto options = std::make_shared<BenchObstaclesOptions>();
  CLI::App* sub =
      app.add_subcommand("obstacles", "swinging boxes cut into the mesh every frame while threads query paths");
  sub->add_option("LEVEL", options->path, ".nav file")->required()->check(CLI::ExistingFile);
  sub->add_option("--obstacles", options->obstacles, "boxes (default 8)")->check(CLI::Range(1, 10000));
  sub->add_option("--hz", options->hz, "frames (updates) per simulated second (default 60)")
      ->check(CLI::Range(1.0, 10000.0));
  sub->add_option("--seconds", options->seconds, "simulated time, s (default 10)")->check(CLI::Range(0.01, 3600.0));
  sub->add_option("--threads", options->threads, "query threads (default 1)")->check(CLI::Range(0, 256));
  sub->add_option("--size", options->sizeM, "edge of the cubes, m (default 1)")->check(CLI::Range(0.01, 100.0));
  sub->add_option("--amplitude", options->amplitudeM, "half the swing, m (default 2)")->check(CLI::Range(0.0, 1000.0));
  sub->add_option("--period", options->periodS, "one full swing, s (default 2)")->check(CLI::Range(0.01, 3600.0));
  sub->add_option("--seed", options->seed, "seed of the query threads' random points (default 1)");
  sub->add_flag("--realtime", options->realtime,
                "start frames on the wall clock's 1/H s boundaries (default: back to back)");
  sub->add_flag("--json", options->json,
                "print {obstacles, updates, update_ms_median, update_ms_p99, tiles_rebuilt, queries, failed_queries, "
                "paths_through_obstacles, ...}");
  return Subcommand{sub, [options] { return runBenchObstacles(*options); }};
}

}  // namespace nav::cli
