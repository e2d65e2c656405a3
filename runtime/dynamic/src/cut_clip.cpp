/// @file cut_clip.cpp
/// Convex clipping on the XZ plane: Sutherland-Hodgman against one half-plane at a time (exact
/// for convex input), and the difference of convex polygons by successive half-plane clipping:
/// for each outline edge, the part of what remains beyond that edge's line is one convex piece,
/// and the part before it is clipped on by the next edge. The pieces tile the difference.

#include "cut_clip.h"

#include <algorithm>
#include <cmath>

namespace nav::dynamic::detail {

namespace {

/// Signed distance of p from the line a->b, positive on its left, metres.
double signedDistance(const CutPoint& a, const CutPoint& b, const CutPoint& p) {
  const double length = std::hypot(b.x - a.x, b.z - a.z);
  return length > 0 ? orientXZ(a, b, p) / length : 0;
}

CutPoint between(const CutPoint& p, const CutPoint& q, double t) {
  return CutPoint{p.x + (q.x - p.x) * t, p.y + (q.y - p.y) * t, p.z + (q.z - p.z) * t, -1};
}

/// Drops consecutive points that coincide.
void dropRepeats(Ring& ring) {
  Ring out;
  out.reserve(ring.size());
  for (const CutPoint& p : ring) {
    if (!out.empty() && std::fabs(out.back().x - p.x) < kClipOnLineM && std::fabs(out.back().z - p.z) < kClipOnLineM) {
      if (out.back().original < 0) out.back() = p;  // keep the input vertex of the two
      continue;
    }
    out.push_back(p);
  }
  while (out.size() > 1 && std::fabs(out.back().x - out.front().x) < kClipOnLineM &&
         std::fabs(out.back().z - out.front().z) < kClipOnLineM) {
    if (out.front().original < 0) out.front() = out.back();
    out.pop_back();
  }
  ring = std::move(out);
}

}  // namespace

Ring clipHalfPlane(const Ring& ring, const CutPoint& a, const CutPoint& b, bool keepLeft) {
  Ring out;
  const size_t n = ring.size();
  if (n < 3) return out;
  out.reserve(n + 2);
  const double sign = keepLeft ? 1.0 : -1.0;
  for (size_t i = 0; i < n; ++i) {
    const CutPoint& p = ring[i];
    const CutPoint& q = ring[(i + 1) % n];
    const double dp = sign * signedDistance(a, b, p), dq = sign * signedDistance(a, b, q);
    if (dp >= -kClipOnLineM) out.push_back(p);
    const bool crosses = (dp > kClipOnLineM && dq < -kClipOnLineM) || (dp < -kClipOnLineM && dq > kClipOnLineM);
    if (crosses) out.push_back(between(p, q, dp / (dp - dq)));
  }
  dropRepeats(out);
  if (out.size() < 3 || twiceAreaXZ(out) <= 0) out.clear();
  return out;
}

Ring intersectConvex(const Ring& ring, const Ring& outline) {
  Ring rest = ring;
  for (size_t i = 0; i < outline.size() && !rest.empty(); ++i) {
    rest = clipHalfPlane(rest, outline[i], outline[(i + 1) % outline.size()], true);
  }
  return rest;
}

std::vector<Ring> subtractConvex(const Ring& ring, const Ring& outline) {
  std::vector<Ring> pieces;
  Ring rest = ring;
  for (size_t i = 0; i < outline.size() && !rest.empty(); ++i) {
    const CutPoint& a = outline[i];
    const CutPoint& b = outline[(i + 1) % outline.size()];
    Ring beyond = clipHalfPlane(rest, a, b, false);
    if (!beyond.empty() && !isSliver(beyond)) pieces.push_back(std::move(beyond));
    rest = clipHalfPlane(rest, a, b, true);
  }
  return pieces;
}

bool isSliver(const Ring& ring) {
  if (ring.size() < 3) return true;
  const double area = 0.5 * twiceAreaXZ(ring);
  if (area < kMinPieceAreaM2) return true;
  double longest = 0;
  for (size_t i = 0; i < ring.size(); ++i) {
    const CutPoint& p = ring[i];
    const CutPoint& q = ring[(i + 1) % ring.size()];
    longest = std::max(longest, std::hypot(q.x - p.x, q.z - p.z));
  }
  return area / longest < kMinPieceWidthM;
}

}  // namespace nav::dynamic::detail
