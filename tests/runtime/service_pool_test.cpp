/// @file service_pool_test.cpp
/// QueryService: pooled results equal synchronous ones, superseding and cancelling, update
/// de-duplication, updates applied with no search running, flushWork, synchronous mode.

#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <future>
#include <stdexcept>
#include <thread>

#include "nav/runtime/nav_query.h"
#include "nav/runtime/query_service.h"
#include "service_fixture.h"

using namespace nav;
using namespace nav::runtime;
using nav::test::GridLevel;

namespace {

/// A 16 x 16 maze-ish level over 4 x 4 tiles.
GridLevel mazeLevel() {
  GridLevel level;
  level.rows = {"................", ".######.#######.", "......#........", "####..#..######.",
                "...#..#.......#.", ".#.#..####.#..#.", ".#.....#...#..#.", ".######.#.##..#.",
                "........#......#", "..#######.####..", "..#.......#.....", "..#.#####.#.###.",
                "..#.#...#.#...#.", "....#.#...###.#.", ".####.#####...#.", "................"};
  for (std::string& row : level.rows) row.resize(16, '.');
  return level;
}

/// `count` requests between walkable cells, deterministic.
std::vector<PathRequest> someRequests(const GridLevel& level, size_t count) {
  std::vector<std::pair<int, int>> cells;
  for (int z = 0; z < 16; ++z) {
    for (int x = 0; x < 16; ++x) {
      if (level.walkable(x, z)) cells.emplace_back(x, z);
    }
  }
  std::vector<PathRequest> requests;
  uint64_t state = 12345;
  auto next = [&] { state = state * 6364136223846793005ull + 1442695040888963407ull; return state >> 33; };
  for (size_t i = 0; i < count; ++i) {
    const auto [sx, sz] = cells[next() % cells.size()];
    const auto [ex, ez] = cells[next() % cells.size()];
    PathRequest request;
    request.start = test::cellCenter(level, sx, sz);
    request.end = test::cellCenter(level, ex, ez);
    request.modifiers.smooth = i % 2 == 0 ? SmoothQuality::None : SmoothQuality::Medium;
    request.modifiers.funnel = i % 3 != 0;
    requests.push_back(request);
  }
  return requests;
}

QueryServiceConfig withThreads(uint32_t threads) {
  QueryServiceConfig config;
  config.threads = threads;
  return config;
}

std::unique_ptr<NavMesh> meshOf(const GridLevel& level) {
  auto mesh = test::buildGridMesh(level);
  if (!mesh) throw std::runtime_error("the grid level's tiles do not load");
  return mesh;
}

/// The maze level, its mesh, and a service with `threads` workers over it.
struct MazeService {
  explicit MazeService(uint32_t threads) : mesh(meshOf(level)), service(*mesh, withThreads(threads)) {}
  const GridLevel level = mazeLevel();
  std::unique_ptr<NavMesh> mesh;
  QueryService service;
};

bool ready(std::future<PathResponse>& future) {
  return future.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}

/// Holds flushUpdates inside an update until release(), so searches stay paused meanwhile.
class PausedService {
 public:
  explicit PausedService(QueryService& service) : service_(service) {
    service_.queueUpdate(999, [this](NavMesh&) {
      entered_.set_value();
      release_.get_future().wait();
    });
    flusher_ = std::thread([this] { service_.flushUpdates(); });
    entered_.get_future().wait();
  }
  ~PausedService() {
    if (flusher_.joinable()) release();  // a failed REQUIRE left early
  }
  void release() {
    release_.set_value();
    flusher_.join();
  }

 private:
  QueryService& service_;
  std::promise<void> entered_, release_;
  std::thread flusher_;
};

}  // namespace

TEST_CASE("pooled results equal synchronous results", "[runtime][service][pool]") {
  MazeService maze(2);
  QueryService& service = maze.service;
  const std::vector<PathRequest> requests = someRequests(maze.level, 120);
  NavQuery query(*maze.mesh);
  REQUIRE_FALSE(service.synchronous());
  std::vector<PendingPath> pending = service.submitBatch(requests);
  REQUIRE(pending.size() == requests.size());
  size_t complete = 0;
  for (size_t i = 0; i < requests.size(); ++i) {
    const PathResponse expected = runPathRequest(query, requests[i]);
    const PathResponse got = pending[i].response.get();
    INFO("request " << i);
    CHECK(got.status == expected.status);
    CHECK(got.points == expected.points);
    CHECK(got.corridor == expected.corridor);
    CHECK(got.nodesTouched == expected.nodesTouched);
    complete += got.complete() ? 1 : 0;
  }
  CHECK(complete > 0);
  CHECK(service.counters().searchesRun >= requests.size() - 1);  // the last may still be counting
}

