/// @file c_api_null_test.cpp
/// Every C API function with NULL for each of its pointer arguments: NAV_INVALID_INPUT and a
/// message naming the argument, outputs cleared, nothing crashes (the free functions accept NULL).

#include <catch2/catch.hpp>

#include <string>

#include "c_api_fixture.h"

using namespace nav::capi::test;

namespace {

/// `status` is NAV_INVALID_INPUT and this thread's message names `argument`.
void requireNullReported(nav_status status, const std::string& argument) {
  const std::string message = nav_last_error();
  INFO("message: " << message);
  CHECK(status == NAV_INVALID_INPUT);
  CHECK(message.find(argument) != std::string::npos);
  CHECK(message.find("NULL") != std::string::npos);
}

}  // namespace

TEST_CASE("C API: the library functions never return NULL", "[c_api][null]") {
  CHECK(nav_abi_version() == NAV_ABI_VERSION);
  REQUIRE(nav_last_error() != nullptr);
  CHECK(std::string(nav_status_name(NAV_BUFFER_TOO_SMALL)) == "buffer_too_small");
  nav_mesh_free(nullptr);
  nav_query_free(nullptr);
  nav_crowd_free(nullptr);
}

TEST_CASE("C API: mesh functions with NULL arguments", "[c_api][null]") {
  const std::vector<uint8_t>& bytes = bakedSampleBytes("door_rooms.glb");
  MeshPtr mesh = loadMesh(bytes);
  nav_mesh* out = reinterpret_cast<nav_mesh*>(&out);  // not NULL: a failed load must clear it
  requireNullReported(nav_mesh_load(nullptr, &out), "path");
  CHECK(out == nullptr);
  requireNullReported(nav_mesh_load("x.nav", nullptr), "out");
  out = reinterpret_cast<nav_mesh*>(&out);
  requireNullReported(nav_mesh_load_memory(nullptr, 10, &out), "bytes");
  CHECK(out == nullptr);
  requireNullReported(nav_mesh_load_memory(bytes.data(), bytes.size(), nullptr), "out");
  requireNullReported(nav_mesh_replace_tiles(nullptr, bytes.data(), bytes.size()), "mesh");
  requireNullReported(nav_mesh_replace_tiles(mesh.get(), nullptr, bytes.size()), "nav_bytes");
  size_t count = 0;
  requireNullReported(nav_mesh_tile_count(nullptr, &count), "mesh");
  requireNullReported(nav_mesh_tile_count(mesh.get(), nullptr), "count");
  requireNullReported(nav_mesh_polygon_count(nullptr, &count), "mesh");
  requireNullReported(nav_mesh_polygon_count(mesh.get(), nullptr), "count");
}

TEST_CASE("C API: door and area functions with NULL arguments", "[c_api][null]") {
  MeshPtr mesh = loadMesh(bakedSampleBytes("door_rooms.glb"));
  size_t count = 0;
  char name[32];
  uint8_t id = 0;
  int open = 0;
  requireNullReported(nav_mesh_door_count(nullptr, &count), "mesh");
  requireNullReported(nav_mesh_door_count(mesh.get(), nullptr), "count");
  requireNullReported(nav_mesh_door_name(nullptr, 0, name, sizeof name, &count), "mesh");
  requireNullReported(nav_mesh_door_name(mesh.get(), 0, nullptr, sizeof name, &count), "name");
  requireNullReported(nav_mesh_door_name(mesh.get(), 0, name, sizeof name, nullptr), "length");
  requireNullReported(nav_mesh_door_id(nullptr, 0, &id), "mesh");
  requireNullReported(nav_mesh_door_id(mesh.get(), 0, nullptr), "id");
  requireNullReported(nav_mesh_door_is_open(nullptr, 0, &open), "mesh");
  requireNullReported(nav_mesh_door_is_open(mesh.get(), 0, nullptr), "open");
  requireNullReported(nav_mesh_set_door_open(nullptr, "door_main", 0), "mesh");
  requireNullReported(nav_mesh_set_door_open(mesh.get(), nullptr, 0), "name");
  requireNullReported(nav_mesh_set_area_enabled(nullptr, 2, 0), "mesh");
  requireNullReported(nav_mesh_set_area_cost_scale(nullptr, 2, 2.0f), "mesh");
}

