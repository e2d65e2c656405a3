/// @file crowd_doors_test.cpp
/// Agents at doors, on the split grid of core_fixtures.h (a wall column at x 5..6 whose door cell
/// is z 4..5, and a way round at z 9..10 in some cases): an agent whose path needs a closed door
/// walks to it, waits there and arrives after it opens; a way round cheaper than the wait cost
/// is taken instead; a door closing in front of a walking agent makes it plan again.

#include <catch2/catch.hpp>

#include "core_fixtures.h"
#include "crowd_fixture.h"
#include "nav/crowd/crowd.h"
#include "nav/runtime/nav_mesh.h"

using namespace nav;
using namespace nav::crowd;
using nav::crowd::test::kDtS;

namespace {

constexpr uint8_t kDoor = 2;
const Vec3 kStart{1.5f, 0, 4.5f};
const Vec3 kGoal{8.5f, 0, 4.5f};

std::unique_ptr<runtime::NavMesh> doorMesh(bool farGap) {
  const nav::test::GridSpec spec = nav::test::doorGridSpec(kDoor, farGap);
  runtime::NavMeshParams params = nav::test::gridParams(spec);
  params.areas = {AreaName{kDoor, "door:gate"}};
  auto mesh = std::make_unique<runtime::NavMesh>(params);
  REQUIRE(mesh->addTile(nav::test::makeGridTile(spec)).ok());
  return mesh;
}

AgentView viewOf(const Crowd& crowd, AgentId id) {
  const AgentResult result = crowd.agent(id);
  REQUIRE(result.status == CrowdStatus::Ok);
  return result.view;
}

/// Ticks until the agent is Arrived (true) or `maxTicks` ran; tracks its largest x.
bool runUntilArrived(Crowd& crowd, AgentId id, int maxTicks, float& maxXM) {
  for (int t = 0; t < maxTicks; ++t) {
    REQUIRE(crowd.update(kDtS) == CrowdStatus::Ok);
    const AgentView view = viewOf(crowd, id);
    maxXM = std::max(maxXM, view.feetM.x);
    if (view.state == AgentState::Arrived) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("an agent waits at a closed door and goes on when it opens", "[crowd][doors]") {
  auto mesh = doorMesh(false);
  REQUIRE(mesh->setDoorOpen("gate", false).ok());
  Crowd crowd(*mesh);
  const AgentId id = nav::crowd::test::addAt(crowd, kStart);
  REQUIRE(crowd.setTarget(id, kGoal) == CrowdStatus::Ok);
  float maxXM = 0;
  CHECK_FALSE(runUntilArrived(crowd, id, 300, maxXM));  // 10 s: the walk to the door takes 2.5 s
  const AgentView waiting = viewOf(crowd, id);
  CHECK(waiting.state == AgentState::Waiting);
  CHECK(waiting.atClosedDoor);
  CHECK(maxXM <= 5.0f + 1e-3f);                  // never into the closed door
  CHECK(waiting.feetM.x >= 5.0f - 0.3f - 0.1f);  // at its face
  CHECK(std::abs(waiting.feetM.z - 4.5f) <= 0.5f);

  REQUIRE(mesh->setDoorOpen("gate", true).ok());
  CHECK(runUntilArrived(crowd, id, 200, maxXM));
  const AgentView arrived = viewOf(crowd, id);
  CHECK_FALSE(arrived.atClosedDoor);
  CHECK(std::hypot(arrived.feetM.x - kGoal.x, arrived.feetM.z - kGoal.z) <= 0.1f);
}

TEST_CASE("a way round cheaper than waiting is taken; a dearer one is not", "[crowd][doors]") {
  auto mesh = doorMesh(true);
  REQUIRE(mesh->setDoorOpen("gate", false).ok());
  SECTION("wait cost 30 m: the 5 m detour wins") {
    Crowd crowd(*mesh);
    const AgentId id = nav::crowd::test::addAt(crowd, kStart);
    REQUIRE(crowd.setTarget(id, kGoal) == CrowdStatus::Ok);
    float maxXM = 0;
    CHECK(runUntilArrived(crowd, id, 600, maxXM));  // with the door still closed
  }
  SECTION("wait cost 1 m: it waits at the door") {
    CrowdConfig config;
    config.doorWaitCostM = 1.0f;
    Crowd crowd(*mesh, config);
    const AgentId id = nav::crowd::test::addAt(crowd, kStart);
    REQUIRE(crowd.setTarget(id, kGoal) == CrowdStatus::Ok);
    float maxXM = 0;
    CHECK_FALSE(runUntilArrived(crowd, id, 300, maxXM));
    CHECK(viewOf(crowd, id).atClosedDoor);
    CHECK(maxXM <= 5.0f + 1e-3f);
  }
}

TEST_CASE("a door closing in front of a walking agent makes it take the way round", "[crowd][doors]") {
  auto mesh = doorMesh(true);
  Crowd crowd(*mesh);
  const AgentId id = nav::crowd::test::addAt(crowd, kStart);
  REQUIRE(crowd.setTarget(id, kGoal) == CrowdStatus::Ok);
  for (int t = 0; t < 15; ++t) REQUIRE(crowd.update(kDtS) == CrowdStatus::Ok);
  REQUIRE(viewOf(crowd, id).feetM.x < 4.0f);  // still short of the door
  REQUIRE(mesh->setDoorOpen("gate", false).ok());
  float maxXM = 0;
  float maxZM = 0;
  bool arrived = false;
  for (int t = 0; t < 600 && !arrived; ++t) {
    REQUIRE(crowd.update(kDtS) == CrowdStatus::Ok);
    const AgentView view = viewOf(crowd, id);
    if (view.feetM.x > 4.9f && view.feetM.x < 6.1f) maxZM = std::max(maxZM, view.feetM.z);
    maxXM = std::max(maxXM, view.feetM.x);
    arrived = view.state == AgentState::Arrived;
  }
  CHECK(arrived);
  CHECK(maxZM > 9.0f);  // crossed the wall column through the far gap, not the door
}

namespace {

constexpr uint8_t kRestricted = 3;

/// The area under the agent's feet now.
uint8_t areaUnder(const runtime::NavMesh& mesh, const AgentView& view) {
  const Poly* poly = mesh.snapshot()->polyOf(view.poly).second;
  REQUIRE(poly != nullptr);
  return poly->area;
}

}  // namespace

TEST_CASE("the paper's restricted area: of two agents with one start and goal, the restricted one never enters it",
          "[crowd][areas]") {
  nav::test::GridSpec spec;
  spec.cells = 10;
  spec.area = [](int i, int j) { return i >= 4 && i <= 5 && j < 8 ? kRestricted : kAreaGround; };
  runtime::NavMeshParams params = nav::test::gridParams(spec);
  params.areas = {AreaName{kRestricted, "restricted"}};
  runtime::NavMesh mesh(params);
  REQUIRE(mesh.addTile(nav::test::makeGridTile(spec)).ok());
  Crowd crowd(mesh);
  AgentParams restricted = humanoidAgent();
  restricted.filter.excludeArea(kRestricted);
  const AgentId free = nav::crowd::test::addAt(crowd, {1.5f, 0, 2.5f});
  const AgentId kept = nav::crowd::test::addAt(crowd, {1.5f, 0, 3.5f}, restricted);
  for (const AgentId id : {free, kept}) REQUIRE(crowd.setTarget(id, {8.5f, 0, 3.0f}) == CrowdStatus::Ok);
  int freeTicksInside = 0, keptTicksInside = 0;
  bool bothArrived = false;
  for (int t = 0; t < 900 && !bothArrived; ++t) {
    REQUIRE(crowd.update(kDtS) == CrowdStatus::Ok);
    if (areaUnder(mesh, viewOf(crowd, free)) == kRestricted) ++freeTicksInside;
    if (areaUnder(mesh, viewOf(crowd, kept)) == kRestricted) ++keptTicksInside;
    bothArrived = viewOf(crowd, free).state == AgentState::Arrived && viewOf(crowd, kept).state == AgentState::Arrived;
  }
  CHECK(bothArrived);
  CHECK(keptTicksInside == 0);
  CHECK(freeTicksInside > 10);  // the straight way crosses it

  SECTION("switched off at runtime, it keeps every agent out; a filter given later does too") {
    REQUIRE(mesh.setAreaEnabled(kRestricted, false).ok());
    for (const AgentId id : {free, kept}) REQUIRE(crowd.setTarget(id, {1.5f, 0, 3.0f}) == CrowdStatus::Ok);
    int inside = 0;
    for (int t = 0; t < 900; ++t) {
      REQUIRE(crowd.update(kDtS) == CrowdStatus::Ok);
      for (const AgentId id : {free, kept}) inside += areaUnder(mesh, viewOf(crowd, id)) == kRestricted ? 1 : 0;
    }
    CHECK(inside == 0);
    CHECK(viewOf(crowd, free).state == AgentState::Arrived);
    REQUIRE(mesh.setAreaEnabled(kRestricted, true).ok());
    runtime::QueryFilter bad;
    bad.closedDoorCostM = -1.0f;
    CHECK(crowd.setFilter(free, bad) == CrowdStatus::InvalidParams);
    CHECK(crowd.setFilter(free, restricted.filter) == CrowdStatus::Ok);
    REQUIRE(crowd.setTarget(free, {8.5f, 0, 3.0f}) == CrowdStatus::Ok);
    inside = 0;
    for (int t = 0; t < 900; ++t) {
      REQUIRE(crowd.update(kDtS) == CrowdStatus::Ok);
      inside += areaUnder(mesh, viewOf(crowd, free)) == kRestricted ? 1 : 0;
    }
    CHECK(inside == 0);
    CHECK(viewOf(crowd, free).state == AgentState::Arrived);
  }
}
