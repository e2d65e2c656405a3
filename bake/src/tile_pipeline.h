#pragma once
/// @file tile_pipeline.h
/// Internal to nav::bake: the per-tile stage sequence (the only place it is written down):
/// rasterize (voxelize .. regions, see raster_pipeline.h) -> contours -> polygons -> detail ->
/// assemble. Compression and the tile grid live in tiled_bake.cpp.
///
/// Threading: bakeTile() may run on many threads at once against one RasterLevel; each call owns
/// its heightfield and frees it before returning.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "compact_heightfield.h"
#include "nav/format/bake_config.h"
#include "nav/format/result.h"
#include "nav/format/tile.h"
#include "raster_pipeline.h"

namespace nav::bake {

/// Wall-clock time of every stage of one tile, milliseconds.
struct TileTimings {
  RasterTimings raster;      ///< voxelize .. regions
  double contoursMs = 0;     ///< contour tracing and simplification
  double polygonsMs = 0;     ///< triangulation, merging, neighbour links, portals
  double detailMs = 0;       ///< detail mesh
  double assembleMs = 0;     ///< TileData and BV tree
};

/// One baked tile: the cooked data (possibly without polygons) and what the stages gave up on.
struct BakedTile {
  TileData tile;                      ///< cooked tile
  std::vector<std::string> warnings;  ///< one line per problem, without the tile prefix
  TileTimings timings;                ///< per-stage times
};

/// Runs every stage for the tile at `rect`, whose triangles (level.trianglesInTile(rect)) the
/// caller has gathered.
Result<BakedTile> bakeTile(const RasterLevel& level, const TileCellRect& rect, std::span<const uint32_t> tileTriangles,
                           const BakeConfig& config);

/// Runs the mesh half (contours .. assemble) on an already rasterized tile heightfield.
BakedTile bakeTileMesh(const CompactHeightfield& chf, const TileCellRect& rect, const BakeConfig& config);

}  // namespace nav::bake
