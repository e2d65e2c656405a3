#pragma once
/// @file snapshot_data.h
/// Internal: SnapshotData, the tables behind every Snapshot (the public class holds none): the
/// slot table valid refs index, the sorted tile index, the tile and link-table owners and the
/// islands. NavMesh and SnapshotBuilder build it; the queries read it through dataOf(). Also the
/// hazard slot a NavQuery pins its snapshot in.
///
/// Threading: a published SnapshotData is immutable (any number of readers); only the
/// SnapshotBuilder that owns an unpublished one writes it.

#include <atomic>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "mesh_tile.h"
#include "nav/runtime/nav_mesh.h"

namespace nav::runtime::detail {

/// A slot of the snapshot's tile table (raw pointers into the owners kept by the Snapshot).
struct SlotEntry {
  const MeshTile* tile = nullptr;    ///< null: empty slot
  const TileLinks* links = nullptr;  ///< cross-tile links of this tile (never null when tile is set)
  uint32_t salt = 0;                 ///< current generation of the slot
  uint32_t polyBase = 0;             ///< sum of polygon counts of lower slots (dense poly index)
};
/// A NavQuery's hazard slot: the snapshot it is reading (null: none). Only its NavQuery stores to
/// `reading`; writers load it before freeing a retired snapshot, and free none a slot names.
struct ReaderSlot {
  std::atomic<const Snapshot*> reading{nullptr};  ///< the pinned snapshot
  bool inUse = false;                             ///< owned by a live NavQuery (NavMesh::readersMutex_)
};
/// Sorted (x, z, layer) -> slot index entry.
struct TileIndexEntry {
  TileKey key;        ///< grid coordinate
  uint32_t slot = 0;  ///< slot holding the tile
};
struct IslandTable;  // runtime/src/islands.h: connected components of the polygons

/// The tables of a Snapshot. The public Snapshot is its empty base, so that a game's headers
/// carry none of this; every Snapshot is a SnapshotData (see dataOf).
class SnapshotData final : public Snapshot {
 public:
  /// Dense index 0 .. polygonCount()-1 of a ref check() accepted (for per-polygon scratch
  /// arrays; no check of its own).
  uint32_t denseIndexOf(PolyRef ref) const noexcept { return slots_[slotOf(ref)].polyBase + polyIndexOf(ref); }
  /// The cross-tile links of the polygon of `ref` (empty when the ref is not valid here).
  std::span<const CrossLink> crossLinksOf(PolyRef ref) const noexcept;
  /// The slot table (valid refs index it).
  std::span<const SlotEntry> slots() const noexcept { return slots_; }
  /// The tile index, sorted by key.
  std::span<const TileIndexEntry> index() const noexcept { return index_; }
  /// Slots of every layer at (x, z) appended to `out`.
  void slotsAt(int32_t x, int32_t z, std::vector<uint32_t>& out) const;
  /// The islands (connected components) of the polygons across tiles; null in an empty mesh's
  /// first snapshot.
  const IslandTable* islands() const noexcept { return islands_.get(); }
  /// True when the area state changes nothing (queries use the caller's filter as it is).
  bool areaStateNeutral() const noexcept { return areaStateNeutral_; }

 private:
  friend class nav::runtime::Snapshot;
  friend class nav::runtime::NavMesh;
  friend class nav::runtime::SnapshotBuilder;
  uint64_t version_ = 0;
  NavMeshParams params_;
  AreaState areaState_;
  bool areaStateNeutral_ = true;  // areaState_.neutral(), worked out when it is set
  uint32_t totalPolys_ = 0;
  std::vector<SlotEntry> slots_;
  std::vector<std::shared_ptr<const MeshTile>> tileOwners_;   // by slot
  std::vector<std::shared_ptr<const TileLinks>> linkOwners_;  // by slot
  std::vector<TileIndexEntry> index_;                         // sorted by key
  std::vector<uint32_t> freeSlots_;                           // empty slots whose salt was bumped, reused LIFO
  std::shared_ptr<const IslandTable> islands_;                // rebuilt by every SnapshotBuilder::finish
};

/// The tables of `snapshot` (every Snapshot is a SnapshotData).
inline const SnapshotData& dataOf(const Snapshot& snapshot) noexcept {
  return static_cast<const SnapshotData&>(snapshot);
}

}  // namespace nav::runtime::detail
