/// @file tile_cut.cpp
/// cutTile: the stages of cutting footprints out of one tile (docs/dynamic.md, "Cutting a
/// tile"). Each polygon a footprint overlaps (in height and with positive XZ area) is replaced by
/// the convex pieces of polygon minus footprints (cut_clip.cpp); new vertices get heights on the
/// source's edges or surface and are welded (cut_weld.cpp); the T-junction repair splices
/// vertices into the edges they lie on (cut_weld.cpp); oversized polygons are split
/// (cut_split.cpp) and pieces merged back where their union is convex (cut_merge.cpp);
/// neighbour codes are derived from vertex pairs and the source's edges (cut_links.cpp); detail
/// meshes, bounds and BV tree are rebuilt (tile_cut_assemble.cpp).

#include "nav/dynamic/tile_cut.h"

#include <algorithm>
#include <cmath>

#include "cut_clip.h"
#include "cut_detail.h"
#include "cut_links.h"
#include "cut_merge.h"
#include "cut_split.h"
#include "cut_weld.h"
#include "tile_cut_assemble.h"
#include "tile_cut_input.h"

namespace nav::dynamic {

namespace {

using detail::CutMesh;
using detail::CutPoint;
using detail::CutPoly;
using detail::PreparedFootprint;
using detail::Ring;

/// Vertices this close in height weld, and lie on an edge for the T-junction repair, metres.
constexpr float kWeldHeightM = 0.1f;
/// A new point this close to a source edge takes that edge's height, metres.
constexpr double kOnSourceEdgeM = 1e-6;

/// A polygon of the input as a ring (counter-clockwise in the (x, z) frame; `reversed` when
/// the polygon winds the other way).
Ring polyRing(const TileData& tile, const Poly& poly, bool& reversed) {
  Ring ring;
  for (int i = 0; i < poly.vertCount; ++i) {
    const Vec3& v = tile.verts[poly.verts[i]];
    ring.push_back(CutPoint{v.x, v.y, v.z, poly.verts[i]});
  }
  reversed = detail::twiceAreaXZ(ring) < 0;
  if (reversed) std::reverse(ring.begin(), ring.end());
  return ring;
}

/// The height range of polygon p's surface: its vertices and its detail vertices.
void surfaceRange(const TileData& tile, size_t p, float& minY, float& maxY) {
  const Poly& poly = tile.polys[p];
  minY = 1e30f;
  maxY = -1e30f;
  for (int i = 0; i < poly.vertCount; ++i) {
    minY = std::min(minY, tile.verts[poly.verts[i]].y);
    maxY = std::max(maxY, tile.verts[poly.verts[i]].y);
  }
  if (p >= tile.detailMeshes.size()) return;
  const DetailSubMesh& sub = tile.detailMeshes[p];
  for (uint32_t d = 0; d < sub.vertCount; ++d) {
    minY = std::min(minY, tile.detailVerts[sub.vertBase + d].y);
    maxY = std::max(maxY, tile.detailVerts[sub.vertBase + d].y);
  }
}

/// The footprints that cut polygon p: overlapping its surface's height range and its XZ area.
std::vector<const PreparedFootprint*> cuttingFootprints(const TileData& tile, size_t p, const Ring& ring,
                                                        const std::vector<PreparedFootprint>& footprints) {
  std::vector<const PreparedFootprint*> hits;
  float minY = 0, maxY = 0;
  surfaceRange(tile, p, minY, maxY);
  double minX = 1e300, maxX = -1e300, minZ = 1e300, maxZ = -1e300;
  for (const CutPoint& q : ring) {
    minX = std::min(minX, q.x);
    maxX = std::max(maxX, q.x);
    minZ = std::min(minZ, q.z);
    maxZ = std::max(maxZ, q.z);
  }
  for (const PreparedFootprint& f : footprints) {
    if (f.maxYM < minY || f.minYM > maxY) continue;
    if (f.maxX <= minX || f.minX >= maxX || f.maxZ <= minZ || f.minZ >= maxZ) continue;
    const Ring overlap = detail::intersectConvex(ring, f.outline);
    if (overlap.empty() || 0.5 * detail::twiceAreaXZ(overlap) < detail::kMinPieceAreaM2) continue;
    hits.push_back(&f);
  }
  return hits;
}

/// Heights of the new points of a piece of input polygon `p` (ring `source`): on a source edge,
/// that edge's height there; inside, the source's surface (detail) height.
void assignHeights(const TileData& tile, uint32_t p, const Ring& source, Ring& piece) {
  for (CutPoint& q : piece) {
    if (q.original >= 0) continue;
    bool onEdge = false;
    for (size_t e = 0; e < source.size() && !onEdge; ++e) {
      const CutPoint& a = source[e];
      const CutPoint& b = source[(e + 1) % source.size()];
      double t = 0;
      if (detail::distToSegmentXZ(a, b, q, t) > kOnSourceEdgeM) continue;
      q.y = a.y + (b.y - a.y) * t;
      onEdge = true;
    }
    double y = q.y;
    if (!onEdge && detail::sourceSurfaceHeight(tile, p, q.x, q.z, y)) q.y = y;
  }
}

/// The pieces of polygon p left by the footprints `hits`.
std::vector<Ring> cutPolygon(const TileData& tile, uint32_t p, const Ring& ring,
                             const std::vector<const PreparedFootprint*>& hits) {
  std::vector<Ring> pieces{ring};
  for (const PreparedFootprint* f : hits) {
    std::vector<Ring> next;
    for (Ring& piece : pieces) {
      const Ring overlap = detail::intersectConvex(piece, f->outline);
      if (overlap.empty() || 0.5 * detail::twiceAreaXZ(overlap) < detail::kMinPieceAreaM2) {
        next.push_back(std::move(piece));
        continue;
      }
      for (Ring& rest : detail::subtractConvex(piece, f->outline)) next.push_back(std::move(rest));
    }
    pieces = std::move(next);
  }
  for (Ring& piece : pieces) assignHeights(tile, p, ring, piece);
  return pieces;
}

/// An input polygon carried over as it is.
CutPoly untouchedPoly(const Poly& poly, uint32_t p) {
  CutPoly out;
  out.source = p;
  for (int i = 0; i < poly.vertCount; ++i) {
    out.verts.push_back(poly.verts[i]);
    out.sourceSlot.push_back(static_cast<int8_t>(i));
  }
  return out;
}

/// A piece of input polygon p as an output polygon in p's winding; false when welding left it
/// without area.
bool piecePoly(Ring piece, const Poly& source, uint32_t p, bool reversed, detail::VertexWelder& welder, CutPoly& out) {
  if (reversed) std::reverse(piece.begin(), piece.end());
  out = CutPoly{};
  out.source = p;
  out.detail = detail::DetailPlan::Fan;
  out.dirty = true;
  for (const CutPoint& q : piece) {
    const uint32_t v =
        q.original >= 0 ? static_cast<uint32_t>(q.original) : welder.add(Vec3{float(q.x), float(q.y), float(q.z)});
    if (!out.verts.empty() && (out.verts.back() == v || out.verts.front() == v)) continue;
    out.verts.push_back(v);
    const auto slot = std::find(source.verts, source.verts + source.vertCount, v) - source.verts;
    out.sourceSlot.push_back(static_cast<int8_t>(slot < source.vertCount ? slot : -1));
  }
  return out.verts.size() >= 3;
}

/// Marks the untouched polygons next to a cut one dirty (their edges may gain vertices).
void markNeighboursDirty(const TileData& tile, const std::vector<uint8_t>& cut, CutMesh& mesh) {
  for (CutPoly& poly : mesh.polys) {
    if (poly.dirty) continue;
    const Poly& source = tile.polys[poly.source];
    for (int e = 0; e < source.vertCount; ++e) {
      if (isInternal(source.neighbours[e]) && cut[source.neighbours[e] - 1u]) poly.dirty = true;
    }
  }
}

/// Drops pieces whose welded ring lost its area or turned the wrong way.
bool keepsArea(const CutMesh& mesh, const CutPoly& poly, bool reversed) {
  std::vector<Vec3> points;
  for (uint32_t v : poly.verts) points.push_back(mesh.verts[v]);
  const double twiceArea = detail::twiceAreaXZ(points) * (reversed ? -1.0 : 1.0);
  return twiceArea > 2 * detail::kMinPieceAreaM2;
}

}  // namespace

CutParams cutParamsFor(const TileGrid& grid, int32_t x, int32_t z, int maxVertsPerPoly) {
  CutParams params;
  params.maxVertsPerPoly = maxVertsPerPoly;
  params.tileMinX = grid.originX + float(x) * grid.tileSizeM;
  params.tileMinZ = grid.originZ + float(z) * grid.tileSizeM;
  params.tileSizeM = grid.tileSizeM;
  return params;
}

Result<TileData> cutTile(const TileData& tile, std::span<const Footprint> footprints, const CutParams& params) {
  if (footprints.empty()) return tile;
  if (Status s = detail::checkCutParams(params); !s.ok()) return s.error();
  if (Status s = validateTile(tile); !s.ok()) return makeError(s.error().kind, "cutTile: input " + s.error().message);
  Result<std::vector<PreparedFootprint>> prepared = detail::prepareFootprints(footprints);
  if (!prepared.ok()) return prepared.error();

  CutMesh mesh;
  mesh.verts = tile.verts;
  const detail::CutTolerances tolerances = detail::tolerancesFor(tile.bounds);
  detail::VertexWelder welder(mesh.verts, tolerances.weldM, kWeldHeightM);
  std::vector<uint8_t> cut(tile.polys.size(), 0);
  std::vector<CutPoly> pieces;
  for (uint32_t p = 0; p < tile.polys.size(); ++p) {
    bool reversed = false;
    const Ring ring = polyRing(tile, tile.polys[p], reversed);
    const std::vector<const PreparedFootprint*> hits = cuttingFootprints(tile, p, ring, prepared.value());
    if (hits.empty()) {
      mesh.polys.push_back(untouchedPoly(tile.polys[p], p));
      continue;
    }
    cut[p] = 1;
    for (Ring& piece : cutPolygon(tile, p, ring, hits)) {
      CutPoly poly;
      if (piecePoly(std::move(piece), tile.polys[p], p, reversed, welder, poly) && keepsArea(mesh, poly, reversed)) {
        pieces.push_back(std::move(poly));
      }
    }
  }
  if (std::find(cut.begin(), cut.end(), 1) == cut.end()) return tile;
  markNeighboursDirty(tile, cut, mesh);
  for (CutPoly& piece : pieces) mesh.polys.push_back(std::move(piece));
  detail::insertEdgeVertices(mesh, tolerances.onEdgeM, kWeldHeightM);
  detail::splitOversized(mesh, params.maxVertsPerPoly);
  detail::mergePieces(mesh, params.maxVertsPerPoly);
  return detail::assembleCutTile(mesh, detail::deriveNeighbours(mesh, tile, params), tile);
}

}  // namespace nav::dynamic
