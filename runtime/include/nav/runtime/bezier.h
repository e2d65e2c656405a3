#pragma once
/// @file bezier.h
/// Quadratic Bezier pieces through the corners of a polyline, the seed paper's smoothing curve:
/// B(t) = (1-t)^2 P0 + 2(1-t)t P1 + t^2 P2. Each corner of the polyline is the control point of
/// one piece; neighbouring pieces meet at segment midpoints, where both have the tangent of that
/// segment, so the curve is C1-continuous at every join. Pure math: no mesh, no allocation
/// beyond the returned vectors.
///
/// Threading: pure functions, safe from any thread.

#include <span>
#include <vector>

#include "nav/format/geometry.h"

namespace nav::runtime {

/// One quadratic Bezier piece: starts at p0, pulled towards p1 (the corner), ends at p2.
struct BezierPiece {
  Vec3 p0;  ///< start point (a segment midpoint, or the polyline's first point), metres
  Vec3 p1;  ///< control point: the polyline corner this piece rounds, metres
  Vec3 p2;  ///< end point (a segment midpoint, or the polyline's last point), metres
};

/// B(t) for t in [0, 1].
Vec3 evaluateBezier(const BezierPiece& piece, float t);
/// dB/dt at t in [0, 1]: 2(1-t)(p1-p0) + 2t(p2-p1).
Vec3 bezierDerivative(const BezierPiece& piece, float t);

/// One piece per interior corner of `polyline` (points.size() - 2 pieces; none for fewer than 3
/// points). Piece i rounds corner i+1; the first piece starts at the first point, the last ends at
/// the last point, and every other join is the midpoint of the segment between two corners.
std::vector<BezierPiece> bezierPiecesThroughCorners(std::span<const Vec3> polyline);

/// `segments` + 1 points of `piece` at t = 0, 1/segments, ..., 1 (segments >= 1).
std::vector<Vec3> sampleBezier(const BezierPiece& piece, int segments);

}  // namespace nav::runtime
