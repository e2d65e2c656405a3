#pragma once
/// @file mesh_access.h
/// Internal: reading polygons and their neighbours out of a Snapshot. Every function expects a
/// ref that Snapshot::check() accepted.

#include "nav/runtime/nav_mesh.h"
#include "nav/runtime/nav_query.h"
#include "poly_geometry.h"
#include "snapshot_data.h"

namespace nav::runtime {

/// A resolved polygon: its tile and the ref's parts.
struct PolyView {
  const TileData* tile = nullptr;  ///< the polygon's tile (inside a detail::MeshTile)
  const Poly* poly = nullptr;      ///< the polygon
  uint32_t slot = 0;               ///< tile slot
  uint32_t salt = 0;               ///< slot salt
  uint32_t index = 0;              ///< polygon index in the tile
  float winding = 0;               ///< +1 / -1 (see windingOf); 0 = not filled in
  const detail::DetailLookup* detailLookup = nullptr;  ///< MeshTile::detailLookup (null: not filled in)
};

/// +1 when the polygon runs counter-clockwise in the (x, z) frame, else -1 (precomputed).
inline float windingOf(const Snapshot& snapshot, PolyRef ref) {
  return detail::dataOf(snapshot).slots()[slotOf(ref)].tile->winding[polyIndexOf(ref)];
}

/// Resolves a valid ref.
inline PolyView view(const Snapshot& snapshot, PolyRef ref) {
  const uint32_t slot = slotOf(ref);
  const detail::SlotEntry& entry = detail::dataOf(snapshot).slots()[slot];
  const uint32_t index = polyIndexOf(ref);
  return PolyView{&entry.tile->data, &entry.tile->data.polys[index], slot, entry.salt, index,
                  static_cast<float>(entry.tile->winding[index]), &entry.tile->detailLookup};
}

/// Snapshot::crossLinksOf without its validity check (the ref was checked already).
inline std::span<const detail::CrossLink> crossLinksOfChecked(const Snapshot& snapshot, PolyRef ref) {
  const detail::TileLinks& links = *detail::dataOf(snapshot).slots()[slotOf(ref)].links;
  const uint32_t poly = polyIndexOf(ref);
  if (poly + 1 >= links.firstByPoly.size()) return {};
  return std::span<const detail::CrossLink>(links.links)
      .subspan(links.firstByPoly[poly], links.firstByPoly[poly + 1] - links.firstByPoly[poly]);
}

/// Calls fn(neighbourRef, neighbourPoly, neighbourDense, edge, a, b) for every polygon reachable
/// across an edge of the polygon `ref` (valid), which lies in slot entry `entry`: its ref, its
/// Poly, its dense index (Snapshot::denseIndexOf), the edge of `ref`'s polygon it lies across,
/// and a-b, the shared part of that edge in the edge's direction (verts[edge] -> verts[edge + 1]).
/// Internal neighbours come from the tile's compact InternalLinks (no wall edge read, no
/// slot-table read: the A* inner loop), cross-tile ones from the snapshot's link tables.
template <class Fn>
void forEachNeighbourPoly(const Snapshot& snapshot, const detail::SlotEntry& entry, PolyRef ref, Fn&& fn) {
  const detail::MeshTile& meshTile = *entry.tile;
  const TileData& tile = meshTile.data;
  const detail::PolyLinks links = meshTile.polyLinks[polyIndexOf(ref)];
  const uint64_t tileBits = ref.value & ~uint64_t{(1u << kPolyRefPolyBits) - 1};  // salt and slot
  const detail::InternalLink* internal = meshTile.internalLinks.data() + links.first;
  for (const detail::InternalLink* end = internal + links.count; internal != end; ++internal) {
    const uint32_t index = internal->poly;
    fn(PolyRef{tileBits | index}, tile.polys[index], entry.polyBase + index, int{internal->edge},
       tile.verts[internal->vertA], tile.verts[internal->vertB]);
  }
  if (!links.hasPortal) return;
  const Poly& poly = tile.polys[polyIndexOf(ref)];
  const int count = poly.vertCount;
  for (const detail::CrossLink& link : crossLinksOfChecked(snapshot, ref)) {
    const detail::SlotEntry& target = detail::dataOf(snapshot).slots()[slotOf(link.target)];
    const uint32_t index = polyIndexOf(link.target);
    const int e = static_cast<int>(link.edge);
    const Vec3& a = tile.verts[poly.verts[e]];
    const Vec3& b = tile.verts[poly.verts[e + 1 == count ? 0 : e + 1]];
    fn(link.target, target.tile->data.polys[index], target.polyBase + index, e, geo::lerp(a, b, link.tMin),
       geo::lerp(a, b, link.tMax));
  }
}

/// Calls fn(neighbourRef, edge, a, b) for every polygon reachable across an edge of `p` (the
/// view of `ref`); a-b as in forEachNeighbourPoly.
template <class Fn>
void forEachNeighbour(const Snapshot& snapshot, PolyRef ref, const PolyView& p, Fn&& fn) {
  forEachNeighbourPoly(
      snapshot, detail::dataOf(snapshot).slots()[p.slot], ref,
      [&](PolyRef next, const Poly&, uint32_t, int edge, const Vec3& a, const Vec3& b) { fn(next, edge, a, b); });
}

/// The point of the polygon closest to `pos`: over the polygon, pos at the surface height;
/// else the closest boundary point. `overPoly` tells which.
Vec3 closestPointOn(const PolyView& p, const Vec3& pos, bool& overPoly);

/// The box of the polygon's surface: its vertices and detail vertices (the surface - detail
/// triangles, else the polygon's fan - and closestPointOn's points lie inside it). Worked out
/// once when the tile is added (detail::MeshTile::surfaceBoxes).
inline const Aabb& surfaceBoxOf(const Snapshot& snapshot, PolyRef ref) {
  return detail::dataOf(snapshot).slots()[slotOf(ref)].tile->surfaceBoxes[polyIndexOf(ref)];
}

/// A lower bound of the squared 3D distance from pos to closestPointOn(p, pos), given the
/// polygon's surfaceBoxOf: the XZ distance to the polygon plus the height gap to the box. Returns
/// early, with a bound already >= `skipAtSq`, when the box lies that far away.
float surfaceDistSqBound(const PolyView& p, const Aabb& surface, const Vec3& pos, float skipAtSq = INFINITY);

/// The surface height of the polygon at (pos.x, pos.z), or the height of the closest boundary
/// point when (x, z) lies just outside (numerical slivers).
float heightOn(const PolyView& p, const Vec3& pos);

/// The height raycastOn gives its hit point: the surface's under it (NavQuery::raycast), or the
/// segment's own (start + t * delta), for callers that read only the polygons crossed.
enum class HitHeight { OnSurface, OnSegment };

/// NavQuery::raycast on a given snapshot (startRef already checked). `maxCostMul`, when given,
/// receives the highest area cost multiplier of the polygons crossed.
RaycastResult raycastOn(const Snapshot& snapshot, PolyRef startRef, const Vec3& startPos, const Vec3& endPos,
                        const QueryFilter& filter, std::span<PolyRef> crossed, float* maxCostMul,
                        HitHeight hitHeight = HitHeight::OnSurface);

/// The portal from polygon `from` to its neighbour `to` as (left, right) seen walking from
/// `from` into `to` in the (x, z) frame. False when they are not adjacent.
bool portalPoints(const Snapshot& snapshot, PolyRef from, PolyRef to, Vec3& left, Vec3& right);

}  // namespace nav::runtime
