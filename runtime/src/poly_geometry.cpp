/// @file poly_geometry.cpp
/// XZ-plane geometry on convex polygons: point-in-convex-polygon by edge orientation,
/// closest points on segments, and heights by barycentric interpolation on triangles.

#include "poly_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ranges>
#include <span>
#include <utility>
#include <vector>

namespace nav::runtime::geo {

float signedAreaXZ(const Vec3* verts, int count) {
  float twiceArea = 0;
  for (int i = 1; i + 1 < count; ++i) twiceArea += orient(verts[0], verts[i], verts[i + 1]);
  return twiceArea * 0.5f;
}

float windingSign(const Vec3* verts, int count) { return signedAreaXZ(verts, count) >= 0 ? 1.0f : -1.0f; }

bool pointInPolyXZ(const Vec3* verts, int count, const Vec3& p) {
  return pointInPolyXZ(verts, count, windingSign(verts, count), p);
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
  // Find the nearest edge and its parameter first; interpolate the point (and its y) only once.
  float bestDistSq = std::numeric_limits<float>::max(), bestT = 0;
  int bestEdge = 0;
  for (int i = 0, j = count - 1; i < count; j = i++) {
    const Vec3& a = verts[j];
    const float dx = verts[i].x - a.x, dz = verts[i].z - a.z;
    const float lengthSq = dx * dx + dz * dz;
    float t = lengthSq > 0 ? ((p.x - a.x) * dx + (p.z - a.z) * dz) / lengthSq : 0.0f;
    t = std::clamp(t, 0.0f, 1.0f);
    const float ex = a.x + dx * t - p.x, ez = a.z + dz * t - p.z;
    const float distSq = ex * ex + ez * ez;
    if (distSq < bestDistSq) {
      bestDistSq = distSq;
      bestT = t;
      bestEdge = i;
    }
  }
  return lerp(verts[bestEdge == 0 ? count - 1 : bestEdge - 1], verts[bestEdge], bestT);
}

namespace {

/// Detail sub-meshes with at least this many triangles reject triangles by x range first (on
/// smaller ones the extra test costs more than it saves).
constexpr uint32_t kManyDetailTris = 8;

/// Barycentric tolerance of the inside test: a point this far outside an edge (as a fraction of
/// the triangle) still counts as inside, so that no point falls between two triangles.
constexpr float kInsideTolerance = 1e-4f;

/// False when coordinate v lies so far outside the range of u0, u1, u2 that no point with
/// barycentric weights >= -kInsideTolerance (at most two of them negative) can have it: such a
/// point lies at most 2 * kInsideTolerance * (max - min) outside. A cheap first reject for the
/// many detail triangles far from the point (margin doubled, plus 10 um, for rounding).
/// [lo - margin, hi + margin] of coordinates u0, u1, u2 (see nearTriangleRange).
std::pair<float, float> widenedRange(float u0, float u1, float u2) {
  const float lo = std::min({u0, u1, u2}), hi = std::max({u0, u1, u2});
  const float margin = 4 * kInsideTolerance * (hi - lo) + 1e-5f;
  return {lo - margin, hi + margin};
}

bool nearTriangleRange(float u0, float u1, float u2, float v) {
  const auto [lo, hi] = widenedRange(u0, u1, u2);
  return v >= lo && v <= hi;
}

/// Height at (x, z) on triangle abc when (x, z) lies inside it (within kInsideTolerance).
/// The weights are tested unnormalised (orient * sign against the tolerance times |area|), one
/// edge at a time, so a miss costs no division and usually one or two edges.
bool triangleHeight(const Vec3& a, const Vec3& b, const Vec3& c, float x, float z, float& heightM) {
  const float area = orient(a, b, c);
  const float sign = area >= 0 ? 1.0f : -1.0f;
  const float areaAbs = area * sign;
  if (areaAbs < 1e-12f) return false;
  const float slack = -kInsideTolerance * areaAbs;
  const Vec3 p{x, 0, z};
  const float wa = orient(b, c, p) * sign;
  if (wa < slack) return false;
  const float wb = orient(c, a, p) * sign;
  if (wb < slack) return false;
  const float wc = areaAbs - wa - wb;
  if (wc < slack) return false;
  heightM = (wa * a.y + wb * b.y + wc * c.y) / areaAbs;
  return true;
}

/// The vertices a polygon's detail triangles index (see DetailTri): index i below the polygon's
/// vertex count names the polygon's vertex i, a higher one the sub-mesh's extra vertex.
/// Holds plain pointers so that the triangle loop reads no vector or struct field twice.
struct DetailVertices {
  const Vec3* tileVerts;       ///< TileData::verts
  const uint16_t* polyVerts;   ///< Poly::verts
  const Vec3* extraVerts;      ///< the sub-mesh's first extra vertex in TileData::detailVerts
  uint32_t polyVertCount;      ///< Poly::vertCount

