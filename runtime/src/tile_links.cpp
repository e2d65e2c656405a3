/// @file tile_links.cpp
/// Cross-tile links. A portal edge on side S of tile (x, z) opens onto every polygon of the tile
/// next to it (any layer) whose portal edge on the opposite side lies on the same boundary line
/// (within linkToleranceM), overlaps it along the line, and meets it in height: the two detail
/// surfaces are within linkClimbM at an end or the middle of the shared part, or cross there.
/// The technique is Detour's portal connection between tiles (connectExtLinks, whose height test
/// compares the edges' chords); this is an independent implementation over per-tile link tables.

#include "tile_links.h"

#include "islands.h"
#include "poly_geometry.h"

#include <algorithm>
#include <cmath>

namespace nav::runtime {

namespace {

constexpr int kSideCount = 4;

int opposite(int side) { return (side + 2) % kSideCount; }

/// The grid step to the tile beyond `side`.
void neighbourOffset(int side, int32_t& dx, int32_t& dz) {
  static constexpr int32_t kDx[kSideCount] = {1, 0, -1, 0};
  static constexpr int32_t kDz[kSideCount] = {0, 1, 0, -1};
  dx = kDx[side];
  dz = kDz[side];
}

/// An edge seen along the boundary line of its side: u = coordinate along the line,
/// w = coordinate across it, y = height; a at u0, b at u1.
struct LineEdge {
  float u0, u1, w0, w1, y0, y1;
};

LineEdge toLine(const Vec3& a, const Vec3& b, int side) {
  const bool alongZ = side == static_cast<int>(TileSide::PosX) || side == static_cast<int>(TileSide::NegX);
  return alongZ ? LineEdge{a.z, b.z, a.x, b.x, a.y, b.y} : LineEdge{a.x, b.x, a.z, b.z, a.y, b.y};
}

/// Height of the edge at u (clamped to its ends).
float heightAt(const LineEdge& e, float u) {
  const float du = e.u1 - e.u0;
  const float t = std::fabs(du) > 1e-9f ? std::clamp((u - e.u0) / du, 0.0f, 1.0f) : 0.0f;
  return e.y0 + (e.y1 - e.y0) * t;
}

/// Parameter of u along the edge (0 at u0, 1 at u1).
float paramAt(const LineEdge& e, float u) {
  const float du = e.u1 - e.u0;
  return std::fabs(du) > 1e-9f ? std::clamp((u - e.u0) / du, 0.0f, 1.0f) : 0.0f;
}

/// The shared part [lo, hi] (along the boundary line) of two edges on the same line; false when
/// they lie apart across the line or share less than 1 cm (or half the shorter edge).
bool sharedPart(const LineEdge& source, const LineEdge& other, const NavMeshParams& params, float& lo, float& hi) {
  const float wSource = 0.5f * (source.w0 + source.w1), wOther = 0.5f * (other.w0 + other.w1);
  if (std::fabs(wSource - wOther) > params.linkToleranceM) return false;
  lo = std::max(std::min(source.u0, source.u1), std::min(other.u0, other.u1));
  hi = std::min(std::max(source.u0, source.u1), std::max(other.u0, other.u1));
  const float shortest = std::min(std::fabs(source.u1 - source.u0), std::fabs(other.u1 - other.u0));
  return hi - lo > std::min(0.01f, 0.5f * shortest);
}

/// A portal edge with the polygon whose surface it bounds.
struct SurfaceEdge {
  const TileData* tile;
  uint32_t poly;
  LineEdge line;
  int side;
};

/// Surface height of the edge's polygon at boundary coordinate u: the detail mesh (which follows
/// the ground between the polygon's vertices), else the edge's straight chord.
float surfaceHeightAt(const SurfaceEdge& e, float u) {
  const float w = 0.5f * (e.line.w0 + e.line.w1);
  const bool alongZ = e.side == static_cast<int>(TileSide::PosX) || e.side == static_cast<int>(TileSide::NegX);
  float heightM = 0;
  if (geo::surfaceHeight(*e.tile, e.poly, alongZ ? w : u, alongZ ? u : w, heightM)) return heightM;
  return heightAt(e.line, u);
}

/// True when the two surfaces meet over [lo, hi]: at the ends or the middle of the shared part
/// their heights are within linkClimbM, or they cross in between. Heights come from the detail
/// meshes, since polygon edges are straight chords and the two tiles may place their boundary
/// vertices differently (the chords of uneven ground can differ by metres).
bool sameFloor(const SurfaceEdge& source, const SurfaceEdge& other, float lo, float hi, float climbM) {
  const float samples[3] = {lo, 0.5f * (lo + hi), hi};
  float previous = 0;
  for (int i = 0; i < 3; ++i) {
    const float d = surfaceHeightAt(other, samples[i]) - surfaceHeightAt(source, samples[i]);
    if (std::fabs(d) <= climbM || (i > 0 && d * previous < 0)) return true;
    previous = d;
  }
  return false;
}

Vec3 edgeStart(const TileData& tile, const Poly& poly, int edge) { return tile.verts[poly.verts[edge]]; }
Vec3 edgeEnd(const TileData& tile, const Poly& poly, int edge) {
  return tile.verts[poly.verts[(edge + 1) % poly.vertCount]];
}

/// Appends the links of edge `edge` of `poly` (on `side`) to every matching neighbour edge.
void linkEdge(const Snapshot& snapshot, const TileData& tile, uint32_t polyIndex, int edge, int side,
              std::span<const uint32_t> neighbourSlots, std::vector<detail::CrossLink>& out) {
  const Poly& poly = tile.polys[polyIndex];
  const SurfaceEdge source{&tile, polyIndex, toLine(edgeStart(tile, poly, edge), edgeEnd(tile, poly, edge), side), side};
  for (const uint32_t neighbourSlot : neighbourSlots) {
    const detail::SlotEntry& entry = detail::dataOf(snapshot).slots()[neighbourSlot];
    const TileData& other = entry.tile->data;
    for (const auto& [otherPoly, otherEdge] : entry.tile->portalEdges[opposite(side)]) {
      const Poly& candidate = other.polys[otherPoly];
      const SurfaceEdge target{&other, otherPoly,
                               toLine(edgeStart(other, candidate, otherEdge), edgeEnd(other, candidate, otherEdge), side), side};
      float lo = 0, hi = 0;
      if (!sharedPart(source.line, target.line, snapshot.params(), lo, hi)) continue;
      if (!sameFloor(source, target, lo, hi, snapshot.params().linkClimbM)) continue;
      const float ta = paramAt(source.line, lo), tb = paramAt(source.line, hi);
      const float tMin = std::min(ta, tb), tMax = std::max(ta, tb);
      out.push_back(detail::CrossLink{encodePolyRef(entry.salt, neighbourSlot, otherPoly),
                                      static_cast<uint32_t>(edge), tMin, tMax});
    }
  }
}

/// MeshTile::innerVerts of `tile`.
std::vector<uint8_t> innerVertsOf(const TileData& tile) {
  std::vector<uint8_t> inner(tile.verts.size(), 1);
  for (const Poly& poly : tile.polys) {
    for (int e = 0; e < poly.vertCount; ++e) {
      const uint16_t code = poly.neighbours[e];
      if (code != kEdgeWall && !isPortal(code)) continue;
      const uint16_t a = poly.verts[e], b = poly.verts[e + 1 == poly.vertCount ? 0 : e + 1];
      if (a < inner.size()) inner[a] = 0;
      if (b < inner.size()) inner[b] = 0;
    }
  }
  return inner;
}

}  // namespace

std::shared_ptr<const detail::MeshTile> makeMeshTile(TileData tile, uint64_t contentHash) {
  auto meshTile = std::make_shared<detail::MeshTile>();
  meshTile->winding.resize(tile.polys.size());
  meshTile->surfaceBoxes.resize(tile.polys.size());
  meshTile->polyLinks.resize(tile.polys.size());
  for (size_t p = 0; p < tile.polys.size(); ++p) {
    const Poly& poly = tile.polys[p];
    Vec3 verts[geo::kMaxVerts];
    const int count = geo::polyVerts(tile, poly, verts);
    meshTile->winding[p] = geo::windingSign(verts, count) > 0 ? 1 : -1;
    meshTile->surfaceBoxes[p] = geo::polySurfaceBox(tile, static_cast<uint32_t>(p));
    detail::PolyLinks& links = meshTile->polyLinks[p];
    links.first = static_cast<uint32_t>(meshTile->internalLinks.size());
    for (int e = 0; e < poly.vertCount; ++e) {
      const uint16_t code = poly.neighbours[e];
      if (isPortal(code)) {
        const int side = code & 0x3;
        meshTile->portalEdges[side].emplace_back(static_cast<uint16_t>(p), static_cast<uint8_t>(e));
        links.hasPortal = true;
      } else if (code != kEdgeWall) {
        const uint16_t next = poly.verts[e + 1 == poly.vertCount ? 0 : e + 1];
        meshTile->internalLinks.push_back(
            detail::InternalLink{static_cast<uint16_t>(code - 1u), poly.verts[e], next, static_cast<uint8_t>(e)});
        ++links.count;
      }
    }
  }
  meshTile->innerVerts = innerVertsOf(tile);
  meshTile->data = std::move(tile);
  meshTile->contentHash = contentHash;
  meshTile->parts = detail::buildTileParts(*meshTile);
  meshTile->detailLookup = geo::buildDetailLookup(meshTile->data);
  return meshTile;
}

std::shared_ptr<const detail::TileLinks> buildTileLinks(const Snapshot& snapshot, uint32_t slot) {
  const detail::MeshTile& meshTile = *detail::dataOf(snapshot).slots()[slot].tile;
  const TileData& tile = meshTile.data;
  auto links = std::make_shared<detail::TileLinks>();
  links->firstByPoly.assign(tile.polys.size() + 1, 0);
  std::vector<uint32_t> neighbourSlots[kSideCount];
  for (int side = 0; side < kSideCount; ++side) {
    if (meshTile.portalEdges[side].empty()) continue;
    int32_t dx = 0, dz = 0;
    neighbourOffset(side, dx, dz);
    detail::dataOf(snapshot).slotsAt(tile.x + dx, tile.z + dz, neighbourSlots[side]);
  }
  for (size_t p = 0; p < tile.polys.size(); ++p) {
    links->firstByPoly[p] = static_cast<uint32_t>(links->links.size());
    const Poly& poly = tile.polys[p];
    for (int e = 0; e < poly.vertCount; ++e) {
      if (!isPortal(poly.neighbours[e])) continue;
      const int side = poly.neighbours[e] & 0x3;
      linkEdge(snapshot, tile, static_cast<uint32_t>(p), e, side, neighbourSlots[side], links->links);
    }
  }
  links->firstByPoly[tile.polys.size()] = static_cast<uint32_t>(links->links.size());
  return links;
}

}  // namespace nav::runtime
