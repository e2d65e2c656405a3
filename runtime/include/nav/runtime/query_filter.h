#pragma once
/// @file query_filter.h
/// QueryFilter: which polygons a query may use and what crossing them costs.
/// An agent whose filter excludes an area never routes through it; another agent's filter may.
///
/// Threading: plain data; a const filter may be shared by any number of threads.

#include <array>
#include <cstdint>
#include <limits>

#include "nav/format/tile.h"

namespace nav::runtime {

/// Polygon acceptance and per-area traversal cost.
struct QueryFilter {
  /// Cost multiplier per area id (distance x multiplier); every entry must be > 0 and finite.
  std::array<float, kAreaCount> areaCost = defaultAreaCosts();
  uint64_t includeAreaMask = ~0ull;  ///< bit a set: area a may be used
  uint64_t excludeAreaMask = 0;      ///< bit a set: area a is never used (wins over include)
  uint16_t includeFlags = 0xffff;    ///< a polygon needs at least one of these flag bits
  uint16_t excludeFlags = 0;         ///< a polygon with any of these flag bits is never used
  /// What entering a closed door (NavMesh::setDoorOpen) costs a path search, metres on top of
  /// the distance: infinity (the default) makes a closed door a wall; a finite value >= 0 lets a
  /// path plan through it at that cost (the crowd plans so, then walks to the door and waits).
  float closedDoorCostM = std::numeric_limits<float>::infinity();
  /// Areas whose polygons cost entryCostM extra to enter from another area. Set by the runtime
  /// when it applies a snapshot's AreaState (closed doors under a finite closedDoorCostM).
  uint64_t entryCostAreaMask = 0;
  float entryCostM = 0;  ///< see entryCostAreaMask, metres, >= 0

  /// Bit a set when area a may be used (included and not excluded).
  constexpr uint64_t usableAreaMask() const noexcept { return includeAreaMask & ~excludeAreaMask; }
  /// True when a polygon with this area and flags may be used.
  constexpr bool passes(uint8_t area, uint16_t flags) const noexcept {
    const uint64_t bit = area < kAreaCount ? (1ull << area) : 0;
    return (usableAreaMask() & bit) != 0 && (flags & includeFlags) != 0 && (flags & excludeFlags) == 0;
  }
  /// True when `poly` may be used.
  constexpr bool passes(const Poly& poly) const noexcept { return passes(poly.area, poly.flags); }
  /// Cost multiplier of `area` (1 for out-of-range ids).
  constexpr float costOf(uint8_t area) const noexcept { return area < kAreaCount ? areaCost[area] : 1.0f; }

  /// Excludes `area` (builder style: filter.excludeArea(3).setAreaCost(2, 5.0f)).
  constexpr QueryFilter& excludeArea(uint8_t area) noexcept {
    if (area < kAreaCount) excludeAreaMask |= 1ull << area;
    return *this;
  }
  /// Sets the cost multiplier of `area` (> 0).
  constexpr QueryFilter& setAreaCost(uint8_t area, float cost) noexcept {
    if (area < kAreaCount) areaCost[area] = cost;
    return *this;
  }
  /// Extra cost of entering a polygon of area `to` from one of area `from`, metres.
  constexpr float entryCostOf(uint8_t from, uint8_t to) const noexcept {
    return to != from && to < kAreaCount && ((entryCostAreaMask >> to) & 1u) != 0 ? entryCostM : 0.0f;
  }
  /// All area costs 1.
  static constexpr std::array<float, kAreaCount> defaultAreaCosts() noexcept {
    std::array<float, kAreaCount> costs{};
    for (float& c : costs) c = 1.0f;
    return costs;
  }
};

}  // namespace nav::runtime
