/// @file detail_mesh.cpp
/// Pipeline stage "detail", after Recast's rcBuildPolyMeshDetail (Mononen): per polygon, a height
/// patch is read from the compact heightfield (spans of the polygon's region, gaps filled from
/// their neighbours); every polygon edge is sampled and simplified in a canonical direction (so a
/// shared edge gets the same samples from both sides); the hull is triangulated; then interior grid
/// samples are inserted greedily, worst height error first, until every sample is within the
/// maximum error. Insertion keeps the triangulation Delaunay with Lawson edge flips.

#include "detail_mesh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "mesh_geometry.h"

namespace nav::bake {
namespace {

/// Most vertices in one polygon's detail mesh (indices are 8-bit).
constexpr size_t kMaxDetailVerts = 127;
/// Most samples along one polygon edge.
constexpr int kMaxEdgeSamples = 64;
constexpr int32_t kUnsetHeight = std::numeric_limits<int32_t>::min();

/// A point in the heightfield's frame, metres (x, z from the origin's corner, y above origin.y).
struct LocalPoint {
  double x = 0, y = 0, z = 0;
};

/// Floor heights (cell heights) of the cells under one polygon.
struct HeightPatch {
  int32_t minX = 0, minZ = 0, width = 0, depth = 0;
  std::vector<int32_t> heights;
};

/// Floor of the span of `region` in `cell` nearest `targetY`, or kUnsetHeight.
int32_t pickSpanHeight(const CompactHeightfield& chf, const CompactCell& cell, uint16_t region, double targetY) {
  if (cell.spanCount == 1) {  // the common case: one floor in the column
    return chf.regions[cell.firstSpan] == region ? chf.spans[cell.firstSpan].floorY : kUnsetHeight;
  }
  int32_t best = kUnsetHeight;
  double bestDistance = 0;
  for (uint32_t s = cell.firstSpan; s < cell.firstSpan + cell.spanCount; ++s) {
    if (chf.regions[s] != region) continue;
    const double distance = std::abs(chf.spans[s].floorY - targetY);
    if (best == kUnsetHeight || distance < bestDistance) { best = chf.spans[s].floorY; bestDistance = distance; }
  }
  return best;
}

/// Fills unset cells from the nearest set cell (breadth first from every set cell at once, in
/// index order; neighbours in direction order -x, +z, +x, -z). Set cells with no unset
/// neighbour would spread nothing, so the queue starts with the others only.
void fillGaps(HeightPatch& patch, int32_t fallback) {
  const int32_t width = patch.width, depth = patch.depth;
  int32_t* heights = patch.heights.data();
  const auto unset = [&](int32_t i) { return heights[i] == kUnsetHeight; };
  std::vector<int32_t> queue;
  size_t unsetCount = 0;
  for (int32_t z = 0; z < depth; ++z) {
    for (int32_t x = 0; x < width; ++x) {
      const int32_t i = x + z * width;
      if (unset(i)) {
        ++unsetCount;
      } else if ((x > 0 && unset(i - 1)) || (z + 1 < depth && unset(i + width)) ||
                 (x + 1 < width && unset(i + 1)) || (z > 0 && unset(i - width))) {
        queue.push_back(i);
      }
    }
  }
  if (unsetCount == patch.heights.size()) {
    std::fill(patch.heights.begin(), patch.heights.end(), fallback);
    return;
  }
  size_t filled = 0;
  auto visit = [&](int32_t from, int32_t to) {
    if (!unset(to)) return;
    heights[to] = heights[from];
    ++filled;
    queue.push_back(to);
  };
  for (size_t head = 0; head < queue.size() && filled < unsetCount; ++head) {
    const int32_t i = queue[head];
    const int32_t z = i / width, x = i - z * width;
    if (x > 0) visit(i, i - 1);
    if (z + 1 < depth) visit(i, i + width);
    if (x + 1 < width) visit(i, i + 1);
    if (z > 0) visit(i, i - width);
  }
}

HeightPatch readHeightPatch(const CompactHeightfield& chf, const PolyMesh& mesh, const MeshPoly& poly) {
  int32_t minX = chf.width, minZ = chf.depth, maxX = 0, maxZ = 0;
  double meanY = 0;
  for (int i = 0; i < poly.vertCount; ++i) {
    const MeshVertex& v = mesh.verts[poly.verts[i]];
    minX = std::min(minX, v.x);
    maxX = std::max(maxX, v.x);
    minZ = std::min(minZ, v.z);
    maxZ = std::max(maxZ, v.z);
    meanY += v.y;
  }
  meanY /= poly.vertCount;
  HeightPatch patch;
  patch.minX = std::max(0, minX - 1);
  patch.minZ = std::max(0, minZ - 1);
  patch.width = std::min(chf.width, maxX + 1) - patch.minX;
  patch.depth = std::min(chf.depth, maxZ + 1) - patch.minZ;
  patch.width = std::max(patch.width, 1);
  patch.depth = std::max(patch.depth, 1);
  patch.heights.assign(size_t(patch.width) * patch.depth, kUnsetHeight);
  // Cells past the heightfield's edge stay unset.
  const int32_t readWidth = std::min(patch.width, chf.width - patch.minX);
  const int32_t readDepth = std::min(patch.depth, chf.depth - patch.minZ);
  for (int32_t z = 0; z < readDepth; ++z) {
    const CompactCell* row = chf.cells.data() + chf.cellIndex(patch.minX, patch.minZ + z);
    int32_t* heights = patch.heights.data() + size_t(z) * patch.width;
    for (int32_t x = 0; x < readWidth; ++x) heights[x] = pickSpanHeight(chf, row[x], poly.region, meanY);
  }
  fillGaps(patch, int32_t(std::lround(meanY)));
  return patch;
}

/// Heightfield floor under local point (x, z), metres.
double sampleHeight(const HeightPatch& patch, const CompactHeightfield& chf, double x, double z) {
  const auto cx = int32_t(std::floor(x / chf.cellSizeM + 1e-6)) - patch.minX;
  const auto cz = int32_t(std::floor(z / chf.cellSizeM + 1e-6)) - patch.minZ;
  const int32_t ix = std::clamp(cx, 0, patch.width - 1), iz = std::clamp(cz, 0, patch.depth - 1);
  return patch.heights[ix + iz * patch.width] * double(chf.cellHeightM);
}

// --- the triangulation ------------------------------------------------------------------------

/// A detail triangulation under construction: points (the polygon's first) and triangles.
struct Triangulation {
  std::vector<LocalPoint> points;
  std::vector<uint8_t> edgeMask;  ///< per point: bit e set when it lies on polygon edge e
  std::vector<std::array<int, 3>> tris;
  std::vector<int> touched;  ///< triangles written since the caller last cleared it

