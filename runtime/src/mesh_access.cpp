/// @file mesh_access.cpp
/// The closest point on a polygon, distance bounds to a polygon's surface, and heights on it.

#include "mesh_access.h"

#include <algorithm>

namespace nav::runtime {

Vec3 closestPointOn(const PolyView& p, const Vec3& pos, bool& overPoly) {
  Vec3 verts[geo::kMaxVerts];
  const int count = geo::polyVerts(*p.tile, *p.poly, verts);
  float heightM = 0;
  overPoly = geo::pointInPolyXZ(verts, count, p.winding, pos) && geo::surfaceHeight(*p.tile, p.index, pos.x, pos.z, heightM, p.detailLookup);
  if (overPoly) return {pos.x, heightM, pos.z};
  Vec3 boundary = geo::closestOnPolyBoundaryXZ(verts, count, pos);
  if (geo::surfaceHeight(*p.tile, p.index, boundary.x, boundary.z, heightM, p.detailLookup)) boundary.y = heightM;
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
  if (geo::surfaceHeight(*p.tile, p.index, pos.x, pos.z, heightM, p.detailLookup)) return heightM;
  bool overPoly = false;
  return closestPointOn(p, pos, overPoly).y;
}

// portalPoints lives in straight_path.cpp, its one caller, where the portal loop inlines it.

}  // namespace nav::runtime
