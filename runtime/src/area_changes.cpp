/// @file area_changes.cpp
/// NavMesh's runtime area changes: doors opened and closed, areas switched off, area costs
/// scaled. Each publishes a snapshot that shares every tile and link table with the previous one
/// and differs only in its AreaState (no relinking, no island labelling: refs stay valid).

#include <algorithm>
#include <cmath>
#include <new>
#include <string>

#include "nav/format/doors.h"
#include "nav/runtime/nav_mesh.h"
#include "snapshot_builder.h"

namespace nav::runtime {

namespace {

/// Bit mask of the area ids that are doors in `params`.
uint64_t doorMaskOf(const NavMeshParams& params) {
  uint64_t mask = 0;
  for (const DoorName& door : doorsOf(params.areas)) {
    if (door.areaId < kAreaCount) mask |= 1ull << door.areaId;
  }
  return mask;
}

}  // namespace

std::vector<DoorState> NavMesh::doors() const {
  const uint64_t closed = snapshot()->areaState().closedDoorMask;
  std::vector<DoorState> out;
  for (const DoorName& door : doorsOf(params_.areas)) {
    out.push_back({door.areaId, door.name, door.areaId >= kAreaCount || ((closed >> door.areaId) & 1u) == 0});
  }
  std::sort(out.begin(), out.end(), [](const DoorState& a, const DoorState& b) { return a.id < b.id; });
  return out;
}

uint8_t NavMesh::doorId(std::string_view name) const noexcept {
  for (const AreaName& area : params_.areas) {
    if (isDoorAreaName(area.name) && doorNameOf(area.name) == name) return area.id;
  }
  return 0;
}

Status NavMesh::setDoorOpen(std::string_view name, bool open) noexcept {
  const uint8_t id = doorId(name);
  if (id == 0) {
    try {
      return makeError(ErrorKind::InvalidInput, "setDoorOpen: no door named '" + std::string(name) + "'");
    } catch (const std::bad_alloc&) {
      return makeError(ErrorKind::InvalidInput, {});
    }
  }
  return setDoorOpen(id, open);
}

Status NavMesh::setDoorOpen(uint8_t doorId, bool open) noexcept {
  return changeAreaState([&](AreaState& state) -> Status {
    if (doorId >= kAreaCount || ((doorMaskOf(params_) >> doorId) & 1u) == 0)
      return makeError(ErrorKind::InvalidInput, "setDoorOpen: no door with id " + std::to_string(doorId));
    const uint64_t bit = 1ull << doorId;
    state.closedDoorMask = open ? state.closedDoorMask & ~bit : state.closedDoorMask | bit;
    return {};
  });
}

Status NavMesh::setAreaEnabled(uint8_t area, bool enabled) noexcept {
  return changeAreaState([&](AreaState& state) -> Status {
    if (area == 0 || area >= kAreaCount)
      return makeError(ErrorKind::InvalidInput, "setAreaEnabled: area " + std::to_string(area) + " is not 1 .. 63");
    const uint64_t bit = 1ull << area;
    state.disabledAreaMask = enabled ? state.disabledAreaMask & ~bit : state.disabledAreaMask | bit;
    return {};
  });
}

Status NavMesh::setAreaCostScale(uint8_t area, float scale) noexcept {
  return changeAreaState([&](AreaState& state) -> Status {
    if (area == 0 || area >= kAreaCount)
      return makeError(ErrorKind::InvalidInput, "setAreaCostScale: area " + std::to_string(area) + " is not 1 .. 63");
    state.costScale[area] = scale;
    return {};
  });
}

Status NavMesh::setAreaState(const AreaState& state) noexcept {
  return changeAreaState([&](AreaState& next) -> Status {
    next = state;
    return {};
  });
}

Status NavMesh::changeAreaState(const std::function<Status(AreaState&)>& change) noexcept {
  const uint64_t doors = doorMaskOf(params_);
  return edit([&](SnapshotBuilder& builder) -> Status {
    AreaState state = builder.areaState();
    if (Status s = change(state); !s.ok()) return s;
    if ((state.closedDoorMask & ~doors) != 0) {
      return makeError(ErrorKind::InvalidInput, "area state: closedDoorMask names areas that are no doors");
    }
    for (const float scale : state.costScale) {
      if (!(scale > 0) || !std::isfinite(scale)) {
        return makeError(ErrorKind::InvalidInput, "area state: an area cost scale is not > 0 and finite");
      }
    }
    builder.setAreaState(state);
    return {};
  });
}

}  // namespace nav::runtime
