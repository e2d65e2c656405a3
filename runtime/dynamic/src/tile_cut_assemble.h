#pragma once
/// @file tile_cut_assemble.h
/// Internal to nav::dynamic: the cut's working mesh turned into a TileData.
///
/// Threading: pure functions.

#include <cstdint>
#include <vector>

#include "cut_mesh.h"
#include "nav/format/result.h"
#include "nav/format/tile.h"

namespace nav::dynamic::detail {

/// The tile of `mesh` with neighbour codes `codes`: only the vertices some polygon uses (in
/// table order, so untouched polygons keep their vertices' order), area and flags of each
/// polygon's source, detail meshes, bounds (the input's, grown to the output) and a BV tree.
/// A Limit error when the vertices or polygons exceed what a tile may hold.
Result<TileData> assembleCutTile(const CutMesh& mesh, const std::vector<std::vector<uint16_t>>& codes,
                                 const TileData& original);

}  // namespace nav::dynamic::detail
