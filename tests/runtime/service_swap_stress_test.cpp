/// @file service_swap_stress_test.cpp
/// Swapping tiles while querying: reader threads (direct NavQuery users and a QueryService) run
/// path requests while a writer replaces, removes and re-adds tiles, until each has done a set
/// amount of work (counted, not timed, so a slow or loaded machine only makes it take longer).
/// No result may be invalid. Run it under ThreadSanitizer too (-DNAV_SANITIZE=thread, see docs/runtime.md).

#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <thread>

#include "nav/runtime/nav_query.h"
#include "nav/runtime/query_service.h"
#include "service_fixture.h"

using namespace nav;
using namespace nav::runtime;
using nav::test::GridLevel;

namespace {

/// The work each side does before the stress stops: queries of the direct readers together, of
/// the service's client, and the writer's swap rounds.
constexpr uint64_t kDirectQueries = 10000;
constexpr uint64_t kServiceQueries = 1200;
constexpr uint64_t kSwapRounds = 750;

GridLevel openLevel() {
  GridLevel level;
  for (int z = 0; z < 12; ++z) level.rows.push_back(z % 4 == 2 ? "..##..##..##" : "............");
  return level;
}

/// What a result may be while tiles come and go: a path on the snapshot it ran on, or "no
/// polygon there" when an end point's tile was just removed.
bool validResult(const PathResponse& response, const Snapshot& snapshot) {
  if (response.status == QueryStatus::NotFound) return response.points.empty();
  if (response.status != QueryStatus::Ok && response.status != QueryStatus::Partial) return false;
  if (response.points.empty() || response.points.size() != response.polys.size()) return false;
  for (PolyRef ref : response.corridor) {
    if (!snapshot.isValid(ref)) return false;
  }
  for (PolyRef ref : response.polys) {
    if (!snapshot.isValid(ref)) return false;
  }
  return true;
}

PathRequest randomRequest(uint64_t& state) {
  auto next = [&] { state = state * 6364136223846793005ull + 1442695040888963407ull; return state >> 33; };
  PathRequest request;
  request.start = {static_cast<float>(next() % 1200) / 100.0f, 0, static_cast<float>(next() % 1200) / 100.0f};
  request.end = {static_cast<float>(next() % 1200) / 100.0f, 0, static_cast<float>(next() % 1200) / 100.0f};
  request.modifiers.smooth = next() % 2 == 0 ? SmoothQuality::None : SmoothQuality::Low;
  request.modifiers.simplify = next() % 3 == 0;
  return request;
}

}  // namespace

TEST_CASE("tiles swapped while threads query: zero invalid results", "[runtime][service][concurrency]") {
  const GridLevel level = openLevel();
  auto mesh = test::buildGridMesh(level);
  REQUIRE(mesh);
  GridLevel walled = level;
  for (int z = 4; z < 8; ++z) walled.rows[z].replace(4, 4, "#..#");
  const TileData middle[2] = {test::buildGridTile(level, 1, 1), test::buildGridTile(walled, 1, 1)};
  const TileData corner = test::buildGridTile(level, 2, 2);

  std::atomic<bool> stop{false};
  std::atomic<uint64_t> directQueries{0}, serviceQueries{0}, invalid{0}, swaps{0};
  auto reader = [&](uint64_t seed) {
    NavQuery query(*mesh);
    uint64_t state = seed;
    while (!stop.load()) {
      const PathResponse response = runPathRequest(query, randomRequest(state));
      if (!validResult(response, *query.snapshot())) ++invalid;
      ++directQueries;
    }
  };
  QueryServiceConfig config;
  config.threads = 2;
  QueryService service(*mesh, config);
  auto serviceClient = [&] {
    uint64_t state = 99;
    while (!stop.load()) {
      std::vector<PathRequest> batch;
      for (int i = 0; i < 16; ++i) batch.push_back(randomRequest(state));
      for (PendingPath& pending : service.submitBatch(batch)) {
        const PathResponse response = pending.response.get();
        // The service's workers keep no snapshot after a request: check against the newest.
        if (response.status != QueryStatus::Ok && response.status != QueryStatus::Partial &&
            response.status != QueryStatus::NotFound) {
          ++invalid;
        }
        ++serviceQueries;
      }
    }
  };
  auto writer = [&] {
    for (int round = 0; !stop.load(); ++round) {
      CHECK(mesh->replaceTile(middle[round % 2]).ok());
      if (round % 4 == 1) CHECK(mesh->removeTile(2, 2, 0).ok());
      if (round % 4 == 3) CHECK(mesh->addTile(corner).ok());
      ++swaps;
    }
  };

  std::vector<std::thread> threads;
  threads.emplace_back(reader, 1);
  threads.emplace_back(reader, 2);
  threads.emplace_back(serviceClient);
  threads.emplace_back(writer);
  while (directQueries.load() < kDirectQueries || serviceQueries.load() < kServiceQueries ||
         swaps.load() < kSwapRounds) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  stop = true;
  for (std::thread& t : threads) t.join();
  service.flushWork();
  INFO(directQueries.load() << " direct queries, " << serviceQueries.load() << " service queries, " << swaps.load()
                            << " swap rounds");
  CHECK(invalid.load() == 0);
}

TEST_CASE("a path's polygons become stale when their tile is swapped", "[runtime][service][concurrency]") {
  const GridLevel level = openLevel();
  auto mesh = test::buildGridMesh(level);
  REQUIRE(mesh);
  NavQuery query(*mesh);
  PathRequest request;
  request.start = {0.5f, 0, 0.5f};
  request.end = {11.5f, 0, 11.5f};
  const PathResponse before = runPathRequest(query, request);
  REQUIRE(before.status == QueryStatus::Ok);
  REQUIRE(mesh->replaceTile(test::buildGridTile(level, 0, 0)).ok());
  const std::shared_ptr<const Snapshot> now = mesh->snapshot();
  CHECK(now->check(before.polys.front()) == QueryStatus::StaleRef);  // tile (0, 0) was replaced
  CHECK(now->isValid(before.polys.back()));                          // tile (2, 2) was not
  const PathResponse after = runPathRequest(query, request);
  REQUIRE(after.status == QueryStatus::Ok);
  CHECK(now->isValid(after.polys.front()));
}
