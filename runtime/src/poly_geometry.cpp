/// @file poly_geometry.cpp
/// XZ-plane geometry on convex polygons: point-in-convex-polygon by edge orientation,
/// closest points on segments, and heights by barycentric interpolation on triangles.

#include "poly_geometry.h"

#include <algorithm>
#include <limits>

namespace nav::runtime::geo {

int polyVerts(const TileData& tile, const Poly& poly, Vec3 (&out)[kMaxVerts]) {
  const int count = std::min<int>(poly.vertCount, kMaxVerts);
  for (int i = 0; i < count; ++i) out[i] = tile.verts[poly.verts[i]];
  return count;
}

float signedAreaXZ(const Vec3* verts, int count) {
  float twiceArea = 0;
  for (int i = 1; i + 1 < count; ++i) twiceArea += orient(verts[0], verts[i], verts[i + 1]);
  return twiceArea * 0.5f;
}

float windingSign(const Vec3* verts, int count) { return signedAreaXZ(verts, count) >= 0 ? 1.0f : -1.0f; }

bool pointInPolyXZ(const Vec3* verts, int count, const Vec3& p) { return pointInPolyXZ(verts, count, 0.0f, p); }

bool pointInPolyXZ(const Vec3* verts, int count, float winding, const Vec3& p) {
  const float sign = winding != 0 ? winding : windingSign(verts, count);
  constexpr float kEpsilon = 1e-6f;
  for (int i = 0, j = count - 1; i < count; j = i++) {
    if (orient(verts[j], verts[i], p) * sign < -kEpsilon) return false;
  }
  return true;
}

Vec3 closestOnSegmentXZ(const Vec3& a, const Vec3& b, const Vec3& p, float& t) {
  const float dx = b.x - a.x, dz = b.z - a.z;
  const float lengthSq = dx * dx + dz * dz;
  t = lengthSq > 0 ? ((p.x - a.x) * dx + (p.z - a.z) * dz) / lengthSq : 0.0f;
  t = std::clamp(t, 0.0f, 1.0f);
  return lerp(a, b, t);
}

float distSqToSegmentXZ(const Vec3& a, const Vec3& b, const Vec3& p) {
  float t = 0;
  return distSqXZ(closestOnSegmentXZ(a, b, p, t), p);
}

Vec3 closestOnPolyBoundaryXZ(const Vec3* verts, int count, const Vec3& p) {
  Vec3 best = verts[0];
  float bestDistSq = std::numeric_limits<float>::max();
  for (int i = 0, j = count - 1; i < count; j = i++) {
    float t = 0;
    const Vec3 q = closestOnSegmentXZ(verts[j], verts[i], p, t);
    const float d = distSqXZ(q, p);
    if (d < bestDistSq) {
      bestDistSq = d;
      best = q;
    }
  }
  return best;
}

namespace {

/// Height at (x, z) on triangle abc when (x, z) lies inside it (with a small tolerance).
bool triangleHeight(const Vec3& a, const Vec3& b, const Vec3& c, float x, float z, float& heightM) {
  const float area = orient(a, b, c);
  if (std::fabs(area) < 1e-12f) return false;
  const Vec3 p{x, 0, z};
  const float wa = orient(b, c, p) / area;
  const float wb = orient(c, a, p) / area;
  const float wc = 1.0f - wa - wb;
  constexpr float kTolerance = -1e-4f;
  if (wa < kTolerance || wb < kTolerance || wc < kTolerance) return false;
  heightM = wa * a.y + wb * b.y + wc * c.y;
  return true;
}

/// Vertex `index` of a detail triangle of polygon `poly` (see DetailTri).
bool detailVertex(const TileData& tile, const Poly& poly, const DetailSubMesh& mesh, uint8_t index, Vec3& out) {
  if (index < poly.vertCount) {
    out = tile.verts[poly.verts[index]];
    return true;
  }
  const size_t extra = mesh.vertBase + (index - poly.vertCount);
  if (extra >= tile.detailVerts.size()) return false;
  out = tile.detailVerts[extra];
  return true;
}

bool detailHeight(const TileData& tile, uint32_t polyIndex, float x, float z, float& heightM) {
  const Poly& poly = tile.polys[polyIndex];
  const DetailSubMesh& mesh = tile.detailMeshes[polyIndex];
  for (uint32_t t = 0; t < mesh.triCount; ++t) {
    const size_t triIndex = mesh.triBase + t;
    if (triIndex >= tile.detailTris.size()) return false;
    const DetailTri& tri = tile.detailTris[triIndex];
    Vec3 a, b, c;
    if (!detailVertex(tile, poly, mesh, tri.v[0], a) || !detailVertex(tile, poly, mesh, tri.v[1], b) ||
        !detailVertex(tile, poly, mesh, tri.v[2], c)) {
      return false;
    }
    if (triangleHeight(a, b, c, x, z, heightM)) return true;
  }
  return false;
}

}  // namespace

bool surfaceHeight(const TileData& tile, uint32_t polyIndex, float x, float z, float& heightM) {
  if (polyIndex < tile.detailMeshes.size() && tile.detailMeshes[polyIndex].triCount > 0 &&
      detailHeight(tile, polyIndex, x, z, heightM)) {
    return true;
  }
  Vec3 verts[kMaxVerts];
  const int count = polyVerts(tile, tile.polys[polyIndex], verts);
  for (int i = 1; i + 1 < count; ++i) {
    if (triangleHeight(verts[0], verts[i], verts[i + 1], x, z, heightM)) return true;
  }
  return false;
}

}  // namespace nav::runtime::geo
