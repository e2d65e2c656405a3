/// @file c_api_obstacles_test.cpp
/// The C API's dynamic obstacles on the baked door_rooms sample: a box in the doorway makes the
/// room-to-room path partial and its removal complete again; NULL arguments, bad shapes, stale
/// ids and a bad interval give a status and a message, and change nothing.

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "c_api_fixture.h"
#include "nav/c/navbake.h"

using namespace nav::capi::test;

namespace {

/// Frees a nav_obstacles.
struct ObstaclesFree {
  void operator()(nav_obstacles* obstacles) const noexcept { nav_obstacles_free(obstacles); }
};
using ObstaclesPtr = std::unique_ptr<nav_obstacles, ObstaclesFree>;

const float kWest[3] = {-5, 0, 0};
const float kEast[3] = {5, 0, 0};
const float kDoorway[3] = {0, 1, 0};
const float kDoorwayBox[3] = {0.5f, 1, 0.8f};

/// The status of a path west -> east.
nav_status pathStatus(nav_query* query) {
  float points[3 * 64];
  size_t count = 0;
  float lengthM = 0;
  return nav_find_path(query, kWest, kEast, nullptr, points, 64, &count, &lengthM);
}

}  // namespace

TEST_CASE("C API: a box in door_rooms' doorway blocks the way until it is removed", "[c_api][obstacles]") {
  const std::vector<uint8_t>& bytes = bakedSampleBytes("door_rooms.glb");
  nav_mesh* rawMesh = nullptr;
  REQUIRE(nav_mesh_load_memory(bytes.data(), bytes.size(), &rawMesh) == NAV_OK);
  MeshPtr mesh(rawMesh);
  nav_query* rawQuery = nullptr;
  REQUIRE(nav_query_create(mesh.get(), &rawQuery) == NAV_OK);
  QueryPtr query(rawQuery);
  nav_obstacles* rawObstacles = nullptr;
  REQUIRE(nav_obstacles_create(mesh.get(), 0.0, &rawObstacles) == NAV_OK);
  ObstaclesPtr obstacles(rawObstacles);

  REQUIRE(pathStatus(query.get()) == NAV_OK);
  nav_obstacle_id box = 0;
  REQUIRE(nav_obstacle_add_box(obstacles.get(), kDoorway, kDoorwayBox, 0.0f, &box) == NAV_OK);
  CHECK(box != 0);
  CHECK(pathStatus(query.get()) == NAV_OK);  // not applied before the update
  size_t tiles = 0;
  REQUIRE(nav_obstacles_update(obstacles.get(), 0.0, &tiles) == NAV_OK);
  CHECK(tiles > 0);
  CHECK(pathStatus(query.get()) == NAV_PARTIAL);
  const float aside[3] = {-5, 1, 2.5f};
  REQUIRE(nav_obstacle_move(obstacles.get(), box, aside, 0.3f) == NAV_OK);
  REQUIRE(nav_obstacles_flush(obstacles.get(), &tiles) == NAV_OK);
  CHECK(pathStatus(query.get()) == NAV_OK);  // moved out of the way
  REQUIRE(nav_obstacle_move(obstacles.get(), box, kDoorway, 0.0f) == NAV_OK);
  REQUIRE(nav_obstacles_flush(obstacles.get(), nullptr) == NAV_OK);
  CHECK(pathStatus(query.get()) == NAV_PARTIAL);
  REQUIRE(nav_obstacle_remove(obstacles.get(), box) == NAV_OK);
  REQUIRE(nav_obstacles_flush(obstacles.get(), &tiles) == NAV_OK);
  CHECK(pathStatus(query.get()) == NAV_OK);
  CHECK(nav_obstacle_remove(obstacles.get(), box) == NAV_STALE);
  CHECK(nav_obstacle_move(obstacles.get(), box, kDoorway, 0.0f) == NAV_STALE);
  CHECK(std::string(nav_last_error()).size() > 0);

  nav_obstacle_id column = 0;
  CHECK(nav_obstacle_add_cylinder(obstacles.get(), kDoorway, 0.4f, 2.0f, &column) == NAV_OK);
  REQUIRE(nav_obstacles_flush(obstacles.get(), nullptr) == NAV_OK);
  CHECK(pathStatus(query.get()) == NAV_PARTIAL);
  // The mesh outlives the obstacle set: freeing it leaves the last cut published.
  obstacles.reset();
  CHECK(pathStatus(query.get()) == NAV_PARTIAL);
}

