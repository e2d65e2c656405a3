#pragma once
/// @file cut_clip.h
/// Internal to nav::dynamic: convex polygon clipping on the XZ plane (Sutherland-Hodgman against
/// one half-plane at a time), and the difference of two convex polygons as convex pieces.
///
/// Threading: pure functions.

#include <vector>

#include "cut_mesh.h"

namespace nav::dynamic::detail {

/// The part of `ring` left of the line a->b (keepLeft) or right of it; y is interpolated along
/// the clipped edges. Points on the line are kept on both sides.
Ring clipHalfPlane(const Ring& ring, const CutPoint& a, const CutPoint& b, bool keepLeft);
/// `ring` intersected with the convex `outline` (both counter-clockwise in the (x, z) frame).
Ring intersectConvex(const Ring& ring, const Ring& outline);
/// `ring` minus the convex `outline`: convex pieces covering exactly the difference (one per
/// outline edge at most, each cut off by that edge's line), slivers dropped.
std::vector<Ring> subtractConvex(const Ring& ring, const Ring& outline);
/// True when the ring is too small or too thin to keep (kMinPieceAreaM2, kMinPieceWidthM).
bool isSliver(const Ring& ring);

}  // namespace nav::dynamic::detail