  const Vec3& operator[](uint8_t index) const {
    return index < polyVertCount ? tileVerts[polyVerts[index]] : extraVerts[index - polyVertCount];
  }
};

/// The cell of coordinate v along one axis of a DetailTriGrid: monotonic in v (a rounded
/// subtraction and product, then clamped), so every point of a range [lo, hi] falls in a cell
/// between those of lo and hi. v must be finite.
inline uint32_t gridCellOf(float v, float minV, float cellsPerM, uint16_t cells) {
  const float f = (v - minV) * cellsPerM;
  if (!(f > 0)) return 0;
  if (f >= static_cast<float>(cells)) return cells - 1u;
  return static_cast<uint32_t>(f);
}

/// The first of the listed triangles (local indices, ascending) whose range holds (x, z) and whose
/// inside test accepts it gives the height.
template <class Indices>
bool firstTriangleHeight(const DetailVertices& verts, const DetailTri* tris, const DetailTriRange* ranges,
                         Indices indices, float x, float z, float& heightM) {
  for (const uint32_t t : indices) {
    const DetailTriRange& r = ranges[t];
    if (x < r.minX || x > r.maxX || z < r.minZ || z > r.maxZ) continue;
    const DetailTri& tri = tris[t];
    if (triangleHeight(verts[tri.v[0]], verts[tri.v[1]], verts[tri.v[2]], x, z, heightM)) return true;
  }
  return false;
}

/// Height from the detail triangles of polygon `polyIndex` (a validated tile: every index in
/// range). With the tile's `lookup`, only the triangles of the point's grid cell (or, for a small
/// sub-mesh, those whose range holds the point) are read; without it a large sub-mesh rejects its
/// triangles by x range once their vertices are read. Either way the first triangle in order
/// that holds the point answers.
bool detailHeight(const TileData& tile, uint32_t polyIndex, float x, float z, float& heightM,
                  const detail::DetailLookup* lookup) {
  const Poly& poly = tile.polys[polyIndex];
  const DetailSubMesh& mesh = tile.detailMeshes[polyIndex];
  const DetailVertices verts{tile.verts.data(), poly.verts, tile.detailVerts.data() + mesh.vertBase, poly.vertCount};
  const DetailTri* tris = tile.detailTris.data() + mesh.triBase;
  if (lookup != nullptr) {
    const DetailTriRange* ranges = lookup->ranges.data() + mesh.triBase;
    const detail::DetailTriGrid& grid = lookup->grids[polyIndex];
    if (grid.cellsX == 0 || !std::isfinite(x) || !std::isfinite(z)) {
      return firstTriangleHeight(verts, tris, ranges, std::views::iota(0u, uint32_t{mesh.triCount}), x, z, heightM);
    }
    const uint32_t cell = grid.firstCell + gridCellOf(x, grid.minX, grid.cellsPerMX, grid.cellsX) +
                          gridCellOf(z, grid.minZ, grid.cellsPerMZ, grid.cellsZ) * grid.cellsX;
    const uint16_t* first = lookup->cellTris.data() + lookup->cellStart[cell];
    const uint16_t* last = lookup->cellTris.data() + lookup->cellStart[cell + 1];
    return firstTriangleHeight(verts, tris, ranges, std::span<const uint16_t>(first, last), x, z, heightM);
  }
  const bool rejectByRange = mesh.triCount >= kManyDetailTris;
  for (uint32_t t = 0; t < mesh.triCount; ++t) {
    const DetailTri& tri = tris[t];
    const Vec3 &a = verts[tri.v[0]], &b = verts[tri.v[1]], &c = verts[tri.v[2]];
    if (rejectByRange && !nearTriangleRange(a.x, b.x, c.x, x)) continue;
    if (triangleHeight(a, b, c, x, z, heightM)) return true;
  }
  return false;
}

/// The grid of one sub-mesh of `count` triangles whose ranges are `ranges`, its cells appended
/// to `lookup`: about one cell a triangle, at most 32 a side, shaped like the ranges' union.
detail::DetailTriGrid buildDetailGrid(const DetailTriRange* ranges, uint32_t count, detail::DetailLookup& lookup) {
  constexpr float kCellsPerTriangle = 1.0f;
  constexpr uint32_t kMaxCellsPerSide = 32;
  float minX = ranges[0].minX, maxX = ranges[0].maxX, minZ = ranges[0].minZ, maxZ = ranges[0].maxZ;
  for (uint32_t t = 1; t < count; ++t) {
    minX = std::min(minX, ranges[t].minX), maxX = std::max(maxX, ranges[t].maxX);
    minZ = std::min(minZ, ranges[t].minZ), maxZ = std::max(maxZ, ranges[t].maxZ);
  }
  const float sizeX = std::max(maxX - minX, 1e-3f), sizeZ = std::max(maxZ - minZ, 1e-3f);
  const float cellM = std::sqrt(sizeX * sizeZ / (kCellsPerTriangle * static_cast<float>(count)));
  detail::DetailTriGrid grid;
  // A validated tile has finite vertices, but a sub-mesh spanning most of the float range
  // overflows its size: no grid then (its lookups test every range).
  if (!std::isfinite(sizeX) || !std::isfinite(sizeZ) || !std::isfinite(cellM) || !(cellM > 0)) return grid;
  const auto cellsAlong = [&](float size) {
    return static_cast<uint16_t>(std::clamp(std::ceil(size / cellM), 1.0f, static_cast<float>(kMaxCellsPerSide)));
  };
  grid.minX = minX;
  grid.minZ = minZ;
  grid.cellsX = cellsAlong(sizeX);
  grid.cellsZ = cellsAlong(sizeZ);
  grid.cellsPerMX = static_cast<float>(grid.cellsX) / sizeX;
  grid.cellsPerMZ = static_cast<float>(grid.cellsZ) / sizeZ;
  grid.firstCell = static_cast<uint32_t>(lookup.cellStart.size());
  // Per cell, in triangle order: every triangle whose range overlaps the cell (by gridCellOf
  // of its range's ends, the same rounding a lookup uses), written straight into the lookup's
  // flat arrays (tiles are cooked on a swap's path): count, place each list's end, then fill
  // back to front, which leaves every cell's start behind and its list ascending.
  const auto forEachCellOf = [&](uint32_t t, auto&& fn) {
    const uint32_t x0 = gridCellOf(ranges[t].minX, minX, grid.cellsPerMX, grid.cellsX);
    const uint32_t x1 = gridCellOf(ranges[t].maxX, minX, grid.cellsPerMX, grid.cellsX);
    const uint32_t z0 = gridCellOf(ranges[t].minZ, minZ, grid.cellsPerMZ, grid.cellsZ);
    const uint32_t z1 = gridCellOf(ranges[t].maxZ, minZ, grid.cellsPerMZ, grid.cellsZ);
    for (uint32_t cz = z0; cz <= z1; ++cz) {
      for (uint32_t cx = x0; cx <= x1; ++cx) fn(cx + cz * grid.cellsX);
    }
  };
  const size_t cells = size_t{grid.cellsX} * grid.cellsZ;
  lookup.cellStart.resize(grid.firstCell + cells, 0);
  uint32_t* start = lookup.cellStart.data() + grid.firstCell;
  for (uint32_t t = 0; t < count; ++t) forEachCellOf(t, [&](uint32_t cell) { ++start[cell]; });
  auto end = static_cast<uint32_t>(lookup.cellTris.size());
  for (size_t cell = 0; cell < cells; ++cell) start[cell] = end += start[cell];
  lookup.cellTris.resize(end);
  for (uint32_t t = count; t-- > 0;) {
    forEachCellOf(t, [&](uint32_t cell) { lookup.cellTris[--start[cell]] = static_cast<uint16_t>(t); });
  }
  return grid;
}

}  // namespace

DetailTriRange detailTriRange(const Vec3& a, const Vec3& b, const Vec3& c) {
  const auto [minX, maxX] = widenedRange(a.x, b.x, c.x);
  const auto [minZ, maxZ] = widenedRange(a.z, b.z, c.z);
  return DetailTriRange{minX, maxX, minZ, maxZ};
}

std::vector<DetailTriRange> detailTriRanges(const TileData& tile) {
  std::vector<DetailTriRange> ranges(tile.detailTris.size());
  for (uint32_t p = 0; p < tile.polys.size() && p < tile.detailMeshes.size(); ++p) {
    const Poly& poly = tile.polys[p];
    const DetailSubMesh& mesh = tile.detailMeshes[p];
    const DetailVertices verts{tile.verts.data(), poly.verts, tile.detailVerts.data() + mesh.vertBase, poly.vertCount};
    for (uint32_t t = mesh.triBase; t < mesh.triBase + mesh.triCount; ++t) {
      const DetailTri& tri = tile.detailTris[t];
      ranges[t] = detailTriRange(verts[tri.v[0]], verts[tri.v[1]], verts[tri.v[2]]);
    }
  }
  return ranges;
}

detail::DetailLookup buildDetailLookup(const TileData& tile) {
  detail::DetailLookup lookup;
  lookup.ranges = detailTriRanges(tile);
  lookup.grids.resize(tile.polys.size());
  for (uint32_t p = 0; p < tile.polys.size() && p < tile.detailMeshes.size(); ++p) {
    const DetailSubMesh& mesh = tile.detailMeshes[p];
    if (mesh.triCount < kDetailGridMinTris) continue;
    lookup.grids[p] = buildDetailGrid(lookup.ranges.data() + mesh.triBase, mesh.triCount, lookup);
  }
  lookup.cellStart.push_back(static_cast<uint32_t>(lookup.cellTris.size()));
  return lookup;
}

bool surfaceHeight(const TileData& tile, uint32_t polyIndex, float x, float z, float& heightM,
                   const detail::DetailLookup* lookup) {
  if (polyIndex < tile.detailMeshes.size() && tile.detailMeshes[polyIndex].triCount > 0 &&
      detailHeight(tile, polyIndex, x, z, heightM, lookup)) {
    return true;
  }
  Vec3 verts[kMaxVerts];
  const int count = polyVerts(tile, tile.polys[polyIndex], verts);
  for (int i = 1; i + 1 < count; ++i) {
    if (triangleHeight(verts[0], verts[i], verts[i + 1], x, z, heightM)) return true;
  }
  return false;
}

Aabb polySurfaceBox(const TileData& tile, uint32_t polyIndex) {
  const Poly& poly = tile.polys[polyIndex];
  Aabb box;
  for (int i = 0; i < std::min<int>(poly.vertCount, kMaxVerts); ++i) box.expand(tile.verts[poly.verts[i]]);
  if (polyIndex < tile.detailMeshes.size()) {
    const DetailSubMesh& detail = tile.detailMeshes[polyIndex];
    for (uint32_t i = 0; i < detail.vertCount; ++i) box.expand(tile.detailVerts[detail.vertBase + i]);
  }
  return box;
}

}  // namespace nav::runtime::geo