TEST_CASE("a new request for the same agent supersedes its pending one; cancel(ticket)", "[runtime][service][pool]") {
  MazeService maze(2);
  const GridLevel& level = maze.level;
  QueryService& service = maze.service;
  std::vector<PathRequest> requests = someRequests(level, 3);
  requests[0].agentId = requests[1].agentId = 7;
  requests[2].agentId = 8;

  PausedService paused(service);  // nothing starts while the update runs
  PendingPath first = service.submit(requests[0]);
  PendingPath second = service.submit(requests[1]);
  PendingPath other = service.submit(requests[2]);
  REQUIRE(ready(first.response));  // resolved at once by the superseding submit
  const PathResponse superseded = first.response.get();
  CHECK(superseded.cancelled());
  CHECK(superseded.status == QueryStatus::Cancelled);
  CHECK_FALSE(superseded.found());
  CHECK(superseded.points.empty());
  CHECK_FALSE(ready(second.response));
  CHECK(service.cancel(other.ticket));
  CHECK_FALSE(service.cancel(other.ticket));  // already gone
  CHECK(other.response.get().status == QueryStatus::Cancelled);
  CHECK(service.counters().pending == 1);
  paused.release();

  const PathResponse ran = second.response.get();
  CHECK_FALSE(ran.cancelled());
  CHECK(hasResult(ran.status));
  service.flushWork();
  CHECK(service.counters().cancelled == 2);
  CHECK_FALSE(service.cancel(second.ticket));  // ran already
}

TEST_CASE("queueUpdate with the same key runs once; flushUpdates applies every key", "[runtime][service][updates]") {
  MazeService maze(2);
  QueryService& service = maze.service;
  int first = 0, second = 0, other = 0;
  service.queueUpdate(5, [&](NavMesh&) { ++first; });
  service.queueUpdate(5, [&](NavMesh&) { ++second; });
  service.queueUpdate(6, [&](NavMesh&) { ++other; });
  CHECK(first + second + other == 0);  // nothing runs before the flush
  service.flushUpdates();
  CHECK(first == 0);
  CHECK(second == 1);
  CHECK(other == 1);
  CHECK(service.counters().updatesApplied == 2);
  service.flushUpdates();  // the queue is empty now
  CHECK(second == 1);
  CHECK(other == 1);
}

TEST_CASE("flushUpdates applies updates while no search runs", "[runtime][service][updates]") {
  MazeService maze(2);
  const GridLevel& level = maze.level;
  QueryService& service = maze.service;
  GridLevel walled = level;
  walled.rows[1][1] = walled.rows[2][1] = '#';
  const TileData tiles[2] = {test::buildGridTile(level, 0, 0), test::buildGridTile(walled, 0, 0)};
  const std::vector<PathRequest> requests = someRequests(level, 64);

  constexpr size_t kSubmissions = 3000;
  std::atomic<bool> submitting{true};
  std::thread submitter([&] {
    for (size_t i = 0; i < kSubmissions; ++i) {
      service.submit(requests[i % requests.size()], [](PathResponse) {});
      if (i % 16 == 15) std::this_thread::yield();
    }
    submitting = false;
  });
  uint32_t runningDuringUpdates = 0;
  uint64_t versionAfter = 0;
  int rounds = 0;
  for (; rounds < 20 || submitting.load(); ++rounds) {  // flush while searches keep arriving
    service.queueUpdate(1, [&, rounds](NavMesh& m) {
      runningDuringUpdates += service.counters().searchesRunning;
      CHECK(m.replaceTile(tiles[rounds % 2]).ok());
    });
    service.flushUpdates();
    versionAfter = maze.mesh->version();
  }
  submitter.join();
  service.flushWork();
  CHECK(runningDuringUpdates == 0);
  CHECK(service.counters().updatesApplied == static_cast<uint64_t>(rounds));
  CHECK(service.counters().searchesRun == kSubmissions);
  // A search submitted after the flush runs on the updated mesh.
  const PathResponse after = service.submit(requests[0]).response.get();
  CHECK(after.meshVersion >= versionAfter);
}

