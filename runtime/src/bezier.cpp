/// @file bezier.cpp
/// Quadratic Bezier pieces of the smooth curve through a polyline (see bezier.h). Two quadratic
/// pieces a span, with control points on the knots' tangents and joined halfway between them,
/// form a C1 quadratic spline that interpolates every knot.

#include "nav/runtime/bezier.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "poly_geometry.h"

namespace nav::runtime {
namespace {

/// Below this length a direction (or u + v) counts as zero.
constexpr float kTinyLength = 1e-3f;

Vec3 add(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 sub(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 scale(const Vec3& a, float s) { return {a.x * s, a.y * s, a.z * s}; }

/// a / |a|, or zero when |a| is below kTinyLength.
Vec3 unitOrZero(const Vec3& a) {
  const float length = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
  return length < kTinyLength ? Vec3{0, 0, 0} : scale(a, 1.0f / length);
}

/// Unit incoming and outgoing directions at interior point i.
std::pair<Vec3, Vec3> turnDirections(std::span<const Vec3> polyline, size_t i) {
  return {unitOrZero(sub(polyline[i], polyline[i - 1])), unitOrZero(sub(polyline[i + 1], polyline[i]))};
}

bool isZero(const Vec3& a) { return a.x == 0.0f && a.y == 0.0f && a.z == 0.0f; }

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

Vec3 curveTangent(std::span<const Vec3> polyline, size_t i) {
  if (polyline.size() < 2 || i >= polyline.size()) return {0, 0, 0};
  if (i == 0) return unitOrZero(sub(polyline[1], polyline[0]));
  if (i + 1 == polyline.size()) return unitOrZero(sub(polyline[i], polyline[i - 1]));
  const auto [in, out] = turnDirections(polyline, i);
  if (isZero(in) || isZero(out)) return {0, 0, 0};
  return unitOrZero(add(in, out));
}

std::pair<BezierPiece, BezierPiece> spanPieces(const CurveKnot& from, const CurveKnot& to) {
  const Vec3 controlA = add(from.pos, scale(from.tangent, from.handleM));
  const Vec3 controlB = sub(to.pos, scale(to.tangent, to.handleM));
  const Vec3 join = geo::lerp(controlA, controlB, 0.5f);
  return {BezierPiece{from.pos, controlA, join}, BezierPiece{join, controlB, to.pos}};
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
