#pragma once
/// @file mesh_support.h
/// Helpers of the mesh-half tests ([bake][mesh]): compact heightfields made directly from a
/// walkable-cell predicate and a height function (regions by flood fill, border strips tagged
/// kBorderRegionBit like the raster half does), generated input meshes, and geometry probes on
/// cooked tiles.

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "compact_heightfield.h"
#include "nav/bake/input_mesh.h"
#include "nav/format/bake_config.h"
#include "nav/format/tile.h"
#include "raster_pipeline.h"

namespace nav::test {

/// A tile of a level given by functions over the global cell grid (origin at world 0, 0, 0).
struct FieldSpec {
  int32_t tileSizeCells = 32;  ///< tile width/depth without border, cells
  int32_t borderCells = 4;     ///< border on each side, cells
  float cellSizeM = 0.25f;     ///< XZ cell size, metres
  float cellHeightM = 0.1f;    ///< vertical cell size, metres
  int32_t climbCells = 4;      ///< neighbours link when their floors differ by at most this
  int32_t tileX = 0;           ///< tile column
  int32_t tileZ = 0;           ///< tile row
  /// Whether global cell (gx, gz) holds a walkable floor.
  std::function<bool(int32_t gx, int32_t gz)> walkable = [](int32_t, int32_t) { return true; };
  /// Area id of walkable global cell (gx, gz); empty = kAreaGround everywhere.
  std::function<uint8_t(int32_t gx, int32_t gz)> area;
  /// Interior region of walkable global cell (gx, gz) (> 0); empty = connected components of
  /// linked cells with the same area.
  std::function<uint16_t(int32_t gx, int32_t gz)> region;
  /// Floor height at world (x, z), metres.
  std::function<double(double x, double z)> heightM = [](double, double) { return 0.0; };
};

/// A BakeConfig whose cell sizes and tile size match `spec`.
BakeConfig configFor(const FieldSpec& spec);
/// The compact heightfield of spec's tile (one span per walkable cell, border included).
bake::CompactHeightfield makeHeightfield(const FieldSpec& spec);
/// The TileCellRect matching spec's tile.
bake::TileCellRect rectOf(const FieldSpec& spec);

/// A flat square floor [0, sizeM]^2 at y = 0 made of `quads` x `quads` quads, every triangle with
/// its own three vertices, plus a thin pillar at the far corner that lifts bounds.max.y.
bake::InputMesh makeFloorMesh(float sizeM, int32_t quads);

/// XZ area of polygon `p` of `tile`, m^2 (positive for counter-clockwise seen from above).
double polygonAreaCcw(const TileData& tile, const Poly& p);
/// True when point (x, z) lies inside (or on) polygon `p`.
bool polygonContains(const TileData& tile, const Poly& p, double x, double z);
/// Height of the detail mesh of polygon `polyIndex` at (x, z), if a detail triangle covers it.
std::optional<double> detailHeight(const TileData& tile, size_t polyIndex, double x, double z);

}  // namespace nav::test
