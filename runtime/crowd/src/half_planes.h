#pragma once
/// @file half_planes.h
/// The ORCA half-planes of permitted velocities: one a neighbour, one an obstacle segment.
/// Internal to nav::crowd (the tests include it). Computed in double so that any finite float
/// input stays finite.

#include <cmath>

#include "nav/crowd/avoidance.h"

namespace nav::crowd::detail {

/// A 2D vector in double precision (metres or metres per second).
struct Vec2d {
  double x = 0, z = 0;  ///< the world's x and z components
};

inline Vec2d operator+(Vec2d a, Vec2d b) { return {a.x + b.x, a.z + b.z}; }
inline Vec2d operator-(Vec2d a, Vec2d b) { return {a.x - b.x, a.z - b.z}; }
inline Vec2d operator*(Vec2d a, double s) { return {a.x * s, a.z * s}; }
inline double dot(Vec2d a, Vec2d b) { return a.x * b.x + a.z * b.z; }
/// The z component of the 3D cross product (a.x, 0, a.z) x ... in the plane: a.x b.z - a.z b.x.
/// Positive when b is turned from a the way +x turns to +z.
inline double det(Vec2d a, Vec2d b) { return a.x * b.z - a.z * b.x; }
inline double lengthSq(Vec2d a) { return dot(a, a); }
inline Vec2d toDouble(Vec2 a) { return {a.x, a.z}; }
/// True when both components are finite.
inline bool isFinite(Vec2 a) { return std::isfinite(a.x) && std::isfinite(a.z); }

/// The velocities v with dot(normal, v) >= offsetMps; normal has unit length.
struct HalfPlane {
  Vec2d normal;          ///< unit normal, pointing into the permitted side
  double offsetMps = 0;  ///< the signed distance of the boundary line from the origin, m/s
};

/// The time the overlap cases separate within: dtS when finite and positive, else `fallbackS`.
double separationTimeS(float dtS, double fallbackS);

/// What agentHalfPlane() found.
enum class PairState {
  Unconstrained,  ///< no half-plane: two points at the same position
  Apart,          ///< the pair does not overlap: the half-plane avoids a collision within the horizon
  Overlapping     ///< the pair overlaps: the half-plane separates it within `separationS`
};

/// Agent `self`'s share of the responsibility for avoiding `other` within the shorter of
/// `maxHorizonS` (> 0) and the agents' own horizons (AvoidanceAgent::timeHorizonS); the share
/// is in proportion to self's horizon (half for equal ones).
/// `separationS` (> 0) is the time in which an overlapping pair separates. `keepRightBias` in
/// [0, 1) (AvoidanceParams::keepRightBias) chooses the cone's leg.
PairState agentHalfPlane(const AvoidanceAgent& self, const AvoidanceAgent& other, double maxHorizonS,
                         double separationS, HalfPlane& out, double keepRightBias = 0);

/// The velocities that keep `self` at least its radius from `segment` for `horizonS` (> 0), or
/// false when no velocity of at most `maxSpeedMps` could come that close. An overlapping agent
/// is pushed out within `separationS`, at most at `maxSpeedMps`.
bool obstacleHalfPlane(const AvoidanceAgent& self, const AvoidanceSegment& segment, double horizonS, double separationS,
                       double maxSpeedMps, HalfPlane& out);

}  // namespace nav::crowd::detail
