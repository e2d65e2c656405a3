/// @file mesh_access.cpp
/// Portal points between adjacent polygons, oriented by the source polygon's winding.

#include "mesh_access.h"

#include <algorithm>

namespace nav::runtime {

Vec3 closestPointOn(const PolyView& p, const Vec3& pos, bool& overPoly) {
  Vec3 verts[geo::kMaxVerts];
  const int count = geo::polyVerts(*p.tile, *p.poly, verts);
  float heightM = 0;
  overPoly = geo::pointInPolyXZ(verts, count, p.winding, pos) && geo::surfaceHeight(*p.tile, p.index, pos.x, pos.z, heightM);
  if (overPoly) return {pos.x, heightM, pos.z};
  Vec3 boundary = geo::closestOnPolyBoundaryXZ(verts, count, pos);
  if (geo::surfaceHeight(*p.tile, p.index, boundary.x, boundary.z, heightM)) boundary.y = heightM;
  return boundary;
}

namespace {

/// Squared distance from v to the interval [lo, hi] (0 inside).
float gapSq(float v, float lo, float hi) {
  const float gap = std::max({lo - v, 0.0f, v - hi});
  return gap * gap;
}

}  // namespace

float surfaceDistSqBound(const PolyView& p, const Aabb& surface, const Vec3& pos, float skipAtSq) {
  const float heightGapSq = gapSq(pos.y, surface.min.y, surface.max.y);
  const float boxDistSq = gapSq(pos.x, surface.min.x, surface.max.x) + heightGapSq + gapSq(pos.z, surface.min.z, surface.max.z);
  if (boxDistSq >= skipAtSq) return boxDistSq;
  Vec3 verts[geo::kMaxVerts];
  const int count = geo::polyVerts(*p.tile, *p.poly, verts);
  if (geo::pointInPolyXZ(verts, count, p.winding, pos)) return heightGapSq;
  return heightGapSq + geo::distSqXZ(geo::closestOnPolyBoundaryXZ(verts, count, pos), pos);
}

float heightOn(const PolyView& p, const Vec3& pos) {
  float heightM = 0;
  if (geo::surfaceHeight(*p.tile, p.index, pos.x, pos.z, heightM)) return heightM;
  bool overPoly = false;
  return closestPointOn(p, pos, overPoly).y;
}

bool portalPoints(const Snapshot& snapshot, PolyRef from, PolyRef to, Vec3& left, Vec3& right) {
  const PolyView p = view(snapshot, from);
  const Poly& poly = *p.poly;
  const int count = poly.vertCount;
  Vec3 a, b;
  bool found = false;
  if (slotOf(to) == p.slot) {  // same tile: an internal neighbour code names `to`
    const uint32_t wanted = polyIndexOf(to) + 1u;
    for (int e = 0; e < count; ++e) {
      const uint16_t code = poly.neighbours[e];
      if (!isInternal(code) || code != wanted) continue;
      a = p.tile->verts[poly.verts[e]];
      b = p.tile->verts[poly.verts[e + 1 == count ? 0 : e + 1]];
      found = true;
      break;
    }
  }
  if (!found) {
    for (const detail::CrossLink& link : crossLinksOfChecked(snapshot, from)) {
      if (link.target != to) continue;
      const Vec3& ea = p.tile->verts[poly.verts[link.edge]];
      const Vec3& eb = p.tile->verts[poly.verts[(link.edge + 1) % poly.vertCount]];
      a = geo::lerp(ea, eb, link.tMin);
      b = geo::lerp(ea, eb, link.tMax);
      found = true;
      break;
    }
  }
  if (!found) return false;
  // Counter-clockwise polygon: walking out across edge a->b, b is on the left hand.
  const bool ccw = p.winding > 0;
  left = ccw ? b : a;
  right = ccw ? a : b;
  return true;
}

}  // namespace nav::runtime
