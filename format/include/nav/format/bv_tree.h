#pragma once
/// @file bv_tree.h
/// The BV tree of a tile's polygons (TileData::bvTree), built by the baker and by the runtime's
/// tile cutter alike: a classic top-down bounding volume hierarchy, median split along the
/// longest axis of each node's box, stored depth first like Detour's.
///
/// Threading: a pure function; safe from any thread.

#include <span>
#include <vector>

#include "nav/format/tile.h"

namespace nav {

/// The BV tree over `boxes` (one per polygon): median split on the longest axis, depth-first
/// layout, internal nodes store -(subtree size including themselves). Deterministic.
std::vector<BvNode> buildBvTree(std::span<const Aabb> boxes);

/// Grows tile.bounds to every polygon's box (its vertices and detail vertices) and every vertex,
/// and sets tile.bvTree to the tree over those boxes: the last step of assembling a tile.
void growBoundsAndBuildBvTree(TileData& tile);

}  // namespace nav
