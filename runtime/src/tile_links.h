#pragma once
/// @file tile_links.h
/// Internal: building a resident tile and matching its portal edges against its neighbours.

#include <memory>

#include "nav/runtime/nav_mesh.h"
#include "snapshot_data.h"

namespace nav::runtime {

/// A MeshTile for `tile`, with its portal edges listed by side.
std::shared_ptr<const detail::MeshTile> makeMeshTile(TileData tile, uint64_t contentHash);

/// The cross-tile link table of the tile in `slot` of `snapshot`, whose slot table (tile pointers
/// and salts) and index already hold the new tile set.
std::shared_ptr<const detail::TileLinks> buildTileLinks(const Snapshot& snapshot, uint32_t slot);

}  // namespace nav::runtime
