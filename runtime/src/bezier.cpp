/// @file bezier.cpp
/// Quadratic Bezier pieces through polyline corners (see bezier.h). The corner-as-control-point,
/// midpoint-join construction is the classic way to round a polyline with C1 quadratic pieces.

#include "nav/runtime/bezier.h"

#include <algorithm>

#include "poly_geometry.h"

namespace nav::runtime {
namespace {

Vec3 midpoint(const Vec3& a, const Vec3& b) { return geo::lerp(a, b, 0.5f); }

}  // namespace

Vec3 evaluateBezier(const BezierPiece& piece, float t) {
  const float u = 1.0f - t;
  const float w0 = u * u, w1 = 2.0f * u * t, w2 = t * t;
  return {w0 * piece.p0.x + w1 * piece.p1.x + w2 * piece.p2.x,
          w0 * piece.p0.y + w1 * piece.p1.y + w2 * piece.p2.y,
          w0 * piece.p0.z + w1 * piece.p1.z + w2 * piece.p2.z};
}

Vec3 bezierDerivative(const BezierPiece& piece, float t) {
  const float a = 2.0f * (1.0f - t), b = 2.0f * t;
  return {a * (piece.p1.x - piece.p0.x) + b * (piece.p2.x - piece.p1.x),
          a * (piece.p1.y - piece.p0.y) + b * (piece.p2.y - piece.p1.y),
          a * (piece.p1.z - piece.p0.z) + b * (piece.p2.z - piece.p1.z)};
}

std::vector<BezierPiece> bezierPiecesThroughCorners(std::span<const Vec3> polyline) {
  std::vector<BezierPiece> pieces;
  if (polyline.size() < 3) return pieces;
  const size_t last = polyline.size() - 1;
  pieces.reserve(last - 1);
  for (size_t corner = 1; corner < last; ++corner) {
    const Vec3 start = corner == 1 ? polyline[0] : midpoint(polyline[corner - 1], polyline[corner]);
    const Vec3 end = corner + 1 == last ? polyline[last] : midpoint(polyline[corner], polyline[corner + 1]);
    pieces.push_back({start, polyline[corner], end});
  }
  return pieces;
}

std::vector<Vec3> sampleBezier(const BezierPiece& piece, int segments) {
  segments = std::max(segments, 1);
  std::vector<Vec3> points;
  points.reserve(static_cast<size_t>(segments) + 1);
  for (int i = 0; i <= segments; ++i) {
    points.push_back(evaluateBezier(piece, static_cast<float>(i) / static_cast<float>(segments)));
  }
  return points;
}

}  // namespace nav::runtime
