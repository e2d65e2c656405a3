/// @file c_api_doors_test.cpp
/// Doors and areas through the C API on the baked door_rooms sample (one door, door_main, the
/// only way between the rooms): names and ids by index, a closed door makes the path partial,
/// a switched-off area does too, cost scales are checked; bad indices, names and ids fail.

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "c_api_fixture.h"

using namespace nav::capi::test;

namespace {

const float kWestRoom[3] = {-5, 0, 0};
const float kEastRoom[3] = {5, 0, 0};

}  // namespace

TEST_CASE("C API: doors by index, opened and closed by name", "[c_api][doors]") {
  MeshPtr mesh = loadMesh(bakedSampleBytes("door_rooms.glb"));
  QueryPtr query = makeQuery(mesh.get());
  size_t count = 0;
  REQUIRE(nav_mesh_door_count(mesh.get(), &count) == NAV_OK);
  REQUIRE(count == 1);
  char name[32];
  size_t length = 0;
  REQUIRE(nav_mesh_door_name(mesh.get(), 0, name, sizeof name, &length) == NAV_OK);
  CHECK(std::string(name) == "door_main");
  CHECK(length == 9);
  char small[4];
  CHECK(nav_mesh_door_name(mesh.get(), 0, small, sizeof small, &length) == NAV_BUFFER_TOO_SMALL);
  CHECK(length == 9);
  CHECK(std::string(small) == "doo");
  CHECK(nav_mesh_door_name(mesh.get(), 0, nullptr, 0, &length) == NAV_BUFFER_TOO_SMALL);
  CHECK(length == 9);
  uint8_t id = 0;
  REQUIRE(nav_mesh_door_id(mesh.get(), 0, &id) == NAV_OK);
  CHECK(id >= 2);
  int open = 0;
  REQUIRE(nav_mesh_door_is_open(mesh.get(), 0, &open) == NAV_OK);
  CHECK(open == 1);
  CHECK(findPath(query.get(), kWestRoom, kEastRoom, nullptr).status == NAV_OK);

  REQUIRE(nav_mesh_set_door_open(mesh.get(), "door_main", 0) == NAV_OK);
  REQUIRE(nav_mesh_door_is_open(mesh.get(), 0, &open) == NAV_OK);
  CHECK(open == 0);
  CHECK(findPath(query.get(), kWestRoom, kEastRoom, nullptr).status == NAV_PARTIAL);
  REQUIRE(nav_mesh_set_door_open(mesh.get(), "door_main", 1) == NAV_OK);
  CHECK(findPath(query.get(), kWestRoom, kEastRoom, nullptr).status == NAV_OK);

  CHECK(nav_mesh_set_door_open(mesh.get(), "door_side", 0) == NAV_NOT_FOUND);
  CHECK(std::string(nav_last_error()).find("door_side") != std::string::npos);
  CHECK(nav_mesh_door_id(mesh.get(), 1, &id) == NAV_NOT_FOUND);
  CHECK(std::string(nav_last_error()).find("out of range") != std::string::npos);
  CHECK(nav_mesh_door_name(mesh.get(), 5, name, sizeof name, &length) == NAV_NOT_FOUND);
  CHECK(nav_mesh_door_is_open(mesh.get(), 5, &open) == NAV_NOT_FOUND);
}

TEST_CASE("C API: areas switched off and cost-scaled", "[c_api][doors][areas]") {
  MeshPtr mesh = loadMesh(bakedSampleBytes("door_rooms.glb"));
  QueryPtr query = makeQuery(mesh.get());
  uint8_t door = 0;
  REQUIRE(nav_mesh_door_id(mesh.get(), 0, &door) == NAV_OK);
  REQUIRE(nav_mesh_set_area_enabled(mesh.get(), door, 0) == NAV_OK);
  CHECK(findPath(query.get(), kWestRoom, kEastRoom, nullptr).status == NAV_PARTIAL);
  REQUIRE(nav_mesh_set_area_enabled(mesh.get(), door, 1) == NAV_OK);
  CHECK(findPath(query.get(), kWestRoom, kEastRoom, nullptr).status == NAV_OK);
  CHECK(nav_mesh_set_area_cost_scale(mesh.get(), door, 3.0f) == NAV_OK);
  CHECK(findPath(query.get(), kWestRoom, kEastRoom, nullptr).status == NAV_OK);  // the only way

  CHECK(nav_mesh_set_area_enabled(mesh.get(), 0, 0) == NAV_INVALID_INPUT);
  CHECK(nav_mesh_set_area_enabled(mesh.get(), 64, 0) == NAV_INVALID_INPUT);
  CHECK(std::string(nav_last_error()).find("area id") != std::string::npos);
  for (const float bad : {0.0f, -1.0f, std::nanf(""), INFINITY}) {
    CHECK(nav_mesh_set_area_cost_scale(mesh.get(), door, bad) == NAV_INVALID_INPUT);
    CHECK(std::string(nav_last_error()).find("scale") != std::string::npos);
  }
}
