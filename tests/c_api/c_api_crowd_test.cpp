/// @file c_api_crowd_test.cpp
/// The crowd through the C API on the baked plaza and door_rooms samples: agents added, sent,
/// stepped until they arrive, read in id order; stale ids after removal; bad values rejected;
/// too-small arrays report the count.

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "c_api_fixture.h"

using namespace nav::capi::test;

namespace {

/// A crowd on `mesh` with default settings but 1 thread (REQUIREs NAV_OK).
CrowdPtr makeCrowd(const nav_mesh* mesh) {
  nav_crowd_config config;
  REQUIRE(nav_crowd_config_defaults(&config) == NAV_OK);
  config.threads = 1;
  nav_crowd* crowd = nullptr;
  REQUIRE(nav_crowd_create(mesh, &config, &crowd) == NAV_OK);
  return CrowdPtr(crowd);
}

}  // namespace

TEST_CASE("C API: agents walk to their targets and arrive", "[c_api][crowd]") {
  MeshPtr mesh = loadMesh(bakedSampleBytes("plaza.glb"));
  CrowdPtr crowd = makeCrowd(mesh.get());
  const float starts[2][3] = {{-20, 0.9f, -20}, {20, 0.9f, -20}};
  const float targets[2][3] = {{-20, 0, -10}, {20, 0, -10}};
  nav_agent_id ids[2] = {0, 0};
  for (int i = 0; i < 2; ++i) {
    REQUIRE(nav_crowd_add_agent(crowd.get(), starts[i], 0.9f, nullptr, &ids[i]) == NAV_OK);
    REQUIRE(ids[i] != 0);
    REQUIRE(nav_crowd_set_target(crowd.get(), ids[i], targets[i]) == NAV_OK);
  }
  uint8_t state = 0;
  REQUIRE(nav_crowd_agent_state(crowd.get(), ids[0], &state) == NAV_OK);
  CHECK(state == NAV_AGENT_WAITING_FOR_PATH);
  for (int tick = 0; tick < 200; ++tick) REQUIRE(nav_crowd_update(crowd.get(), 0.1f) == NAV_OK);  // 20 s for 10 m
  size_t count = 0;
  REQUIRE(nav_crowd_agent_count(crowd.get(), &count) == NAV_OK);
  CHECK(count == 2);
  nav_agent_id readIds[2];
  REQUIRE(nav_crowd_read_agent_ids(crowd.get(), readIds, 2, &count) == NAV_OK);
  CHECK(readIds[0] == ids[0]);
  CHECK(readIds[1] == ids[1]);
  float positions[6], velocities[4];
  uint8_t states[2];
  REQUIRE(nav_crowd_read_agents(crowd.get(), positions, velocities, states, 2, &count) == NAV_OK);
  for (int i = 0; i < 2; ++i) {
    CHECK(states[i] == NAV_AGENT_ARRIVED);
    CHECK(std::hypot(positions[3 * i] - targets[i][0], positions[3 * i + 2] - targets[i][2]) < 0.2f);
    float position[3], velocity[2];
    REQUIRE(nav_crowd_agent_position(crowd.get(), ids[i], position, velocity) == NAV_OK);
    CHECK(position[0] == positions[3 * i]);
    CHECK(velocity[1] == velocities[2 * i + 1]);
  }
  // Too small: the first agent is written, the count says two.
  REQUIRE(nav_crowd_read_agents(crowd.get(), positions, velocities, states, 1, &count) == NAV_BUFFER_TOO_SMALL);
  CHECK(count == 2);
  CHECK(nav_crowd_read_agents(crowd.get(), nullptr, nullptr, nullptr, 0, &count) == NAV_BUFFER_TOO_SMALL);
  CHECK(nav_crowd_read_agent_ids(crowd.get(), nullptr, 0, &count) == NAV_BUFFER_TOO_SMALL);
  CHECK(count == 2);

  REQUIRE(nav_crowd_clear_target(crowd.get(), ids[0]) == NAV_OK);
  REQUIRE(nav_crowd_agent_state(crowd.get(), ids[0], &state) == NAV_OK);
  CHECK(state == NAV_AGENT_IDLE);
}

TEST_CASE("C API: a removed agent's id is NAV_STALE everywhere, even after its slot is reused", "[c_api][crowd]") {
  MeshPtr mesh = loadMesh(bakedSampleBytes("plaza.glb"));
  CrowdPtr crowd = makeCrowd(mesh.get());
  const float pivot[3] = {0, 0.9f, -20};
  nav_agent_id first = 0, second = 0;
  REQUIRE(nav_crowd_add_agent(crowd.get(), pivot, 0.9f, nullptr, &first) == NAV_OK);
  REQUIRE(nav_crowd_remove_agent(crowd.get(), first) == NAV_OK);
  REQUIRE(nav_crowd_add_agent(crowd.get(), pivot, 0.9f, nullptr, &second) == NAV_OK);
  CHECK(second != first);
  uint8_t state = 0;
  float position[3], velocity[2];
  CHECK(nav_crowd_remove_agent(crowd.get(), first) == NAV_STALE);
  CHECK(std::string(nav_last_error()).find("no live agent") != std::string::npos);
  CHECK(nav_crowd_set_target(crowd.get(), first, pivot) == NAV_STALE);
  CHECK(nav_crowd_clear_target(crowd.get(), first) == NAV_STALE);
  CHECK(nav_crowd_agent_state(crowd.get(), first, &state) == NAV_STALE);
  CHECK(nav_crowd_agent_position(crowd.get(), first, position, velocity) == NAV_STALE);
  CHECK(nav_crowd_agent_state(crowd.get(), 0, &state) == NAV_STALE);
  CHECK(nav_crowd_agent_state(crowd.get(), second, &state) == NAV_OK);
}

