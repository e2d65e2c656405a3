/// @file area_state_test.cpp
/// Doors and runtime area changes on a hand-made 10 x 10 grid split by a wall column at x 5..6
/// with a door cell at z 4..5 and (in some tests) a plain gap at z 9..10: a closed door is a wall
/// to queries, planning through it costs closedDoorCostM, switched-off areas and cost scales
/// change routes, refs stay valid, and concurrent readers see one state or the other.

#include <atomic>
#include <catch2/catch.hpp>
#include <thread>

#include "core_fixtures.h"
#include "nav/runtime/nav_mesh.h"
#include "nav/runtime/nav_query.h"

using namespace nav;
using namespace nav::runtime;
using nav::test::GridSpec;

namespace {

constexpr uint8_t kDoor = 2;
constexpr uint8_t kWater = 3;
const Vec3 kWest{0.5f, 0, 4.5f};
const Vec3 kEast{9.5f, 0, 4.5f};

/// The split grid: the door cell (5, 4); with `farGap`, the cell (5, 9) is open ground too.
std::unique_ptr<NavMesh> splitMesh(bool farGap) {
  const GridSpec spec = nav::test::doorGridSpec(kDoor, farGap);
  NavMeshParams params = nav::test::gridParams(spec);
  params.areas = {AreaName{kDoor, "door:gate"}, AreaName{kWater, "water"}};
  auto mesh = std::make_unique<NavMesh>(params);
  REQUIRE(mesh->addTile(nav::test::makeGridTile(spec)).ok());
  return mesh;
}

bool usesArea(const Snapshot& snapshot, const std::vector<PolyRef>& corridor, uint8_t area) {
  for (const PolyRef ref : corridor) {
    if (snapshot.polyOf(ref).second->area == area) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("a closed door is a wall: the path ends at it, and goes through once it opens", "[runtime][doors]") {
  auto mesh = splitMesh(false);
  NavQuery query(*mesh);
  REQUIRE(mesh->doors().size() == 1);
  CHECK(mesh->doors()[0].name == "gate");
  CHECK(mesh->doors()[0].open);
  CHECK(mesh->doorId("gate") == kDoor);
  const auto open = nav::test::queryPath(query, kWest, kEast);
  REQUIRE(open.path.status == QueryStatus::Ok);
  CHECK(usesArea(*query.snapshot(), open.corridor, kDoor));

  const uint64_t before = mesh->version();
  REQUIRE(mesh->setDoorOpen("gate", false).ok());
  CHECK(mesh->version() == before + 1);
  CHECK_FALSE(mesh->doors()[0].open);
  CHECK(query.isValid(open.corridor.front()));  // no tile changed: refs stay valid
  const auto closed = nav::test::queryPath(query, kWest, kEast);
  REQUIRE(closed.path.status == QueryStatus::Partial);
  CHECK_FALSE(usesArea(*query.snapshot(), closed.corridor, kDoor));
  REQUIRE_FALSE(closed.corners.empty());
  CHECK(closed.corners.back().pos.x == Approx(5.0f).margin(0.01f));  // at the door's face
  CHECK(closed.corners.back().pos.z >= 4.0f - 1e-3f);
  CHECK(closed.corners.back().pos.z <= 5.0f + 1e-3f);
  // A ray through the closed door hits it.
  std::vector<PolyRef> crossed;
  const RaycastResult ray = query.raycast(open.corridor.front(), kWest, kEast, {}, crossed);
  REQUIRE(ray.status == QueryStatus::Ok);
  CHECK(ray.hit);

  REQUIRE(mesh->setDoorOpen(kDoor, true).ok());
  const auto reopened = nav::test::queryPath(query, kWest, kEast);
  CHECK(reopened.path.status == QueryStatus::Ok);
  CHECK(reopened.corridor == open.corridor);
}

TEST_CASE("planning through a closed door costs closedDoorCostM: a cheaper detour wins, a dearer one loses",
          "[runtime][doors]") {
  auto mesh = splitMesh(true);
  NavQuery query(*mesh);
  REQUIRE(mesh->setDoorOpen("gate", false).ok());
  const auto around = nav::test::queryPath(query, kWest, kEast);  // closed doors are walls
  REQUIRE(around.path.status == QueryStatus::Ok);
  CHECK_FALSE(usesArea(*query.snapshot(), around.corridor, kDoor));
  const float detourM = around.lengthM - 9.0f;
  REQUIRE(detourM > 3.0f);

  QueryFilter waitCheap;
  waitCheap.closedDoorCostM = detourM * 0.5f;  // waiting costs less than the detour
  const auto wait = nav::test::queryPath(query, kWest, kEast, waitCheap);
  REQUIRE(wait.path.status == QueryStatus::Ok);
  CHECK(usesArea(*query.snapshot(), wait.corridor, kDoor));
  const PathCostResult cost = query.pathCost(wait.corridor, wait.corners.front().pos, kEast, waitCheap);
  REQUIRE(cost.status == QueryStatus::Ok);
  CHECK(cost.cost == Approx(9.0f + waitCheap.closedDoorCostM).epsilon(1e-3));

  QueryFilter waitDear;
  waitDear.closedDoorCostM = detourM * 2.0f;
  const auto detour = nav::test::queryPath(query, kWest, kEast, waitDear);
  REQUIRE(detour.path.status == QueryStatus::Ok);
  CHECK_FALSE(usesArea(*query.snapshot(), detour.corridor, kDoor));

  // Once the door is open the door cost no longer applies.
  REQUIRE(mesh->setDoorOpen("gate", true).ok());
  const auto through = nav::test::queryPath(query, kWest, kEast, waitDear);
  CHECK(usesArea(*query.snapshot(), through.corridor, kDoor));
  CHECK(through.lengthM == Approx(9.0f).epsilon(1e-4));
}

TEST_CASE("unknown doors and bad area changes are errors and publish nothing", "[runtime][doors]") {
  auto mesh = splitMesh(false);
  const uint64_t before = mesh->version();
  CHECK_FALSE(mesh->setDoorOpen("nope", false).ok());
  CHECK_FALSE(mesh->setDoorOpen(kWater, false).ok());  // an area, not a door
  CHECK_FALSE(mesh->setDoorOpen(uint8_t{200}, false).ok());
  CHECK_FALSE(mesh->setAreaEnabled(0, false).ok());
  CHECK_FALSE(mesh->setAreaEnabled(64, false).ok());
  CHECK_FALSE(mesh->setAreaCostScale(kWater, 0.0f).ok());
  CHECK_FALSE(mesh->setAreaCostScale(kWater, std::nanf("")).ok());
  CHECK_FALSE(mesh->setAreaCostScale(kWater, INFINITY).ok());
  AreaState state;
  state.closedDoorMask = 1ull << kWater;
  CHECK_FALSE(mesh->setAreaState(state).ok());
  CHECK(mesh->version() == before);
  CHECK(mesh->snapshot()->areaState() == AreaState{});
  QueryFilter nanDoor;
  nanDoor.closedDoorCostM = std::nanf("");
  NavQuery query(*mesh);
  const auto bad = nav::test::queryPath(query, kWest, kEast, nanDoor);
  CHECK(bad.path.status == QueryStatus::InvalidInput);
}

TEST_CASE("areas switched off and cost scales at runtime change routes for every filter", "[runtime][areas]") {
  GridSpec spec;
  spec.cells = 10;
  spec.area = [](int i, int j) { return i == 5 && j < 9 ? kWater : kAreaGround; };
  NavMeshParams params = nav::test::gridParams(spec);
  params.areas = {AreaName{kWater, "water"}};
  NavMesh mesh(params);
  REQUIRE(mesh.addTile(nav::test::makeGridTile(spec)).ok());
  NavQuery query(mesh);
  CHECK(usesArea(*query.snapshot(), nav::test::queryPath(query, kWest, kEast).corridor, kWater));
  REQUIRE(mesh.setAreaEnabled(kWater, false).ok());
  const auto dry = nav::test::queryPath(query, kWest, kEast);
  REQUIRE(dry.path.status == QueryStatus::Ok);
  CHECK_FALSE(usesArea(*query.snapshot(), dry.corridor, kWater));
  REQUIRE(mesh.setAreaEnabled(kWater, true).ok());
  REQUIRE(mesh.setAreaCostScale(kWater, 10.0f).ok());
  CHECK_FALSE(usesArea(*query.snapshot(), nav::test::queryPath(query, kWest, kEast).corridor, kWater));
  // A filter that made water cheap still meets the scale: 0.1 x 10 = 1, the straight line again.
  QueryFilter swimmer;
  swimmer.setAreaCost(kWater, 0.1f);
  const auto swim = nav::test::queryPath(query, kWest, kEast, swimmer);
  CHECK(usesArea(*query.snapshot(), swim.corridor, kWater));
  CHECK(swim.lengthM == Approx(9.0f).epsilon(1e-4));
  REQUIRE(mesh.setAreaCostScale(kWater, 1.0f).ok());
  CHECK(mesh.snapshot()->areaState().neutral());
}

TEST_CASE("readers never see a door half closed while a writer toggles it", "[runtime][doors][concurrency]") {
  auto mesh = splitMesh(false);
  std::atomic<bool> stop{false};
  std::atomic<int> wrong{0}, closedSeen{0}, openSeen{0};
  std::vector<std::thread> readers;
  for (int t = 0; t < 2; ++t) {
    readers.emplace_back([&] {
      NavQuery query(*mesh);
      while (!stop.load()) {
        SnapshotHold hold(query);
        const auto path = nav::test::queryPath(query, kWest, kEast);
        const bool closed = query.snapshot()->areaState().closedDoorMask != 0;
        (closed ? closedSeen : openSeen).fetch_add(1);
        const bool expected =
            closed ? path.path.status == QueryStatus::Partial && !usesArea(*query.snapshot(), path.corridor, kDoor)
                   : path.path.status == QueryStatus::Ok && usesArea(*query.snapshot(), path.corridor, kDoor);
        if (!expected) wrong.fetch_add(1);
      }
    });
  }
  for (int i = 0; i < 400 || closedSeen.load() == 0 || openSeen.load() == 0; ++i) {
    REQUIRE(mesh->setDoorOpen("gate", i % 2 == 1).ok());
    std::this_thread::yield();
  }
  stop = true;
  for (std::thread& t : readers) t.join();
  CHECK(wrong.load() == 0);
  CHECK(closedSeen.load() > 0);
  CHECK(openSeen.load() > 0);
}
