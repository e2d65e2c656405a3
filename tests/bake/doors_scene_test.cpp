/// @file doors_scene_test.cpp
/// Door volumes in the bake (docs/baking.md, "Doors"), on an analytic scene: a 12 m corridor,
/// 3 m wide between two walls, with a 1 m deep door volume across it that straddles a tile edge.
/// The door's walkable floor becomes polygons of the door's area whose outline is the volume's
/// (the corridor's eroded width across), nothing else lies inside the volume, the door joins the
/// corridor's two halves, the tile input hash follows the volume, and a door over no floor is
/// reported by name.

#include <catch2/catch.hpp>

#include <algorithm>

#include "doors_support.h"
#include "e2e_support.h"
#include "nav/format/doors.h"
#include "nav/runtime/nav_query.h"

namespace {

constexpr float kCorridorLengthM = 12.0f;  ///< the floor spans x 0 .. 12
constexpr float kCorridorWidthM = 3.0f;    ///< and z 0 .. 3, walls outside it
constexpr float kWallHeightM = 2.5f;
constexpr float kDoorMinX = 5.9f;  ///< the volume spans x 5.9 .. 6.9 (the tile edge is at 6.4)
constexpr float kDoorDepthM = 1.0f;
constexpr float kDoorTopY = 2.2f;
constexpr uint8_t kDoorArea = 2;
constexpr float kCellM = 0.1f;
constexpr float kRadiusM = 0.5f;

/// The paper preset on 64-cell (6.4 m) tiles, so the door lies across two tiles.
nav::BakeConfig corridorConfig() {
  nav::BakeConfig config = nav::paperPreset();
  config.tileSizeCells = 64;
  return config;
}

/// A door volume over x [minX, minX + depth], reaching past the corridor's walls in z.
nav::bake::DoorVolume doorAcross(float minX, float bottomY, float topY) {
  nav::bake::DoorVolume door;
  door.name = "gate";
  door.nodeName = "door_gate";
  door.areaId = kDoorArea;
  door.hullXZ = {{minX, -0.5f},
                 {minX + kDoorDepthM, -0.5f},
                 {minX + kDoorDepthM, kCorridorWidthM + 0.5f},
                 {minX, kCorridorWidthM + 0.5f}};
  door.minY = bottomY;
  door.maxY = topY;
  return door;
}

/// The corridor with door volume `door` (area table entry "door:gate").
nav::bake::InputMesh corridor(const nav::bake::DoorVolume& door) {
  nav::bake::InputMesh mesh;
  nav::test::addFloor(mesh, 0, 0, kCorridorLengthM, kCorridorWidthM, 0);
  nav::test::addBox(mesh, {0, 0, -0.3f}, {kCorridorLengthM, kWallHeightM, 0});
  nav::test::addBox(mesh, {0, 0, kCorridorWidthM}, {kCorridorLengthM, kWallHeightM, kCorridorWidthM + 0.3f});
  mesh.doors.push_back(door);
  mesh.areaNames.push_back({kDoorArea, nav::doorAreaName(door.name)});
  return mesh;
}

bool insideDoorXZ(const nav::Vec3& p, float doorMinX) {
  return p.x > doorMinX && p.x < doorMinX + kDoorDepthM && p.z > -0.5f && p.z < kCorridorWidthM + 0.5f;
}

}  // namespace

TEST_CASE("doors: the floor inside a door volume becomes the door's own polygons", "[bake][doors]") {
  const nav::test::BakedNav nav =
      nav::test::loadBaked(nav::test::bakeToNavBytes(corridor(doorAcross(kDoorMinX, 0, kDoorTopY)), corridorConfig()));
  const nav::Aabb door = nav::test::boundsOfArea(nav, kDoorArea);
  REQUIRE_FALSE(door.empty());
  // Along the corridor: the volume's extent within a cell. Across it: the walls' side, eroded by
  // the agent radius (the volume reaches past the walls).
  CHECK(door.min.x == Approx(kDoorMinX).margin(kCellM + 1e-3));
  CHECK(door.max.x == Approx(kDoorMinX + kDoorDepthM).margin(kCellM + 1e-3));
  CHECK(door.min.z == Approx(kRadiusM).margin(kCellM + 1e-3));
  CHECK(door.max.z == Approx(kCorridorWidthM - kRadiusM).margin(kCellM + 1e-3));
  int doorPolygons = 0;
  for (const nav::test::BakedPolygon& polygon : nav.polygons) {
    if (polygon.area == kDoorArea) {
      ++doorPolygons;
      for (const nav::Vec3& c : polygon.corners) {
        CHECK(c.x >= kDoorMinX - kCellM - 1e-3f);
        CHECK(c.x <= kDoorMinX + kDoorDepthM + kCellM + 1e-3f);
      }
    } else {
      INFO("ground polygon centroid x " << polygon.centroid().x << " z " << polygon.centroid().z);
      CHECK_FALSE(insideDoorXZ(polygon.centroid(), kDoorMinX));
    }
  }
  CHECK(doorPolygons >= 2);  // one on each side of the tile edge at x = 6.4
}

