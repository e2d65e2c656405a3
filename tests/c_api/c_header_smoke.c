/* c_header_smoke.c: compiled as C99 (-pedantic -Werror): proves nav/c/navbake.h is C, and calls
 * every function of the C API once on a mesh loaded from `bytes` (a baked door_rooms). Returns 0
 * when every call gave the expected status, else the number of the first call that did not.
 * c_api_smoke_test.cpp runs it. */
#include <stddef.h>
#include <string.h>

#include "nav/c/navbake.h"

int nav_c_smoke(const void* bytes, size_t size, const char* missing_path);

#define EXPECT(number, call, status) \
  if ((call) != (status)) return (number)

int nav_c_smoke(const void* bytes, size_t size, const char* missing_path) {
  nav_mesh* mesh = NULL;
  nav_query* query = NULL;
  nav_crowd* crowd = NULL;
  nav_path_options options;
  nav_crowd_config config;
  nav_agent_params params;
  nav_agent_id id = 0, ids[4];
  nav_obstacles* obstacles = NULL;
  nav_obstacle_id box = 0, column = 0;
  const float box_center[3] = {-5.0f, 0.5f, 3.0f};
  const float box_half[3] = {0.5f, 0.5f, 0.5f};
  const float start[3] = {-5.0f, 0.0f, 0.0f};
  const float end[3] = {5.0f, 0.0f, 0.0f};
  const float pivot[3] = {-5.0f, 0.9f, 0.0f};
  float points[3 * 64], positions[12], velocities[8], length_m = 0, position[3], velocity[2];
  uint8_t states[4], state = 0, door = 0;
  size_t count = 0, length = 0;
  char name[32];
  int open = 0;

  if (nav_abi_version() != NAV_ABI_VERSION) return 1;
  if (nav_last_error() == NULL || nav_status_name(NAV_OK) == NULL) return 2;
  EXPECT(3, nav_mesh_load(missing_path, &mesh), NAV_IO_ERROR);
  EXPECT(4, nav_mesh_load_memory(bytes, size, &mesh), NAV_OK);
  EXPECT(5, nav_mesh_replace_tiles(mesh, bytes, size), NAV_OK);
  EXPECT(6, nav_mesh_tile_count(mesh, &count), NAV_OK);
  EXPECT(7, nav_mesh_polygon_count(mesh, &count), NAV_OK);
  EXPECT(8, nav_mesh_door_count(mesh, &count), NAV_OK);
  EXPECT(9, nav_mesh_door_name(mesh, 0, name, sizeof name, &length), NAV_OK);
  EXPECT(10, nav_mesh_door_id(mesh, 0, &door), NAV_OK);
  EXPECT(11, nav_mesh_door_is_open(mesh, 0, &open), NAV_OK);
  EXPECT(12, nav_mesh_set_door_open(mesh, name, 1), NAV_OK);
  EXPECT(13, nav_mesh_set_area_enabled(mesh, door, 1), NAV_OK);
  EXPECT(14, nav_mesh_set_area_cost_scale(mesh, door, 1.0f), NAV_OK);
  EXPECT(15, nav_query_create(mesh, &query), NAV_OK);
  EXPECT(16, nav_path_options_defaults(&options), NAV_OK);
  EXPECT(17, nav_find_path(query, start, end, &options, points, 64, &count, &length_m), NAV_OK);
  EXPECT(18, nav_crowd_config_defaults(&config), NAV_OK);
  config.threads = 1;
  EXPECT(19, nav_agent_params_defaults(&params), NAV_OK);
  EXPECT(20, nav_crowd_create(mesh, &config, &crowd), NAV_OK);
  EXPECT(21, nav_crowd_add_agent(crowd, pivot, 0.9f, &params, &id), NAV_OK);
  EXPECT(22, nav_crowd_set_target(crowd, id, end), NAV_OK);
  EXPECT(23, nav_crowd_update(crowd, 0.1f), NAV_OK);
  EXPECT(24, nav_crowd_agent_count(crowd, &count), NAV_OK);
  EXPECT(25, nav_crowd_read_agent_ids(crowd, ids, 4, &count), NAV_OK);
  EXPECT(26, nav_crowd_read_agents(crowd, positions, velocities, states, 4, &count), NAV_OK);
  EXPECT(27, nav_crowd_agent_state(crowd, id, &state), NAV_OK);
  EXPECT(28, nav_crowd_agent_position(crowd, id, position, velocity), NAV_OK);
  EXPECT(29, nav_crowd_clear_target(crowd, id), NAV_OK);
  EXPECT(30, nav_crowd_remove_agent(crowd, id), NAV_OK);
  nav_crowd_free(crowd);
  EXPECT(32, nav_obstacles_create(mesh, 0.0, &obstacles), NAV_OK);
  EXPECT(33, nav_obstacle_add_box(obstacles, box_center, box_half, 0.0f, &box), NAV_OK);
  EXPECT(34, nav_obstacle_add_cylinder(obstacles, box_center, 0.5f, 1.0f, &column), NAV_OK);
  EXPECT(35, nav_obstacles_flush(obstacles, &count), NAV_OK);
  EXPECT(36, nav_obstacle_move(obstacles, box, start, 0.5f), NAV_OK);
  EXPECT(37, nav_obstacle_remove(obstacles, column), NAV_OK);
  EXPECT(38, nav_obstacles_update(obstacles, 1.0, NULL), NAV_OK);
  nav_obstacles_free(obstacles);
  nav_query_free(query);
  nav_mesh_free(mesh);
  if (strlen(nav_last_error()) != 0) return 31;
  return 0;
}
