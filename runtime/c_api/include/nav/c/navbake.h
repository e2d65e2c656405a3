/* navbake.h: navbake's C API (C99), the stable ABI of libnavbake_runtime.so.
 *
 * Loads baked .nav meshes, finds paths, opens and closes doors, switches areas, and runs a crowd
 * of agents, for engines and languages that cannot link C++ (P/Invoke, GDExtension, Rust FFI).
 * docs/c-api.md gives every function's ownership and threading rules.
 *
 * Conventions:
 * - Every function is prefixed nav_; every one that can fail returns a nav_status and sets this
 *   thread's message (nav_last_error(): "" after NAV_OK). No function throws, aborts or prints.
 * - Every pointer argument is checked: NULL is NAV_INVALID_INPUT with a message, except where a
 *   parameter says "NULL = ...", and an output array whose capacity is 0.
 * - Output arrays: when the result needs more elements than the capacity, the call fills the
 *   array with the part that fits, sets the count to the number needed and returns
 *   NAV_BUFFER_TOO_SMALL.
 * - Options structs start with `size` (set it to sizeof the struct, or fill the struct with its
 *   nav_*_defaults function): fields past `size` take their defaults, so a program built against
 *   an older header keeps working with a newer library.
 * - Threading: a nav_mesh may be shared by any number of threads (queries, door and area changes
 *   and nav_mesh_replace_tiles from any thread at any time); a nav_query is used by one thread at
 *   a time (one per thread); a nav_crowd is driven from one thread.
 * - Units: metres, seconds, metres per second; +Y is up.
 */
#ifndef NAV_C_NAVBAKE_H
#define NAV_C_NAVBAKE_H

#include <stddef.h>
#include <stdint.h>

#if defined(NAV_C_API_BUILD) && (defined(__GNUC__) || defined(__clang__))
#define NAV_API __attribute__((visibility("default")))
#else
#define NAV_API
#endif

/* The ABI version this header describes; nav_abi_version() returns the library's. */
#define NAV_ABI_VERSION 2u

