/// @file raycast.cpp
/// Raycast along the surface: walk the polygons the XZ segment start->end crosses. In each convex
/// polygon the exit parameter comes from clipping the segment against the edges' half-planes
/// (Cyrus and Beck, 1978); the walk continues into the neighbour that shares the exit point of
/// the exit edge, and stops at a wall or at a polygon the filter rejects.

#include <algorithm>
#include <cmath>
#include <new>

#include "mesh_access.h"
#include "nav/runtime/nav_query.h"
#include "query_scratch.h"

namespace nav::runtime {

namespace {

/// Where the segment leaves a polygon.
struct Exit {
  float t = 1;     // segment parameter of the exit point (may be >= 1: the segment ends inside)
  int edge = -1;   // exit edge, -1 when the segment ends inside
  Vec3 outward;    // outward XZ normal of the exit edge, not normalised
};

/// Exit parameters this close count as one (collinear edges of a polygon share their line).
constexpr float kSameExitT = 1e-6f;

/// True when the point start + t * delta lies on edge a-b in XZ (its projection within the edge).
bool crossesEdge(const Vec3& a, const Vec3& b, const Vec3& start, const Vec3& delta, float t) {
  float along = 0;
  geo::closestOnSegmentXZ(a, b, geo::madd(start, delta, t), along);
  return along > 0 && along < 1;
}

/// Clips start + t * delta (t in [tEnter, 1]) against the polygon; returns the exit. A polygon
/// may have collinear edges (a wall piece between two portals on one side): of the edges the
/// segment leaves through at the same t, the exit is the one holding the crossing point.
Exit exitOf(const Vec3* verts, int count, float sign, const Vec3& start, const Vec3& delta, float tEnter) {
  Exit exit;
  exit.t = 1;
  for (int i = 0; i < count; ++i) {
    const Vec3& a = verts[i];
    const Vec3& b = verts[i + 1 == count ? 0 : i + 1];
    // Counter-clockwise in (x, z): the outward normal of a->b is (dz, -dx).
    const Vec3 outward{(b.z - a.z) * sign, 0, -(b.x - a.x) * sign};
    const float along = outward.x * delta.x + outward.z * delta.z;
    if (along <= 0) continue;  // moving inwards or parallel: this edge cannot be the exit
    const float t = (outward.x * (a.x - start.x) + outward.z * (a.z - start.z)) / along;
    const bool tie = exit.edge >= 0 && std::fabs(t - exit.t) <= kSameExitT;
    if (tie ? crossesEdge(a, b, start, delta, t) : t < exit.t) {
      exit.t = t;
      exit.edge = i;
      exit.outward = outward;
    }
  }
  exit.t = std::max(exit.t, tEnter);
  return exit;
}

/// The polygon beyond edge `edge` (a-b) of polygon p at point `crossing`, or null for a wall.
PolyRef neighbourAcross(const Snapshot& snapshot, PolyRef ref, const PolyView& p, int edge, const Vec3& a,
                        const Vec3& b, const Vec3& crossing) {
  const uint16_t code = p.poly->neighbours[edge];
  if (isInternal(code)) return encodePolyRef(p.salt, p.slot, code - 1u);  // the whole edge is shared
  if (!isPortal(code)) return {};
  float along = 0;
  geo::closestOnSegmentXZ(a, b, crossing, along);
  constexpr float kSlack = 1e-4f;
  for (const detail::CrossLink& link : crossLinksOfChecked(snapshot, ref)) {
    if (static_cast<int>(link.edge) == edge && along >= link.tMin - kSlack && along <= link.tMax + kSlack) return link.target;
  }
  return {};
}

}  // namespace

RaycastResult raycastOn(const Snapshot& snapshot, PolyRef startRef, const Vec3& startPos, const Vec3& endPos,
                        const QueryFilter& filter, std::span<PolyRef> crossed, float* maxCostMul,
                        HitHeight hitHeight) {
  RaycastResult result;
  if (maxCostMul) *maxCostMul = 0;
  const Vec3 delta = geo::sub(endPos, startPos);
  PolyRef current = startRef;
  float t = 0;
  const size_t stepLimit = static_cast<size_t>(snapshot.polygonCount()) + 2;
  for (size_t step = 0; step < stepLimit; ++step) {
    if (result.polysNeeded < crossed.size()) crossed[result.polysNeeded] = current;
    ++result.polysNeeded;
    const PolyView p = view(snapshot, current);
    if (maxCostMul) *maxCostMul = std::max(*maxCostMul, filter.costOf(p.poly->area));
    Vec3 verts[geo::kMaxVerts];
    const int count = geo::polyVerts(*p.tile, *p.poly, verts);
    const Exit exit = exitOf(verts, count, windingOf(snapshot, current), startPos, delta, t);
    result.lastPoly = current;
    if (exit.edge < 0 || exit.t >= 1) {  // the segment ends in this polygon
      t = 1;
      break;
    }
    t = exit.t;
    const Vec3 crossing = geo::madd(startPos, delta, t);
    const Vec3& a = verts[exit.edge];
    const Vec3& b = verts[exit.edge + 1 == count ? 0 : exit.edge + 1];
    PolyRef next = neighbourAcross(snapshot, current, p, exit.edge, a, b, crossing);
    if (next && !filter.passes(*view(snapshot, next).poly)) next = PolyRef{};
    if (!next) {  // a wall, or a polygon the filter rejects
      result.hit = true;
      const float length = std::sqrt(exit.outward.x * exit.outward.x + exit.outward.z * exit.outward.z);
      result.hitNormal = length > 0 ? Vec3{-exit.outward.x / length, 0, -exit.outward.z / length} : Vec3{};
      break;
    }
    current = next;
  }
  result.t = t;
  result.hitPoint = geo::madd(startPos, delta, t);
  if (hitHeight == HitHeight::OnSurface) result.hitPoint.y = heightOn(view(snapshot, result.lastPoly), result.hitPoint);
  result.polyCount = std::min(result.polysNeeded, crossed.size());
  result.status = result.polyCount < result.polysNeeded && !crossed.empty() ? QueryStatus::BufferTooSmall : QueryStatus::Ok;
  return result;
}

RaycastResult NavQuery::raycast(PolyRef startRef, const Vec3& startPos, const Vec3& endPos,
                                const QueryFilter& callerFilter, std::span<PolyRef> crossed) noexcept {
  if (!geo::finite(startPos) || !geo::finite(endPos)) return RaycastResult{};
  const Snapshot& snapshot = acquire();
  const QueryFilter& filter = underAreaState(snapshot, callerFilter);
  if (const QueryStatus s = snapshot.check(startRef); s != QueryStatus::Ok) {
    RaycastResult result;
    result.status = s;
    return result;
  }
  return raycastOn(snapshot, startRef, startPos, endPos, filter, crossed, nullptr);
}

RaycastResult NavQuery::raycast(PolyRef startRef, const Vec3& startPos, const Vec3& endPos, const QueryFilter& filter,
                                std::vector<PolyRef>& crossed) noexcept {
  try {
    if (crossed.size() < 64) crossed.resize(64);
    RaycastResult result = raycast(startRef, startPos, endPos, filter, std::span<PolyRef>(crossed));
    if (result.status == QueryStatus::BufferTooSmall) {
      crossed.resize(result.polysNeeded);
      result = raycast(startRef, startPos, endPos, filter, std::span<PolyRef>(crossed));
    }
    crossed.resize(result.polyCount);
    return result;
  } catch (const std::bad_alloc&) {
    RaycastResult result;
    result.status = QueryStatus::OutOfMemory;
    return result;
  }
}

}  // namespace nav::runtime