TEST_CASE("flushUpdates waits for the running search before it applies", "[runtime][service][updates]") {
  MazeService maze(2);
  const GridLevel& level = maze.level;
  QueryService& service = maze.service;
  std::promise<void> callbackEntered, releaseCallback;
  std::shared_future<void> released = releaseCallback.get_future().share();
  // The callback runs inside the search's slot: the search counts as running until it returns.
  service.submit(someRequests(level, 1)[0], [&](PathResponse) {
    callbackEntered.set_value();
    released.wait();
  });
  callbackEntered.get_future().wait();
  std::atomic<bool> applied{false};
  uint32_t runningWhenApplied = 99;
  service.queueUpdate(1, [&](NavMesh&) {
    runningWhenApplied = service.counters().searchesRunning;
    applied = true;
  });
  std::thread flusher([&] { service.flushUpdates(); });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  CHECK_FALSE(applied.load());  // still waiting: a search is running
  releaseCallback.set_value();
  flusher.join();
  CHECK(applied.load());
  CHECK(runningWhenApplied == 0);
}

TEST_CASE("flushWork finishes every queued request", "[runtime][service][pool]") {
  MazeService maze(2);
  const GridLevel& level = maze.level;
  QueryService& service = maze.service;
  std::atomic<int> delivered{0};
  const std::vector<PathRequest> requests = someRequests(level, 300);
  for (const PathRequest& request : requests) service.submit(request, [&](PathResponse) { ++delivered; });
  service.flushWork();
  CHECK(delivered.load() == 300);
  const ServiceCounters counters = service.counters();
  CHECK(counters.pending == 0);
  CHECK(counters.searchesRunning == 0);
  CHECK(counters.searchesRun == 300);
}

TEST_CASE("a throwing callback does not escape the service", "[runtime][service][pool]") {
  for (uint32_t threads : {1u, 2u}) {
    MazeService maze(threads);
    const std::vector<PathRequest> requests = someRequests(maze.level, 8);
    std::atomic<int> delivered{0};
    for (const PathRequest& request : requests) {
      maze.service.submit(request, [&](PathResponse) {
        ++delivered;
        throw std::runtime_error("a game's bug");
      });
    }
    maze.service.flushWork();
    CHECK(delivered.load() == 8);
    CHECK(maze.service.counters().searchesRun == 8);
    CHECK(hasResult(maze.service.submit(requests[0]).response.get().status));  // still serving
  }
}

TEST_CASE("one thread: requests run synchronously on the caller", "[runtime][service][pool]") {
  MazeService maze(1);
  const GridLevel& level = maze.level;
  QueryService& service = maze.service;
  CHECK(service.synchronous());
  CHECK(service.threadCount() == 1);
  const std::vector<PathRequest> requests = someRequests(level, 4);
  PendingPath pending = service.submit(requests[0]);
  CHECK(ready(pending.response));
  std::thread::id ranOn;
  service.submit(requests[1], [&](PathResponse) { ranOn = std::this_thread::get_id(); });
  CHECK(ranOn == std::this_thread::get_id());
  // A callback that submits again queues; the drain loop runs it before submit returns.
  int nested = 0;
  service.submit(requests[2], [&](PathResponse) { service.submit(requests[3], [&](PathResponse) { ++nested; }); });
  CHECK(nested == 1);
  CHECK(service.counters().searchesRun == 4);
}

TEST_CASE("the default thread count comes from the cores", "[runtime][service][pool]") {
  const uint32_t cores = std::max(1u, std::thread::hardware_concurrency());
  const uint32_t threads = resolveThreadCount({});
  CHECK(threads >= 1);
  CHECK(threads <= cores);
  QueryServiceConfig hugeWorkers;
  hugeWorkers.bytesPerWorker = SIZE_MAX / 2;  // no machine has room for two of these
  CHECK(resolveThreadCount(hugeWorkers) == 1);
  QueryServiceConfig explicitThreads;
  explicitThreads.threads = 3;
  CHECK(resolveThreadCount(explicitThreads) == 3);
}
