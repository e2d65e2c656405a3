#pragma once
/// @file doors.h
/// Doors in a .nav: a door is a named area whose name starts with "door:" (kDoorAreaPrefix);
/// the rest of the name is the door's name (a level node "door_main" becomes the area
/// "door:door_main"). Its polygons carry that area id, so a door is its own set of polygons and
/// its id is the area id. docs/format.md and docs/dynamic.md describe the convention.
///
/// Threading: constexpr functions and plain data.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "nav/format/container.h"

namespace nav {

/// The prefix that marks an area name as a door.
inline constexpr std::string_view kDoorAreaPrefix = "door:";
/// Longest door name, bytes (an area name holds 31 bytes, the prefix takes 5).
inline constexpr size_t kMaxDoorNameBytes = 31 - kDoorAreaPrefix.size();

/// True when the area name `areaName` names a door.
constexpr bool isDoorAreaName(std::string_view areaName) noexcept {
  return areaName.size() > kDoorAreaPrefix.size() && areaName.substr(0, kDoorAreaPrefix.size()) == kDoorAreaPrefix;
}
/// The door's name of a door area name (empty when `areaName` is not a door's).
constexpr std::string_view doorNameOf(std::string_view areaName) noexcept {
  return isDoorAreaName(areaName) ? areaName.substr(kDoorAreaPrefix.size()) : std::string_view{};
}
/// The area name that stores door `doorName`.
inline std::string doorAreaName(std::string_view doorName) {
  return std::string(kDoorAreaPrefix) + std::string(doorName);
}

/// One door of a header: its area id and name.
struct DoorName {
  uint8_t areaId = 0;  ///< the area id its polygons carry
  std::string name;    ///< the door's name, without the prefix
};
/// The doors of `areas` (the header's area table), in table order.
inline std::vector<DoorName> doorsOf(const std::vector<AreaName>& areas) {
  std::vector<DoorName> doors;
  for (const AreaName& area : areas) {
    if (isDoorAreaName(area.name)) doors.push_back({area.id, std::string(doorNameOf(area.name))});
  }
  return doors;
}

}  // namespace nav
