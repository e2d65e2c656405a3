#pragma once
/// @file islands.h
/// Internal: the islands of a snapshot, the connected components of its polygons over every
/// link (internal neighbours and cross-tile links), whatever a filter says. No path joins two
/// polygons of different islands, for any filter, so a search between them can only give a
/// partial path; findPath then finds that path's end by scanning the start's island instead of
/// searching all of it (find_path.cpp).
///
/// Threading: built once by the writer that finishes a snapshot; immutable afterwards and read
/// by any number of threads.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "nav/runtime/nav_mesh.h"

namespace nav::runtime::detail {

/// The islands of one snapshot. Island ids run 0 .. islandCount() - 1 in the dense order of
/// their first polygon.
struct IslandTable {
  std::vector<uint32_t> islandOf;   ///< by dense polygon index (Snapshot::denseIndexOf)
  std::vector<uint32_t> firstByIsland;  ///< island count + 1 offsets into members
  std::vector<PolyRef> members;     ///< every polygon, grouped by island, in dense order within one
  std::vector<Aabb> memberBoxes;    ///< the surface box (MeshTile::surfaceBoxes) of each of members
  std::vector<uint64_t> areaMask;   ///< per island: bit a set when a polygon has area a (< kAreaCount)
  std::vector<uint16_t> flagsAll;   ///< per island: the flag bits every one of its polygons has
  std::vector<uint16_t> flagsAny;   ///< per island: the flag bits some polygon of it has
  std::vector<uint8_t> oddArea;     ///< per island: 1 when a polygon's area id is >= kAreaCount

  /// Number of islands.
  uint32_t islandCount() const noexcept { return static_cast<uint32_t>(areaMask.size()); }
  /// The polygons of island `island`.
  std::span<const PolyRef> membersOf(uint32_t island) const noexcept {
    return std::span<const PolyRef>(members).subspan(firstByIsland[island],
                                                     firstByIsland[island + 1] - firstByIsland[island]);
  }
  /// The surface boxes of island `island`'s polygons, in membersOf order.
  std::span<const Aabb> memberBoxesOf(uint32_t island) const noexcept {
    return std::span<const Aabb>(memberBoxes).subspan(firstByIsland[island],
                                                      firstByIsland[island + 1] - firstByIsland[island]);
  }
  /// True when a filter with these terms accepts every polygon of `island` (then every polygon
  /// of the island is reachable from any other). `usableAreas`: bit a set when the filter may
  /// use area a. Conservative: false may also mean "not known".
  bool acceptsAll(uint32_t island, uint64_t usableAreas, uint16_t includeFlags, uint16_t excludeFlags) const noexcept {
    return oddArea[island] == 0 && (areaMask[island] & ~usableAreas) == 0 && (flagsAll[island] & includeFlags) != 0 &&
           (flagsAny[island] & excludeFlags) == 0;
  }
};

/// Labels the islands of `snapshot`, whose slots and link tables are final. O(polygons + links).
std::shared_ptr<const IslandTable> buildIslands(const Snapshot& snapshot);

}  // namespace nav::runtime::detail
