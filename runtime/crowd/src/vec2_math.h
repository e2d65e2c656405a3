#pragma once
/// @file vec2_math.h
/// Internal: the two XZ-plane helpers every crowd stage uses.
///
/// Threading: pure functions.

#include <cmath>

#include "nav/crowd/avoidance.h"
#include "nav/format/geometry.h"

namespace nav::crowd {

/// The XZ components of a point.
inline Vec2 xz(const Vec3& v) { return {v.x, v.z}; }
/// Length of an XZ vector (std::sqrt: std::hypot is slower and its care for overflow is not needed).
inline float length(Vec2 v) { return std::sqrt(v.x * v.x + v.z * v.z); }

}  // namespace nav::crowd
