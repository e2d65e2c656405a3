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

/// One side of the funnel: its point (in the portal arrays), that point's XZ offset from the
/// apex, and its portal index. The offsets are the differences geo::orient and samePointXZ take
/// of apex and side, so the tests below give bit for bit the values those functions give.
struct FunnelSide {
  const Vec3* point;
  float dx, dz;  // point - apex in x and z, metres
  size_t portal;

  /// geo::orient(apex, point, p) for p at offset (px, pz) from the apex.
  float orient(float px, float pz) const { return dx * pz - dz * px; }
  /// samePointXZ(apex, point).
  bool atApex() const { return dx * dx + dz * dz < kSamePointM * kSamePointM; }
};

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

/// The portal from the polygon `from` (a view) to its neighbour `to`, as portalPoints says.
/// Inline into the corridor loop, which resolves each polygon's view once for two portals.
inline bool portalFrom(const Snapshot& snapshot, PolyRef fromRef, const PolyView& from, PolyRef to, Vec3& left,
                       Vec3& right) {
  const Poly& poly = *from.poly;
  const Vec3* verts = from.tile->verts.data();
  const int count = poly.vertCount;
  const Vec3* a = nullptr;
  const Vec3* b = nullptr;
  Vec3 linkA, linkB;
  if (slotOf(to) == from.slot) {  // same tile: an internal neighbour code names `to`
    const uint32_t wanted = polyIndexOf(to) + 1u;
    for (int e = 0; e < count; ++e) {
      const uint16_t code = poly.neighbours[e];
      if (!isInternal(code) || code != wanted) continue;
      a = &verts[poly.verts[e]];
      b = &verts[poly.verts[e + 1 == count ? 0 : e + 1]];
      break;
    }
  }
  if (a == nullptr) {
    for (const detail::CrossLink& link : crossLinksOfChecked(snapshot, fromRef)) {
      if (link.target != to) continue;
      const Vec3& ea = verts[poly.verts[link.edge]];
      const Vec3& eb = verts[poly.verts[(link.edge + 1) % poly.vertCount]];
      linkA = geo::lerp(ea, eb, link.tMin);
      linkB = geo::lerp(ea, eb, link.tMax);
      a = &linkA;
      b = &linkB;
      break;
    }
  }
  if (a == nullptr) return false;
  // Counter-clockwise polygon: walking out across edge a->b, b is on the left hand.
  const bool ccw = from.winding > 0;
  left = ccw ? *b : *a;
  right = ccw ? *a : *b;
  return true;
}

/// The portals between the polygons of `corridor` (checked refs): portal i, between corridor[i-1]
/// and corridor[i], into left[i] and right[i] for i = 1 .. size-1. False when two polygons in a
/// row are not adjacent.
bool corridorPortals(const Snapshot& snapshot, std::span<const PolyRef> corridor, Vec3* left, Vec3* right) {
  PolyView from = view(snapshot, corridor[0]);
  for (size_t i = 1; i < corridor.size(); ++i) {
    if (!portalFrom(snapshot, corridor[i - 1], from, corridor[i], left[i], right[i])) return false;
    from = view(snapshot, corridor[i]);
  }
  return true;
}

}  // namespace

bool portalPoints(const Snapshot& snapshot, PolyRef from, PolyRef to, Vec3& left, Vec3& right) {
  return portalFrom(snapshot, from, view(snapshot, from), to, left, right);
}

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
  // for that polygon is on it already (the usual nearest -> findPath -> straight path sequence),
  // and findPath projected a partial path's goal onto its last polygon already.
  auto clampOnto = [&](PolyRef ref, const Vec3& pos) {
    if (isSurfacePoint(ref, pos)) return pos;
    const Projection& known = lastProjection_;
    if (known.ref == ref && known.from == pos) return known.to;
    bool overPoly = false;
    return closestPointOn(view(snapshot, ref), pos, overPoly);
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
  Vec3* left = scratch.portalLeft.data();
  Vec3* right = scratch.portalRight.data();
  left[0] = right[0] = start;
  left[n] = right[n] = end;
  if (!corridorPortals(snapshot, corridor, left, right)) return result;  // not a corridor

  CornerSink sink{corners, 0, {}};
  sink.add(start, corridor.front(), kCornerStart);
  // The apex and the funnel's sides point into left[] / right[] (no copies as the funnel moves);
  // each side keeps its offset from the apex, so a portal point costs one subtraction per axis.
  const Vec3* apex = &left[0];
  size_t apexIndex = 0;
  FunnelSide funnelLeft{apex, 0, 0, 0}, funnelRight{apex, 0, 0, 0};
  // A side crossed the other: that other side's point becomes a corner and the new apex, and
  // the scan restarts at the portal after it.
  auto turnAt = [&](const FunnelSide& corner) {
    apex = corner.point;
    apexIndex = corner.portal;
    funnelLeft = funnelRight = FunnelSide{apex, 0, 0, apexIndex};
    sink.add(*apex, corridor[std::min(apexIndex, n - 1)], 0);
  };
  for (size_t i = 1; i <= n; ++i) {
    // Narrow the right side: r is on or left of apex->funnelRight. A side still at the apex
    // (within kSamePointM: a portal point a hair from the corner just taken) has no direction
    // to test against, so any point narrows it; else its rounding noise could keep it forever.
    const Vec3& r = right[i];
    const float rx = r.x - apex->x, rz = r.z - apex->z;
    if (funnelRight.atApex() || funnelRight.orient(rx, rz) >= 0) {
      if (funnelRight.atApex() || funnelLeft.orient(rx, rz) < kCollinearM2) {
        funnelRight = FunnelSide{&r, rx, rz, i};
      } else {  // r crosses the left side: the left point is a corner
        turnAt(funnelLeft);
        i = apexIndex;
        continue;
      }
    }
    // Narrow the left side: l is on or right of apex->funnelLeft.
    const Vec3& l = left[i];
    const float lx = l.x - apex->x, lz = l.z - apex->z;
    if (funnelLeft.atApex() || funnelLeft.orient(lx, lz) <= 0) {
      if (funnelLeft.atApex() || funnelRight.orient(lx, lz) > -kCollinearM2) {
        funnelLeft = FunnelSide{&l, lx, lz, i};
      } else {  // l crosses the right side: the right point is a corner
        turnAt(funnelRight);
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
