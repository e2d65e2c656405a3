/// @file obstacle_run.cpp
/// The frames of `navbench obstacles` and the query threads beside them (obstacle_run.h).

#include "obstacle_run.h"

#include <time.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

namespace nav::cli {

namespace {

/// Counters of the query threads.
struct QueryCounters {
  std::atomic<bool> stop{false};
  std::atomic<uint64_t> queries{0};
  std::atomic<uint64_t> failed{0};
  std::atomic<uint64_t> crossing{0};
  std::vector<std::atomic<uint64_t>> perThread;
  explicit QueryCounters(int threads) : perThread(static_cast<size_t>(threads)) {}
};

void queryLoop(const runtime::NavMesh& mesh, const FootprintHistory& history, uint64_t seed, QueryCounters& counters,
               std::atomic<uint64_t>& mine) {
  runtime::NavQuery query(mesh);
  PathScratch scratch;
  uint64_t rng = seed * 0x9E3779B97F4A7C15ull + 1;
  while (!counters.stop.load(std::memory_order_relaxed)) {
    const CheckedPath path = checkedRandomPath(query, rng, history, scratch);
    counters.failed += path.failed ? 1 : 0;
    counters.crossing += path.crosses ? 1 : 0;
    ++counters.queries;
    ++mine;
  }
}

void waitForQueries(const QueryCounters& counters, uint64_t atLeast) {
  for (const std::atomic<uint64_t>& count : counters.perThread) {
    while (count.load() < atLeast) std::this_thread::yield();
  }
}

/// CPU time the calling thread has used, milliseconds (preemption does not count).
double threadCpuMs() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) * 1e3 + static_cast<double>(now.tv_nsec) * 1e-6;
}

dynamic::ObstaclePose poseAt(const ObstacleSwing& swing, double tS) { return {swing.centerAt(tS), 0}; }

Status addAll(dynamic::ObstacleWorld& world, const std::vector<ObstacleSwing>& swings, const Vec3& halfExtentsM,
              std::vector<dynamic::ObstacleId>& ids) {
  for (const ObstacleSwing& swing : swings) {
    Result<dynamic::ObstacleId> id = world.addObstacle(dynamic::ObstacleShape::box(halfExtentsM), poseAt(swing, 0));
    if (!id.ok()) return id.error();
    ids.push_back(id.value());
  }
  return world.flush().status;
}

}  // namespace

ObstacleRunResult runObstacles(runtime::NavMesh& mesh, dynamic::ObstacleWorld& world,
                               const std::vector<ObstacleSwing>& swings, const ObstacleRunParams& params,
                               std::vector<dynamic::ObstacleId>& ids) {
  ObstacleRunResult result;
  result.obstacles = static_cast<int>(swings.size());
  if (result.status = addAll(world, swings, params.halfExtentsM, ids); !result.status.ok()) return result;
  FootprintHistory history;
  history.record(mesh.version(), world.footprints());
  QueryCounters counters(params.threads);
  std::vector<std::thread> threads;
  for (int i = 0; i < params.threads; ++i) {
    threads.emplace_back(queryLoop, std::cref(mesh), std::cref(history), params.seed + static_cast<uint64_t>(i),
                         std::ref(counters), std::ref(counters.perThread[static_cast<size_t>(i)]));
  }
  if (params.minQueriesPerThread > 0) waitForQueries(counters, 1);
  const auto frames = static_cast<int>(std::llround(params.hz * params.seconds));
  const auto firstFrame = std::chrono::steady_clock::now();
  for (int frame = 1; frame <= frames && result.status.ok(); ++frame) {
    const double tS = frame / params.hz;
    if (params.realtime) std::this_thread::sleep_until(firstFrame + std::chrono::duration<double>(tS));
    for (size_t i = 0; i < swings.size(); ++i) {
      if (Status s = world.moveObstacle(ids[i], poseAt(swings[i], tS)); !s.ok()) result.status = s;
    }
    const double cpuBeforeMs = threadCpuMs();
    const dynamic::UpdateStats stats = world.update(tS);
    result.updateCpuMs.push_back(threadCpuMs() - cpuBeforeMs);
    if (stats.published) history.record(stats.version, world.footprints());
    if (!stats.status.ok()) result.status = stats.status;
    result.updateMs.push_back(stats.milliseconds);
    result.tilesRebuilt += stats.tilesRebuilt;
    result.publishes += stats.published ? 1 : 0;
    ++result.updates;
  }
  waitForQueries(counters, params.minQueriesPerThread);
  counters.stop = true;
  for (std::thread& thread : threads) thread.join();
  result.queries = counters.queries;
  result.failedQueries = counters.failed;
  result.pathsThroughObstacles = counters.crossing;
  result.memory = world.memory();
  return result;
}

}  // namespace nav::cli
