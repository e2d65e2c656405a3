#pragma once
/// @file mesh_geometry.h
/// Internal to nav::bake: small 2D predicates on the XZ plane shared by the contour, polygon and
/// detail stages. "Counter-clockwise" always means counter-clockwise seen from above (+Y), the
/// winding of every contour outline and polygon the mesh half produces.
///
/// Threading: pure functions.

#include <cstdint>

namespace nav::bake {

/// Twice the signed XZ area of triangle (a, b, c): positive when a -> b -> c turns
/// counter-clockwise seen from above. Works for any type with x and z members.
template <class P>
inline auto cross2(const P& a, const P& b, const P& c) {
  return (c.x - a.x) * (b.z - a.z) - (b.x - a.x) * (c.z - a.z);
}

/// True when c lies strictly to the left of a -> b seen from above.
template <class P>
inline bool leftOf(const P& a, const P& b, const P& c) { return cross2(a, b, c) > 0; }

/// True when c lies to the left of a -> b or on its line.
template <class P>
inline bool leftOfOrOn(const P& a, const P& b, const P& c) { return cross2(a, b, c) >= 0; }

/// True when a and b have the same x and z.
template <class P>
inline bool sameXZ(const P& a, const P& b) { return a.x == b.x && a.z == b.z; }

/// True when c (collinear with a, b) lies on the closed segment a-b.
template <class P>
inline bool betweenOnLine(const P& a, const P& b, const P& c) {
  if (a.x != b.x) return (a.x <= c.x && c.x <= b.x) || (a.x >= c.x && c.x >= b.x);
  return (a.z <= c.z && c.z <= b.z) || (a.z >= c.z && c.z >= b.z);
}

/// True when segments a-b and c-d share any point (touching and collinear overlap included).
template <class P>
inline bool segmentsIntersect(const P& a, const P& b, const P& c, const P& d) {
  const auto abc = cross2(a, b, c), abd = cross2(a, b, d), cda = cross2(c, d, a), cdb = cross2(c, d, b);
  if (((abc > 0 && abd < 0) || (abc < 0 && abd > 0)) && ((cda > 0 && cdb < 0) || (cda < 0 && cdb > 0))) return true;
  return (abc == 0 && betweenOnLine(a, b, c)) || (abd == 0 && betweenOnLine(a, b, d)) ||
         (cda == 0 && betweenOnLine(c, d, a)) || (cdb == 0 && betweenOnLine(c, d, b));
}

/// Squared XZ distance from point p to segment a-b.
template <class P, class S>
inline double distanceToSegmentSqXZ(const P& p, const S& a, const S& b) {
  const double abx = double(b.x) - a.x, abz = double(b.z) - a.z;
  const double apx = double(p.x) - a.x, apz = double(p.z) - a.z;
  const double lengthSq = abx * abx + abz * abz;
  double t = lengthSq > 0 ? (apx * abx + apz * abz) / lengthSq : 0;
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  const double dx = apx - t * abx, dz = apz - t * abz;
  return dx * dx + dz * dz;
}

}  // namespace nav::bake
