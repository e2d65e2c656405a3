#pragma once
/// @file tile_cut.h
/// Cutting obstacle footprints out of one tile's polygons, without a heightfield: the pure
/// geometry step under the ObstacleWorld (docs/dynamic.md).
///
/// Threading: pure functions of their arguments; safe from any thread.

#include <span>
#include <vector>

#include "nav/format/geometry.h"
#include "nav/format/result.h"
#include "nav/format/tile.h"

namespace nav::dynamic {

/// The part of the walkable surface one obstacle takes away: a convex outline on the XZ plane
/// (already grown by the agent radius) and the height range it blocks.
struct Footprint {
  std::vector<Vec3> outline;  ///< convex, counter-clockwise seen from above (y ignored), 3 .. 32 points
  float minYM = 0;            ///< surface points with y in [minYM, maxYM] under the outline are removed
  float maxYM = 0;            ///< see minYM
};

/// How cut polygons are built.
struct CutParams {
  int maxVertsPerPoly = 6;  ///< most vertices of an output polygon (3 .. 8; the bake's maxVertsPerPoly)
  float tileMinX = 0;       ///< the tile's XZ square on the grid (edges on it keep their portal codes)
  float tileMinZ = 0;       ///< see tileMinX
  float tileSizeM = 0;      ///< edge of the tile square, metres (0: no portal edges are produced)
};

/// `tile` with every footprint cut out of its polygons: the surface outside the footprints is
/// kept exactly (polygons no footprint touches are unchanged), the surface inside them is gone,
/// internal neighbours and portal codes are consistent, detail meshes and the BV tree are rebuilt
/// for the cut polygons. The result passes the format's validation. An empty `footprints` returns
/// the tile unchanged (byte for byte).
Result<TileData> cutTile(const TileData& tile, std::span<const Footprint> footprints, const CutParams& params);

}  // namespace nav::dynamic
