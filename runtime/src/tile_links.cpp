/// @file tile_links.cpp
/// Cross-tile links. A portal edge on side S of tile (x, z) opens onto every polygon of the tile
/// next to it (any layer) whose portal edge on the opposite side lies on the same boundary line
/// (within linkToleranceM), overlaps it along the line, and is at a similar height there (the
/// edges cross, or are within 2 x linkClimbM at one end of the shared part). The technique is Detour's portal connection between tiles ("connectExtLinks");
/// this is an independent implementation over per-tile link tables.

#include "tile_links.h"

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

/// True when the two edges share a part; tMin/tMax receive it along `source`.
bool overlap(const LineEdge& source, const LineEdge& other, const NavMeshParams& params, float& tMin, float& tMax) {
  const float wSource = 0.5f * (source.w0 + source.w1), wOther = 0.5f * (other.w0 + other.w1);
  if (std::fabs(wSource - wOther) > params.linkToleranceM) return false;
  const float lo = std::max(std::min(source.u0, source.u1), std::min(other.u0, other.u1));
  const float hi = std::min(std::max(source.u0, source.u1), std::max(other.u0, other.u1));
  const float shortest = std::min(std::fabs(source.u1 - source.u0), std::fabs(other.u1 - other.u0));
  const float minOverlapM = std::min(0.01f, 0.5f * shortest);
  if (hi - lo <= minOverlapM) return false;
  // Height: polygon edges are straight chords of the surface, and the two tiles may place their
  // boundary vertices differently, so the chords can differ on uneven ground. The edges match
  // when they cross each other over the shared part or are within twice the climb at one end
  // (the slab test of Detour's overlapSlabs).
  const float dLo = heightAt(other, lo) - heightAt(source, lo);
  const float dHi = heightAt(other, hi) - heightAt(source, hi);
  const float reachM = 2 * params.linkClimbM;
  if (dLo * dHi >= 0 && std::fabs(dLo) > reachM && std::fabs(dHi) > reachM) return false;
  const float ta = paramAt(source, lo), tb = paramAt(source, hi);
  tMin = std::min(ta, tb);
  tMax = std::max(ta, tb);
  return true;
}

Vec3 edgeStart(const TileData& tile, const Poly& poly, int edge) { return tile.verts[poly.verts[edge]]; }
Vec3 edgeEnd(const TileData& tile, const Poly& poly, int edge) {
  return tile.verts[poly.verts[(edge + 1) % poly.vertCount]];
}

/// Appends the links of edge `edge` of `poly` (on `side`) to every matching neighbour edge.
void linkEdge(const Snapshot& snapshot, const TileData& tile, const Poly& poly, int edge, int side,
              std::span<const uint32_t> neighbourSlots, std::vector<detail::CrossLink>& out) {
  const LineEdge source = toLine(edgeStart(tile, poly, edge), edgeEnd(tile, poly, edge), side);
  for (const uint32_t neighbourSlot : neighbourSlots) {
    const detail::SlotEntry& entry = snapshot.slots()[neighbourSlot];
    const TileData& other = entry.tile->data;
    for (const auto& [otherPoly, otherEdge] : entry.tile->portalEdges[opposite(side)]) {
      const Poly& candidate = other.polys[otherPoly];
      const LineEdge target = toLine(edgeStart(other, candidate, otherEdge), edgeEnd(other, candidate, otherEdge), side);
      float tMin = 0, tMax = 1;
      if (!overlap(source, target, snapshot.params(), tMin, tMax)) continue;
      out.push_back(detail::CrossLink{encodePolyRef(entry.salt, neighbourSlot, otherPoly),
                                      static_cast<uint32_t>(edge), tMin, tMax});
    }
  }
}

}  // namespace

std::shared_ptr<const detail::MeshTile> makeMeshTile(TileData tile, uint64_t contentHash) {
  auto meshTile = std::make_shared<detail::MeshTile>();
  meshTile->winding.resize(tile.polys.size());
  for (size_t p = 0; p < tile.polys.size(); ++p) {
    const Poly& poly = tile.polys[p];
    Vec3 verts[geo::kMaxVerts];
    const int count = geo::polyVerts(tile, poly, verts);
    meshTile->winding[p] = geo::windingSign(verts, count) > 0 ? 1 : -1;
    for (int e = 0; e < poly.vertCount; ++e) {
      if (!isPortal(poly.neighbours[e])) continue;
      const int side = poly.neighbours[e] & 0x3;
      meshTile->portalEdges[side].emplace_back(static_cast<uint16_t>(p), static_cast<uint8_t>(e));
    }
  }
  meshTile->data = std::move(tile);
  meshTile->contentHash = contentHash;
  return meshTile;
}

std::shared_ptr<const detail::TileLinks> buildTileLinks(const Snapshot& snapshot, uint32_t slot) {
  const detail::MeshTile& meshTile = *snapshot.slots()[slot].tile;
  const TileData& tile = meshTile.data;
  auto links = std::make_shared<detail::TileLinks>();
  links->firstByPoly.assign(tile.polys.size() + 1, 0);
  std::vector<uint32_t> neighbourSlots[kSideCount];
  for (int side = 0; side < kSideCount; ++side) {
    if (meshTile.portalEdges[side].empty()) continue;
    int32_t dx = 0, dz = 0;
    neighbourOffset(side, dx, dz);
    snapshot.slotsAt(tile.x + dx, tile.z + dz, neighbourSlots[side]);
  }
  for (size_t p = 0; p < tile.polys.size(); ++p) {
    links->firstByPoly[p] = static_cast<uint32_t>(links->links.size());
    const Poly& poly = tile.polys[p];
    for (int e = 0; e < poly.vertCount; ++e) {
      if (!isPortal(poly.neighbours[e])) continue;
      const int side = poly.neighbours[e] & 0x3;
      linkEdge(snapshot, tile, poly, e, side, neighbourSlots[side], links->links);
    }
  }
  links->firstByPoly[tile.polys.size()] = static_cast<uint32_t>(links->links.size());
  return links;
}

}  // namespace nav::runtime
