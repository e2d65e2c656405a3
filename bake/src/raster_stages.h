#pragma once
/// @file raster_stages.h
/// Internal to nav::bake: the solid heightfield and the raster stage functions that RasterLevel
/// runs in order (voxelize -> span filters -> compact -> erode -> mark doors -> distance field ->
/// watershed).
/// Each stage lives in its own .cpp file.
///
/// Threading: every function here works only on the data passed in; concurrent calls on
/// different heightfields are safe.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "compact_heightfield.h"
#include "nav/bake/input_mesh.h"
#include "nav/format/bake_config.h"
#include "nav/format/geometry.h"

namespace nav::bake {

/// A solid interval of one column, in cell heights above the heightfield's base y:
/// solid from minY (inclusive, bottom) to maxY (the top surface). Trivial (no member
/// defaults), so that the span arrays a tile fills are not constructed element by element
/// first; value-initialised (SolidSpan{}) it is {0, 0, kAreaNull}.
struct SolidSpan {
  int32_t minY;  ///< bottom of the solid, cell heights
  int32_t maxY;  ///< top surface of the solid, cell heights (> minY)
  uint8_t area;  ///< area id of the top surface (kAreaNull = 0 = not walkable)
};

/// Sorted, non-overlapping solid spans per cell of a tile (plus border), lowest first.
struct SolidHeightfield {
  int32_t width = 0;        ///< cells along x, border included
  int32_t depth = 0;        ///< cells along z, border included
  int32_t borderCells = 0;  ///< border width on each side, cells
  float cellSizeM = 0;      ///< XZ cell size, metres
  float cellHeightM = 0;    ///< vertical cell size, metres
  Vec3 origin;              ///< world position of cell (0, 0)'s min corner; y is the base height
  std::vector<uint32_t> columnStart;  ///< width*depth+1 offsets into spans, index cx + cz*width
  std::vector<SolidSpan> spans;       ///< every column's spans, lowest first within a column
  /// A box outside which every column is empty (voxelizeTile sets it to the columns its rays
  /// and wall pieces reach; the stages after it visit only those). Unset: any column may hold
  /// spans.
  std::optional<CellBox> occupied;

  /// The columns that may hold spans: `occupied`, or the whole field when it is unset.
  CellBox columnsToVisit() const { return occupied ? *occupied : CellBox{0, 0, width - 1, depth - 1}; }

