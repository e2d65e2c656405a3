// Crowds walking grid levels (1/30 s ticks): one agent round a wall, clearTarget, 20 agents
// crossing, a head-on pair in a 1.2 m corridor, a dense pack, the overlap projection against a
// wall, determinism. Every tick the runner measures pair overlaps, the distance to the mesh
// surface and wall-cell visits (crowd_fixture.h).

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "crowd_fixture.h"

namespace nav::crowd::test {
namespace {

using nav::test::cellCenter;
using nav::test::GridLevel;

constexpr float kPenetrationBoundM = 0.02f;
constexpr float kOffMeshBoundM = 0.05f;

float speedOf(const AgentView& view) { return std::hypot(view.velocityMps.x, view.velocityMps.z); }

GridLevel openLevel(int cells) { return GridLevel{std::vector<std::string>(cells, std::string(cells, '.'))}; }

TEST_CASE("one agent walks round a wall to its target and arrives", "[crowd][walk]") {
  const GridLevel level{{
      "............",
      "............",
      ".....#......",
      ".....#......",
      ".....#......",
      ".....#......",
      ".....#......",
      ".....#......",
  }};
  auto mesh = nav::test::buildGridMesh(level);
  Crowd crowd(*mesh);
  const AgentId id = addAt(crowd, cellCenter(level, 2, 6));
  REQUIRE(crowd.setTarget(id, cellCenter(level, 9, 6)) == CrowdStatus::Ok);
  CrowdRunner runner(crowd, *mesh, &level, {id});
  const CrowdReport& report = runner.runUntilArrived(900);
  const AgentView view = crowd.agent(id).view;
  std::printf("crowd walk round a wall: arrived at tick %d, off the mesh at most %.4f m\n", report.lastArrivalTick,
              report.maxOffMeshM);
  CAPTURE(report.ticks, report.maxOffMeshM, view.feetM.x, view.feetM.z, toString(view.state));
  REQUIRE(view.state == AgentState::Arrived);
  CHECK(speedOf(view) < 0.01f);
  CHECK(std::hypot(view.feetM.x - 9.5f, view.feetM.z - 6.5f) <= 0.05f);
  CHECK(report.maxOffMeshM <= kOffMeshBoundM);
  CHECK(report.wallCellVisits == 0);
  // Round the wall's end (z < 2) the path is about 2 x 5.3 m: 11 s at 1.4 m/s, plus the slow-down.
  CHECK(report.lastArrivalTick < 500);
  // It stays arrived.
  for (int tick = 0; tick < 30; ++tick) runner.step();
  CHECK(crowd.agent(id).view.state == AgentState::Arrived);
}

TEST_CASE("clearTarget stops the agent where it is", "[crowd][walk]") {
  const GridLevel level = openLevel(12);
  auto mesh = nav::test::buildGridMesh(level);
  Crowd crowd(*mesh);
  const AgentId id = addAt(crowd, cellCenter(level, 1, 1));
  REQUIRE(crowd.setTarget(id, cellCenter(level, 10, 10)) == CrowdStatus::Ok);
  for (int tick = 0; tick < 30; ++tick) REQUIRE(crowd.update(kDtS) == CrowdStatus::Ok);
  REQUIRE(crowd.agent(id).view.state == AgentState::Moving);
  REQUIRE(speedOf(crowd.agent(id).view) > 0.5f);
  REQUIRE(crowd.clearTarget(id) == CrowdStatus::Ok);
  const AgentView stopped = crowd.agent(id).view;
  CHECK(stopped.state == AgentState::Idle);
  CHECK(speedOf(stopped) == 0.0f);
  for (int tick = 0; tick < 30; ++tick) REQUIRE(crowd.update(kDtS) == CrowdStatus::Ok);
  CHECK(crowd.agent(id).view.feetM == stopped.feetM);
}

/// 20 agents in two rows of 10 on a 20 m level, each walking to the other row's side.
std::vector<AgentId> crossingAgents(Crowd& crowd, const GridLevel& level) {
  std::vector<AgentId> ids;
  for (int i = 0; i < 10; ++i) {
    const int x = 1 + 2 * i;
    ids.push_back(addAt(crowd, cellCenter(level, x, 2)));
    REQUIRE(crowd.setTarget(ids.back(), cellCenter(level, 19 - x, 18)) == CrowdStatus::Ok);
    ids.push_back(addAt(crowd, cellCenter(level, x, 18)));
    REQUIRE(crowd.setTarget(ids.back(), cellCenter(level, 19 - x, 2)) == CrowdStatus::Ok);
  }
  return ids;
}

TEST_CASE("20 agents crossing an open level all arrive without overlapping", "[crowd][walk][dense]") {
  const GridLevel level = openLevel(20);
  auto mesh = nav::test::buildGridMesh(level);
  Crowd crowd(*mesh);
  CrowdRunner runner(crowd, *mesh, &level, crossingAgents(crowd, level));
  const CrowdReport& report = runner.runUntilArrived(1500);
  std::printf("crowd 20 crossing: last arrival tick %d, deepest overlap %.4f m, off the mesh %.4f m\n",
              report.lastArrivalTick, report.maxPairPenetrationM, report.maxOffMeshM);
  CAPTURE(report.ticks, report.maxPairPenetrationM, report.maxOffMeshM);
  CHECK(report.lastArrivalTick > 0);
  CHECK(report.maxPairPenetrationM <= kPenetrationBoundM);
  CHECK(report.maxOffMeshM <= kOffMeshBoundM);
  CHECK(report.wallCellVisits == 0);
}

TEST_CASE("two agents head-on in a 1.2 m corridor pass without overlap and arrive", "[crowd][walk]") {
  GridLevel level{std::vector<std::string>(3, std::string(40, '.'))};
  level.cellM = 0.4f;
  level.tileCells = 8;
  auto mesh = nav::test::buildGridMesh(level);
  Crowd crowd(*mesh);
  AgentParams params = humanoidAgent();
  params.radiusM = 0.25f;
  std::vector<AgentId> ids{addAt(crowd, cellCenter(level, 1, 1), params),
                           addAt(crowd, cellCenter(level, 38, 1), params)};
  REQUIRE(crowd.setTarget(ids[0], cellCenter(level, 38, 1)) == CrowdStatus::Ok);
  REQUIRE(crowd.setTarget(ids[1], cellCenter(level, 1, 1)) == CrowdStatus::Ok);
  CrowdRunner runner(crowd, *mesh, &level, ids);
  const CrowdReport& report = runner.runUntilArrived(1500);
  std::printf("crowd corridor head-on: last arrival tick %d, deepest overlap %.4f m, off the mesh %.4f m\n",
              report.lastArrivalTick, report.maxPairPenetrationM, report.maxOffMeshM);
  CAPTURE(report.ticks, report.maxPairPenetrationM, report.maxOffMeshM);
  CHECK(report.lastArrivalTick > 0);
  CHECK(report.maxPairPenetrationM <= 0.001f);
  CHECK(report.maxOffMeshM <= kOffMeshBoundM);
  CHECK(report.wallCellVisits == 0);
}

TEST_CASE("two agents of 0.3 m head-on in a 1.2 m corridor: one passes or waits, no overlap, both arrive",
          "[crowd][walk]") {
  // Side by side two discs of 0.3 m fill the 1.2 m exactly: they pass touching both walls and
  // each other, or one waits for the other; either way neither may stop for good.
  GridLevel level{std::vector<std::string>(3, std::string(40, '.'))};
  level.cellM = 0.4f;
  level.tileCells = 8;
  auto mesh = nav::test::buildGridMesh(level);
  Crowd crowd(*mesh);
  std::vector<AgentId> ids{addAt(crowd, cellCenter(level, 1, 1)), addAt(crowd, cellCenter(level, 38, 1))};
  REQUIRE(crowd.setTarget(ids[0], cellCenter(level, 38, 1)) == CrowdStatus::Ok);
  REQUIRE(crowd.setTarget(ids[1], cellCenter(level, 1, 1)) == CrowdStatus::Ok);
  CrowdRunner runner(crowd, *mesh, &level, ids);
  const CrowdReport& report = runner.runUntilArrived(3000);
  std::printf("crowd corridor head-on, 0.3 m: last arrival tick %d, deepest overlap %.4f m, off the mesh %.4f m\n",
              report.lastArrivalTick, report.maxPairPenetrationM, report.maxOffMeshM);
  CAPTURE(report.ticks, report.maxPairPenetrationM, report.maxOffMeshM, report.wallCellVisits);
  REQUIRE(runner.allArrived());  // no deadlock
  CHECK(report.maxPairPenetrationM <= kPenetrationBoundM);
  CHECK(report.maxOffMeshM <= kOffMeshBoundM);
  CHECK(report.wallCellVisits == 0);
}

TEST_CASE("a dense pack converging on one point: the projection keeps overlaps within 2 cm", "[crowd][walk][dense]") {
  const GridLevel level = openLevel(24);
  auto mesh = nav::test::buildGridMesh(level);
  Crowd crowd(*mesh);
  std::vector<AgentId> ids;
  for (int i = 0; i < 80; ++i) {
    const double angle = 2.0 * 3.14159265358979 * i / 80.0;
    const Vec3 start{static_cast<float>(12 + 10 * std::cos(angle)), 0, static_cast<float>(12 + 10 * std::sin(angle))};
    ids.push_back(addAt(crowd, start));
    REQUIRE(crowd.setTarget(ids.back(), {12, 0, 12}) == CrowdStatus::Ok);
  }
  CrowdRunner runner(crowd, *mesh, &level, ids);
  float deepestBeforeM = 0;
  for (int tick = 0; tick < 450; ++tick) {
    runner.step();
    deepestBeforeM = std::max(deepestBeforeM, crowd.lastStats().maxOverlapBeforeSeparationM);
  }
  const CrowdReport& report = runner.report();
  std::printf("crowd 80 converging: deepest overlap %.4f m after the projection, %.4f m before it\n",
              report.maxPairPenetrationM, deepestBeforeM);
  CAPTURE(report.maxPairPenetrationM, deepestBeforeM, report.maxOffMeshM);
  CHECK(report.maxPairPenetrationM <= kPenetrationBoundM);
  CHECK(report.maxOffMeshM <= kOffMeshBoundM);
}

TEST_CASE("the overlap projection never pushes an agent through a wall", "[crowd][walk][walls]") {
  // A 1 m wide corridor along z; two agents of 0.5 m radius overlapping across it.
  const GridLevel level{{"#.#", "#.#", "#.#", "#.#"}};
  auto mesh = nav::test::buildGridMesh(level);
  Crowd crowd(*mesh);
  AgentParams params = humanoidAgent();
  params.radiusM = 0.5f;
  std::vector<AgentId> ids{addAt(crowd, {1.1f, 0, 2.0f}, params), addAt(crowd, {1.3f, 0, 2.0f}, params)};
  CrowdRunner runner(crowd, *mesh, &level, ids);
  for (int tick = 0; tick < 10; ++tick) runner.step();
  CHECK(runner.report().wallCellVisits == 0);
  CHECK(runner.report().maxOffMeshM <= kOffMeshBoundM);
}

TEST_CASE("on a ramp the feet follow the surface height", "[crowd][walk][surface]") {
  GridLevel level = openLevel(12);
  level.slopeYPerX = 0.2f;
  auto mesh = nav::test::buildGridMesh(level);
  Crowd crowd(*mesh);
  const AgentId id = addAt(crowd, cellCenter(level, 1, 6));
  REQUIRE(crowd.setTarget(id, cellCenter(level, 10, 6)) == CrowdStatus::Ok);
  CrowdRunner runner(crowd, *mesh, &level, {id});
  float maxHeightErrorM = 0;
  while (crowd.agent(id).view.state != AgentState::Arrived && runner.report().ticks < 600) {
    runner.step();
    const Vec3 feet = crowd.agent(id).view.feetM;
    maxHeightErrorM = std::max(maxHeightErrorM, std::abs(feet.y - level.floorY(feet.x)));
  }
  CAPTURE(maxHeightErrorM, runner.report().maxOffMeshM);
  CHECK(crowd.agent(id).view.state == AgentState::Arrived);
  CHECK(crowd.agent(id).view.feetM.y == Approx(level.floorY(10.5f)).margin(0.01));
  CHECK(maxHeightErrorM <= 0.01f);
  CHECK(runner.report().maxOffMeshM <= kOffMeshBoundM);
}

TEST_CASE("a tile swap mid-walk: the stale corridor is planned again and the agent arrives", "[crowd][walk][swap]") {
  const GridLevel level = openLevel(12);
  auto mesh = nav::test::buildGridMesh(level);
  Crowd crowd(*mesh);
  const AgentId id = addAt(crowd, cellCenter(level, 1, 1));
  REQUIRE(crowd.setTarget(id, cellCenter(level, 10, 10)) == CrowdStatus::Ok);
  CrowdRunner runner(crowd, *mesh, &level, {id});
  for (int tick = 0; tick < 60; ++tick) runner.step();
  const runtime::PolyRef before = crowd.agent(id).view.poly;
  for (int tz = 0; tz < level.tilesZ(); ++tz) {
    for (int tx = 0; tx < level.tilesX(); ++tx)
      REQUIRE(mesh->replaceTile(nav::test::buildGridTile(level, tx, tz)).ok());
  }
  runner.step();
  CHECK(crowd.lastStats().pathsPlanned == 1);
  CHECK(crowd.agent(id).view.poly != before);  // on the new tile's polygon
  runner.runUntilArrived(900);
  CHECK(crowd.agent(id).view.state == AgentState::Arrived);
  CHECK(runner.report().maxOffMeshM <= kOffMeshBoundM);
}

TEST_CASE("a vehicle turns slowly and reaches a target behind it", "[crowd][walk][vehicle]") {
  const GridLevel level = openLevel(24);
  auto mesh = nav::test::buildGridMesh(level);
  Crowd crowd(*mesh);
  const AgentId id = addAt(crowd, cellCenter(level, 12, 12), vehicleAgent());
  REQUIRE(crowd.setTarget(id, cellCenter(level, 4, 12)) == CrowdStatus::Ok);  // heading 0 faces +x: behind it
  CrowdRunner runner(crowd, *mesh, &level, {id});
  runner.step();
  runner.step();
  // After two ticks it has turned at most 2 x 3 degrees.
  CHECK(std::abs(crowd.agent(id).view.headingRad) <= 2 * 3.0f * 3.14159265f / 180.0f + 1e-4f);
  const CrowdReport& report = runner.runUntilArrived(900);
  std::printf("crowd vehicle turning back: arrived at tick %d\n", report.lastArrivalTick);
  CHECK(crowd.agent(id).view.state == AgentState::Arrived);
  CHECK(report.maxOffMeshM <= kOffMeshBoundM);
  CHECK(report.wallCellVisits == 0);
}

TEST_CASE("a crowd is deterministic: two runs are bit-identical", "[crowd][walk][determinism]") {
  const GridLevel level = openLevel(20);
  auto mesh = nav::test::buildGridMesh(level);
  std::vector<uint32_t> bits[2];
  for (auto& run : bits) {
    Crowd crowd(*mesh);
    const std::vector<AgentId> ids = crossingAgents(crowd, level);
    for (int tick = 0; tick < 240; ++tick) REQUIRE(crowd.update(kDtS) == CrowdStatus::Ok);
    run = crowdBits(crowd, ids);
  }
  CHECK(bits[0] == bits[1]);
}

}  // namespace
}  // namespace nav::crowd::test
