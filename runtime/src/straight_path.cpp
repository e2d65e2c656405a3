/// @file straight_path.cpp
/// The straight path through a polygon corridor by string pulling: the "simple stupid funnel
/// algorithm" (Mononen, 2010; the funnel of Lee and Preparata 1984). The funnel keeps an apex and
/// a left and a right boundary; each portal narrows it, and when a side would cross the other,
/// that other side's point becomes a corner and the new apex.

#include <algorithm>
#include <new>

#include "mesh_access.h"
#include "nav/runtime/nav_query.h"
#include "query_scratch.h"

namespace nav::runtime {

namespace {

/// Points closer than this in XZ are one corner, metres.
constexpr float kSamePointM = 1e-3f;

/// A portal point this close to the funnel's other side (twice the triangle area, m^2) still
/// narrows the funnel: a point on the line apex->corner needs no corner.
constexpr float kCollinearM2 = 1e-5f;

bool samePointXZ(const Vec3& a, const Vec3& b) { return geo::distSqXZ(a, b) < kSamePointM * kSamePointM; }

/// Collects corners into the caller's span, counting those that do not fit. A corner equal to the
/// previous one is dropped; the end replaces a last corner it coincides with.
struct CornerSink {
  std::span<PathCorner> out;
  size_t needed = 0;
  Vec3 last;

  void add(const Vec3& pos, PolyRef poly, uint8_t flags) {
    if (needed > 0 && samePointXZ(last, pos)) {
      if (flags != kCornerEnd) return;
      if (needed > 1) --needed;  // the end replaces a coinciding interior corner
    }
    if (needed < out.size()) out[needed] = PathCorner{pos, poly, flags};
    ++needed;
    last = pos;
  }
};

}  // namespace

StraightPathResult NavQuery::findStraightPath(const Vec3& startPos, const Vec3& endPos,
                                              std::span<const PolyRef> corridor,
                                              std::span<PathCorner> corners) noexcept {
  StraightPathResult result;
  if (!geo::finite(startPos) || !geo::finite(endPos) || corridor.empty()) return result;
  if (!scratch_) {
    result.status = QueryStatus::OutOfMemory;
    return result;
  }
  const Snapshot& snapshot = acquire();
  Scratch& scratch = *scratch_;
  if (!scratch.holdsCorridorOf(snapshot, corridor)) {
    for (const PolyRef ref : corridor) {
      if (const QueryStatus s = snapshot.check(ref); s != QueryStatus::Ok) {
        result.status = s;
        return result;
      }
    }
  }
  // Clamp the end points onto the first and last polygons; a point findNearestPoly just returned
  // for that polygon is on it already (the usual nearest -> findPath -> straight path sequence).
  auto clampOnto = [&](PolyRef ref, const Vec3& pos) {
    bool overPoly = false;
    return isSurfacePoint(ref, pos) ? pos : closestPointOn(view(snapshot, ref), pos, overPoly);
  };
  const Vec3 start = clampOnto(corridor.front(), startPos);
  const Vec3 end = clampOnto(corridor.back(), endPos);
  // Portals: 0 = the start point, i = between corridor[i-1] and corridor[i], n = the end point.
  const size_t n = corridor.size();
  try {
    scratch.portalLeft.resize(n + 1);
    scratch.portalRight.resize(n + 1);
  } catch (const std::bad_alloc&) {
    result.status = QueryStatus::OutOfMemory;
    return result;
  }
  std::vector<Vec3>& left = scratch.portalLeft;
  std::vector<Vec3>& right = scratch.portalRight;
  left[0] = right[0] = start;
  left[n] = right[n] = end;
  for (size_t i = 1; i < n; ++i) {
    if (!portalPoints(snapshot, corridor[i - 1], corridor[i], left[i], right[i])) return result;  // not a corridor
  }

  CornerSink sink{corners, 0, {}};
  sink.add(start, corridor.front(), kCornerStart);
  Vec3 apex = start, funnelLeft = start, funnelRight = start;
  size_t apexIndex = 0, leftIndex = 0, rightIndex = 0;
  for (size_t i = 1; i <= n; ++i) {
    const Vec3& l = left[i];
    const Vec3& r = right[i];
    // Narrow the right side: r is on or left of apex->funnelRight.
    if (geo::orient(apex, funnelRight, r) >= 0) {
      if (samePointXZ(apex, funnelRight) || geo::orient(apex, funnelLeft, r) < kCollinearM2) {
        funnelRight = r;
        rightIndex = i;
      } else {  // r crosses the left side: the left point is a corner
        apex = funnelLeft;
        apexIndex = leftIndex;
        sink.add(apex, corridor[std::min(apexIndex, n - 1)], 0);
        funnelLeft = funnelRight = apex;
        leftIndex = rightIndex = apexIndex;
        i = apexIndex;
        continue;
      }
    }
    // Narrow the left side: l is on or right of apex->funnelLeft.
    if (geo::orient(apex, funnelLeft, l) <= 0) {
      if (samePointXZ(apex, funnelLeft) || geo::orient(apex, funnelRight, l) > -kCollinearM2) {
        funnelLeft = l;
        leftIndex = i;
      } else {  // l crosses the right side: the right point is a corner
        apex = funnelRight;
        apexIndex = rightIndex;
        sink.add(apex, corridor[std::min(apexIndex, n - 1)], 0);
        funnelLeft = funnelRight = apex;
        leftIndex = rightIndex = apexIndex;
        i = apexIndex;
        continue;
      }
    }
  }
  sink.add(end, corridor.back(), kCornerEnd);
  result.cornersNeeded = sink.needed;
  result.cornerCount = std::min(sink.needed, corners.size());
  result.status = result.cornerCount < result.cornersNeeded ? QueryStatus::BufferTooSmall : QueryStatus::Ok;
  return result;
}

StraightPathResult NavQuery::findStraightPath(const Vec3& startPos, const Vec3& endPos,
                                              std::span<const PolyRef> corridor,
                                              std::vector<PathCorner>& corners) noexcept {
  try {
    // The funnel writes into a buffer kept between calls (a straight path has at most one corner
    // per portal plus the end points); only the corners found are copied out.
    if (cornerScratch_.size() < corridor.size() + 2) cornerScratch_.resize(corridor.size() + 2);
    StraightPathResult result = findStraightPath(startPos, endPos, corridor, std::span<PathCorner>(cornerScratch_));
    corners.assign(cornerScratch_.begin(), cornerScratch_.begin() + static_cast<std::ptrdiff_t>(result.cornerCount));
    return result;
  } catch (const std::bad_alloc&) {
    StraightPathResult result;
    result.status = QueryStatus::OutOfMemory;
    return result;
  }
}

}  // namespace nav::runtime