TEST_CASE("doors: the door joins the two halves of the corridor, and excluding it cuts them", "[bake][doors]") {
  const nav::test::BakedNav nav =
      nav::test::loadBaked(nav::test::bakeToNavBytes(corridor(doorAcross(kDoorMinX, 0, kDoorTopY)), corridorConfig()));
  const nav::Vec3 west{1.5f, 0, kCorridorWidthM / 2}, east{10.5f, 0, kCorridorWidthM / 2};
  const nav::test::PathOutcome through = nav::test::pathBetween(nav, west, east, {});
  REQUIRE(through.found);
  CHECK(through.complete);
  CHECK(std::count(through.corridorAreas.begin(), through.corridorAreas.end(), kDoorArea) >= 1);
  CHECK(through.corridorAreas.front() == nav::kAreaGround);
  CHECK(through.corridorAreas.back() == nav::kAreaGround);

  nav::runtime::QueryFilter closed;
  closed.excludeArea(kDoorArea);
  const nav::test::PathOutcome blocked = nav::test::pathBetween(nav, west, east, closed);
  REQUIRE(blocked.found);
  CHECK_FALSE(blocked.complete);
  CHECK(blocked.lastCorner.x == Approx(kDoorMinX).margin(2 * kCellM));
}

TEST_CASE("doors: a door bakes the same bytes on one thread and on four", "[bake][doors]") {
  const nav::bake::InputMesh mesh = corridor(doorAcross(kDoorMinX, 0, kDoorTopY));
  nav::bake::BakeOptions one, four;
  one.threads = 1;
  four.threads = 4;
  CHECK(nav::test::bakeToNavBytes(mesh, corridorConfig(), one) ==
        nav::test::bakeToNavBytes(mesh, corridorConfig(), four));
}

TEST_CASE("doors: moving a door volume rebakes the tiles it reaches, and only those", "[bake][doors][incremental]") {
  // Tiles of 6.4 m with a 0.8 m border: the tile at x 0 .. 6.4 reaches x 7.2, so a door at x 9 ..
  // 10 (and at 9.3 .. 10.3 after the move) reaches only the tile at x 6.4 .. 12.8.
  const nav::BakeConfig config = corridorConfig();
  nav::bake::BakeStats firstStats;
  const std::vector<uint8_t> first =
      nav::test::bakeToNavBytes(corridor(doorAcross(9.0f, 0, kDoorTopY)), config, {}, &firstStats);
  nav::Result<nav::NavFile> previous = nav::parseNavFile(first);
  REQUIRE(previous.ok());
  const nav::bake::InputMesh moved = corridor(doorAcross(9.3f, 0, kDoorTopY));
  nav::bake::BakeOptions options;
  options.previous = &previous.value();
  nav::bake::BakeStats stats;
  const std::vector<uint8_t> incremental = nav::test::bakeToNavBytes(moved, config, options, &stats);
  REQUIRE(firstStats.tilesTotal == 2);
  CHECK(stats.tilesReused == 1);
  CHECK(stats.tilesBaked == 1);
  CHECK(incremental == nav::test::bakeToNavBytes(moved, config));
  CHECK(incremental != first);
}

TEST_CASE("doors: a door volume over no walkable floor is reported by its node's name", "[bake][doors]") {
  nav::bake::BakeStats stats;
  const nav::test::BakedNav nav = nav::test::loadBaked(
      nav::test::bakeToNavBytes(corridor(doorAcross(kDoorMinX, 10.0f, 12.0f)), corridorConfig(), {}, &stats));
  CHECK(nav::test::boundsOfArea(nav, kDoorArea).empty());
  int lines = 0;
  for (const std::string& warning : stats.warnings) {
    if (warning.find("\"door_gate\"") != std::string::npos) ++lines;
  }
  CHECK(lines == 1);
  // The door's area stays in the table (so that the runtime still knows the door's name).
  REQUIRE(nav.file.header.areas.size() == 1);
  CHECK(nav.file.header.areas[0].name == "door:gate");
}

TEST_CASE("doors: a door volume reaching a climb below its bottom marks the floor, not above its top",
          "[bake][doors]") {
  // Floor at y 0; a volume starting 0.4 m up (less than the 0.5 m climb) still holds it, one
  // whose top is below the floor does not.
  const nav::test::BakedNav raised =
      nav::test::loadBaked(nav::test::bakeToNavBytes(corridor(doorAcross(kDoorMinX, 0.4f, 2.4f)), corridorConfig()));
  CHECK_FALSE(nav::test::boundsOfArea(raised, kDoorArea).empty());
  const nav::test::BakedNav sunk =
      nav::test::loadBaked(nav::test::bakeToNavBytes(corridor(doorAcross(kDoorMinX, -2.0f, -0.3f)), corridorConfig()));
  CHECK(nav::test::boundsOfArea(sunk, kDoorArea).empty());
}
