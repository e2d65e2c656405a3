#pragma once
/// @file optimal_interval.h
/// Internal: the XZ geometry of the optimal (Polyanya-style) search: points in the plane, the
/// cone a root sees through an interval, clipping a polygon's portal piece to a half-plane
/// through the root, and the search's heuristic (root -> interval -> goal, with the goal
/// mirrored across the interval's line when it lies on the root's side). Doubles throughout:
/// the search compares lengths to 1e-9 m.
///
/// Threading: pure functions, safe anywhere.

#include <cmath>

namespace nav::runtime::optimal {

/// A point in the (x, z) plane, metres.
struct P2 {
  double x = 0, z = 0;
};

inline P2 operator-(P2 a, P2 b) { return {a.x - b.x, a.z - b.z}; }
inline P2 operator+(P2 a, P2 b) { return {a.x + b.x, a.z + b.z}; }
inline P2 scaled(P2 a, double s) { return {a.x * s, a.z * s}; }
/// Cross product a x b (> 0: b counter-clockwise of a).
inline double cross(P2 a, P2 b) { return a.x * b.z - a.z * b.x; }
inline double dot(P2 a, P2 b) { return a.x * b.x + a.z * b.z; }
/// Euclidean distance, metres.
inline double dist(P2 a, P2 b) {
  const double dx = a.x - b.x, dz = a.z - b.z;
  return std::sqrt(dx * dx + dz * dz);
}
/// Squared distance, m^2.
inline double distSq(P2 a, P2 b) {
  const double dx = a.x - b.x, dz = a.z - b.z;
  return dx * dx + dz * dz;
}
/// Twice the signed area of triangle (o, a, b): > 0 when b lies counter-clockwise of a seen from o.
inline double orient(P2 o, P2 a, P2 b) { return cross(a - o, b - o); }

/// Points closer than this are one point, metres: the float vertices of one corner, seen from
/// two tiles (a cross-tile link's ends are interpolated), differ by about 1e-6 m.
inline constexpr double kSameM = 1e-5;
/// True when a and b are one point (kSameM).
inline bool same(P2 a, P2 b) { return distSq(a, b) < kSameM * kSameM; }
/// Twice a triangle's area below which its three points count as collinear, m^2 (relative to
/// the lengths involved: see collinear()).
inline constexpr double kCollinearRel = 1e-10;

/// True when p lies on the line through a and b, within rounding.
inline bool collinear(P2 a, P2 b, P2 p) {
  const double scaleSq = std::max(distSq(a, b), 1e-12) * std::max(distSq(a, p), 1e-12);
  const double area = orient(a, b, p);
  return area * area <= kCollinearRel * kCollinearRel * std::max(scaleSq, 1.0);
}

/// The part of segment [p0, p1] where side(p) = orient(o, d, p) * sign >= 0 (a half-plane
/// bounded by the line through o and d): false when none is left; p0/p1 updated (each end
/// keeps its side of the segment, so the order along it is kept).
inline bool clipToHalfPlane(P2 o, P2 d, double sign, P2& p0, P2& p1) {
  const double s0 = orient(o, d, p0) * sign, s1 = orient(o, d, p1) * sign;
  auto span = [](P2 a, P2 b) { return std::fabs(a.x - b.x) + std::fabs(a.z - b.z); };  // >= the distance
  const double tolerance = 1e-12 * std::max(1.0, span(o, d) * std::max(span(o, p0), span(o, p1)));
  const bool in0 = s0 >= -tolerance, in1 = s1 >= -tolerance;
  if (in0 && in1) return true;
  if (!in0 && !in1) return false;
  const double t = s0 / (s0 - s1);  // where the side changes sign
  const P2 cut = p0 + scaled(p1 - p0, t);
  (in0 ? p1 : p0) = cut;
  return true;
}

/// The length of the shortest path root -> some point of [a, b] -> goal (goal on the far side
/// of the line through a and b from the root, or mirrored there): the search's heuristic.
inline double viaIntervalM(P2 root, P2 a, P2 b, P2 goal) {
  const P2 edge = b - a;
  const double lengthSq = dot(edge, edge);
  P2 target = goal;
  if (lengthSq > 0 && orient(a, b, root) * orient(a, b, goal) > 0) {  // same side: mirror the goal
    const P2 foot = a + scaled(edge, dot(goal - a, edge) / lengthSq);
    target = foot + foot - goal;
  }
  const double sideA = orient(root, a, target), sideB = orient(root, target, b);
  const bool ordered = orient(root, a, b) >= 0;  // a clockwise of b seen from the root
  if (lengthSq > 0 && (ordered ? (sideA >= 0 && sideB >= 0) : (sideA <= 0 && sideB <= 0))) {
    return dist(root, target);  // the straight line crosses the interval
  }
  return std::min(dist(root, a) + dist(a, target), dist(root, b) + dist(b, target));
}

}  // namespace nav::runtime::optimal
