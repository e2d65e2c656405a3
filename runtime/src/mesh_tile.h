#pragma once
/// @file mesh_tile.h
/// Internal: a resident tile (MeshTile) and what the runtime derives from it once, when the tile
/// is prepared: cross-tile link tables, compact internal-neighbour tables, the tile's parts and
/// the detail-triangle lookup. Immutable once built; shared between snapshots.

#include <cstdint>
#include <utility>
#include <vector>

#include "nav/format/geometry.h"
#include "nav/format/tile.h"
#include "nav/runtime/poly_ref.h"

namespace nav::runtime::detail {

/// One cross-tile link: the part [tMin, tMax] of a polygon's portal edge that opens onto `target`.
/// t runs along the source edge from verts[edge] (0) to verts[edge + 1] (1).
struct CrossLink {
  PolyRef target;     ///< polygon in the adjacent tile
  uint32_t edge = 0;  ///< edge index in the source polygon
  float tMin = 0;     ///< start of the shared part along the source edge, 0..1
  float tMax = 1;     ///< end of the shared part along the source edge, 0..1
};
/// The cross-tile links of one tile: polygon p's links are links[firstByPoly[p] .. firstByPoly[p+1]).
struct TileLinks {
  std::vector<uint32_t> firstByPoly;  ///< polygon count + 1 offsets into links
  std::vector<CrossLink> links;       ///< every link of the tile, grouped by polygon
};
/// One internal neighbour of a polygon: the A* inner loop's compact copy of a neighbour code
/// (walls and portal edges left out), with the shared edge's vertex indices.
struct InternalLink {
  uint16_t poly = 0;   ///< neighbour polygon index in the same tile
  uint16_t vertA = 0;  ///< the shared edge runs TileData::verts[vertA] -> verts[vertB] (its own direction)
  uint16_t vertB = 0;  ///< see vertA
  uint8_t edge = 0;    ///< edge index in the source polygon
};
/// Where one polygon's InternalLinks lie, and whether it has a portal edge.
struct PolyLinks {
  uint32_t first = 0;      ///< index of its first InternalLink (they follow in edge order)
  uint8_t count = 0;       ///< number of InternalLinks
  bool hasPortal = false;  ///< some edge is a portal edge (cross-tile links may leave it)
};
/// What a set of polygons holds, for deciding whether a filter accepts all of them.
struct PolySetSummary {
  uint64_t areaMask = 0;       ///< bit a set when a polygon has area a (< kAreaCount)
  uint16_t flagsAll = 0xffff;  ///< the flag bits every polygon has
  uint16_t flagsAny = 0;       ///< the flag bits some polygon has
  bool oddArea = false;        ///< some polygon's area id is >= kAreaCount
  /// Adds one polygon.
  void add(const Poly& poly) noexcept {
    if (poly.area < kAreaCount) areaMask |= 1ull << poly.area;
    else oddArea = true;
    flagsAll &= poly.flags;
    flagsAny |= poly.flags;
  }
  /// Adds every polygon of another set.
  void add(const PolySetSummary& other) noexcept {
    areaMask |= other.areaMask;
    flagsAll &= other.flagsAll;
    flagsAny |= other.flagsAny;
    oddArea = oddArea || other.oddArea;
  }
};
/// A tile's parts: the connected components of its polygons over its internal links alone.
/// A snapshot's islands join parts across tiles (runtime/src/islands.h), so a swap relabels
/// parts, not polygons.
struct TileParts {
  std::vector<uint16_t> partOf;         ///< per polygon: its part
  std::vector<uint32_t> firstByPart;    ///< part count + 1 offsets into polys and boxes
  std::vector<uint16_t> polys;          ///< polygon indices grouped by part (flood-fill order)
  std::vector<Aabb> boxes;              ///< the surface box of each of polys
  std::vector<Aabb> partBoxes;          ///< per part: the union of its polygons' surface boxes
  std::vector<PolySetSummary> summary;  ///< per part
  /// Number of parts.
  uint32_t count() const noexcept { return static_cast<uint32_t>(summary.size()); }
};
/// The XZ range a point must lie in for a detail triangle's inside test to accept it: the
/// triangle's own range widened by that test's tolerance (and rounding). A point outside it
/// lies outside the triangle, so a surface lookup skips the triangle without reading it.
struct DetailTriRange {
  float minX, maxX, minZ, maxZ;  ///< metres
};
/// A uniform XZ grid over one polygon's detail triangles: each cell lists, in triangle order, the
/// triangles whose DetailTriRange overlaps it, so a lookup reads one short list, not every range.
struct DetailTriGrid {
  float minX = 0, minZ = 0;              ///< the grid's corner (the union of its triangles' ranges), metres
  float cellsPerMX = 0, cellsPerMZ = 0;  ///< inverse cell size along x and z, 1/m
  uint16_t cellsX = 0, cellsZ = 0;       ///< cells along x and z; 0: no grid (a small sub-mesh)
  uint32_t firstCell = 0;                ///< its first cell in DetailLookup::cellStart
};
/// What a resident tile keeps to find the detail triangle under a point fast (see
/// geo::buildDetailLookup): every triangle's range, and a grid for each large sub-mesh.
struct DetailLookup {
  std::vector<DetailTriRange> ranges;  ///< per detail triangle, in TileData::detailTris order
  std::vector<DetailTriGrid> grids;    ///< per polygon
  std::vector<uint32_t> cellStart;     ///< every grid's cells in turn, then one end: offsets into cellTris
  std::vector<uint16_t> cellTris;      ///< per cell: triangle indices within the sub-mesh, ascending
};
/// A resident tile: immutable geometry plus what the runtime derives from it once.
struct MeshTile {
  TileData data;             ///< the cooked tile
  uint64_t contentHash = 0;  ///< content hash it was added with (0 = unknown)
  /// (polygon, edge) of every portal edge, by TileSide: what the neighbours link against.
  std::vector<std::pair<uint16_t, uint8_t>> portalEdges[4];
  /// Per polygon: +1 when its vertices run counter-clockwise in the (x, z) frame, else -1.
  std::vector<int8_t> winding;
  /// Per polygon: the box of its vertices and its detail vertices (the surface it can return a
  /// point on); the partial-path goal search bounds distances with it.
  std::vector<Aabb> surfaceBoxes;
  /// Per polygon: its range of internalLinks (neighbour iteration reads no wall edge).
  std::vector<PolyLinks> polyLinks;
  /// Every polygon's internal neighbours, grouped by polygon, in edge order.
  std::vector<InternalLink> internalLinks;
  /// Per vertex: 1 when every polygon edge at it is an internal link (no wall, no tile-border
  /// edge): polygons close round it, so no path turns there (the optimal search's corners).
  std::vector<uint8_t> innerVerts;
  /// The connected components of its polygons within the tile.
  TileParts parts;
  /// The detail triangles' ranges and grids, which surface lookups read first.
  DetailLookup detailLookup;
};

}  // namespace nav::runtime::detail
