/// @file crowd_door_rooms_test.cpp
/// The door of samples/levels/door_rooms.glb (two rooms joined by one doorway filled by the node
/// door_main), baked here: an agent sent from (-5, 0, 0) to (5, 0, 0) while the door is closed
/// walks to it, waits there, never passes x = -1 (the door's west face), and arrives after the
/// door opens; a path query meanwhile ends at the door.

#include <catch2/catch.hpp>

#include <cmath>

#include "baked_sample.h"
#include "nav/crowd/crowd.h"
#include "nav/runtime/nav_query.h"

using namespace nav;
using namespace nav::crowd;

namespace {

constexpr float kDtS = 1.0f / 30.0f;
const Vec3 kWestRoom{-5, 0, 0};
const Vec3 kEastRoom{5, 0, 0};

AgentView viewOf(const Crowd& crowd, AgentId id) {
  const AgentResult result = crowd.agent(id);
  REQUIRE(result.status == CrowdStatus::Ok);
  return result.view;
}

}  // namespace

TEST_CASE("door_rooms: an agent waits at the closed door_main and arrives after it opens",
          "[crowd][doors][door_rooms]") {
  std::unique_ptr<runtime::NavMesh> mesh = nav::crowd::test::bakeSampleMesh("door_rooms.glb");
  REQUIRE(mesh->doorId("door_main") != 0);
  REQUIRE(mesh->setDoorOpen("door_main", false).ok());

  runtime::NavQuery query(*mesh);
  const runtime::NearestPoly start = query.findNearestPoly(kWestRoom, {});
  const runtime::NearestPoly end = query.findNearestPoly(kEastRoom, {});
  REQUIRE(start.status == runtime::QueryStatus::Ok);
  REQUIRE(end.status == runtime::QueryStatus::Ok);
  std::vector<runtime::PolyRef> corridor;
  CHECK(query.findPath(start.ref, end.ref, start.point, end.point, {}, corridor).status ==
        runtime::QueryStatus::Partial);

  Crowd crowd(*mesh);
  const AddAgentResult added = crowd.addAgent(kWestRoom, 0.0f, humanoidAgent());
  REQUIRE(added.status == CrowdStatus::Ok);
  REQUIRE(crowd.setTarget(added.id, kEastRoom) == CrowdStatus::Ok);
  float maxXM = -10;
  for (int t = 0; t < 300; ++t) {  // 10 s; the walk to the door takes about 3 s
    REQUIRE(crowd.update(kDtS) == CrowdStatus::Ok);
    maxXM = std::max(maxXM, viewOf(crowd, added.id).feetM.x);
  }
  const AgentView waiting = viewOf(crowd, added.id);
  CHECK(waiting.state == AgentState::Waiting);
  CHECK(waiting.atClosedDoor);
  CHECK(maxXM <= -1.0f + 1e-3f);
  CHECK(waiting.feetM.x >= -1.0f - humanoidAgent().radiusM - 0.1f);

  REQUIRE(mesh->setDoorOpen("door_main", true).ok());
  bool arrived = false;
  for (int t = 0; t < 300 && !arrived; ++t) {
    REQUIRE(crowd.update(kDtS) == CrowdStatus::Ok);
    arrived = viewOf(crowd, added.id).state == AgentState::Arrived;
  }
  CHECK(arrived);
  const AgentView last = viewOf(crowd, added.id);
  CHECK(std::hypot(last.feetM.x - kEastRoom.x, last.feetM.z - kEastRoom.z) <= 0.1f);
}