TEST_CASE("C API: bad crowd values are rejected with a message, nothing changes", "[c_api][crowd]") {
  MeshPtr mesh = loadMesh(bakedSampleBytes("plaza.glb"));
  CrowdPtr crowd = makeCrowd(mesh.get());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float onMesh[3] = {0, 0.9f, -20};
  const float badPivot[3] = {nan, 0, 0};
  const float offMesh[3] = {500, 0.9f, 500};
  nav_agent_id id = 0;
  CHECK(nav_crowd_add_agent(crowd.get(), badPivot, 0.9f, nullptr, &id) == NAV_INVALID_INPUT);
  CHECK(nav_crowd_add_agent(crowd.get(), onMesh, nan, nullptr, &id) == NAV_INVALID_INPUT);
  CHECK(nav_crowd_add_agent(crowd.get(), onMesh, -1, nullptr, &id) == NAV_INVALID_INPUT);
  CHECK(nav_crowd_add_agent(crowd.get(), offMesh, 0.9f, nullptr, &id) == NAV_NOT_FOUND);
  nav_agent_params params;
  REQUIRE(nav_agent_params_defaults(&params) == NAV_OK);
  params.radius_m = -1;
  CHECK(nav_crowd_add_agent(crowd.get(), onMesh, 0.9f, &params, &id) == NAV_INVALID_INPUT);
  CHECK(std::string(nav_last_error()).find("parameter") != std::string::npos);
  params.radius_m = 0.4f;
  REQUIRE(nav_crowd_add_agent(crowd.get(), onMesh, 0.9f, &params, &id) == NAV_OK);
  CHECK(nav_crowd_set_target(crowd.get(), id, badPivot) == NAV_INVALID_INPUT);
  CHECK(nav_crowd_set_target(crowd.get(), id, offMesh) == NAV_NOT_FOUND);
  for (const float dt : {0.0f, -0.1f, 2.0f, nan}) CHECK(nav_crowd_update(crowd.get(), dt) == NAV_INVALID_INPUT);
  size_t count = 0;
  REQUIRE(nav_crowd_agent_count(crowd.get(), &count) == NAV_OK);
  CHECK(count == 1);
  nav_crowd_config config;
  REQUIRE(nav_crowd_config_defaults(&config) == NAV_OK);
  config.neighbour_range_m = nan;
  nav_crowd* out = nullptr;
  CHECK(nav_crowd_create(mesh.get(), &config, &out) == NAV_INVALID_INPUT);
  CHECK(out == nullptr);
}

TEST_CASE("C API: an agent waits at the closed door and walks on when it opens", "[c_api][crowd][doors]") {
  MeshPtr mesh = loadMesh(bakedSampleBytes("door_rooms.glb"));
  CrowdPtr crowd = makeCrowd(mesh.get());
  REQUIRE(nav_mesh_set_door_open(mesh.get(), "door_main", 0) == NAV_OK);
  const float west[3] = {-5, 0.9f, 0};
  const float east[3] = {5, 0, 0};
  nav_agent_id id = 0;
  REQUIRE(nav_crowd_add_agent(crowd.get(), west, 0.9f, nullptr, &id) == NAV_OK);
  REQUIRE(nav_crowd_set_target(crowd.get(), id, east) == NAV_OK);
  for (int tick = 0; tick < 100; ++tick) REQUIRE(nav_crowd_update(crowd.get(), 0.1f) == NAV_OK);
  uint8_t state = 0;
  float position[3], velocity[2];
  REQUIRE(nav_crowd_agent_state(crowd.get(), id, &state) == NAV_OK);
  CHECK(state == NAV_AGENT_WAITING);
  REQUIRE(nav_crowd_agent_position(crowd.get(), id, position, velocity) == NAV_OK);
  CHECK(position[0] < -0.5f);  // on the west side of the door
  REQUIRE(nav_mesh_set_door_open(mesh.get(), "door_main", 1) == NAV_OK);
  for (int tick = 0; tick < 100; ++tick) REQUIRE(nav_crowd_update(crowd.get(), 0.1f) == NAV_OK);
  REQUIRE(nav_crowd_agent_state(crowd.get(), id, &state) == NAV_OK);
  CHECK(state == NAV_AGENT_ARRIVED);
}
