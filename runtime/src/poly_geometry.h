#pragma once
/// @file poly_geometry.h
/// Internal: 2D (XZ-plane) geometry on convex polygons and detail triangles, used by every query.
/// All "2D" functions ignore y. Orientation is measured in the (x, z) frame:
/// orient(a, b, c) > 0 when c lies to the left of a->b with x to the right and z up.

#include <cmath>
#include <cstdint>
#include <vector>

#include "mesh_tile.h"
#include "nav/format/geometry.h"
#include "nav/format/tile.h"
#include "nav/runtime/nav_mesh.h"

namespace nav::runtime::geo {

/// Most vertices a polygon has.
inline constexpr int kMaxVerts = kMaxVertsPerPoly;
/// pointInPolyXZ's tolerance: a point this little outside an edge (twice the triangle area, m^2;
/// within rounding) counts as inside.
inline constexpr float kOnEdgeEpsilon = 1e-6f;

/// a - b.
inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
/// a + b * s.
inline Vec3 madd(const Vec3& a, const Vec3& b, float s) { return {a.x + b.x * s, a.y + b.y * s, a.z + b.z * s}; }
/// Linear interpolation a + (b - a) t.
inline Vec3 lerp(const Vec3& a, const Vec3& b, float t) { return madd(a, sub(b, a), t); }
/// 3D distance.
inline float dist(const Vec3& a, const Vec3& b) {
  const Vec3 d = sub(a, b);
  return std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
}
/// Squared XZ distance.
inline float distSqXZ(const Vec3& a, const Vec3& b) {
  const float dx = a.x - b.x, dz = a.z - b.z;
  return dx * dx + dz * dz;
}
/// Twice the signed XZ area of triangle abc (> 0: c left of a->b).
inline float orient(const Vec3& a, const Vec3& b, const Vec3& c) {
  return (b.x - a.x) * (c.z - a.z) - (b.z - a.z) * (c.x - a.x);
}
/// True when every coordinate is finite.
inline bool finite(const Vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

/// The vertices of `poly` copied out (returns the count). Inline: every query calls it per polygon.
inline int polyVerts(const TileData& tile, const Poly& poly, Vec3 (&out)[kMaxVerts]) {
  const int count = poly.vertCount < kMaxVerts ? poly.vertCount : kMaxVerts;
  const Vec3* tileVerts = tile.verts.data();
  for (int i = 0; i < count; ++i) out[i] = tileVerts[poly.verts[i]];
  return count;
}
/// +1 when the polygon winds counter-clockwise in the (x, z) frame, -1 otherwise.
float windingSign(const Vec3* verts, int count);
/// Signed XZ area of a polygon (positive when counter-clockwise in the (x, z) frame).
float signedAreaXZ(const Vec3* verts, int count);
/// True when p lies inside or on the convex polygon in XZ (either winding).
bool pointInPolyXZ(const Vec3* verts, int count, const Vec3& p);
/// pointInPolyXZ for a polygon whose windingSign is known (+1 / -1; 0 = unknown, computed).
/// Inline: the queries' inner loops call it with the precomputed winding.
inline bool pointInPolyXZ(const Vec3* verts, int count, float winding, const Vec3& p) {
  const float sign = winding != 0 ? winding : windingSign(verts, count);
  for (int i = 0, j = count - 1; i < count; j = i++) {
    if (orient(verts[j], verts[i], p) * sign < -kOnEdgeEpsilon) return false;
  }
  return true;
}
/// pointInPolyXZ on `poly`'s vertices read in place from the tile (no copy; the same test),
/// for a search that only asks whether p lies over the polygon.
inline bool pointInPolyXZ(const TileData& tile, const Poly& poly, float winding, const Vec3& p) {
  const int count = poly.vertCount < kMaxVerts ? poly.vertCount : kMaxVerts;
  const Vec3* tileVerts = tile.verts.data();
  if (winding == 0) {
    Vec3 verts[kMaxVerts];
    return pointInPolyXZ(verts, polyVerts(tile, poly, verts), winding, p);
  }
  for (int i = 0, j = count - 1; i < count; j = i++) {
    if (orient(tileVerts[poly.verts[j]], tileVerts[poly.verts[i]], p) * winding < -kOnEdgeEpsilon) return false;
  }
  return true;
}
/// Closest point to p on segment a-b in XZ; `t` receives its parameter 0..1; y interpolated.
Vec3 closestOnSegmentXZ(const Vec3& a, const Vec3& b, const Vec3& p, float& t);
/// Squared XZ distance from p to segment a-b.
float distSqToSegmentXZ(const Vec3& a, const Vec3& b, const Vec3& p);
/// Closest point to p on the polygon boundary in XZ (y interpolated along the edge).
Vec3 closestOnPolyBoundaryXZ(const Vec3* verts, int count, const Vec3& p);
/// See detail::DetailTriRange (mesh_tile.h: every resident tile keeps one per detail triangle).
using DetailTriRange = detail::DetailTriRange;
/// The DetailTriRange of triangle abc.
DetailTriRange detailTriRange(const Vec3& a, const Vec3& b, const Vec3& c);
/// The DetailTriRange of every detail triangle of `tile`, in TileData::detailTris order.
std::vector<DetailTriRange> detailTriRanges(const TileData& tile);
/// Sub-meshes with at least this many detail triangles get a DetailTriGrid.
inline constexpr uint32_t kDetailGridMinTris = 16;
/// The detail lookup of `tile` (see detail::DetailLookup): every triangle's range, and a grid
/// for each sub-mesh of kDetailGridMinTris triangles or more, about one cell a triangle.
detail::DetailLookup buildDetailLookup(const TileData& tile);

/// Height of the surface of polygon `polyIndex` at (x, z): detail triangles when present, else
/// the polygon's own fan. False when (x, z) lies outside every triangle. The tile must have
/// passed validateTile (every NavMesh tile has): detail indices are not checked again.
/// `lookup` (buildDetailLookup of the tile, or null) lets the lookup skip far triangles
/// unread; the answer is the same either way (the first triangle in order that holds the point).
bool surfaceHeight(const TileData& tile, uint32_t polyIndex, float x, float z, float& heightM,
                   const detail::DetailLookup* lookup = nullptr);
/// The box of polygon `polyIndex`'s vertices and detail vertices (its whole surface).
Aabb polySurfaceBox(const TileData& tile, uint32_t polyIndex);

}  // namespace nav::runtime::geo
