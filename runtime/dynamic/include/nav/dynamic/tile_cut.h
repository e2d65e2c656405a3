#pragma once
/// @file tile_cut.h
/// Cutting obstacle footprints out of one tile's polygons, without a heightfield: the pure
/// geometry step under the ObstacleWorld (docs/dynamic.md).
///
/// Threading: pure functions of their arguments; safe from any thread.

#include <span>
#include <vector>

#include "nav/format/container.h"
#include "nav/format/geometry.h"
#include "nav/format/result.h"
#include "nav/format/tile.h"

namespace nav::dynamic {

/// The part of the walkable surface one obstacle takes away: a convex outline on the XZ plane
/// (already grown by the agent radius) and the height range it blocks. cutTile also accepts an
/// outline given clockwise.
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
  float tileSizeM = 0;      ///< edge of the tile square, metres (0: no square check, see cutTile)
};

/// The CutParams of tile (x, z) of `grid`, with polygons of at most `maxVertsPerPoly` vertices
/// (pass the bake's BakeConfig::maxVertsPerPoly).
CutParams cutParamsFor(const TileGrid& grid, int32_t x, int32_t z, int maxVertsPerPoly);

/// `tile` with every footprint cut out of its polygons: the surface outside the footprints is
/// kept exactly (polygons no footprint touches keep their outline, area and flags; those next to
/// a cut one gain the vertices the cut puts on their shared edges), the surface inside them is gone,
/// internal neighbours and portal codes are consistent, detail meshes and the BV tree are rebuilt
/// for the cut polygons. The result passes the format's validation. An empty `footprints` returns
/// the tile unchanged (byte for byte). An output edge lying on a portal edge of its source
/// polygon keeps that portal code if it lies on that side of the params' tile square (with
/// tileSizeM 0, always). Errors: InvalidInput for a bad footprint, params or tile (the message
/// names it), Limit when the cut tile would exceed kMaxTileVerts or kMaxTilePolys.
/// docs/dynamic.md ("Cutting a tile") describes the method and its tolerances.
Result<TileData> cutTile(const TileData& tile, std::span<const Footprint> footprints, const CutParams& params);

}  // namespace nav::dynamic
