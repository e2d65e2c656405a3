#pragma once
/// @file bezier.h
/// Quadratic Bezier pieces for the seed paper's smoothing curve:
/// B(t) = (1-t)^2 P0 + 2(1-t)t P1 + t^2 P2.
/// The smooth curve passes through every point of a polyline. At each point it has a tangent
/// (the bisector of the incoming and outgoing directions at a corner, the segment's direction at
/// the two ends) and a handle length h (metres). The span between two points is two quadratic
/// pieces: control points Qa = from + h_from T_from and Qb = to - h_to T_to, joined at
/// M = (Qa + Qb) / 2. Both sides of every join (M, and each polyline point) have the same
/// derivative, so the curve is C1. A handle of 0 at both ends gives the straight segment; a
/// corner with handle 0 is kept sharp. See docs/runtime.md "Path modifiers" for why.
/// Pure math: no mesh, no allocation beyond the returned vectors.
///
/// Threading: pure functions, safe from any thread.

#include <span>
#include <utility>
#include <vector>

#include "nav/format/geometry.h"

namespace nav::runtime {

/// One quadratic Bezier piece: starts at p0, pulled towards the control point p1, ends at p2.
struct BezierPiece {
  Vec3 p0;  ///< start point, metres
  Vec3 p1;  ///< control point, metres
  Vec3 p2;  ///< end point, metres
};

/// B(t) for t in [0, 1].
Vec3 evaluateBezier(const BezierPiece& piece, float t);
/// dB/dt at t in [0, 1]: 2(1-t)(p1-p0) + 2t(p2-p1).
Vec3 bezierDerivative(const BezierPiece& piece, float t);

/// Unit tangent of the smooth curve at `polyline[i]`: the first (last) segment's direction at the
/// first (last) point; at a corner the bisector normalize(u + v) of the unit incoming direction u
/// and outgoing direction v. Zero when a segment has no length or the path turns back on itself
/// (u + v close to zero): such a point must keep a handle of 0.
Vec3 curveTangent(std::span<const Vec3> polyline, size_t i);

/// One end of a span of the smooth curve: the point, its unit tangent and its handle length.
struct CurveKnot {
  Vec3 pos;              ///< the point the curve passes through, metres
  Vec3 tangent;          ///< unit tangent there
  float handleM = 0.0f;  ///< distance from pos to the control points on either side, metres
};

/// The two C1-joined pieces of the span from `from` to `to` (see the file comment).
std::pair<BezierPiece, BezierPiece> spanPieces(const CurveKnot& from, const CurveKnot& to);

/// `segments` + 1 points of `piece` at t = 0, 1/segments, ..., 1 (segments >= 1).
std::vector<Vec3> sampleBezier(const BezierPiece& piece, int segments);

}  // namespace nav::runtime
