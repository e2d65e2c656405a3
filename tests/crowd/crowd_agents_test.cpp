// Crowd agent management: generational ids, parameter validation, the feet point on a two-storey
// mesh, bad input.

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "boundary.h"
#include "core_fixtures.h"
#include "crowd_fixture.h"

namespace nav::crowd::test {
namespace {

using nav::test::GridLevel;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

GridLevel openLevel(int cells) { return GridLevel{std::vector<std::string>(cells, std::string(cells, '.'))}; }

/// Two 8 m floors in one tile cell: layer 0 at y = 0, layer 1 at y = 3.
std::unique_ptr<runtime::NavMesh> twoStoreyMesh() {
  nav::test::GridSpec spec = nav::test::gridSpecAt(0, 0);
  auto mesh = std::make_unique<runtime::NavMesh>(nav::test::gridParams(spec));
  for (uint32_t layer = 0; layer < 2; ++layer) {
    const float heightM = 3.0f * static_cast<float>(layer);
    spec.height = [heightM](float, float) { return heightM; };
    TileData tile = nav::test::makeGridTile(spec);
    tile.layer = layer;
    REQUIRE(mesh->addTile(std::move(tile)).ok());
  }
  return mesh;
}

TEST_CASE("crowd ids are generational: a removed agent's id is rejected", "[crowd][agents]") {
  const GridLevel level = openLevel(8);
  auto mesh = nav::test::buildGridMesh(level);
  Crowd crowd(*mesh);
  const AgentId first = addAt(crowd, nav::test::cellCenter(level, 2, 2));
  CHECK(crowd.agentCount() == 1);
  REQUIRE(crowd.removeAgent(first) == CrowdStatus::Ok);
  CHECK(crowd.agentCount() == 0);
  const AgentId second = addAt(crowd, nav::test::cellCenter(level, 3, 3));
  CHECK(second.index == first.index);  // the slot is reused with a new generation
  CHECK(second.generation != first.generation);
  CHECK(crowd.removeAgent(first) == CrowdStatus::StaleId);
  CHECK(crowd.setTarget(first, nav::test::cellCenter(level, 5, 5)) == CrowdStatus::StaleId);
  CHECK(crowd.clearTarget(first) == CrowdStatus::StaleId);
  CHECK(crowd.agent(first).status == CrowdStatus::StaleId);
  CHECK(crowd.agent(AgentId{}).status == CrowdStatus::StaleId);
  CHECK(crowd.agent(AgentId{99, 1}).status == CrowdStatus::StaleId);
  REQUIRE(crowd.agent(second).status == CrowdStatus::Ok);
  CHECK(crowd.agent(second).view.state == AgentState::Idle);
  CHECK(crowd.agentIds() == std::vector<AgentId>{second});
}

TEST_CASE("agent parameters are validated, the presets pass", "[crowd][agents]") {
  CHECK(validateAgentParams(humanoidAgent()) == CrowdStatus::Ok);
  CHECK(validateAgentParams(vehicleAgent()) == CrowdStatus::Ok);
  CHECK(vehicleAgent().maxTurnRateDegPerS < humanoidAgent().maxTurnRateDegPerS);
  const auto broken = [](auto change) {
    AgentParams params = humanoidAgent();
    change(params);
    return validateAgentParams(params);
  };
  CHECK(broken([](AgentParams& p) { p.radiusM = 0; }) == CrowdStatus::InvalidParams);
  CHECK(broken([](AgentParams& p) { p.radiusM = kNaN; }) == CrowdStatus::InvalidParams);
  CHECK(broken([](AgentParams& p) { p.heightM = -1; }) == CrowdStatus::InvalidParams);
  CHECK(broken([](AgentParams& p) { p.maxSpeedMps = 1e9f; }) == CrowdStatus::InvalidParams);
  CHECK(broken([](AgentParams& p) { p.maxAccelerationMps2 = kInf; }) == CrowdStatus::InvalidParams);
  CHECK(broken([](AgentParams& p) { p.maxTurnRateDegPerS = 0; }) == CrowdStatus::InvalidParams);
  CHECK(broken([](AgentParams& p) { p.repathIntervalS = kNaN; }) == CrowdStatus::InvalidParams);
  CHECK(broken([](AgentParams& p) { p.slowDownDistanceM = -0.1f; }) == CrowdStatus::InvalidParams);
  CHECK(broken([](AgentParams& p) { p.pickNextWaypointDistanceM = kNaN; }) == CrowdStatus::InvalidParams);
  CHECK(broken([](AgentParams& p) { p.filter.areaCost[1] = 0; }) == CrowdStatus::InvalidParams);

  const GridLevel level = openLevel(4);
  auto mesh = nav::test::buildGridMesh(level);
  Crowd crowd(*mesh);
  AgentParams bad = humanoidAgent();
  bad.maxSpeedMps = kNaN;
  CHECK(crowd.addAgent(nav::test::cellCenter(level, 1, 1), 0, bad).status == CrowdStatus::InvalidParams);
  CHECK(crowd.agentCount() == 0);
}

TEST_CASE("a centre pivot maps to the agent's own floor of a two-storey mesh", "[crowd][agents][layers]") {
  auto mesh = twoStoreyMesh();
  Crowd crowd(*mesh);
  const float centreM = humanoidAgent().heightM * 0.5f;  // the pivot at the character's centre
  for (float floorM : {0.0f, 3.0f}) {
    CAPTURE(floorM);
    const AddAgentResult added = crowd.addAgent({4.5f, floorM + centreM, 4.5f}, centreM, humanoidAgent());
    REQUIRE(added.status == CrowdStatus::Ok);
    CHECK(crowd.agent(added.id).view.feetM.y == Approx(floorM).margin(1e-4));
  }
  // Feet guessed 1.4 m below the upper floor and 1.6 m above the lower: within a storey of both
  // but nearer than 0.9 m to neither, so no floor is taken.
  CHECK(crowd.addAgent({4.5f, 1.6f + centreM, 4.5f}, centreM, humanoidAgent()).status == CrowdStatus::NotOnMesh);
  // A pivot a little above its floor (feet 0.5 m too high) still finds it, not the one above.
  const AddAgentResult high = crowd.addAgent({4.5f, 0.5f + centreM, 4.5f}, centreM, humanoidAgent());
  REQUIRE(high.status == CrowdStatus::Ok);
  CHECK(crowd.agent(high.id).view.feetM.y == Approx(0.0f).margin(1e-4));
}

TEST_CASE("the wall segments near an agent are its neighbourhood's edges without a neighbour",
          "[crowd][agents][walls]") {
  const GridLevel level = openLevel(4);
  auto mesh = nav::test::buildGridMesh(level);
  const std::shared_ptr<const runtime::Snapshot> snapshot = mesh->snapshot();
  runtime::NavQuery query(*mesh);
  const Vec3 centre = nav::test::cellCenter(level, 1, 1);  // (1.5, 1.5)
  const runtime::PolyRef seed = query.findNearestPoly(centre, {}).ref;
  std::vector<AvoidanceSegment> walls;
  detail::collectWallSegments(*snapshot, std::span(&seed, 1), {centre.x, centre.z}, 2.0f, walls);
  // Within 2 m: the x = 0 edges of rows 0..2 and the z = 0 edges of columns 0..2.
  CHECK(walls.size() == 6);
  for (const AvoidanceSegment& wall : walls) {
    CHECK(detail::distanceToSegmentM({centre.x, centre.z}, wall.aM, wall.bM) <= 2.0f);
    CHECK((wall.aM.x == wall.bM.x ? wall.aM.x : wall.aM.z) == 0.0f);
  }
  walls.clear();
  detail::collectWallSegments(*snapshot, std::span(&seed, 1), {centre.x, centre.z}, 1.0f, walls);
  CHECK(walls.empty());
}

TEST_CASE("bad input gives a status, never a NaN", "[crowd][agents][bad_input]") {
  const GridLevel level = openLevel(8);
  auto mesh = nav::test::buildGridMesh(level);
  Crowd crowd(*mesh);
  CHECK(crowd.addAgent({kNaN, 0, 1}, 0, humanoidAgent()).status == CrowdStatus::InvalidInput);
  CHECK(crowd.addAgent({1, kInf, 1}, 0, humanoidAgent()).status == CrowdStatus::InvalidInput);
  CHECK(crowd.addAgent({1, 0, 1}, kNaN, humanoidAgent()).status == CrowdStatus::InvalidInput);
  CHECK(crowd.addAgent({1, 0, 1}, -1, humanoidAgent()).status == CrowdStatus::InvalidInput);
  CHECK(crowd.addAgent({100, 0, 100}, 0, humanoidAgent()).status == CrowdStatus::NotOnMesh);
  CHECK(crowd.addAgent({4, 50, 4}, 0, humanoidAgent()).status == CrowdStatus::NotOnMesh);
  const AgentId id = addAt(crowd, nav::test::cellCenter(level, 1, 1));
  CHECK(crowd.setTarget(id, {kNaN, 0, 3}) == CrowdStatus::InvalidInput);
  CHECK(crowd.setTarget(id, {3, 0, -kInf}) == CrowdStatus::InvalidInput);
  CHECK(crowd.setTarget(id, {300, 0, 3}) == CrowdStatus::NotOnMesh);
  CHECK(crowd.agent(id).view.state == AgentState::Idle);
  for (float dtS : {kNaN, kInf, -kDtS, 0.0f, 5.0f}) CHECK(crowd.update(dtS) == CrowdStatus::InvalidInput);
  REQUIRE(crowd.setTarget(id, nav::test::cellCenter(level, 6, 6)) == CrowdStatus::Ok);
  for (int tick = 0; tick < 10; ++tick) REQUIRE(crowd.update(kDtS) == CrowdStatus::Ok);
  const AgentView view = crowd.agent(id).view;
  CHECK(std::isfinite(view.feetM.x));
  CHECK(std::isfinite(view.velocityMps.x));
  CHECK(std::isfinite(view.headingRad));
  CHECK(view.state == AgentState::Moving);
}

TEST_CASE("zero, huge and extreme radii: refused out of range, finite when walking", "[crowd][agents][bad_input]") {
  const GridLevel level = openLevel(24);
  auto mesh = nav::test::buildGridMesh(level);
  Crowd crowd(*mesh);
  AgentParams params = humanoidAgent();
  for (float radiusM : {0.0f, -0.3f, 10.5f, 1e30f, kInf}) {
    params.radiusM = radiusM;
    CAPTURE(radiusM);
    CHECK(crowd.addAgent(nav::test::cellCenter(level, 5, 5), 0, params).status == CrowdStatus::InvalidParams);
  }
  CHECK(crowd.agentCount() == 0);
  // The largest and a tiny valid radius, side by side with a walker: 10 m (larger than the level's
  // half width) and 1 mm, all three sent across the level for 300 ticks.
  std::vector<AgentId> ids;
  for (const auto& [radiusM, x] : {std::pair{10.0f, 12}, std::pair{0.001f, 3}, std::pair{0.3f, 20}}) {
    params.radiusM = radiusM;
    ids.push_back(addAt(crowd, nav::test::cellCenter(level, x, 12), params));
    REQUIRE(crowd.setTarget(ids.back(), nav::test::cellCenter(level, 23 - x, 3)) == CrowdStatus::Ok);
  }
  for (int tick = 0; tick < 300; ++tick) REQUIRE(crowd.update(kDtS) == CrowdStatus::Ok);
  for (AgentId id : ids) {
    const AgentView view = crowd.agent(id).view;
    CAPTURE(view.params.radiusM);
    CHECK(std::isfinite(view.feetM.x));
    CHECK(std::isfinite(view.feetM.z));
    CHECK(std::isfinite(view.velocityMps.x));
    CHECK(std::isfinite(view.headingRad));
    CHECK(std::hypot(view.velocityMps.x, view.velocityMps.z) <= view.params.maxSpeedMps * 1.01f);
    CHECK(view.feetM.x >= 0.0f);
    CHECK(view.feetM.x <= 24.0f);
  }
}

TEST_CASE("a target on another island: the agent walks as close as it can and waits", "[crowd][agents][bad_input]") {
  // Two rooms with a full wall between them (column 4).
  const GridLevel level{{"....#....", "....#....", "....#....", "....#...."}};
  auto mesh = nav::test::buildGridMesh(level);
  Crowd crowd(*mesh);
  const AgentId id = addAt(crowd, nav::test::cellCenter(level, 1, 1));
  REQUIRE(crowd.setTarget(id, nav::test::cellCenter(level, 7, 1)) == CrowdStatus::Ok);
  CrowdRunner runner(crowd, *mesh, &level, {id});
  for (int tick = 0; tick < 150; ++tick) runner.step();
  const AgentView view = crowd.agent(id).view;
  CAPTURE(view.feetM.x, view.feetM.z, toString(view.state));
  CHECK(view.pathPartial);
  CHECK(view.state == AgentState::Waiting);
  CHECK(view.feetM.x > 3.5f);  // at the wall (x = 4), as near the target as it gets
  CHECK(view.feetM.x < 4.0f);
  CHECK(runner.report().wallCellVisits == 0);
}

}  // namespace
}  // namespace nav::crowd::test