#ifdef __cplusplus
extern "C" {
#endif

/* A navmesh: the tiles of a .nav, shared by threads. Opaque. */
typedef struct nav_mesh nav_mesh;
/* One thread's query context over a nav_mesh. Opaque, one per thread. */
typedef struct nav_query nav_query;
/* Agents walking a nav_mesh. Opaque, driven from one thread. */
typedef struct nav_crowd nav_crowd;
typedef struct nav_obstacles nav_obstacles; /* opaque: a mesh's dynamic obstacles, driven from one thread */

/* What a call did. */
typedef enum nav_status {
  NAV_OK = 0,               /* done */
  NAV_PARTIAL = 1,          /* a usable path that ends short of the goal (unreachable, budget) */
  NAV_NOT_FOUND = 2,        /* nothing near the point, no such door, no path */
  NAV_INVALID_INPUT = 3,    /* NULL pointer, NaN or infinite number, value out of range */
  NAV_BUFFER_TOO_SMALL = 4, /* the output array was too small: the count holds the need */
  NAV_IO_ERROR = 5,         /* the file could not be read */
  NAV_CORRUPT = 6,          /* the bytes are not a valid .nav (truncated, damaged, wrong version) */
  NAV_STALE = 7,            /* the handle or id names something that is gone (a removed agent) */
  NAV_OUT_OF_MEMORY = 8     /* memory ran out; nothing changed */
} nav_status;

/* Bezier smoothing quality of a path (nav_path_options.smooth). */
typedef enum nav_smooth_quality {
  NAV_SMOOTH_NONE = 0,   /* no smoothing */
  NAV_SMOOTH_LOW = 1,    /* 4 segments a curve piece */
  NAV_SMOOTH_MEDIUM = 2, /* 8 segments a curve piece */
  NAV_SMOOTH_HIGH = 3    /* 16 segments a curve piece */
} nav_smooth_quality;

/* How nav_find_path searches and post-processes a path. Fill with nav_path_options_defaults. */
typedef struct nav_path_options {
  size_t size;                /* sizeof(nav_path_options): fields past it take their defaults */
  float half_extents[3];      /* nearest-polygon search box half size, metres (2, 4, 2) */
  int32_t funnel;             /* nonzero: string pulling (1); 0: through portal midpoints */
  int32_t simplify;           /* nonzero: raycast simplification after the funnel (0) */
  int32_t smooth;             /* a nav_smooth_quality (NAV_SMOOTH_NONE) */
  int32_t optimal;            /* nonzero: the shortest any-angle path (docs/runtime.md, "Optimal paths") (0) */
  uint64_t include_area_mask; /* bit a set: area a may be used (all bits) */
  uint64_t exclude_area_mask; /* bit a set: area a is never used, wins over include (0) */
  uint32_t max_nodes;         /* A* node budget, 0 = unlimited (0); hit: NAV_PARTIAL */
} nav_path_options;

/* What an agent does (nav_crowd_read_agents, nav_crowd_agent_state). */
typedef enum nav_agent_state {
  NAV_AGENT_IDLE = 0,             /* no target */
  NAV_AGENT_WAITING_FOR_PATH = 1, /* has a target; its path is planned at the next update */
  NAV_AGENT_MOVING = 2,           /* follows its path */
  NAV_AGENT_WAITING = 3,          /* blocked, at a closed door, or at the end of a partial path */
  NAV_AGENT_ARRIVED = 4           /* stands at its target */
} nav_agent_state;

/* An agent: slot index in the low 32 bits, generation in the high 32 bits; 0 is no agent. A
 * removed agent's id stays stale (NAV_STALE) even when its slot holds a newer agent. */
typedef uint64_t nav_agent_id;
/* An obstacle: slot index in the low 32 bits, generation in the high 32 (0 = none); a removed
 * obstacle's id stays stale. */
typedef uint64_t nav_obstacle_id;

/* Crowd-wide settings. Fill with nav_crowd_config_defaults. */
typedef struct nav_crowd_config {
  size_t size;              /* sizeof(nav_crowd_config): fields past it take their defaults */
  uint32_t threads;         /* threads of an update, the caller's included; 0 = one a core (0) */
  uint32_t max_neighbours;  /* neighbours an agent avoids, nearest first (10) */
  float neighbour_range_m;  /* farthest neighbour, centre to centre, metres (4) */
  float arrival_distance_m; /* an agent this close to its target has arrived, metres (0.05) */
  float door_wait_cost_m;   /* what waiting at a closed door costs a plan, metres (30); INFINITY: walls */
  int32_t density_enabled;  /* nonzero: route round packed areas (1) */
} nav_crowd_config;

/* How one agent moves. Fill with nav_agent_params_defaults (a walking person). */
typedef struct nav_agent_params {
  size_t size;                         /* sizeof(nav_agent_params): fields past it take their defaults */
  float radius_m;                      /* disc radius, (0, 10] (0.3) */
  float height_m;                      /* standing height, (0, 20] (1.8) */
  float max_speed_mps;                 /* top speed, (0, 50] (1.4) */
  float max_acceleration_mps2;         /* (0, 1000] (6) */
  float max_turn_rate_deg_per_s;       /* (0, 36000] (720) */
  float repath_interval_s;             /* seconds between path refreshes, (0, 3600] (2) */
  float slow_down_distance_m;          /* decelerates within this of the target, [0, 1000] (1) */
  float pick_next_waypoint_distance_m; /* a corner this close is passed, [0, 100] (0.3) */
  uint64_t include_area_mask;          /* bit a set: area a may be walked (all bits) */
  uint64_t exclude_area_mask;          /* bit a set: area a is never walked (0) */
} nav_agent_params;

/* ---- library ---- */

/* The library's ABI version (NAV_ABI_VERSION of the header it was built from). Any thread. */
NAV_API uint32_t nav_abi_version(void);
/* This thread's message about its last nav_ call that returns a status ("" after NAV_OK).
 * Never NULL; valid until this thread's next nav_ call. */
NAV_API const char* nav_last_error(void);
/* The name of `status` ("ok", "buffer_too_small", ...; "unknown" for other values). Never NULL. */
NAV_API const char* nav_status_name(nav_status status);

/* ---- mesh ---- */

/* Loads the .nav file at `path` (UTF-8) into a new mesh: *out is set on NAV_OK, else NULL.
 * NAV_IO_ERROR: unreadable; NAV_CORRUPT: not a valid .nav. Free with nav_mesh_free. */
NAV_API nav_status nav_mesh_load(const char* path, nav_mesh** out);
/* Like nav_mesh_load, from `size` bytes of a .nav in memory (copied; the caller keeps them). */
NAV_API nav_status nav_mesh_load_memory(const void* bytes, size_t size, nav_mesh** out);
/* Releases the handle (NULL: nothing). Queries and crowds made from it keep the mesh alive
 * until they are freed. No other thread may use this handle during or after the call. */
NAV_API void nav_mesh_free(nav_mesh* mesh);
/* Hot swap: makes the mesh match the .nav in `nav_bytes` (copied): replaces exactly the tiles
 * whose content differs, adds and removes tiles, in one step. Queries running on other threads
 * keep their snapshot and see the new tiles at their next call. NAV_CORRUPT: nothing changed. */
NAV_API nav_status nav_mesh_replace_tiles(nav_mesh* mesh, const void* nav_bytes, size_t size);
/* Number of resident tiles. */
NAV_API nav_status nav_mesh_tile_count(const nav_mesh* mesh, size_t* count);
/* Number of polygons over every resident tile. */
NAV_API nav_status nav_mesh_polygon_count(const nav_mesh* mesh, size_t* count);

/* ---- doors and areas (a new mesh snapshot; running queries are unaffected until their next call) ---- */

/* Number of doors of the mesh (baked door volumes). */
NAV_API nav_status nav_mesh_door_count(const nav_mesh* mesh, size_t* count);
/* The name of door `index` (0 .. count-1, in id order) as a NUL-terminated string in `name`
 * (`capacity` bytes); *length is its length without the NUL. NAV_BUFFER_TOO_SMALL when
 * capacity < *length + 1 (the part that fits is written, NUL-terminated, when capacity > 0). */
NAV_API nav_status nav_mesh_door_name(const nav_mesh* mesh, size_t index, char* name, size_t capacity, size_t* length);
/* The id of door `index` (the area id its polygons carry). */
NAV_API nav_status nav_mesh_door_id(const nav_mesh* mesh, size_t index, uint8_t* id);
/* Whether door `index` is open (1) or closed (0) now. */
NAV_API nav_status nav_mesh_door_is_open(const nav_mesh* mesh, size_t index, int* open);
/* Opens (nonzero) or closes (0) the door named `name`. A closed door is a wall to nav_find_path;
 * crowd agents plan through it and wait at it. NAV_NOT_FOUND: no door of that name. */
NAV_API nav_status nav_mesh_set_door_open(nav_mesh* mesh, const char* name, int open);
/* Switches area `area` (1 .. 63) off (0) or on (nonzero) for every query and agent. */
NAV_API nav_status nav_mesh_set_area_enabled(nav_mesh* mesh, uint8_t area, int enabled);
/* Scales every query's cost of area `area` (1 .. 63) by `scale` (> 0, finite; 1 = unchanged). */
NAV_API nav_status nav_mesh_set_area_cost_scale(nav_mesh* mesh, uint8_t area, float scale);

/* ---- queries ---- */

/* A query context over `mesh` (it keeps the mesh alive). One per thread. Free with nav_query_free. */
NAV_API nav_status nav_query_create(const nav_mesh* mesh, nav_query** out);
/* Frees the query (NULL: nothing). Not while another thread uses it. */
NAV_API void nav_query_free(nav_query* query);
/* `options` with every default, size = sizeof(nav_path_options). */
NAV_API nav_status nav_path_options_defaults(nav_path_options* options);
/* A path from `start` to `end`: nearest polygons, A*, then the options' post-processing.
 * points_xyz receives up to max_points points (x, y, z each; NULL allowed when max_points is 0),
 * *point_count the number the path has, *length_m its 3D length. NAV_OK: reaches the end;
 * NAV_PARTIAL: ends as close as it gets; NAV_NOT_FOUND: no polygon near start or end;
 * NAV_BUFFER_TOO_SMALL: *point_count is the need (call again with a larger array). */
NAV_API nav_status nav_find_path(nav_query* query, const float start[3], const float end[3],
                                 const nav_path_options* options /* NULL = defaults */, float* points_xyz,
                                 size_t max_points, size_t* point_count, float* length_m);

/* ---- crowd ---- */

/* `config` with every default, size = sizeof(nav_crowd_config). */
NAV_API nav_status nav_crowd_config_defaults(nav_crowd_config* config);
/* `params` with the walking-person defaults, size = sizeof(nav_agent_params). */
NAV_API nav_status nav_agent_params_defaults(nav_agent_params* params);
/* A crowd on `mesh` (it keeps the mesh alive). Free with nav_crowd_free. */
NAV_API nav_status nav_crowd_create(const nav_mesh* mesh, const nav_crowd_config* config /* NULL = defaults */,
                                    nav_crowd** out);
/* Frees the crowd and its agents (NULL: nothing). */
NAV_API void nav_crowd_free(nav_crowd* crowd);
/* Adds an agent whose pivot is `pivot_height` metres above its feet (the feet go on the nearest
 * polygon). NAV_NOT_FOUND: no polygon near the feet; NAV_INVALID_INPUT: a parameter out of range. */
NAV_API nav_status nav_crowd_add_agent(nav_crowd* crowd, const float pivot[3], float pivot_height,
                                       const nav_agent_params* params /* NULL = humanoid */, nav_agent_id* out);
/* Removes an agent; its id becomes stale. NAV_STALE: no such live agent. */
NAV_API nav_status nav_crowd_remove_agent(nav_crowd* crowd, nav_agent_id id);
/* Sends an agent to `target` (planned at the next update). NAV_NOT_FOUND: no polygon near it. */
NAV_API nav_status nav_crowd_set_target(nav_crowd* crowd, nav_agent_id id, const float target[3]);
/* Drops an agent's target; it stops and is idle. */
NAV_API nav_status nav_crowd_clear_target(nav_crowd* crowd, nav_agent_id id);
/* Advances every agent by dt_s seconds, in (0, 1]. */
NAV_API nav_status nav_crowd_update(nav_crowd* crowd, float dt_s);
/* Number of live agents. */
NAV_API nav_status nav_crowd_agent_count(const nav_crowd* crowd, size_t* count);
/* The live agents' ids in id order (ascending slot index), the order nav_crowd_read_agents uses. */
NAV_API nav_status nav_crowd_read_agent_ids(const nav_crowd* crowd, nav_agent_id* ids, size_t max_agents,
                                            size_t* count);
/* Every live agent in id order (ascending slot index, as nav_crowd_read_agent_ids): feet points
 * (3 floats each), velocities (x and z, 2 floats each) and nav_agent_state values, up to
 * max_agents of each; *count = live agents. */
NAV_API nav_status nav_crowd_read_agents(const nav_crowd* crowd, float* positions_xyz, float* velocities_xz,
                                         uint8_t* states, size_t max_agents, size_t* count);
/* One agent's nav_agent_state. NAV_STALE: no such live agent. */
NAV_API nav_status nav_crowd_agent_state(const nav_crowd* crowd, nav_agent_id id, uint8_t* state);
/* One agent's feet point and velocity (x, z). NAV_STALE: no such live agent. */
NAV_API nav_status nav_crowd_agent_position(const nav_crowd* crowd, nav_agent_id id, float position_xyz[3],
                                            float velocity_xz[2]);

/* ---- dynamic obstacles (docs/dynamic.md): boxes and cylinders cut into the mesh's tiles ---- */

/* The obstacles of `mesh` (which it keeps alive), cut for the agent size the mesh was baked
 * for; changes are applied at most once per update_interval_s seconds (0 = at every update).
 * One thread drives it; queries and crowds on other threads never wait for it. */
NAV_API nav_status nav_obstacles_create(nav_mesh* mesh, double update_interval_s, nav_obstacles** out);
/* Frees the obstacle set (NULL: nothing); the mesh keeps the cut tiles last published. */
NAV_API void nav_obstacles_free(nav_obstacles* obstacles);
/* Adds a box of half extents (x, y, z) centred at `center`, turned by yaw_rad about +Y.
 * NAV_INVALID_INPUT (nothing changed): NaN, a size <= 0, larger than the level, or off it. */
NAV_API nav_status nav_obstacle_add_box(nav_obstacles* obstacles, const float center[3], const float half_extents[3],
                                        float yaw_rad, nav_obstacle_id* out);
/* Adds a vertical cylinder of `radius` and full `height` centred at `center`. */
NAV_API nav_status nav_obstacle_add_cylinder(nav_obstacles* obstacles, const float center[3], float radius,
                                             float height, nav_obstacle_id* out);
/* Moves an obstacle (one recut of its old and new tiles). NAV_STALE: no such live obstacle. */
NAV_API nav_status nav_obstacle_move(nav_obstacles* obstacles, nav_obstacle_id id, const float center[3],
                                     float yaw_rad);
/* Removes an obstacle (its tiles are recut or put back as baked). NAV_STALE: no such live obstacle. */
NAV_API nav_status nav_obstacle_remove(nav_obstacles* obstacles, nav_obstacle_id id);
/* Applies the pending changes when update_interval_s has passed since the last apply (now_s is
 * the caller's clock, seconds), publishing every recut tile in one snapshot; *tiles_rebuilt
 * (NULL allowed) = tiles published. */
NAV_API nav_status nav_obstacles_update(nav_obstacles* obstacles, double now_s, size_t* tiles_rebuilt);
/* Applies the pending changes now, whatever the interval. */
NAV_API nav_status nav_obstacles_flush(nav_obstacles* obstacles, size_t* tiles_rebuilt);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* NAV_C_NAVBAKE_H */