TEST_CASE("C API: query functions with NULL arguments", "[c_api][null]") {
  MeshPtr mesh = loadMesh(bakedSampleBytes("door_rooms.glb"));
  QueryPtr query = makeQuery(mesh.get());
  nav_query* out = reinterpret_cast<nav_query*>(&out);
  requireNullReported(nav_query_create(nullptr, &out), "mesh");
  CHECK(out == nullptr);
  requireNullReported(nav_query_create(mesh.get(), nullptr), "out");
  requireNullReported(nav_path_options_defaults(nullptr), "options");
  const float a[3] = {-5, 0, 0};
  const float b[3] = {5, 0, 0};
  float points[30];
  size_t count = 7;
  float length = 7;
  requireNullReported(nav_find_path(nullptr, a, b, nullptr, points, 10, &count, &length), "query");
  requireNullReported(nav_find_path(query.get(), nullptr, b, nullptr, points, 10, &count, &length), "start");
  requireNullReported(nav_find_path(query.get(), a, nullptr, nullptr, points, 10, &count, &length), "end");
  requireNullReported(nav_find_path(query.get(), a, b, nullptr, points, 10, nullptr, &length), "point_count");
  requireNullReported(nav_find_path(query.get(), a, b, nullptr, points, 10, &count, nullptr), "length_m");
  requireNullReported(nav_find_path(query.get(), a, b, nullptr, nullptr, 10, &count, &length), "points_xyz");
  CHECK(count == 0);
  CHECK(length == 0);
}

TEST_CASE("C API: crowd functions with NULL arguments", "[c_api][null]") {
  MeshPtr mesh = loadMesh(bakedSampleBytes("door_rooms.glb"));
  nav_crowd* raw = nullptr;
  REQUIRE(nav_crowd_create(mesh.get(), nullptr, &raw) == NAV_OK);
  CrowdPtr crowd(raw);
  nav_crowd* out = reinterpret_cast<nav_crowd*>(&out);
  requireNullReported(nav_crowd_create(nullptr, nullptr, &out), "mesh");
  CHECK(out == nullptr);
  requireNullReported(nav_crowd_create(mesh.get(), nullptr, nullptr), "out");
  requireNullReported(nav_crowd_config_defaults(nullptr), "config");
  requireNullReported(nav_agent_params_defaults(nullptr), "params");
  const float pivot[3] = {-5, 0.9f, 0};
  nav_agent_id id = 5;
  requireNullReported(nav_crowd_add_agent(nullptr, pivot, 0.9f, nullptr, &id), "crowd");
  CHECK(id == 0);
  requireNullReported(nav_crowd_add_agent(crowd.get(), nullptr, 0.9f, nullptr, &id), "pivot");
  requireNullReported(nav_crowd_add_agent(crowd.get(), pivot, 0.9f, nullptr, nullptr), "out");
  REQUIRE(nav_crowd_add_agent(crowd.get(), pivot, 0.9f, nullptr, &id) == NAV_OK);
  requireNullReported(nav_crowd_remove_agent(nullptr, id), "crowd");
  requireNullReported(nav_crowd_set_target(nullptr, id, pivot), "crowd");
  requireNullReported(nav_crowd_set_target(crowd.get(), id, nullptr), "target");
  requireNullReported(nav_crowd_clear_target(nullptr, id), "crowd");
  requireNullReported(nav_crowd_update(nullptr, 0.1f), "crowd");
  size_t count = 0;
  requireNullReported(nav_crowd_agent_count(nullptr, &count), "crowd");
  requireNullReported(nav_crowd_agent_count(crowd.get(), nullptr), "count");
  nav_agent_id ids[4];
  requireNullReported(nav_crowd_read_agent_ids(nullptr, ids, 4, &count), "crowd");
  requireNullReported(nav_crowd_read_agent_ids(crowd.get(), nullptr, 4, &count), "ids");
  requireNullReported(nav_crowd_read_agent_ids(crowd.get(), ids, 4, nullptr), "count");
  float positions[12], velocities[8];
  uint8_t states[4];
  requireNullReported(nav_crowd_read_agents(nullptr, positions, velocities, states, 4, &count), "crowd");
  requireNullReported(nav_crowd_read_agents(crowd.get(), nullptr, velocities, states, 4, &count), "positions_xyz");
  requireNullReported(nav_crowd_read_agents(crowd.get(), positions, nullptr, states, 4, &count), "velocities_xz");
  requireNullReported(nav_crowd_read_agents(crowd.get(), positions, velocities, nullptr, 4, &count), "states");
  requireNullReported(nav_crowd_read_agents(crowd.get(), positions, velocities, states, 4, nullptr), "count");
  uint8_t state = 0;
  requireNullReported(nav_crowd_agent_state(nullptr, id, &state), "crowd");
  requireNullReported(nav_crowd_agent_state(crowd.get(), id, nullptr), "state");
  requireNullReported(nav_crowd_agent_position(nullptr, id, positions, velocities), "crowd");
  requireNullReported(nav_crowd_agent_position(crowd.get(), id, nullptr, velocities), "position_xyz");
  requireNullReported(nav_crowd_agent_position(crowd.get(), id, positions, nullptr), "velocity_xz");
}
