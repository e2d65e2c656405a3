// Density-aware re-routing (docs/crowd.md, "Density"): two parallel corridors between a start
// room and a goal room, the free one about 20 % longer than the short one, which a standing crowd
// (Idle agents, packed) blocks. With density on the walkers take the free corridor and arrive;
// with density off they walk into the short one and queue at the crowd. Also: density re-paths
// with their comparison, and determinism with density on.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

#include "crowd_fixture.h"
#include "nav/runtime/query_service.h"

namespace nav::crowd::test {
namespace {

using nav::test::GridLevel;

/// Rooms x in [0, 6) and [30, 36), joined by two 2 m corridors 24 m long: the short one at
/// z in [0, 2), the long one at z in [7, 9), a wall block between them (1 m cells, 8-cell tiles).
/// From (2, 1) to (34, 1) the short way is 32 m, the long one 2 x sqrt(4^2 + 6^2) + 24 = 38.4 m,
/// 20 % longer.
GridLevel twoCorridors() {
  GridLevel level;
  level.tileCells = 8;
  const std::string open(36, '.');
  const std::string walled = std::string(6, '.') + std::string(24, '#') + std::string(6, '.');
  level.rows = {open, open, walled, walled, walled, walled, walled, open, open};
  return level;
}

bool inLongCorridor(const Vec3& p) { return p.x > 6.0f && p.x < 30.0f && p.z > 7.0f; }
bool inShortCorridor(const Vec3& p) { return p.x > 6.0f && p.x < 30.0f && p.z < 2.0f; }

/// What the walkers did in one run.
struct CorridorRun {
  std::vector<bool> usedLong;   // per walker: its feet were in the long corridor at some tick
  std::vector<bool> usedShort;  // past the crowd's front, x > 12.3 m, in the short corridor
  std::vector<Vec3> endM;       // feet at the end
  std::vector<AgentState> endState;
  uint32_t densityRepaths = 0;
  uint32_t densityPathsTaken = 0;
  std::vector<uint32_t> bits;  // the walkers' bits at the end (determinism)
};

/// The standing crowd: 3 rows x 13 columns packed in the short corridor from x = 12 m to 20 m.
void addStandingCrowd(Crowd& crowd) {
  for (int column = 0; column < 13; ++column) {
    for (const float z : {0.32f, 1.0f, 1.68f}) addAt(crowd, {12.3f + 0.62f * static_cast<float>(column), 0.0f, z});
  }
}

/// Walkers from the short corridor's mouth to the goal room, with density on or off, for `ticks`.
/// With `crowdAfterFirstPath` the standing crowd appears after the walkers' first paths were
/// planned (through the short corridor), and the walkers refresh no path on their own, so only a
/// density re-path can send them round. With `onService` the paths, density re-paths included,
/// are requests to a QueryService of two workers.
CorridorRun runCorridors(bool densityOn, int ticks, bool crowdAfterFirstPath = false, bool onService = false) {
  const GridLevel level = twoCorridors();
  auto mesh = nav::test::buildGridMesh(level);
  CrowdConfig config;
  config.density.enabled = densityOn;
  runtime::QueryService service(*mesh, runtime::QueryServiceConfig{2});
  Crowd crowd = onService ? Crowd(service, *mesh, config) : Crowd(*mesh, config);
  if (!crowdAfterFirstPath) addStandingCrowd(crowd);
  AgentParams params = humanoidAgent();
  if (crowdAfterFirstPath) params.repathIntervalS = 3600.0f;
  // Six walkers at the short corridor's mouth, each to its mirror point in the goal room.
  std::vector<AgentId> walkers;
  for (const float x : {1.0f, 2.0f, 3.0f}) {
    for (const float z : {0.6f, 1.5f}) {
      walkers.push_back(addAt(crowd, {x, 0.0f, z}, params));
      REQUIRE(crowd.setTarget(walkers.back(), {36.0f - x, 0.0f, z}) == CrowdStatus::Ok);
    }
  }
  CorridorRun run;
  run.usedLong.assign(walkers.size(), false);
  run.usedShort.assign(walkers.size(), false);
  for (int tick = 0; tick < ticks; ++tick) {
    if (crowdAfterFirstPath && tick == 1) addStandingCrowd(crowd);
    REQUIRE(crowd.update(kDtS) == CrowdStatus::Ok);
    run.densityRepaths += crowd.lastStats().densityRepaths;
    run.densityPathsTaken += crowd.lastStats().densityPathsTaken;
    for (size_t i = 0; i < walkers.size(); ++i) {
      const Vec3 feet = crowd.agent(walkers[i]).view.feetM;
      if (inLongCorridor(feet)) run.usedLong[i] = true;
      if (inShortCorridor(feet) && feet.x > 12.3f) run.usedShort[i] = true;
    }
  }
  for (const AgentId id : walkers) {
    run.endM.push_back(crowd.agent(id).view.feetM);
    run.endState.push_back(crowd.agent(id).view.state);
  }
  run.bits = crowdBits(crowd, walkers);
  return run;
}

}  // namespace

TEST_CASE("with density on, walkers take the free corridor round a standing crowd", "[crowd][density][corridor]") {
  const CorridorRun run = runCorridors(true, 1200);
  int arrived = 0;
  for (size_t i = 0; i < run.usedLong.size(); ++i) {
    CAPTURE(i, run.endM[i].x, run.endM[i].z, toString(run.endState[i]));
    CHECK(run.usedLong[i]);
    CHECK_FALSE(run.usedShort[i]);
    arrived += run.endState[i] == AgentState::Arrived ? 1 : 0;
  }
  std::printf("crowd density on: %d of %zu walkers arrived through the long corridor, %u density re-paths, %u taken\n",
              arrived, run.usedLong.size(), run.densityRepaths, run.densityPathsTaken);
  CHECK(arrived == static_cast<int>(run.usedLong.size()));
}

TEST_CASE("with density off, walkers queue in the blocked corridor", "[crowd][density][corridor]") {
  const CorridorRun run = runCorridors(false, 1200);
  int queued = 0;
  for (size_t i = 0; i < run.usedLong.size(); ++i) {
    CAPTURE(i, run.endM[i].x, run.endM[i].z, toString(run.endState[i]));
    CHECK_FALSE(run.usedLong[i]);
    CHECK(run.endState[i] != AgentState::Arrived);
    // In the short corridor or at its mouth, in front of the crowd.
    CHECK(run.endM[i].z < 2.0f);
    CHECK(run.endM[i].x < 30.0f);
    queued += run.endM[i].x > 6.0f ? 1 : 0;
  }
  std::printf("crowd density off: %d of %zu walkers in the short corridor at the end, none in the long one\n", queued,
              run.usedLong.size());
  CHECK(run.densityRepaths == 0);
  CHECK(queued >= 1);
}

TEST_CASE("a crowd that appears after the paths were planned makes the walkers re-path round it",
          "[crowd][density][corridor]") {
  const CorridorRun on = runCorridors(true, 2400, true);
  std::printf("crowd density on, crowd after the first paths: %u density re-paths, %u taken\n", on.densityRepaths,
              on.densityPathsTaken);
  // Most walkers take a density re-path; one pushed out of its corridor may be planned round
  // the crowd by the ordinary plan, which uses the same density costs.
  CHECK(on.densityPathsTaken > 0);
  for (size_t i = 0; i < on.usedLong.size(); ++i) {
    CAPTURE(i, on.endM[i].x, on.endM[i].z, toString(on.endState[i]));
    CHECK(on.usedLong[i]);
    CHECK(on.endState[i] == AgentState::Arrived);
  }
  const CorridorRun off = runCorridors(false, 1200, true);
  for (size_t i = 0; i < off.usedLong.size(); ++i) {
    CAPTURE(i, off.endM[i].x, off.endM[i].z, toString(off.endState[i]));
    CHECK_FALSE(off.usedLong[i]);
    CHECK(off.endState[i] != AgentState::Arrived);
  }
}

TEST_CASE("density re-paths on a QueryService are compared when they arrive", "[crowd][density][corridor][service]") {
  const CorridorRun on = runCorridors(true, 2400, true, true);
  std::printf("crowd density on a service, crowd after the first paths: %u density re-paths, %u taken\n",
              on.densityRepaths, on.densityPathsTaken);
  CHECK(on.densityPathsTaken > 0);
  for (size_t i = 0; i < on.usedLong.size(); ++i) {
    CAPTURE(i, on.endM[i].x, on.endM[i].z, toString(on.endState[i]));
    CHECK(on.usedLong[i]);
    CHECK(on.endState[i] == AgentState::Arrived);
  }
  const CorridorRun off = runCorridors(false, 1200, true, true);
  for (size_t i = 0; i < off.usedLong.size(); ++i) CHECK_FALSE(off.usedLong[i]);
  CHECK(off.densityRepaths == 0);
}

TEST_CASE("density re-routing is deterministic", "[crowd][density][determinism]") {
  const CorridorRun a = runCorridors(true, 300, true);
  const CorridorRun b = runCorridors(true, 300, true);
  CHECK(a.bits == b.bits);
  CHECK(a.densityRepaths == b.densityRepaths);
  CHECK(a.densityRepaths > 0);
  const CorridorRun c = runCorridors(true, 300, true, true);
  const CorridorRun d = runCorridors(true, 300, true, true);
  CHECK(c.bits == d.bits);
  CHECK(c.densityRepaths == d.densityRepaths);
}

}  // namespace nav::crowd::test
