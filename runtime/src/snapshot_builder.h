#pragma once
/// @file snapshot_builder.h
/// Internal: the writer's side of a swap. Copies the previous snapshot's tables (sharing every
/// tile and link table), applies puts and removes, then rebuilds the link tables of exactly the
/// changed tiles and their 4 grid neighbours. The result is published by NavMesh in one store.

#include <memory>
#include <vector>

#include "mesh_tile.h"
#include "nav/runtime/nav_mesh.h"
#include "snapshot_data.h"

namespace nav::runtime {

/// Builds the next snapshot from the current one. Single-threaded (the NavMesh writer).
class SnapshotBuilder {
 public:
  /// Starts from a copy of `previous`'s tables; the result will carry `version`.
  SnapshotBuilder(const Snapshot& previous, uint64_t version);

  /// True when a tile is resident at `key` in the snapshot being built.
  bool has(const TileKey& key) const;
  /// Adds the tile, or replaces the resident tile at its key (the slot's salt changes).
  /// False when every slot is in use.
  bool put(std::shared_ptr<const detail::MeshTile> tile);
  /// Removes the tile at `key` (the slot's salt changes). False when none is resident.
  bool remove(const TileKey& key);
  /// Sets the area state (closed doors, switched-off areas, cost scales) of the next snapshot.
  void setAreaState(const AreaState& state) {
    next_->areaState_ = state;
    next_->areaStateNeutral_ = state.neutral();
  }
  /// The area state of the next snapshot (the previous one's until set).
  const AreaState& areaState() const { return next_->areaState_; }
  /// Relinks the changed tiles and their neighbours, labels the islands again (islands.h) and
  /// returns the finished snapshot.
  std::shared_ptr<const Snapshot> finish();

 private:
  uint32_t takeSlot();
  void bumpSalt(uint32_t slot);
  void relink();
  void refreshSlots(bool links);

  std::shared_ptr<detail::SnapshotData> next_;
  std::vector<TileKey> changed_;
};

}  // namespace nav::runtime
