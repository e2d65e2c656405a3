#pragma once
/// @file compact_heightfield.h
/// Internal to nav::bake. The compact heightfield: for each cell of a tile (plus border), the
/// walkable floor spans with their clearance, neighbour links, area ids, distance field and
/// region ids. The raster stages (voxelize .. watershed) fill it; the mesh stages (contours ..
/// detail mesh) read it. Layout follows Recast's rcCompactHeightfield, with spelled-out names.
///
/// Threading: plain data, one per tile in flight; never shared between threads while written.

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "nav/format/geometry.h"

namespace nav::bake {

/// Direction index 0..3: -x, +z, +x, -z (Recast's order).
inline constexpr std::array<int, 4> kDirOffsetX = {-1, 0, 1, 0};
/// Direction index 0..3: -x, +z, +x, -z (Recast's order).
inline constexpr std::array<int, 4> kDirOffsetZ = {0, 1, 0, -1};
/// Value of CompactSpan::neighbourLayer for "no walkable neighbour in that direction".
inline constexpr uint8_t kNoNeighbour = 0xff;
/// Region id 0: the span belongs to no region.
inline constexpr uint16_t kNoRegion = 0;
/// Bit set in a region id for regions in the tile border (dropped when building contours).
inline constexpr uint16_t kBorderRegionBit = 0x8000;

/// A rectangle of cells, bounds inclusive; empty while max < min.
struct CellBox {
  int32_t minX = 0, minZ = 0, maxX = -1, maxZ = -1;  ///< cells

  /// True when the box holds no cell.
  bool empty() const { return maxX < minX || maxZ < minZ; }
  /// Grows the box to hold cells [x0, x1] x [z0, z1] (nothing when that range is empty).
  void add(int32_t x0, int32_t z0, int32_t x1, int32_t z1) {
    if (x1 < x0 || z1 < z0) return;
    if (empty()) {
      *this = CellBox{x0, z0, x1, z1};
      return;
    }
    minX = std::min(minX, x0);
    minZ = std::min(minZ, z0);
    maxX = std::max(maxX, x1);
    maxZ = std::max(maxZ, z1);
  }
};

/// The spans of one cell: spans[firstSpan .. firstSpan + spanCount).
struct CompactCell {
  uint32_t firstSpan = 0;  ///< index of the cell's lowest span
  uint32_t spanCount = 0;  ///< number of spans in the column
};

/// One walkable floor surface in a column.
struct CompactSpan {
  int32_t floorY = 0;      ///< floor height, in cell heights above CompactHeightfield::origin.y
  int32_t clearance = 0;   ///< free space above the floor, in cell heights (capped at 0xffff)
  std::array<uint8_t, 4> neighbourLayer = {kNoNeighbour, kNoNeighbour, kNoNeighbour, kNoNeighbour};
  ///< per direction: index within the neighbour cell's spans, or kNoNeighbour
};

/// A tile's compact heightfield. Cell (cx, cz) covers world x in
/// [origin.x + cx*cellSizeM, origin.x + (cx+1)*cellSizeM), likewise z.
struct CompactHeightfield {
  int32_t width = 0;        ///< cells along x, border included
  int32_t depth = 0;        ///< cells along z, border included
  int32_t borderCells = 0;  ///< border width on each side, cells
  float cellSizeM = 0;      ///< XZ cell size, metres
  float cellHeightM = 0;    ///< vertical cell size, metres
  Vec3 origin;              ///< world position of cell (0, 0)'s min corner; y is the base height
  int32_t walkableHeightCells = 0;  ///< agent height, cell heights (rounded up)
  int32_t walkableClimbCells = 0;   ///< agent climb, cell heights (rounded down)
  int32_t walkableRadiusCells = 0;  ///< agent radius, cells (rounded up)
  std::vector<CompactCell> cells;   ///< width * depth, index cx + cz * width
  std::vector<CompactSpan> spans;   ///< all spans
  std::vector<uint8_t> areas;       ///< per span: area id (kAreaNull = not walkable)
  std::vector<uint16_t> distances;  ///< per span: distance to the nearest boundary (filled by the distance stage)
  std::vector<uint16_t> regions;    ///< per span: region id (filled by the watershed stage)
  /// per span and direction: index in spans of the linked neighbour span, or -1; the same links
  /// as neighbourLayer, resolved once by buildCompactHeightfield so the raster stages after it
  /// skip the cell lookup (empty in fields that tests build by hand for the mesh stages)
  std::vector<std::array<int32_t, 4>> linkedSpans;
  uint16_t maxDistance = 0;         ///< largest value in distances
  uint16_t regionCount = 0;         ///< region ids used are 1 .. regionCount (plus border bit)
  /// A box outside which every cell is empty (buildCompactHeightfield takes the solid field's);
  /// unset (fields built by hand): any cell may hold spans.
  std::optional<CellBox> occupied;

  /// The cells that may hold spans: `occupied`, or the whole field when it is unset.
  CellBox cellsToVisit() const { return occupied ? *occupied : CellBox{0, 0, width - 1, depth - 1}; }

  /// Index of cell (cx, cz).
  int32_t cellIndex(int32_t cx, int32_t cz) const { return cx + cz * width; }
  /// Index of the neighbour of span `spanIndex` (in cell cx, cz) in direction `dir`, or -1
  /// (read from linkedSpans when buildCompactHeightfield filled it).
  int64_t neighbourSpan(int32_t cx, int32_t cz, uint32_t spanIndex, int dir) const {
    if (!linkedSpans.empty()) return linkedSpans[spanIndex][dir];
    const uint8_t layer = spans[spanIndex].neighbourLayer[dir];
    if (layer == kNoNeighbour) return -1;
    const CompactCell& cell = cells[cellIndex(cx + kDirOffsetX[dir], cz + kDirOffsetZ[dir])];
    return static_cast<int64_t>(cell.firstSpan) + layer;
  }
};

}  // namespace nav::bake
