#pragma once
/// @file mesh_access.h
/// Internal: reading polygons and their neighbours out of a Snapshot. Every function expects a
/// ref that Snapshot::check() accepted.

#include "nav/runtime/nav_mesh.h"
#include "nav/runtime/nav_query.h"
#include "poly_geometry.h"

namespace nav::runtime {

/// A resolved polygon: its tile and the ref's parts.
struct PolyView {
  const TileData* tile = nullptr;  ///< the polygon's tile (inside a detail::MeshTile)
  const Poly* poly = nullptr;      ///< the polygon
  uint32_t slot = 0;               ///< tile slot
  uint32_t salt = 0;               ///< slot salt
  uint32_t index = 0;              ///< polygon index in the tile
  float winding = 0;               ///< +1 / -1 (see windingOf); 0 = not filled in
};

/// +1 when the polygon runs counter-clockwise in the (x, z) frame, else -1 (precomputed).
inline float windingOf(const Snapshot& snapshot, PolyRef ref) {
  return snapshot.slots()[slotOf(ref)].tile->winding[polyIndexOf(ref)];
}

/// Resolves a valid ref.
inline PolyView view(const Snapshot& snapshot, PolyRef ref) {
  const uint32_t slot = slotOf(ref);
  const detail::SlotEntry& entry = snapshot.slots()[slot];
  const uint32_t index = polyIndexOf(ref);
  return PolyView{&entry.tile->data, &entry.tile->data.polys[index], slot, entry.salt, index,
                  static_cast<float>(entry.tile->winding[index])};
}

/// A valid ref's polygon and dense index (Snapshot::denseIndexOf) from one slot-table read.
struct PolyAndDense {
  const Poly* poly = nullptr;  ///< the polygon
  uint32_t dense = 0;          ///< dense polygon index
};

/// The polygon and dense index of a valid ref (the A* inner loop's lookup).
inline PolyAndDense polyAndDense(const Snapshot& snapshot, PolyRef ref) {
  const detail::SlotEntry& entry = snapshot.slots()[slotOf(ref)];
  const uint32_t index = polyIndexOf(ref);
  return PolyAndDense{&entry.tile->data.polys[index], entry.polyBase + index};
}

/// Snapshot::crossLinksOf without its validity check (the ref was checked already).
inline std::span<const detail::CrossLink> crossLinksOfChecked(const Snapshot& snapshot, PolyRef ref) {
  const detail::TileLinks& links = *snapshot.slots()[slotOf(ref)].links;
  const uint32_t poly = polyIndexOf(ref);
  if (poly + 1 >= links.firstByPoly.size()) return {};
  return std::span<const detail::CrossLink>(links.links)
      .subspan(links.firstByPoly[poly], links.firstByPoly[poly + 1] - links.firstByPoly[poly]);
}

/// Calls fn(neighbourRef, edge, a, b) for every polygon reachable across an edge of `p`;
/// a-b is the shared part of the edge, in the direction of the polygon's own edge
/// (verts[edge] -> verts[edge + 1]). Internal neighbours come from the tile's neighbour codes,
/// cross-tile ones from the snapshot's link tables.
template <class Fn>
void forEachNeighbour(const Snapshot& snapshot, PolyRef ref, const PolyView& p, Fn&& fn) {
  const Poly& poly = *p.poly;
  const TileData& tile = *p.tile;
  bool hasPortal = false;
  for (int e = 0; e < poly.vertCount; ++e) {
    const uint16_t code = poly.neighbours[e];
    if (isPortal(code)) {
      hasPortal = true;
    } else if (code != kEdgeWall) {
      const Vec3& a = tile.verts[poly.verts[e]];
      const Vec3& b = tile.verts[poly.verts[(e + 1) % poly.vertCount]];
      fn(encodePolyRef(p.salt, p.slot, code - 1u), e, a, b);
    }
  }
  if (!hasPortal) return;
  for (const detail::CrossLink& link : crossLinksOfChecked(snapshot, ref)) {
    const int e = static_cast<int>(link.edge);
    const Vec3& a = tile.verts[poly.verts[e]];
    const Vec3& b = tile.verts[poly.verts[(e + 1) % poly.vertCount]];
    fn(link.target, e, geo::lerp(a, b, link.tMin), geo::lerp(a, b, link.tMax));
  }
}

/// The point of the polygon closest to `pos`: over the polygon, pos at the surface height;
/// else the closest boundary point. `overPoly` tells which.
Vec3 closestPointOn(const PolyView& p, const Vec3& pos, bool& overPoly);

/// Squared XZ distance from pos to the polygon (0 inside): a lower bound of the 3D distance to
/// closestPointOn, cheap enough to skip polygons that cannot win. Returns at once (with a
/// value >= `skipAtSq`) when the polygon's XZ box already lies that far away.
float distSqXZToPoly(const PolyView& p, const Vec3& pos, float skipAtSq = INFINITY);

/// The surface height of the polygon at (pos.x, pos.z), or the height of the closest boundary
/// point when (x, z) lies just outside (numerical slivers).
float heightOn(const PolyView& p, const Vec3& pos);

/// NavQuery::raycast on a given snapshot (startRef already checked). `maxCostMul`, when given,
/// receives the highest area cost multiplier of the polygons crossed.
RaycastResult raycastOn(const Snapshot& snapshot, PolyRef startRef, const Vec3& startPos, const Vec3& endPos,
                        const QueryFilter& filter, std::span<PolyRef> crossed, float* maxCostMul);

/// The portal from polygon `from` to its neighbour `to` as (left, right) seen walking from
/// `from` into `to` in the (x, z) frame. False when they are not adjacent.
bool portalPoints(const Snapshot& snapshot, PolyRef from, PolyRef to, Vec3& left, Vec3& right);

}  // namespace nav::runtime
