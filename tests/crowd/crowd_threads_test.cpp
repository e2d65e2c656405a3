// The Crowd's passes on its pool and its paths on a QueryService: the same scene ticked with 1,
// 2, 3 and 4 threads, with paths inline and on services of 1 (synchronous), 2 and 4 workers,
// gives bit-identical agents; a new target while a request is in flight wins; the fast
// (non-deterministic) mode still walks everyone home. Tagged [concurrency]: scripts/sanitize.sh
// runs them under ThreadSanitizer.

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdio>

#include "crowd_fixture.h"

namespace nav::crowd::test {
namespace {

using nav::test::cellCenter;
using nav::test::GridLevel;

/// A 32 x 32 m level with a few wall blocks, so that paths turn and agents meet in gaps.
GridLevel blockLevel() {
  GridLevel level{std::vector<std::string>(32, std::string(32, '.'))};
  for (int z = 6; z < 26; z += 8) {
    for (int x = 4; x < 28; x += 8) {
      for (int dz = 0; dz < 3; ++dz)
        for (int dx = 0; dx < 3; ++dx) level.rows[z + dz][x + dx] = '#';
    }
  }
  return level;
}

/// A seeded LCG over the walkable cells, so that every run picks the same targets; one target in
/// three is the cell (16, 16), so that a pack forms there and the overlap projection works.
struct CellPicker {
  uint64_t state;
  Vec3 next(const GridLevel& level) {
    for (;;) {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      if ((state >> 40) % 3 == 0) return cellCenter(level, 16, 16);
      const int x = static_cast<int>((state >> 33) % 32), z = static_cast<int>((state >> 17) % 32);
      if (level.walkable(x, z)) return cellCenter(level, x, z);
    }
  }
};

/// How a scene run plans its paths.
struct PathMode {
  bool service = false;
  uint32_t serviceThreads = 1;  ///< 1 = a synchronous service
};

/// 140 agents on `level`, each sent to a random cell and to a new one on arrival, for 300 ticks;
/// the agents' bits at the end.
std::vector<uint32_t> runScene(const GridLevel& level, const runtime::NavMesh& mesh, uint32_t threads, PathMode mode) {
  CrowdConfig config;
  config.threads = threads;
  std::unique_ptr<runtime::QueryService> service;
  if (mode.service) {
    service = std::make_unique<runtime::QueryService>(const_cast<runtime::NavMesh&>(mesh),
                                                      runtime::QueryServiceConfig{mode.serviceThreads});
  }
  std::unique_ptr<Crowd> crowd =
      service ? std::make_unique<Crowd>(*service, mesh, config) : std::make_unique<Crowd>(mesh, config);
  REQUIRE(crowd->threadCount() == threads);
  CellPicker picker{7};
  std::vector<AgentId> ids;
  for (int z = 1; z < 31 && ids.size() < 140; z += 2) {
    for (int x = 1; x < 31 && ids.size() < 140; x += 3) {
      if (!level.walkable(x, z)) continue;
      ids.push_back(addAt(*crowd, cellCenter(level, x, z)));
      REQUIRE(crowd->setTarget(ids.back(), picker.next(level)) == CrowdStatus::Ok);
    }
  }
  REQUIRE(ids.size() == 140);
  for (int tick = 0; tick < 300; ++tick) {
    REQUIRE(crowd->update(kDtS) == CrowdStatus::Ok);
    for (AgentId id : ids) {
      if (crowd->agent(id).view.state == AgentState::Arrived)
        REQUIRE(crowd->setTarget(id, picker.next(level)) == CrowdStatus::Ok);
    }
  }
  return crowdBits(*crowd, ids);
}

TEST_CASE("a crowd gives bit-identical agents on 1, 2, 3 and 4 threads", "[crowd][threads][concurrency]") {
  const GridLevel level = blockLevel();
  auto mesh = nav::test::buildGridMesh(level);
  const std::vector<uint32_t> one = runScene(level, *mesh, 1, {});
  for (uint32_t threads : {2u, 3u, 4u}) {
    INFO("threads " << threads);
    CHECK(runScene(level, *mesh, threads, {}) == one);
  }
}

TEST_CASE("paths on a QueryService are applied at tick boundaries: bit-identical for any workers and threads",
          "[crowd][threads][service][concurrency]") {
  const GridLevel level = blockLevel();
  auto mesh = nav::test::buildGridMesh(level);
  const std::vector<uint32_t> synchronous = runScene(level, *mesh, 1, {true, 1});
  CHECK(synchronous != runScene(level, *mesh, 1, {}));  // a path arrives a tick later than inline
  for (const auto& [threads, workers] : {std::pair{1u, 2u}, std::pair{2u, 2u}, std::pair{2u, 4u}, std::pair{3u, 1u}}) {
    INFO("crowd threads " << threads << ", service workers " << workers);
    CHECK(runScene(level, *mesh, threads, {true, workers}) == synchronous);
  }
}

TEST_CASE("a new target while a request is in flight: the old response is dropped", "[crowd][threads][service]") {
  const GridLevel level = blockLevel();
  auto mesh = nav::test::buildGridMesh(level);
  runtime::QueryService service(*mesh, runtime::QueryServiceConfig{2});
  Crowd crowd(service, *mesh);
  const AgentId id = addAt(crowd, cellCenter(level, 1, 1));
  REQUIRE(crowd.setTarget(id, cellCenter(level, 30, 1)) == CrowdStatus::Ok);
  REQUIRE(crowd.update(kDtS) == CrowdStatus::Ok);  // submits the path to (30, 1)
  CHECK(crowd.lastStats().pathsRequested == 1);
  CHECK(crowd.agent(id).view.state == AgentState::WaitingForPath);
  REQUIRE(crowd.setTarget(id, cellCenter(level, 1, 30)) == CrowdStatus::Ok);
  REQUIRE(crowd.update(kDtS) == CrowdStatus::Ok);  // drops the first response, submits the second
  CHECK(crowd.lastStats().pathsApplied == 0);
  CHECK(crowd.lastStats().pathsRequested == 1);
  CHECK(crowd.agent(id).view.state == AgentState::WaitingForPath);
  for (int tick = 0; tick < 1200 && crowd.agent(id).view.state != AgentState::Arrived; ++tick)
    REQUIRE(crowd.update(kDtS) == CrowdStatus::Ok);
  const AgentView view = crowd.agent(id).view;
  CHECK(view.state == AgentState::Arrived);
  CHECK(std::abs(view.feetM.x - cellCenter(level, 1, 30).x) < 0.1f);
  CHECK(std::abs(view.feetM.z - cellCenter(level, 1, 30).z) < 0.1f);
}

TEST_CASE("removing an agent or clearing its target with a request in flight is safe", "[crowd][threads][service]") {
  const GridLevel level = blockLevel();
  auto mesh = nav::test::buildGridMesh(level);
  runtime::QueryService service(*mesh, runtime::QueryServiceConfig{2});
  Crowd crowd(service, *mesh);
  const AgentId a = addAt(crowd, cellCenter(level, 1, 1)), b = addAt(crowd, cellCenter(level, 3, 1));
  REQUIRE(crowd.setTarget(a, cellCenter(level, 30, 30)) == CrowdStatus::Ok);
  REQUIRE(crowd.setTarget(b, cellCenter(level, 30, 30)) == CrowdStatus::Ok);
  REQUIRE(crowd.update(kDtS) == CrowdStatus::Ok);
  REQUIRE(crowd.removeAgent(a) == CrowdStatus::Ok);
  REQUIRE(crowd.clearTarget(b) == CrowdStatus::Ok);
  for (int tick = 0; tick < 30; ++tick) REQUIRE(crowd.update(kDtS) == CrowdStatus::Ok);
  CHECK(crowd.agent(a).status == CrowdStatus::StaleId);
  CHECK(crowd.agent(b).view.state == AgentState::Idle);
  CHECK(crowd.agent(b).view.velocityMps.x == 0.0f);
  CHECK(crowd.lastStats().pathsPending == 0);
}

TEST_CASE("the fast path mode applies responses when they are ready and everyone still arrives",
          "[crowd][threads][service][concurrency]") {
  // Twenty agents in lanes 1.5 m apart, each to the far end of its own lane, so that no two
  // meet: when each path arrives (the timing this mode gives up) changes only when each agent
  // starts, not whether the crowd gets home. (Where agents meet, the order of arrivals can lead
  // to a local-avoidance deadlock: docs/crowd.md, "What is missing".)
  GridLevel level{std::vector<std::string>(32, std::string(32, '.'))};
  auto mesh = nav::test::buildGridMesh(level);
  runtime::QueryService service(*mesh, runtime::QueryServiceConfig{2});
  CrowdConfig config;
  config.threads = 2;
  config.deterministicPaths = false;
  Crowd crowd(service, *mesh, config);
  std::vector<AgentId> ids;
  for (int i = 0; i < 20; ++i) {
    const float z = 1.0f + 1.5f * static_cast<float>(i);
    ids.push_back(addAt(crowd, {1.0f, 0.0f, z}));
    REQUIRE(crowd.setTarget(ids.back(), {31.0f, 0.0f, z}) == CrowdStatus::Ok);
  }
  CrowdRunner runner(crowd, *mesh, &level, ids);
  uint32_t applied = 0, requested = 0;
  for (int tick = 0; tick < 1200 && !runner.allArrived(); ++tick) {
    runner.step();
    applied += crowd.lastStats().pathsApplied;
    requested += crowd.lastStats().pathsRequested;
  }
  const CrowdReport& report = runner.report();
  std::printf("crowd fast path mode, 20 agents: last arrival tick %d, %u requests, %u applied\n",
              report.lastArrivalTick, requested, applied);
  CHECK(runner.allArrived());
  CHECK(requested >= 20);
  CHECK(applied >= 20);
  CHECK(applied <= requested);
  CHECK(report.maxPairPenetrationM <= 0.02f);
}

}  // namespace
}  // namespace nav::crowd::test
