/// @file tile_cut_provisional.cpp
/// PROVISIONAL cutTile, until the real polygon cutter (branch h-cut, src/tile_cut*.cpp) lands:
/// it removes every polygon whose XZ outline overlaps a footprint and whose height range meets
/// the footprint's, instead of cutting the polygon along the footprint. Conservative (more
/// surface goes than the footprint covers), consistent (internal neighbours remapped, edges to a
/// removed polygon become walls, detail meshes kept, BV tree dropped: the runtime then scans).

#include <algorithm>
#include <limits>

#include "nav/dynamic/tile_cut.h"

namespace nav::dynamic {

namespace {

/// Projections of `points` on the axis (ax, az): [min, max].
template <typename Points>
std::pair<float, float> project(const Points& points, float ax, float az) {
  float lo = std::numeric_limits<float>::max();
  float hi = std::numeric_limits<float>::lowest();
  for (const Vec3& p : points) {
    const float d = p.x * ax + p.z * az;
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  return {lo, hi};
}

/// True when some edge normal of `edges` separates the two convex outlines in XZ.
bool separatedByEdgesOf(const std::vector<Vec3>& edges, const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  for (size_t i = 0; i < edges.size(); ++i) {
    const Vec3& p = edges[i];
    const Vec3& q = edges[(i + 1) % edges.size()];
    const float ax = q.z - p.z;
    const float az = p.x - q.x;
    const auto [aLo, aHi] = project(a, ax, az);
    const auto [bLo, bHi] = project(b, ax, az);
    if (aHi <= bLo || bHi <= aLo) return true;
  }
  return false;
}

bool overlaps(const std::vector<Vec3>& poly, const Footprint& footprint) {
  float lowY = std::numeric_limits<float>::max();
  float highY = std::numeric_limits<float>::lowest();
  for (const Vec3& p : poly) {
    lowY = std::min(lowY, p.y);
    highY = std::max(highY, p.y);
  }
  if (highY < footprint.minYM || lowY > footprint.maxYM) return false;
  return !separatedByEdgesOf(poly, poly, footprint.outline) &&
         !separatedByEdgesOf(footprint.outline, poly, footprint.outline);
}

std::vector<Vec3> outlineOf(const TileData& tile, const Poly& poly) {
  std::vector<Vec3> points;
  for (int i = 0; i < poly.vertCount; ++i) points.push_back(tile.verts[poly.verts[i]]);
  return points;
}

}  // namespace

Result<TileData> cutTile(const TileData& tile, std::span<const Footprint> footprints, const CutParams&) {
  if (footprints.empty()) return tile;
  std::vector<int32_t> newIndex(tile.polys.size(), -1);
  int32_t kept = 0;
  for (size_t p = 0; p < tile.polys.size(); ++p) {
    const std::vector<Vec3> outline = outlineOf(tile, tile.polys[p]);
    const bool hit =
        std::any_of(footprints.begin(), footprints.end(), [&](const Footprint& f) { return overlaps(outline, f); });
    if (!hit) newIndex[p] = kept++;
  }
  TileData out = tile;
  out.polys.clear();
  out.detailMeshes.clear();
  out.bvTree.clear();
  for (size_t p = 0; p < tile.polys.size(); ++p) {
    if (newIndex[p] < 0) continue;
    Poly poly = tile.polys[p];
    for (int e = 0; e < poly.vertCount; ++e) {
      if (!isInternal(poly.neighbours[e])) continue;
      const int32_t to = newIndex[poly.neighbours[e] - 1];
      poly.neighbours[e] = to < 0 ? kEdgeWall : edgeToPoly(static_cast<uint32_t>(to));
    }
    out.polys.push_back(poly);
    if (!tile.detailMeshes.empty()) out.detailMeshes.push_back(tile.detailMeshes[p]);
  }
  if (out.detailMeshes.empty()) {  // every polygon went (or there was no detail)
    out.detailVerts.clear();
    out.detailTris.clear();
  }
  return out;
}

}  // namespace nav::dynamic
