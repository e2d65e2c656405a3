#pragma once
/// @file islands.h
/// Internal: the islands of a snapshot, the connected components of its polygons over every
/// link (internal neighbours and cross-tile links), whatever a filter says. No path joins two
/// polygons of different islands, for any filter, so a search between them can only give a
/// partial path; findPath then finds that path's end by scanning the start's island instead of
/// searching all of it (find_path.cpp).
///
/// An island is a set of tile parts (detail::TileParts: the components within one tile, worked
/// out once when the tile is cooked) joined by cross-tile links, so relabelling after a swap
/// costs O(tiles + parts + portal edges), not O(polygons).
///
/// Threading: built once by the writer that finishes a snapshot; immutable afterwards and read
/// by any number of threads.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "nav/runtime/nav_mesh.h"
#include "snapshot_data.h"

namespace nav::runtime::detail {

/// A tile part of the snapshot: tile slot and part index within the tile.
struct PartAt {
  uint32_t slot = 0;  ///< the tile's slot
  uint32_t part = 0;  ///< index into its MeshTile::parts
};

/// The islands of one snapshot. Island ids run 0 .. islandCount() - 1 in the order of their first
/// part (by slot, then part index).
struct IslandTable {
  std::vector<uint32_t> firstPartBySlot;  ///< per slot: the snapshot-wide index of its part 0
  std::vector<uint32_t> islandOfPart;     ///< per snapshot-wide part index
  std::vector<uint32_t> firstByIsland;    ///< island count + 1 offsets into parts
  std::vector<PartAt> parts;              ///< every part, grouped by island, by slot within one
  std::vector<Aabb> partBoxes;            ///< the box of each of parts (TileParts::partBoxes)
  std::vector<PolySetSummary> summary;    ///< per island

  /// Number of islands.
  uint32_t islandCount() const noexcept { return static_cast<uint32_t>(summary.size()); }
  /// The island of polygon `ref` (valid in the snapshot the table belongs to).
  uint32_t islandOf(const Snapshot& snapshot, PolyRef ref) const noexcept {
    const uint32_t slot = slotOf(ref);
    return islandOfPart[firstPartBySlot[slot] +
                        detail::dataOf(snapshot).slots()[slot].tile->parts.partOf[polyIndexOf(ref)]];
  }
  /// The parts of island `island`.
  std::span<const PartAt> partsOf(uint32_t island) const noexcept {
    return std::span<const PartAt>(parts).subspan(firstByIsland[island], firstByIsland[island + 1] - firstByIsland[island]);
  }
  /// The boxes of island `island`'s parts, in partsOf order.
  std::span<const Aabb> partBoxesOf(uint32_t island) const noexcept {
    return std::span<const Aabb>(partBoxes).subspan(firstByIsland[island], firstByIsland[island + 1] - firstByIsland[island]);
  }
  /// True when a filter with these terms accepts every polygon of `island` (then every polygon
  /// of the island is reachable from any other). `usableAreas`: bit a set when the filter may
  /// use area a. Conservative: false may also mean "not known".
  bool acceptsAll(uint32_t island, uint64_t usableAreas, uint16_t includeFlags, uint16_t excludeFlags) const noexcept {
    const PolySetSummary& s = summary[island];
    return !s.oddArea && (s.areaMask & ~usableAreas) == 0 && (s.flagsAll & includeFlags) != 0 &&
           (s.flagsAny & excludeFlags) == 0;
  }
};

/// Calls fn(ref, surfaceBox) for every polygon of part `at` of `snapshot`.
template <class Fn>
void forEachPartPoly(const Snapshot& snapshot, PartAt at, Fn&& fn) {
  const SlotEntry& entry = detail::dataOf(snapshot).slots()[at.slot];
  const TileParts& parts = entry.tile->parts;
  for (uint32_t k = parts.firstByPart[at.part]; k < parts.firstByPart[at.part + 1]; ++k) {
    fn(encodePolyRef(entry.salt, at.slot, parts.polys[k]), parts.boxes[k]);
  }
}

/// Number of polygons of part `at` of `snapshot`.
inline uint32_t partSize(const Snapshot& snapshot, PartAt at) {
  const TileParts& parts = detail::dataOf(snapshot).slots()[at.slot].tile->parts;
  return parts.firstByPart[at.part + 1] - parts.firstByPart[at.part];
}

/// Calls fn(ref, surfaceBox) for every polygon of island `island` of `table` (the islands of
/// `snapshot`), part by part (the island's polygon order).
template <class Fn>
void forEachIslandPoly(const Snapshot& snapshot, const IslandTable& table, uint32_t island, Fn&& fn) {
  for (const PartAt at : table.partsOf(island)) forEachPartPoly(snapshot, at, fn);
}

/// The parts of a tile whose polyLinks, internalLinks and surfaceBoxes are filled in.
TileParts buildTileParts(const MeshTile& tile);

/// Labels the islands of `snapshot`, whose slots and link tables are final.
std::shared_ptr<const IslandTable> buildIslands(const Snapshot& snapshot);

}  // namespace nav::runtime::detail
