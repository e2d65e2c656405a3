#pragma once
/// @file area_state.h
/// AreaState: what the game changed about areas at runtime, without a rebake: doors it closed,
/// areas it switched off, area costs it scaled. Every Snapshot carries one (NavMesh::setDoorOpen,
/// setAreaEnabled, setAreaCostScale publish a new snapshot that shares every tile); every query
/// applies the state of the snapshot it reads to the caller's filter (apply()). docs/dynamic.md.
///
/// Threading: plain data; a const AreaState may be read by any number of threads.

#include <array>
#include <cmath>
#include <cstdint>

#include "nav/runtime/query_filter.h"

namespace nav::runtime {

/// Runtime changes to areas, by area id (door ids are area ids: nav/format/doors.h).
struct AreaState {
  uint64_t closedDoorMask = 0;    ///< bit a: door a is closed
  uint64_t disabledAreaMask = 0;  ///< bit a: area a is switched off for every query
  /// Multiplier of every filter's cost of area a (> 0, finite; 1 = unchanged).
  std::array<float, kAreaCount> costScale = QueryFilter::defaultAreaCosts();

  /// True when it changes nothing (queries then use the caller's filter as it is).
  bool neutral() const noexcept {
    if (closedDoorMask != 0 || disabledAreaMask != 0) return false;
    for (const float scale : costScale) {
      if (scale != 1.0f) return false;
    }
    return true;
  }
  /// `filter` under this state: disabled areas excluded, costs scaled, closed doors excluded (or,
  /// when filter.closedDoorCostM is finite, usable at that entry cost).
  QueryFilter apply(const QueryFilter& filter) const noexcept {
    QueryFilter out = filter;
    out.excludeAreaMask |= disabledAreaMask;
    for (int area = 0; area < kAreaCount; ++area) out.areaCost[area] *= costScale[area];
    if (std::isfinite(filter.closedDoorCostM)) {
      out.entryCostAreaMask = closedDoorMask & ~disabledAreaMask;
      out.entryCostM = filter.closedDoorCostM;
    } else {
      out.excludeAreaMask |= closedDoorMask;
    }
    return out;
  }
  friend bool operator==(const AreaState&, const AreaState&) = default;
};

}  // namespace nav::runtime