  void setTri(int index, std::array<int, 3> tri) {
    tris[size_t(index)] = tri;
    touched.push_back(index);
  }
  void addTri(std::array<int, 3> tri) {
    touched.push_back(int(tris.size()));
    tris.push_back(tri);
  }
};

/// Index of the triangle holding edge b -> a (the twin of a -> b), and the third vertex, or -1.
int findTwin(const Triangulation& t, int a, int b, int& third) {
  for (size_t i = 0; i < t.tris.size(); ++i) {
    const auto& tri = t.tris[i];
    for (int k = 0; k < 3; ++k) {
      if (tri[k] == b && tri[(k + 1) % 3] == a) { third = tri[(k + 2) % 3]; return int(i); }
    }
  }
  return -1;
}

bool insideCircumcircle(const LocalPoint& a, const LocalPoint& b, const LocalPoint& c, const LocalPoint& p) {
  const double bx = b.x - a.x, bz = b.z - a.z, cx = c.x - a.x, cz = c.z - a.z;
  const double d = 2 * (bx * cz - bz * cx);
  if (std::abs(d) < 1e-12) return false;
  const double ux = (cz * (bx * bx + bz * bz) - bz * (cx * cx + cz * cz)) / d;
  const double uz = (bx * (cx * cx + cz * cz) - cx * (bx * bx + bz * bz)) / d;
  const double radiusSquared = ux * ux + uz * uz;
  const double px = p.x - a.x - ux, pz = p.z - a.z - uz;
  return px * px + pz * pz < radiusSquared * (1 - 1e-9);
}

/// Lawson flips from the edges opposite the new point `p` until the mesh is locally Delaunay.
void legalize(Triangulation& t, int p, std::vector<std::pair<int, int>> edges) {
  size_t guard = 0;
  while (!edges.empty() && guard++ < 4096) {
    const auto [u, v] = edges.back();
    edges.pop_back();
    int q = -1;
    const int twin = findTwin(t, u, v, q);
    if (twin < 0) continue;  // a hull edge: never flipped
    if (!insideCircumcircle(t.points[u], t.points[v], t.points[p], t.points[q])) continue;
    int self = -1;  // the last triangle u -> v -> p: searched from the back, first hit wins
    for (size_t i = t.tris.size(); i-- > 0 && self < 0;) {
      const auto& tri = t.tris[i];
      for (int k = 0; k < 3; ++k) {
        if (tri[k] == u && tri[(k + 1) % 3] == v && tri[(k + 2) % 3] == p) self = int(i);
      }
    }
    if (self < 0) continue;
    t.setTri(self, {u, q, p});
    t.setTri(twin, {q, v, p});
    edges.push_back({u, q});
    edges.push_back({q, v});
  }
}

/// Inserts point `p` (already in t.points) into the triangulation; false when it lies outside or
/// on an existing vertex.
bool insertPoint(Triangulation& t, int p) {
  const LocalPoint& pt = t.points[size_t(p)];
  constexpr double kEps = 1e-9;
  for (size_t i = 0; i < t.tris.size(); ++i) {
    const auto tri = t.tris[i];
    const LocalPoint& a = t.points[size_t(tri[0])];
    const LocalPoint& b = t.points[size_t(tri[1])];
    const LocalPoint& c = t.points[size_t(tri[2])];
    const double w[3] = {cross2(b, c, pt), cross2(c, a, pt), cross2(a, b, pt)};  // opposite vertex k
    if (w[0] < -kEps || w[1] < -kEps || w[2] < -kEps) continue;
    const int onEdges = int(std::abs(w[0]) <= kEps) + int(std::abs(w[1]) <= kEps) + int(std::abs(w[2]) <= kEps);
    if (onEdges >= 2) return false;  // on a vertex
    if (onEdges == 0) {
      t.setTri(int(i), {tri[0], tri[1], p});
      t.addTri({tri[1], tri[2], p});
      t.addTri({tri[2], tri[0], p});
      legalize(t, p, {{tri[0], tri[1]}, {tri[1], tri[2]}, {tri[2], tri[0]}});
      return true;
    }
    // On the edge opposite vertex k: split this triangle and its twin (if any) in two.
    const int k = std::abs(w[0]) <= kEps ? 0 : (std::abs(w[1]) <= kEps ? 1 : 2);
    const int apex = tri[k], e0 = tri[(k + 1) % 3], e1 = tri[(k + 2) % 3];
    int other = -1;
    const int twin = findTwin(t, e0, e1, other);
    t.setTri(int(i), {apex, e0, p});
    t.addTri({e1, apex, p});
    std::vector<std::pair<int, int>> edges = {{apex, e0}, {e1, apex}};
    if (twin >= 0) {
      t.setTri(twin, {other, e1, p});
      t.addTri({e0, other, p});
      edges.push_back({other, e1});
      edges.push_back({e0, other});
    }
    legalize(t, p, edges);
    return true;
  }
  return false;
}

/// Interpolated height at (x, z) if triangle `index` contains the point.
std::optional<double> heightInTriangle(const Triangulation& t, int index, const LocalPoint& pt) {
  const auto& tri = t.tris[size_t(index)];
  const LocalPoint& a = t.points[size_t(tri[0])];
  const LocalPoint& b = t.points[size_t(tri[1])];
  const LocalPoint& c = t.points[size_t(tri[2])];
  const double area = cross2(a, b, c);
  if (area <= 0) return std::nullopt;
  const double wa = cross2(b, c, pt) / area, wb = cross2(c, a, pt) / area, wc = cross2(a, b, pt) / area;
  if (wa < -1e-9 || wb < -1e-9 || wc < -1e-9) return std::nullopt;
  return wa * a.y + wb * b.y + wc * c.y;
}

/// An interior sample: where it is, which triangle holds it and how far the surface is off there.
struct Candidate {
  LocalPoint point;
  int tri = -1;         ///< containing triangle, -1 when outside the triangulation
  double error = 0;     ///< |surface height - sampled height|
  bool used = false;    ///< inserted (or tried)
};

/// Finds the candidate's triangle among `triangles` and updates its error.
template <class Indices>
void locate(const Triangulation& t, Candidate& c, const Indices& triangles) {
  c.tri = -1;
  c.error = 0;
  for (int index : triangles) {
    if (const std::optional<double> h = heightInTriangle(t, index, c.point)) {
      c.tri = index;
      c.error = std::abs(*h - c.point.y);
      return;
    }
  }
}

/// 0, 1, .. count-1, for locate() over every triangle.
std::vector<int> allTriangles(const Triangulation& t) {
  std::vector<int> all(t.tris.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = int(i);
  return all;
}

// --- hull -------------------------------------------------------------------------------------

/// Samples of edge a -> b kept by the error rule, in a -> b order, endpoints excluded.
std::vector<LocalPoint> edgeSamples(LocalPoint a, LocalPoint b, const HeightPatch& patch, const CompactHeightfield& chf,
                                    double sampleDistM, double maxErrorM) {
  const bool swapped = b.x < a.x || (b.x == a.x && b.z < a.z);
  if (swapped) std::swap(a, b);
  const double length = std::hypot(b.x - a.x, b.z - a.z);
  const int segments = std::clamp(int(std::floor(length / sampleDistM)), 1, kMaxEdgeSamples);
  std::vector<LocalPoint> samples(size_t(segments) + 1);
  for (int k = 0; k <= segments; ++k) {
    const double u = double(k) / segments;
    LocalPoint& s = samples[size_t(k)];
    s.x = a.x + (b.x - a.x) * u;
    s.z = a.z + (b.z - a.z) * u;
    s.y = (k == 0) ? a.y : (k == segments ? b.y : sampleHeight(patch, chf, s.x, s.z));
  }
  std::vector<int> kept = {0, segments};
  for (size_t i = 0; i + 1 < kept.size();) {
    const int lo = kept[i], hi = kept[i + 1];
    double worst = 0;
    int worstIndex = -1;
    for (int k = lo + 1; k < hi; ++k) {
      const double u = double(k - lo) / (hi - lo);
      const double error = std::abs(samples[size_t(k)].y - (samples[size_t(lo)].y * (1 - u) + samples[size_t(hi)].y * u));
      if (error > worst) { worst = error; worstIndex = k; }
    }
    if (worstIndex >= 0 && worst > maxErrorM) kept.insert(kept.begin() + long(i) + 1, worstIndex);
    else ++i;
  }
  std::vector<LocalPoint> out;
  for (size_t i = 1; i + 1 < kept.size(); ++i) out.push_back(samples[size_t(kept[i])]);
  if (swapped) std::reverse(out.begin(), out.end());
  return out;
}

/// Ear-clips the convex hull ring (collinear points allowed), shortest diagonal first.
void triangulateHull(Triangulation& t, std::vector<int> ring) {
  while (ring.size() > 3) {
    size_t best = ring.size();
    double bestLength = 0;
    for (size_t i = 0; i < ring.size(); ++i) {
      const LocalPoint& prev = t.points[size_t(ring[(i + ring.size() - 1) % ring.size()])];
      const LocalPoint& at = t.points[size_t(ring[i])];
      const LocalPoint& next = t.points[size_t(ring[(i + 1) % ring.size()])];
      if (cross2(prev, at, next) <= 1e-12) continue;
      const double length = std::hypot(next.x - prev.x, next.z - prev.z);
      if (best == ring.size() || length < bestLength) { best = i; bestLength = length; }
    }
    if (best == ring.size()) return;  // the rest is collinear
    const size_t prev = (best + ring.size() - 1) % ring.size(), next = (best + 1) % ring.size();
    t.tris.push_back({ring[prev], ring[best], ring[next]});
    ring.erase(ring.begin() + long(best));
  }
  const LocalPoint& a = t.points[size_t(ring[0])];
  const LocalPoint& b = t.points[size_t(ring[1])];
  const LocalPoint& c = t.points[size_t(ring[2])];
  if (cross2(a, b, c) > 1e-12) t.tris.push_back({ring[0], ring[1], ring[2]});
}

double distanceToPolygonEdges(const std::vector<LocalPoint>& polygon, const LocalPoint& p) {
  double best = 1e30;
  for (size_t i = 0; i < polygon.size(); ++i) {
    best = std::min(best, distanceToSegmentSqXZ(p, polygon[i], polygon[(i + 1) % polygon.size()]));
  }
  return std::sqrt(best);
}

bool insideConvex(const std::vector<LocalPoint>& polygon, const LocalPoint& p) {
  for (size_t i = 0; i < polygon.size(); ++i) {
    if (cross2(polygon[i], polygon[(i + 1) % polygon.size()], p) <= 0) return false;
  }
  return true;
}

/// Inserts interior grid samples, worst height error first, until all are within maxErrorM.
void addInteriorSamples(Triangulation& t, const std::vector<LocalPoint>& polygon, const HeightPatch& patch,
                        const CompactHeightfield& chf, double sampleDistM, double maxErrorM) {
  double minX = 1e30, minZ = 1e30, maxX = -1e30, maxZ = -1e30;
  for (const LocalPoint& v : polygon) {
    minX = std::min(minX, v.x); maxX = std::max(maxX, v.x);
    minZ = std::min(minZ, v.z); maxZ = std::max(maxZ, v.z);
  }
  std::vector<Candidate> candidates;
  const auto x0 = int64_t(std::floor(minX / sampleDistM)), x1 = int64_t(std::ceil(maxX / sampleDistM));
  const auto z0 = int64_t(std::floor(minZ / sampleDistM)), z1 = int64_t(std::ceil(maxZ / sampleDistM));
  for (int64_t gz = z0; gz <= z1; ++gz) {
    for (int64_t gx = x0; gx <= x1; ++gx) {
      LocalPoint p{double(gx) * sampleDistM, 0, double(gz) * sampleDistM};
      if (!insideConvex(polygon, p) || distanceToPolygonEdges(polygon, p) < sampleDistM * 0.5) continue;
      p.y = sampleHeight(patch, chf, p.x, p.z);
      candidates.push_back({p});
    }
  }
  const std::vector<int> all = allTriangles(t);
  for (Candidate& c : candidates) locate(t, c, all);
  std::vector<bool> changed;
  while (t.points.size() < kMaxDetailVerts) {
    double worst = maxErrorM;
    Candidate* pick = nullptr;
    for (Candidate& c : candidates) {
      if (!c.used && c.error > worst) { worst = c.error; pick = &c; }
    }
    if (pick == nullptr) return;
    pick->used = true;
    t.points.push_back(pick->point);
    t.edgeMask.push_back(0);
    t.touched.clear();
    if (!insertPoint(t, int(t.points.size()) - 1)) {
      t.points.pop_back();
      t.edgeMask.pop_back();
      continue;
    }
    // Only candidates in rewritten triangles moved; they now lie in one of the rewritten ones.
    changed.assign(t.tris.size(), false);
    for (int index : t.touched) changed[size_t(index)] = true;
    for (Candidate& c : candidates) {
      if (!c.used && c.tri >= 0 && changed[size_t(c.tri)]) locate(t, c, t.touched);
    }
  }
}

/// The detail triangulation of one polygon, in the heightfield's local frame.
Triangulation triangulatePoly(const PolyMesh& mesh, const MeshPoly& poly, const CompactHeightfield& chf,
                              const DetailParams& params) {
  Triangulation t;
  std::vector<LocalPoint> polygon;
  for (int i = 0; i < poly.vertCount; ++i) {
    const MeshVertex& v = mesh.verts[poly.verts[i]];
    polygon.push_back({v.x * double(chf.cellSizeM), v.y * double(chf.cellHeightM), v.z * double(chf.cellSizeM)});
    t.points.push_back(polygon.back());
    t.edgeMask.push_back(uint8_t((1u << i) | (1u << ((i + poly.vertCount - 1) % poly.vertCount))));
  }
  const double sampleDistM = double(params.sampleDistCells) * chf.cellSizeM;
  const double maxErrorM = double(params.maxErrorCellHeights) * chf.cellHeightM;
  std::vector<int> ring;
  HeightPatch patch;
  if (sampleDistM > 0) patch = readHeightPatch(chf, mesh, poly);
  for (int i = 0; i < poly.vertCount; ++i) {
    ring.push_back(i);
    if (sampleDistM <= 0) continue;
    const LocalPoint& a = polygon[size_t(i)];
    const LocalPoint& b = polygon[size_t((i + 1) % poly.vertCount)];
    for (const LocalPoint& s : edgeSamples(a, b, patch, chf, sampleDistM, maxErrorM)) {
      if (t.points.size() >= kMaxDetailVerts / 2) break;
      ring.push_back(int(t.points.size()));
      t.points.push_back(s);
      t.edgeMask.push_back(uint8_t(1u << i));
    }
  }
  triangulateHull(t, ring);
  if (sampleDistM > 0 && !t.tris.empty()) addInteriorSamples(t, polygon, patch, chf, sampleDistM, maxErrorM);
  return t;
}

uint8_t boundaryFlags(const Triangulation& t, const std::array<int, 3>& tri) {
  uint8_t flags = 0;
  for (int k = 0; k < 3; ++k) {
    if (t.edgeMask[size_t(tri[k])] & t.edgeMask[size_t(tri[(k + 1) % 3])]) flags |= uint8_t(1u << k);
  }
  return flags;
}

}  // namespace

Vec3 meshVertexToWorld(const CompactHeightfield& chf, const MeshVertex& v) {
  return {chf.origin.x + float(v.x) * chf.cellSizeM, chf.origin.y + float(v.y) * chf.cellHeightM,
          chf.origin.z + float(v.z) * chf.cellSizeM};
}

DetailMesh buildDetailMesh(const PolyMesh& mesh, const CompactHeightfield& chf, const DetailParams& params,
                           std::vector<std::string>& warnings) {
  DetailMesh out;
  out.subMeshes.reserve(mesh.polys.size());
  for (size_t p = 0; p < mesh.polys.size(); ++p) {
    const MeshPoly& poly = mesh.polys[p];
    Triangulation t = triangulatePoly(mesh, poly, chf, params);
    if (t.tris.empty()) {
      warnings.push_back("polygon " + std::to_string(p) + ": degenerate, detail mesh is a plain fan");
      t.points.resize(poly.vertCount);
      for (int i = 1; i + 1 < poly.vertCount; ++i) t.tris.push_back({0, i, i + 1});
    }
    DetailSubMesh sub;
    sub.vertBase = uint32_t(out.verts.size());
    sub.triBase = uint32_t(out.tris.size());
    sub.vertCount = uint16_t(t.points.size() - poly.vertCount);
    sub.triCount = uint16_t(t.tris.size());
    for (size_t i = poly.vertCount; i < t.points.size(); ++i) {
      const LocalPoint& lp = t.points[i];
      out.verts.push_back({chf.origin.x + float(lp.x), chf.origin.y + float(lp.y), chf.origin.z + float(lp.z)});
    }
    for (const auto& tri : t.tris) {
      DetailTri dt;
      for (int k = 0; k < 3; ++k) dt.v[k] = uint8_t(tri[size_t(k)]);
      dt.edgeFlags = boundaryFlags(t, tri);
      out.tris.push_back(dt);
    }
    out.subMeshes.push_back(sub);
  }
  return out;
}

}  // namespace nav::bake
