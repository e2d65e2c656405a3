/// @file obstacle_crowd_test.cpp
/// Crowd agents and moving obstacles: an agent whose way a box blocks goes round it (never into
/// its footprint), and on door_rooms an agent whose only way (the doorway) a box fills waits and
/// goes on when the box is removed.

#include <catch2/catch.hpp>

#include <cmath>

#include "nav/crowd/crowd.h"
#include "nav/dynamic/obstacle_world.h"
#include "obstacle_fixture.h"

using namespace nav;
using namespace nav::dynamic;

namespace {

constexpr float kDtS = 1.0f / 30.0f;

crowd::AgentView viewOf(const crowd::Crowd& crowd, crowd::AgentId id) {
  const crowd::AgentResult result = crowd.agent(id);
  REQUIRE(result.status == crowd::CrowdStatus::Ok);
  return result.view;
}

/// True when the agent's feet lie inside the box's footprint (grown by the agent radius) shrunk
/// by `slackM`.
bool insideFootprint(const Footprint& footprint, const Vec3& feetM, float slackM) {
  const size_t n = footprint.outline.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec3& a = footprint.outline[i];
    const Vec3& b = footprint.outline[(i + 1) % n];
    const float ex = b.x - a.x, ez = b.z - a.z;
    const float cross = ex * (feetM.z - a.z) - ez * (feetM.x - a.x);  // > 0: left of a -> b (inside)
    if (cross <= slackM * std::hypot(ex, ez)) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("a crowd agent goes round a box dropped on its way", "[dynamic][crowd]") {
  const test::BakedLevel& level = test::bakedSample("plaza.glb");
  std::unique_ptr<runtime::NavMesh> mesh = test::loadMesh(level);
  ObstacleWorld world(*mesh, ObstacleConfig::fromHeader(level.file.header));
  crowd::Crowd crowd(*mesh);
  // Open ground of the plaza, away from its pillars (samples/levelgen/plaza_layout.h).
  const Vec3 startM{-30, 0, -40}, goalM{-10, 0, -40};
  const crowd::AddAgentResult added = crowd.addAgent(startM, 0.0f, crowd::humanoidAgent());
  REQUIRE(added.status == crowd::CrowdStatus::Ok);
  REQUIRE(crowd.setTarget(added.id, goalM) == crowd::CrowdStatus::Ok);
  for (int t = 0; t < 60; ++t) REQUIRE(crowd.update(kDtS) == crowd::CrowdStatus::Ok);  // 2 s: about 2.8 m on
  Result<ObstacleId> box = world.addObstacle(ObstacleShape::box({1.5f, 1.0f, 1.5f}), ObstaclePose{{-20, 1.0f, -40}, 0});
  REQUIRE(box.ok());
  REQUIRE(world.flush().published);
  const Footprint footprint = *world.footprint(box.value());
  int ticksInside = 0;
  bool arrived = false;
  for (int t = 0; t < 900 && !arrived; ++t) {
    REQUIRE(crowd.update(kDtS) == crowd::CrowdStatus::Ok);
    const crowd::AgentView view = viewOf(crowd, added.id);
    ticksInside += insideFootprint(footprint, view.feetM, 0.05f) ? 1 : 0;
    arrived = view.state == crowd::AgentState::Arrived;
  }
  CHECK(arrived);
  CHECK(ticksInside == 0);
}

TEST_CASE("door_rooms: an agent whose doorway a box fills waits, and goes on when it is removed", "[dynamic][crowd]") {
  const test::BakedLevel& level = test::bakedSample("door_rooms.glb");
  std::unique_ptr<runtime::NavMesh> mesh = test::loadMesh(level);
  ObstacleWorld world(*mesh, ObstacleConfig::fromHeader(level.file.header));
  Result<ObstacleId> box = world.addObstacle(ObstacleShape::box({0.5f, 1.0f, 0.8f}), ObstaclePose{{0, 1.0f, 0}, 0});
  REQUIRE(box.ok());
  REQUIRE(world.flush().published);
  crowd::Crowd crowd(*mesh);
  const Vec3 westM{-5, 0, 0}, eastM{5, 0, 0};
  const crowd::AddAgentResult added = crowd.addAgent(westM, 0.0f, crowd::humanoidAgent());
  REQUIRE(added.status == crowd::CrowdStatus::Ok);
  REQUIRE(crowd.setTarget(added.id, eastM) == crowd::CrowdStatus::Ok);
  float maxXM = -10;
  for (int t = 0; t < 300; ++t) {
    REQUIRE(crowd.update(kDtS) == crowd::CrowdStatus::Ok);
    maxXM = std::max(maxXM, viewOf(crowd, added.id).feetM.x);
  }
  const crowd::AgentView blocked = viewOf(crowd, added.id);
  CHECK(blocked.state == crowd::AgentState::Waiting);
  CHECK(blocked.pathPartial);
  CHECK(maxXM < -0.5f);  // short of the box's footprint (x -1 .. 1 grown by the radius)

  REQUIRE(world.removeObstacle(box.value()).ok());
  REQUIRE(world.flush().published);
  bool arrived = false;
  for (int t = 0; t < 450 && !arrived; ++t) {
    REQUIRE(crowd.update(kDtS) == crowd::CrowdStatus::Ok);
    arrived = viewOf(crowd, added.id).state == crowd::AgentState::Arrived;
  }
  CHECK(arrived);
}
