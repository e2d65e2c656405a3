/// @file mesh_access.cpp
/// Portal points between adjacent polygons, oriented by the source polygon's winding.

#include "mesh_access.h"

namespace nav::runtime {

Vec3 closestPointOn(const PolyView& p, const Vec3& pos, bool& overPoly) {
  Vec3 verts[geo::kMaxVerts];
  const int count = geo::polyVerts(*p.tile, *p.poly, verts);
  float heightM = 0;
  overPoly = geo::pointInPolyXZ(verts, count, pos) && geo::surfaceHeight(*p.tile, p.index, pos.x, pos.z, heightM);
  if (overPoly) return {pos.x, heightM, pos.z};
  Vec3 boundary = geo::closestOnPolyBoundaryXZ(verts, count, pos);
  if (geo::surfaceHeight(*p.tile, p.index, boundary.x, boundary.z, heightM)) boundary.y = heightM;
  return boundary;
}

float heightOn(const PolyView& p, const Vec3& pos) {
  float heightM = 0;
  if (geo::surfaceHeight(*p.tile, p.index, pos.x, pos.z, heightM)) return heightM;
  bool overPoly = false;
  return closestPointOn(p, pos, overPoly).y;
}

bool portalPoints(const Snapshot& snapshot, PolyRef from, PolyRef to, Vec3& left, Vec3& right) {
  const PolyView p = view(snapshot, from);
  bool found = false;
  Vec3 a, b;
  forEachNeighbour(snapshot, from, p, [&](PolyRef neighbour, int, const Vec3& ea, const Vec3& eb) {
    if (found || neighbour != to) return;
    found = true;
    a = ea;
    b = eb;
  });
  if (!found) return false;
  Vec3 verts[geo::kMaxVerts];
  const int count = geo::polyVerts(*p.tile, *p.poly, verts);
  // Counter-clockwise polygon: walking out across edge a->b, b is on the left hand.
  if (geo::windingSign(verts, count) > 0) {
    left = b;
    right = a;
  } else {
    left = a;
    right = b;
  }
  return true;
}

}  // namespace nav::runtime
