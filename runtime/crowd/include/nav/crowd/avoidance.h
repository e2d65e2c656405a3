#pragma once
/// @file avoidance.h
/// Local collision avoidance of the ORCA class (optimal reciprocal collision avoidance, after
/// van den Berg, Guy, Lin and Manocha, "Reciprocal n-Body Collision Avoidance"): each neighbour
/// and each static obstacle segment gives a half-plane of permitted velocities, and a linear
/// program picks the permitted velocity closest to the preferred one. docs/crowd.md
/// "Local avoidance" explains the model.
///
/// Everything lives in the XZ plane of the world (+Y up): x and z are the world's x and z.
/// Units: metres, seconds, metres per second.
///
/// Threading: pure functions over their arguments (no global state, no allocation shared between
/// calls), safe from any number of threads at once. Deterministic: the same arguments, in the
/// same order, give bit-identical results.

#include <cmath>
#include <span>

namespace nav::crowd {

/// A point or vector in the XZ plane (metres, or metres per second for a velocity).
struct Vec2 {
  float x = 0, z = 0;  ///< the world's x and z components
  friend bool operator==(const Vec2&, const Vec2&) = default;
};

/// One disc-shaped agent as the solver sees it.
struct AvoidanceAgent {
  Vec2 positionM{};    ///< centre, metres
  Vec2 velocityMps{};  ///< the velocity it moves with now, metres per second
  float radiusM = 0;   ///< radius, metres (negative counts as 0)
  /// Its own time horizon, seconds: a pair avoids each other within the shorter of the two
  /// agents' horizons (and of AvoidanceParams::timeHorizonS), and each agent takes a share of
  /// the pair's avoidance in proportion to its horizon (equal horizons: half each, plain ORCA).
  /// Both agents compute the same pair, so they still avoid each other. An agent near its target
  /// with a short horizon can stop there, and those passing it do most of the avoiding. The
  /// default (infinity), NaN, zero or negative: AvoidanceParams::timeHorizonS.
  float timeHorizonS = INFINITY;
};

/// A static obstacle: a line segment from aM to bM (metres), e.g. a navmesh boundary edge.
/// Both sides block: an agent stays at least its radius away from every point of the segment,
/// and one that already overlaps it is pushed out to the side its centre is on (the segment's
/// left side, seen from above walking from aM to bM, when the centre lies on the segment).
struct AvoidanceSegment {
  Vec2 aM{};  ///< first end, metres
  Vec2 bM{};  ///< second end, metres
};

/// The solver's parameters. Values that are not finite, or not above zero, are handled as
/// avoidanceVelocity() says.
struct AvoidanceParams {
  /// How far ahead agents are avoided, seconds: the chosen velocity keeps clear of every
  /// neighbour for this long if the neighbour does its half. Longer: earlier, gentler evasion,
  /// but less freedom in a crowd. Default 2 s.
  float timeHorizonS = 2.0f;
  /// How far ahead obstacle segments are avoided, seconds (usually shorter than timeHorizonS:
  /// walls do not move). Default 0.5 s.
  float obstacleTimeHorizonS = 0.5f;
  /// The largest speed the solver may return, metres per second. Default 1.5 m/s, a little
  /// above a walking crowd's 1.2-1.4 m/s (docs/crowd.md: a larger margin deepens the overlaps
  /// of dense crowds).
  float maxSpeedMps = 1.5f;
  /// How strongly a pair passes keeping to the right, [0, 1): the sine of the angle by which
  /// the relative velocity may point to the left of the neighbour and still the right-hand leg of
  /// its velocity obstacle is taken (plain ORCA, 0, takes the nearest leg). Both agents of a
  /// pair make the same choice, so the pair still avoids each other; a crowd forms lanes and
  /// roundabouts instead of jams. Outside [0, 0.9] it is clamped to it, NaN counts as 0.
  /// Default 0; the Crowd's default (CrowdConfig::avoidance) is 0.5, 30 degrees.
  float keepRightBias = 0.0f;
};

/// The velocity `self` should move with for the next `dtS` seconds: of the velocities no faster
/// than params.maxSpeedMps that keep it clear of every neighbour for params.timeHorizonS
/// (taking half of the responsibility for each pair, the neighbour being expected to take the
/// other half) and of every obstacle segment for params.obstacleTimeHorizonS, the one closest to
/// `preferredVelocityMps`. When no velocity keeps clear of all of them (dense crowds), the one
/// that least violates the most violated neighbour constraint while still respecting every
/// obstacle segment; when even the segments cannot all be respected (an agent wedged in a gap
/// narrower than itself), the segments' constraints are first relaxed as little as possible, and
/// the neighbours' then as above. Agents that already overlap (a neighbour or a
/// segment) are given a velocity that separates them within one tick of `dtS`, as far as the
/// max speed permits.
///
/// Neighbours and segments are read in the order given; the result depends on it only when no
/// velocity satisfies every constraint. The caller chooses the neighbours (the nearest ones,
/// usually) and leaves `self` out of them.
///
/// Degenerate input, never a NaN or an infinity in the result:
/// - `self`'s fields, `preferredVelocityMps`, params.maxSpeedMps or a time horizon not finite,
///   or params.maxSpeedMps <= 0: the zero velocity;
/// - a neighbour or a segment with a field that is not finite: left out;
/// - a time horizon below 1 ms: taken as 1 ms; `dtS` not finite or <= 0: the overlap cases
///   separate over the time horizon (params.obstacleTimeHorizonS for segments) instead of one tick;
/// - zero radii: points, which collide only at the same position (and are then left alone);
/// - a neighbour at `self`'s position and with its velocity cannot be told apart from `self`:
///   both are pushed along +x, so the caller must separate exact copies (an id-based offset).
Vec2 avoidanceVelocity(const AvoidanceAgent& self, std::span<const AvoidanceAgent> neighbours,
                       std::span<const AvoidanceSegment> obstacles, Vec2 preferredVelocityMps,
                       const AvoidanceParams& params, float dtS);

}  // namespace nav::crowd
