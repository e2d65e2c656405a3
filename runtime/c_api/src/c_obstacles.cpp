/// @file c_obstacles.cpp
/// The C API's dynamic obstacles: nav::dynamic::ObstacleWorld behind nav_obstacles, generational
/// ids packed into a uint64, every Status turned into a nav_status with its message.

#include <cmath>

#include "c_api_support.h"

using nav::capi::fail;
using nav::capi::guarded;
using nav::capi::nullArgument;
using nav::capi::succeed;
using nav::dynamic::ObstacleId;

namespace {

nav::Vec3 vec3(const float v[3]) noexcept { return {v[0], v[1], v[2]}; }

// NAV_OK, or NAV_STALE for an id the world does not hold, or NAV_INVALID_INPUT with the message.
nav_status fromStatus(const nav_obstacles& obstacles, nav_obstacle_id id, const nav::Status& status) noexcept {
  if (status.ok()) return succeed();
  if (!obstacles.world.contains(nav::capi::unpackId<ObstacleId>(id)))
    return fail(NAV_STALE, status.error().message.c_str());
  return fail(NAV_INVALID_INPUT, status.error().message.c_str());
}

// Adds `shape` at `pose` and writes its id.
nav_status add(const char* function, nav_obstacles& obstacles, const nav::dynamic::ObstacleShape& shape,
               const nav::dynamic::ObstaclePose& pose, nav_obstacle_id* out) {
  nav::Result<ObstacleId> added = obstacles.world.addObstacle(shape, pose);
  if (!added.ok()) return fail(NAV_INVALID_INPUT, function, added.error().message.c_str());
  *out = nav::capi::packId(added.value());
  return succeed();
}

// The stats of an update or flush into *tilesRebuilt (when not null).
nav_status applied(const char* function, const nav::dynamic::UpdateStats& stats, size_t* tilesRebuilt) {
  if (tilesRebuilt != nullptr) *tilesRebuilt = stats.published ? stats.tilesRebuilt : 0;
  if (!stats.status.ok()) return fail(NAV_INVALID_INPUT, function, stats.status.error().message.c_str());
  return succeed();
}

}  // namespace

extern "C" {

nav_status nav_obstacles_create(nav_mesh* mesh, double update_interval_s, nav_obstacles** out) {
  constexpr const char* kFunction = "nav_obstacles_create";
  if (out == nullptr) return nullArgument(kFunction, "out");
  *out = nullptr;
  if (mesh == nullptr) return nullArgument(kFunction, "mesh");
  if (!(update_interval_s >= 0) || !std::isfinite(update_interval_s)) {
    return fail(NAV_INVALID_INPUT, kFunction, "update_interval_s must be >= 0 and finite");
  }
  return guarded(kFunction, [&] {
    nav::dynamic::ObstacleConfig config = nav::dynamic::ObstacleConfig::fromHeader(mesh->header);
    config.updateIntervalS = update_interval_s;
    if (const nav::Status valid = config.validate(); !valid.ok()) {
      return fail(NAV_INVALID_INPUT, kFunction, valid.error().message.c_str());
    }
    *out = new nav_obstacles(mesh->mesh, config);
    return succeed();
  });
}

void nav_obstacles_free(nav_obstacles* obstacles) {
  try {
    delete obstacles;
  } catch (...) {  // nothing may escape a C function
  }
}

nav_status nav_obstacle_add_box(nav_obstacles* obstacles, const float center[3], const float half_extents[3],
                                float yaw_rad, nav_obstacle_id* out) {
  constexpr const char* kFunction = "nav_obstacle_add_box";
  if (out == nullptr) return nullArgument(kFunction, "out");
  *out = 0;
  if (obstacles == nullptr) return nullArgument(kFunction, "obstacles");
  if (center == nullptr) return nullArgument(kFunction, "center");
  if (half_extents == nullptr) return nullArgument(kFunction, "half_extents");
  return guarded(kFunction, [&] {
    return add(kFunction, *obstacles, nav::dynamic::ObstacleShape::box(vec3(half_extents)), {vec3(center), yaw_rad},
               out);
  });
}

nav_status nav_obstacle_add_cylinder(nav_obstacles* obstacles, const float center[3], float radius, float height,
                                     nav_obstacle_id* out) {
  constexpr const char* kFunction = "nav_obstacle_add_cylinder";
  if (out == nullptr) return nullArgument(kFunction, "out");
  *out = 0;
  if (obstacles == nullptr) return nullArgument(kFunction, "obstacles");
  if (center == nullptr) return nullArgument(kFunction, "center");
  return guarded(kFunction, [&] {
    return add(kFunction, *obstacles, nav::dynamic::ObstacleShape::cylinder(radius, height), {vec3(center), 0}, out);
  });
}

nav_status nav_obstacle_move(nav_obstacles* obstacles, nav_obstacle_id id, const float center[3], float yaw_rad) {
  constexpr const char* kFunction = "nav_obstacle_move";
  if (obstacles == nullptr) return nullArgument(kFunction, "obstacles");
  if (center == nullptr) return nullArgument(kFunction, "center");
  return guarded(kFunction, [&] {
    return fromStatus(*obstacles, id,
                      obstacles->world.moveObstacle(nav::capi::unpackId<ObstacleId>(id), {vec3(center), yaw_rad}));
  });
}

nav_status nav_obstacle_remove(nav_obstacles* obstacles, nav_obstacle_id id) {
  constexpr const char* kFunction = "nav_obstacle_remove";
  if (obstacles == nullptr) return nullArgument(kFunction, "obstacles");
  return guarded(kFunction, [&] {
    return fromStatus(*obstacles, id, obstacles->world.removeObstacle(nav::capi::unpackId<ObstacleId>(id)));
  });
}

nav_status nav_obstacles_update(nav_obstacles* obstacles, double now_s, size_t* tiles_rebuilt) {
  constexpr const char* kFunction = "nav_obstacles_update";
  if (obstacles == nullptr) return nullArgument(kFunction, "obstacles");
  if (!std::isfinite(now_s)) return fail(NAV_INVALID_INPUT, kFunction, "now_s must be finite");
  return guarded(kFunction, [&] { return applied(kFunction, obstacles->world.update(now_s), tiles_rebuilt); });
}

nav_status nav_obstacles_flush(nav_obstacles* obstacles, size_t* tiles_rebuilt) {
  constexpr const char* kFunction = "nav_obstacles_flush";
  if (obstacles == nullptr) return nullArgument(kFunction, "obstacles");
  return guarded(kFunction, [&] { return applied(kFunction, obstacles->world.flush(), tiles_rebuilt); });
}

}  // extern "C"
