/// @file c_doors.cpp
/// The C API's door and area functions: doors by index and name, areas switched and scaled.

#include <cmath>
#include <string>
#include <vector>

#include "c_api_support.h"

using nav::capi::fail;
using nav::capi::guarded;
using nav::capi::nullArgument;
using nav::capi::succeed;

namespace {

// Door `index` of `mesh` into `door`, or NAV_NOT_FOUND (with the door count) when out of range.
nav_status doorAt(const char* function, const nav_mesh& mesh, size_t index, nav::runtime::DoorState& door) {
  const std::vector<nav::runtime::DoorState> doors = mesh.mesh->doors();
  if (index >= doors.size()) {
    const std::string detail = "door index " + std::to_string(index) + " out of range (the mesh has " +
                               std::to_string(doors.size()) + " doors)";
    return fail(NAV_NOT_FOUND, function, detail.c_str());
  }
  door = doors[index];
  return NAV_OK;
}

// NAV_OK for an area id a game may change (1 .. kAreaCount-1), else NAV_INVALID_INPUT.
nav_status checkArea(const char* function, uint8_t area) noexcept {
  if (area == 0 || area >= nav::kAreaCount) return fail(NAV_INVALID_INPUT, function, "area id must be 1 .. 63");
  return NAV_OK;
}

// NAV_OK for a successful mesh Status, else NAV_INVALID_INPUT with its message.
nav_status fromStatus(const nav::Status& status) noexcept {
  if (!status.ok()) return fail(NAV_INVALID_INPUT, status.error().message.c_str());
  return succeed();
}

}  // namespace

extern "C" {

nav_status nav_mesh_door_count(const nav_mesh* mesh, size_t* count) {
  if (mesh == nullptr) return nullArgument("nav_mesh_door_count", "mesh");
  if (count == nullptr) return nullArgument("nav_mesh_door_count", "count");
  return guarded("nav_mesh_door_count", [&] {
    *count = mesh->mesh->doors().size();
    return succeed();
  });
}

nav_status nav_mesh_door_name(const nav_mesh* mesh, size_t index, char* name, size_t capacity, size_t* length) {
  constexpr const char* kFunction = "nav_mesh_door_name";
  if (mesh == nullptr) return nullArgument(kFunction, "mesh");
  if (length == nullptr) return nullArgument(kFunction, "length");
  if (name == nullptr && capacity > 0) return nullArgument(kFunction, "name");
  return guarded(kFunction, [&] {
    nav::runtime::DoorState door;
    if (const nav_status status = doorAt(kFunction, *mesh, index, door); status != NAV_OK) return status;
    *length = door.name.size();
    if (capacity > 0) {
      const size_t copied = door.name.size() < capacity ? door.name.size() : capacity - 1;
      std::memcpy(name, door.name.data(), copied);
      name[copied] = '\0';
    }
    if (capacity < door.name.size() + 1) {
      return fail(NAV_BUFFER_TOO_SMALL, kFunction, "the name needs *length + 1 bytes");
    }
    return succeed();
  });
}

nav_status nav_mesh_door_id(const nav_mesh* mesh, size_t index, uint8_t* id) {
  if (mesh == nullptr) return nullArgument("nav_mesh_door_id", "mesh");
  if (id == nullptr) return nullArgument("nav_mesh_door_id", "id");
  return guarded("nav_mesh_door_id", [&] {
    nav::runtime::DoorState door;
    if (const nav_status status = doorAt("nav_mesh_door_id", *mesh, index, door); status != NAV_OK) return status;
    *id = door.id;
    return succeed();
  });
}

nav_status nav_mesh_door_is_open(const nav_mesh* mesh, size_t index, int* open) {
  if (mesh == nullptr) return nullArgument("nav_mesh_door_is_open", "mesh");
  if (open == nullptr) return nullArgument("nav_mesh_door_is_open", "open");
  return guarded("nav_mesh_door_is_open", [&] {
    nav::runtime::DoorState door;
    if (const nav_status status = doorAt("nav_mesh_door_is_open", *mesh, index, door); status != NAV_OK) return status;
    *open = door.open ? 1 : 0;
    return succeed();
  });
}

nav_status nav_mesh_set_door_open(nav_mesh* mesh, const char* name, int open) {
  if (mesh == nullptr) return nullArgument("nav_mesh_set_door_open", "mesh");
  if (name == nullptr) return nullArgument("nav_mesh_set_door_open", "name");
  return guarded("nav_mesh_set_door_open", [&] {
    if (mesh->mesh->doorId(name) == 0) return fail(NAV_NOT_FOUND, "nav_mesh_set_door_open: no door named", name);
    return fromStatus(mesh->mesh->setDoorOpen(name, open != 0));
  });
}

nav_status nav_mesh_set_area_enabled(nav_mesh* mesh, uint8_t area, int enabled) {
  if (mesh == nullptr) return nullArgument("nav_mesh_set_area_enabled", "mesh");
  if (const nav_status status = checkArea("nav_mesh_set_area_enabled", area); status != NAV_OK) return status;
  return guarded("nav_mesh_set_area_enabled",
                 [&] { return fromStatus(mesh->mesh->setAreaEnabled(area, enabled != 0)); });
}

nav_status nav_mesh_set_area_cost_scale(nav_mesh* mesh, uint8_t area, float scale) {
  if (mesh == nullptr) return nullArgument("nav_mesh_set_area_cost_scale", "mesh");
  if (const nav_status status = checkArea("nav_mesh_set_area_cost_scale", area); status != NAV_OK) return status;
  if (!std::isfinite(scale) || scale <= 0)
    return fail(NAV_INVALID_INPUT, "nav_mesh_set_area_cost_scale: scale must be > 0 and finite");
  return guarded("nav_mesh_set_area_cost_scale", [&] { return fromStatus(mesh->mesh->setAreaCostScale(area, scale)); });
}

}  // extern "C"