TEST_CASE("C API: obstacles' bad input is a status and a message, and changes nothing", "[c_api][obstacles]") {
  const std::vector<uint8_t>& bytes = bakedSampleBytes("door_rooms.glb");
  nav_mesh* rawMesh = nullptr;
  REQUIRE(nav_mesh_load_memory(bytes.data(), bytes.size(), &rawMesh) == NAV_OK);
  MeshPtr mesh(rawMesh);
  nav_obstacles* raw = nullptr;
  CHECK(nav_obstacles_create(nullptr, 0.0, &raw) == NAV_INVALID_INPUT);
  CHECK(nav_obstacles_create(mesh.get(), 0.0, nullptr) == NAV_INVALID_INPUT);
  CHECK(nav_obstacles_create(mesh.get(), -1.0, &raw) == NAV_INVALID_INPUT);
  CHECK(raw == nullptr);
  CHECK(nav_obstacles_create(mesh.get(), std::nan(""), &raw) == NAV_INVALID_INPUT);
  REQUIRE(nav_obstacles_create(mesh.get(), 0.5, &raw) == NAV_OK);
  ObstaclesPtr obstacles(raw);
  nav_obstacle_id id = 7;
  const float nanCenter[3] = {std::nanf(""), 0, 0};
  const float flat[3] = {0.5f, 0, 0.5f};
  const float huge[3] = {500, 1, 500};
  const float offLevel[3] = {1000, 0, 1000};
  CHECK(nav_obstacle_add_box(nullptr, kDoorway, kDoorwayBox, 0, &id) == NAV_INVALID_INPUT);
  CHECK(nav_obstacle_add_box(obstacles.get(), nullptr, kDoorwayBox, 0, &id) == NAV_INVALID_INPUT);
  CHECK(nav_obstacle_add_box(obstacles.get(), kDoorway, nullptr, 0, &id) == NAV_INVALID_INPUT);
  CHECK(nav_obstacle_add_box(obstacles.get(), kDoorway, kDoorwayBox, 0, nullptr) == NAV_INVALID_INPUT);
  CHECK(nav_obstacle_add_box(obstacles.get(), nanCenter, kDoorwayBox, 0, &id) == NAV_INVALID_INPUT);
  CHECK(nav_obstacle_add_box(obstacles.get(), kDoorway, flat, 0, &id) == NAV_INVALID_INPUT);
  CHECK(nav_obstacle_add_box(obstacles.get(), kDoorway, huge, 0, &id) == NAV_INVALID_INPUT);
  CHECK(nav_obstacle_add_box(obstacles.get(), offLevel, kDoorwayBox, 0, &id) == NAV_INVALID_INPUT);
  CHECK(nav_obstacle_add_cylinder(obstacles.get(), kDoorway, -1.0f, 1.0f, &id) == NAV_INVALID_INPUT);
  CHECK(nav_obstacle_add_cylinder(obstacles.get(), kDoorway, 0.5f, std::nanf(""), &id) == NAV_INVALID_INPUT);
  CHECK(id == 0);
  CHECK(nav_obstacle_move(obstacles.get(), 12345, kDoorway, 0) == NAV_STALE);
  CHECK(nav_obstacle_remove(obstacles.get(), 0) == NAV_STALE);
  CHECK(nav_obstacle_move(nullptr, 1, kDoorway, 0) == NAV_INVALID_INPUT);
  CHECK(nav_obstacles_update(obstacles.get(), INFINITY, nullptr) == NAV_INVALID_INPUT);
  CHECK(nav_obstacles_update(nullptr, 0, nullptr) == NAV_INVALID_INPUT);
  CHECK(nav_obstacles_flush(nullptr, nullptr) == NAV_INVALID_INPUT);
  size_t tiles = 9;
  CHECK(nav_obstacles_flush(obstacles.get(), &tiles) == NAV_OK);
  CHECK(tiles == 0);  // nothing was pending: nothing published
  nav_obstacles_free(nullptr);
}
