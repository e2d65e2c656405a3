/// @file random_point.cpp
/// Seeded random points on the mesh. A polygon is chosen with probability proportional to its XZ
/// area (a cumulative-area search), then a triangle of its fan by area, then a uniform point in
/// the triangle (the square-root parametrisation of Osada et al., "Shape distributions", 2002).
/// The generator is SplitMix64 (Steele, Lea, Flood 2014) over the caller's 64-bit state.

#include <algorithm>
#include <cmath>
#include <new>

#include "mesh_access.h"
#include "nav/runtime/nav_query.h"
#include "query_scratch.h"

namespace nav::runtime {

namespace {

uint64_t nextRandom(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// Uniform in [0, 1).
float unitRandom(uint64_t& state) { return static_cast<float>(nextRandom(state) >> 40) * (1.0f / 16777216.0f); }

float polyArea(const PolyView& p) {
  Vec3 verts[geo::kMaxVerts];
  const int count = geo::polyVerts(*p.tile, *p.poly, verts);
  return std::fabs(geo::signedAreaXZ(verts, count));
}

/// A uniform point in the polygon, on its surface.
Vec3 pointInPoly(const PolyView& p, uint64_t& state) {
  Vec3 verts[geo::kMaxVerts];
  const int count = geo::polyVerts(*p.tile, *p.poly, verts);
  float areas[geo::kMaxVerts] = {};
  float total = 0;
  for (int i = 1; i + 1 < count; ++i) {
    areas[i] = std::fabs(geo::orient(verts[0], verts[i], verts[i + 1]));
    total += areas[i];
  }
  float pick = unitRandom(state) * total;
  int tri = count - 2;
  for (int i = 1; i + 1 < count; ++i) {
    if (pick < areas[i]) {
      tri = i;
      break;
    }
    pick -= areas[i];
  }
  const float s = std::sqrt(unitRandom(state)), r = unitRandom(state);
  const Vec3 &a = verts[0], &b = verts[tri], &c = verts[tri + 1];
  Vec3 point{(1 - s) * a.x + s * (1 - r) * b.x + s * r * c.x, 0, (1 - s) * a.z + s * (1 - r) * b.z + s * r * c.z};
  point.y = heightOn(p, point);
  return point;
}

}  // namespace

RandomPoint NavQuery::findRandomPoint(const QueryFilter& callerFilter, uint64_t& rngState) noexcept {
  const Snapshot& snapshot = acquire();
  const QueryFilter& filter = underAreaState(snapshot, callerFilter);
  double totalM2 = 0;
  for (const detail::TileIndexEntry& entry : detail::dataOf(snapshot).index()) {
    const detail::SlotEntry& slot = detail::dataOf(snapshot).slots()[entry.slot];
    for (uint32_t i = 0; i < slot.tile->data.polys.size(); ++i) {
      const Poly& poly = slot.tile->data.polys[i];
      if (filter.passes(poly)) totalM2 += polyArea(PolyView{&slot.tile->data, &poly, entry.slot, slot.salt, i});
    }
  }
  if (!(totalM2 > 0)) return RandomPoint{QueryStatus::NotFound, {}, {}};
  double pick = unitRandom(rngState) * totalM2;
  PolyView chosen;
  for (const detail::TileIndexEntry& entry : detail::dataOf(snapshot).index()) {
    const detail::SlotEntry& slot = detail::dataOf(snapshot).slots()[entry.slot];
    for (uint32_t i = 0; i < slot.tile->data.polys.size(); ++i) {
      const Poly& poly = slot.tile->data.polys[i];
      if (!filter.passes(poly)) continue;
      const PolyView p{&slot.tile->data, &poly, entry.slot, slot.salt, i};
      chosen = p;  // the last passing polygon absorbs rounding at the end
      pick -= polyArea(p);
      if (pick < 0) break;
    }
    if (pick < 0) break;
  }
  return RandomPoint{QueryStatus::Ok, encodePolyRef(chosen.salt, chosen.slot, chosen.index), pointInPoly(chosen, rngState)};
}

RandomPoint NavQuery::findRandomPointAround(PolyRef startRef, const Vec3& center, float radiusM,
                                            const QueryFilter& callerFilter, uint64_t& rngState) noexcept {
  if (!geo::finite(center) || !std::isfinite(radiusM) || radiusM < 0) return RandomPoint{QueryStatus::InvalidInput, {}, {}};
  if (!scratch_) return RandomPoint{QueryStatus::OutOfMemory, {}, {}};
  const Snapshot& snapshot = acquire();
  const QueryFilter& filter = underAreaState(snapshot, callerFilter);
  if (const QueryStatus s = snapshot.check(startRef); s != QueryStatus::Ok) return RandomPoint{s, {}, {}};
  if (!filter.passes(*view(snapshot, startRef).poly)) return RandomPoint{QueryStatus::NotFound, {}, {}};
  Scratch& scratch = *scratch_;
  const float radiusSq = radiusM * radiusM;
  // Breadth-first flood over polygons whose shared edge the circle touches; the node pool marks
  // visited polygons and keeps them in visit order.
  try {
    scratch.beginSearch(snapshot.polygonCount());
    scratch.addNode(detail::dataOf(snapshot).denseIndexOf(startRef), startRef);
    for (size_t next = 0; next < scratch.nodes.size(); ++next) {
      const PolyRef ref = scratch.nodes[next].ref;
      forEachNeighbour(snapshot, ref, view(snapshot, ref), [&](PolyRef neighbour, int, const Vec3& a, const Vec3& b) {
        const uint32_t dense = detail::dataOf(snapshot).denseIndexOf(neighbour);
        if (scratch.nodeOf(dense) != UINT32_MAX) return;
        if (geo::distSqToSegmentXZ(a, b, center) > radiusSq) return;
        if (!filter.passes(*view(snapshot, neighbour).poly)) return;
        scratch.addNode(dense, neighbour);
      });
    }
  } catch (const std::bad_alloc&) {
    return RandomPoint{QueryStatus::OutOfMemory, {}, {}};
  }
  double totalM2 = 0;
  for (SearchNode& node : scratch.nodes) {
    node.costM = polyArea(view(snapshot, node.ref));
    totalM2 += node.costM;
  }
  double pick = unitRandom(rngState) * totalM2;
  PolyRef chosen = scratch.nodes.back().ref;
  for (const SearchNode& node : scratch.nodes) {
    pick -= node.costM;
    if (pick < 0) {
      chosen = node.ref;
      break;
    }
  }
  const PolyView p = view(snapshot, chosen);
  // Rejection sampling inside the circle; the closest point of the polygon is the fallback
  // (every chosen polygon is the start polygon or touches the circle).
  constexpr int kAttempts = 16;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    const Vec3 point = pointInPoly(p, rngState);
    if (geo::distSqXZ(point, center) <= radiusSq) return RandomPoint{QueryStatus::Ok, chosen, point};
  }
  bool overPoly = false;
  return RandomPoint{QueryStatus::Ok, chosen, closestPointOn(p, center, overPoly)};
}

}  // namespace nav::runtime