  /// The spans of cell (cx, cz).
  std::span<const SolidSpan> column(int32_t cx, int32_t cz) const {
    const size_t c = static_cast<size_t>(cx + cz * width);
    return {spans.data() + columnStart[c], spans.data() + columnStart[c + 1]};
  }
  /// The spans of cell (cx, cz), writable (areas only: the filters never move spans).
  std::span<SolidSpan> column(int32_t cx, int32_t cz) {
    const size_t c = static_cast<size_t>(cx + cz * width);
    return {spans.data() + columnStart[c], spans.data() + columnStart[c + 1]};
  }
};

/// Per-triangle facts the voxelizer needs, precomputed once per level. The members have no
/// defaults, so that the level's table of them is not written twice: value-initialise
/// (TriangleInfo{}, or a std::vector's new elements) for all zero and false.
struct TriangleInfo {
  float normalY;      ///< y of the unit geometric normal (ccw = outward)
  bool walkable;      ///< up-facing and no steeper than maxSlopeDeg
  bool steep;         ///< not walkable and not a flat ceiling (walls, cliffs, steep overhangs): rasterized conservatively
  /// Not steep, and its XZ box holds a ray sample point (boxHoldsRaySample): only these go
  /// into the Embree scene and mark the cells that cast rays. A triangle between the sample
  /// points cannot be hit by any ray.
  bool rayReachable;
};

/// A triangle's box in the XZ plane, world metres. No member defaults, as TriangleInfo.
struct XZBox {
  float minX, maxX, minZ, maxZ;  ///< the lowest and highest x and z of its vertices
};

/// True when a ray sample point of the cell lattice may lie in the XZ box [minX, maxX] x
/// [minZ, maxZ] (metres from the lattice origin, the level's bounds.min; cells of cellSizeM).
/// A cell's samples are its centre and its four floor-edge sub-samples (voxelize.cpp); the box
/// is widened by the rays' rounding slack, so a false answer means no ray can hit a triangle
/// inside the box.
bool boxHoldsRaySample(float minX, float maxX, float minZ, float maxZ, float cellSizeM);

/// Agent limits converted to cells, as Recast rounds them.
struct AgentCells {
  int32_t heightCells = 0;  ///< agent height, cell heights, rounded up
  int32_t climbCells = 0;   ///< agent climb, cell heights, rounded down
  int32_t radiusCells = 0;  ///< agent radius, cells, rounded up
};

/// Converts the agent parameters of `config` to cells.
AgentCells agentCells(const BakeConfig& config);

/// One surface crossing of a vertical ray, sorted by (distanceM, triangle).
struct ColumnHit {
  float distanceM = 0;    ///< distance below the ray origin, metres
  uint32_t triangle = 0;  ///< input triangle index
};

/// Adds solid spans for the hits of one downward ray (sorted by distance) to `out`, the
/// lowest first (overlapping spans are left to the column merge).
/// `originY` is the ray origin's height above the heightfield base, metres.
void spansFromColumnHits(std::span<const ColumnHit> hits, float originY, const InputMesh& mesh,
                         std::span<const TriangleInfo> triangles, float cellHeightM,
                         std::vector<SolidSpan>& out);

/// A solid span produced by conservatively rasterizing a steep triangle into one column.
struct ColumnSpan {
  uint32_t column = 0;  ///< cell index cx + cz*width
  SolidSpan span;       ///< the triangle's y-range over the column, area kAreaNull
};

/// True when a non-walkable span `piece` changes nothing in mergeColumnSpans on any column that
/// also holds `kept`: the two are equal, or `kept` starts lower and ends no lower. Such a piece
/// sorts after `kept` and meets a merged span already reaching its top, where a non-walkable
/// area never wins.
inline bool pieceIsRedundant(const SolidSpan& kept, const SolidSpan& piece) {
  return (kept.minY == piece.minY && kept.maxY == piece.maxY) || (kept.minY < piece.minY && kept.maxY >= piece.maxY);
}

/// Clips each steep triangle of `triangleIds` to every cell column it overlaps (Recast's
/// rasterizeTri idea) and appends one non-walkable span per overlapped column to `out`, except
/// that a piece redundant next to its column's previous piece (pieceIsRedundant) is dropped, and
/// a previous piece that a new one makes redundant is replaced by it: the merged columns are the
/// same as with every piece. Returns the box of the columns that got a piece.
CellBox rasterizeSteepTriangles(const InputMesh& mesh, std::span<const uint32_t> triangleIds,
                                std::span<const TriangleInfo> triangles, const SolidHeightfield& field,
                                std::vector<ColumnSpan>& out);

/// Sorts `spans` by minY and merges overlapping or touching ones in place. When two merged
/// tops are within `mergeClimbCells`, the top area is the larger id; else the higher top's.
void mergeColumnSpans(std::vector<SolidSpan>& spans, int32_t mergeClimbCells);
/// The same on a column held in place: the merged spans end up first in `spans`; returns how
/// many there are.
size_t mergeColumnSpans(std::span<SolidSpan> spans, int32_t mergeClimbCells);

/// Low-hanging obstacles: a non-walkable span whose top is at most climbCells above a walkable
/// span directly below it becomes walkable (curbs, stair edges).
void filterLowHangingObstacles(SolidHeightfield& field, int32_t climbCells);
/// Ledges: a walkable span next to a drop deeper than climbCells, or whose reachable
/// neighbours differ by more than climbCells among themselves (steep slope), becomes unwalkable.
void filterLedgeSpans(SolidHeightfield& field, int32_t heightCells, int32_t climbCells);
/// Low height: a walkable span with less than heightCells free above it becomes unwalkable.
void filterLowHeightSpans(SolidHeightfield& field, int32_t heightCells);

/// Builds the compact heightfield (walkable spans, clearance, neighbour links) of `field`.
/// Two spans are linked when their floors differ by at most climbCells and the shared free
/// space is at least heightCells.
void buildCompactHeightfield(const SolidHeightfield& field, const AgentCells& agent,
                             CompactHeightfield& out);

/// Removes walkable spans closer than radiusCells to a non-walkable boundary (Recast's
/// distance-based erosion with a 2/3 chamfer metric).
void erodeWalkableArea(CompactHeightfield& field, int32_t radiusCells);

/// Gives the door's area id to every walkable span of `field` whose cell centre lies inside the
/// XZ hull of door volume doors[d] (d in `doorIds`) and whose floor lies in [minY - climbM, maxY]
/// (mark_doors.cpp). Runs after erosion, so a door keeps the eroded outline of the walkable area.
void markDoorVolumes(CompactHeightfield& field, std::span<const DoorVolume> doors, std::span<const uint32_t> doorIds,
                     float climbM);

/// Two-pass chamfer distance transform over the compact spans (2 per straight step, 3 per
/// diagonal, Recast's metric). `distances` holds 0 on boundary spans and a large value
/// elsewhere on entry; on return each span holds its distance to the nearest boundary.
void chamferDistances(const CompactHeightfield& field, std::vector<uint16_t>& distances);

/// Fills field.distances (distance to the nearest boundary, in half-cells: 2 per straight
/// step) and field.maxDistance; a boundary is a missing link or a link to another area.
void buildDistanceField(CompactHeightfield& field);

/// Partitions the walkable spans into watershed regions (field.regions, field.regionCount):
/// tile-border spans get their own regions tagged kBorderRegionBit; regions smaller than
/// minRegionAreaCells not touching the border are removed; those smaller than
/// mergeRegionAreaCells are merged into a neighbour. Regions never join different areas.
void buildWatershedRegions(CompactHeightfield& field, int32_t minRegionAreaCells,
                           int32_t mergeRegionAreaCells);

}  // namespace nav::bake
