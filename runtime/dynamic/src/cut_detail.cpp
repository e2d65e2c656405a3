/// @file cut_detail.cpp
/// Detail meshes of cut polygons. An untouched polygon keeps its source's triangles (renumbered
/// when the T-junction repair inserted vertices: the triangles still cover the polygon, the new
/// vertices lie on their boundary edges). A cut piece is triangulated as a fan from a strict
/// corner (degenerate triangles of collinear runs skipped), then each detail vertex of its
/// source that lies inside it splits the triangle holding it in three, which keeps the surface
/// height exact at those samples; elsewhere the height is interpolated (docs/dynamic.md).

#include "cut_detail.h"

#include <array>
#include <cmath>

namespace nav::dynamic::detail {

namespace {

constexpr double kDegenerateM2 = 1e-6;  // twice the area; float positions round by ~1e-6 m
constexpr double kInsideMarginM = 1e-3;

/// Barycentric height of (x, z) on triangle abc; false when outside it (with a small tolerance).
bool triangleHeight(const Vec3& a, const Vec3& b, const Vec3& c, double x, double z, double& y) {
  const CutPoint p{x, 0, z, -1};
  const double area = orientXZ(a, b, c);
  if (std::fabs(area) < kDegenerateM2) return false;
  const double wa = orientXZ(b, c, p) / area, wb = orientXZ(c, a, p) / area, wc = orientXZ(a, b, p) / area;
  constexpr double kTolerance = -1e-6;
  if (wa < kTolerance || wb < kTolerance || wc < kTolerance) return false;
  y = wa * a.y + wb * b.y + wc * c.y;
  return true;
}

/// Vertex k of a detail triangle of input polygon `poly`.
const Vec3& detailVertex(const TileData& tile, const Poly& poly, const DetailSubMesh& sub, uint8_t k) {
  return k < poly.vertCount ? tile.verts[poly.verts[k]] : tile.detailVerts[sub.vertBase + k - poly.vertCount];
}

using Triangle = std::array<uint8_t, 4>;  // three local indices and the edge flags

/// The positions of a Fan polygon's local indices: its vertices, then its detail vertices.
struct FanMesh {
  std::vector<Vec3> points;
  std::vector<Triangle> tris;
  size_t polyCount = 0;
};

/// True when the segment between local points u and w runs along the polygon's boundary: its
/// quarter points all lie on some edge (a chord across a run of collinear vertices does; one
/// beside a very short edge does not).
bool onBoundary(const FanMesh& fan, uint8_t u, uint8_t w) {
  for (const double t : {0.25, 0.5, 0.75}) {
    const Vec3& a = fan.points[u];
    const Vec3& b = fan.points[w];
    const CutPoint q{a.x + (b.x - a.x) * t, 0, a.z + (b.z - a.z) * t, -1};
    bool onEdge = false;
    for (size_t e = 0; e < fan.polyCount && !onEdge; ++e) {
      double along = 0;
      onEdge = distToSegmentXZ(fan.points[e], fan.points[(e + 1) % fan.polyCount], q, along) < kOnBoundaryM;
    }
    if (!onEdge) return false;
  }
  return true;
}

/// The fan of the polygon from its sharpest-turning vertex; degenerate triangles (and slivers
/// that rounding turned the wrong way, at a vertex all but collinear with its neighbours) skipped.
void fanTriangles(FanMesh& fan, double winding) {
  const size_t n = fan.polyCount;
  size_t corner = 0;
  double best = -1;
  for (size_t i = 0; i < n; ++i) {
    const double turn = std::fabs(orientXZ(fan.points[(i + n - 1) % n], fan.points[i], fan.points[(i + 1) % n]));
    if (turn > best) {
      best = turn;
      corner = i;
    }
  }
  for (size_t i = 1; i + 1 < n; ++i) {
    const auto a = static_cast<uint8_t>(corner), b = static_cast<uint8_t>((corner + i) % n),
               c = static_cast<uint8_t>((corner + i + 1) % n);
    if (winding * orientXZ(fan.points[a], fan.points[b], fan.points[c]) < kDegenerateM2) continue;
    const auto flags = static_cast<uint8_t>((onBoundary(fan, a, b) ? 1 : 0) | (onBoundary(fan, b, c) ? 2 : 0) |
                                            (onBoundary(fan, c, a) ? 4 : 0));
    fan.tris.push_back(Triangle{a, b, c, flags});
  }
}

/// True when p lies inside the polygon, farther than kInsideMarginM from every edge.
bool deepInside(const FanMesh& fan, const Vec3& p, double winding) {
  for (size_t e = 0; e < fan.polyCount; ++e) {
    const Vec3& a = fan.points[e];
    const Vec3& b = fan.points[(e + 1) % fan.polyCount];
    const double length = std::hypot(double(b.x) - a.x, double(b.z) - a.z);
    if (length <= 0) continue;
    if (winding * orientXZ(a, b, p) / length < kInsideMarginM) return false;
  }
  return true;
}

/// Splits the triangle holding detail point `k` (strictly inside it) in three.
void splitAt(FanMesh& fan, uint8_t k) {
  const Vec3& p = fan.points[k];
  for (size_t t = 0; t < fan.tris.size(); ++t) {
    const Triangle tri = fan.tris[t];
    const Vec3 &a = fan.points[tri[0]], &b = fan.points[tri[1]], &c = fan.points[tri[2]];
    const double area = orientXZ(a, b, c);
    const double wa = orientXZ(b, c, p) / area, wb = orientXZ(c, a, p) / area, wc = orientXZ(a, b, p) / area;
    constexpr double kStrict = 1e-4;
    if (wa < kStrict || wb < kStrict || wc < kStrict) continue;
    fan.tris[t] = Triangle{tri[0], tri[1], k, static_cast<uint8_t>(tri[3] & 1)};
    fan.tris.push_back(Triangle{tri[1], tri[2], k, static_cast<uint8_t>((tri[3] >> 1) & 1)});
    fan.tris.push_back(Triangle{tri[2], tri[0], k, static_cast<uint8_t>((tri[3] >> 2) & 1)});
    return;
  }
}

void appendFan(const CutMesh& mesh, const CutPoly& poly, const TileData& original, TileData& out) {
  FanMesh fan;
  fan.polyCount = poly.verts.size();
  for (uint32_t v : poly.verts) fan.points.push_back(mesh.verts[v]);
  const double winding = twiceAreaXZ(fan.points) >= 0 ? 1.0 : -1.0;
  fanTriangles(fan, winding);
  const DetailSubMesh& sub = original.detailMeshes[poly.source];
  DetailSubMesh result{static_cast<uint32_t>(out.detailVerts.size()), static_cast<uint32_t>(out.detailTris.size()), 0,
                       0};
  for (uint32_t d = 0; d < sub.vertCount && result.vertCount < kMaxPieceDetailVerts; ++d) {
    const Vec3& p = original.detailVerts[sub.vertBase + d];
    if (!deepInside(fan, p, winding)) continue;
    fan.points.push_back(p);
    const size_t trisBefore = fan.tris.size();
    splitAt(fan, static_cast<uint8_t>(fan.points.size() - 1));
    if (fan.tris.size() == trisBefore) {  // on an inner edge: not needed for the surface
      fan.points.pop_back();
      continue;
    }
    out.detailVerts.push_back(p);
    ++result.vertCount;
  }
  for (const Triangle& tri : fan.tris) out.detailTris.push_back(DetailTri{{tri[0], tri[1], tri[2]}, tri[3]});
  result.triCount = static_cast<uint16_t>(fan.tris.size());
  out.detailMeshes.push_back(result);
}

/// The source's triangles and detail vertices, its vertex slots renumbered to `poly`'s.
void appendSourceDetail(const CutPoly& poly, const TileData& original, TileData& out) {
  const Poly& source = original.polys[poly.source];
  const DetailSubMesh& sub = original.detailMeshes[poly.source];
  std::array<uint8_t, kMaxVertsPerPoly> slotToLocal{};
  for (size_t i = 0; i < poly.sourceSlot.size(); ++i) {
    if (poly.sourceSlot[i] >= 0) slotToLocal[size_t(poly.sourceSlot[i])] = static_cast<uint8_t>(i);
  }
  const auto shift = static_cast<int>(poly.verts.size()) - source.vertCount;
  DetailSubMesh result{static_cast<uint32_t>(out.detailVerts.size()), static_cast<uint32_t>(out.detailTris.size()),
                       sub.vertCount, sub.triCount};
  for (uint32_t d = 0; d < sub.vertCount; ++d) out.detailVerts.push_back(original.detailVerts[sub.vertBase + d]);
  for (uint32_t t = 0; t < sub.triCount; ++t) {
    DetailTri tri = original.detailTris[sub.triBase + t];
    for (uint8_t& k : tri.v) k = k < source.vertCount ? slotToLocal[k] : static_cast<uint8_t>(k + shift);
    out.detailTris.push_back(tri);
  }
  out.detailMeshes.push_back(result);
}

}  // namespace

bool sourceSurfaceHeight(const TileData& tile, uint32_t poly, double x, double z, double& y) {
  const Poly& p = tile.polys[poly];
  if (poly < tile.detailMeshes.size()) {
    const DetailSubMesh& sub = tile.detailMeshes[poly];
    for (uint32_t t = sub.triBase; t < sub.triBase + sub.triCount; ++t) {
      const DetailTri& tri = tile.detailTris[t];
      if (triangleHeight(detailVertex(tile, p, sub, tri.v[0]), detailVertex(tile, p, sub, tri.v[1]),
                         detailVertex(tile, p, sub, tri.v[2]), x, z, y)) {
        return true;
      }
    }
  }
  for (int i = 1; i + 1 < p.vertCount; ++i) {
    if (triangleHeight(tile.verts[p.verts[0]], tile.verts[p.verts[i]], tile.verts[p.verts[i + 1]], x, z, y))
      return true;
  }
  return false;
}

void buildDetailMeshes(const CutMesh& mesh, const TileData& original, TileData& out) {
  if (original.detailMeshes.empty()) return;
  for (const CutPoly& poly : mesh.polys) {
    const size_t localCount = poly.verts.size() + original.detailMeshes[poly.source].vertCount;
    if (poly.detail == DetailPlan::Fan || localCount > 255) {
      appendFan(mesh, poly, original, out);
    } else {
      appendSourceDetail(poly, original, out);
    }
  }
}

}  // namespace nav::dynamic::detail
