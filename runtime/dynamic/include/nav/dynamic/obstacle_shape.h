#pragma once
/// @file obstacle_shape.h
/// Obstacle shapes (box, vertical cylinder), their poses, and the footprint an obstacle cuts out
/// of the walkable surface (docs/dynamic.md, Dynamic obstacles): the outline grown by the agent
/// radius, over the height range in which an agent's feet would collide with it.
///
/// Threading: plain data and pure functions; safe from any thread.

#include <cstdint>
#include <vector>

#include "nav/dynamic/tile_cut.h"
#include "nav/format/geometry.h"
#include "nav/format/result.h"

namespace nav::dynamic {

/// The kinds of obstacle shape.
enum class ShapeKind : uint8_t {
  Box,       ///< a box: half extents x, y, z, turned by the pose's yaw about +Y
  Cylinder,  ///< a vertical cylinder: radius and height (yaw turns its 12-gon footprint only)
};

/// An obstacle's shape, in its own frame (centred on the pose's position).
struct ObstacleShape {
  ShapeKind kind = ShapeKind::Box;      ///< which of the fields below apply
  Vec3 halfExtentsM{0.5f, 0.5f, 0.5f};  ///< Box: half sizes along its x, y (up), z, metres; > 0
  float radiusM = 0.5f;                 ///< Cylinder: radius, metres; > 0
  float heightM = 1.0f;                 ///< Cylinder: full height, metres; > 0
  /// A box of half extents `halfExtentsM` (a 1 m cube: {0.5, 0.5, 0.5}).
  static ObstacleShape box(const Vec3& halfExtentsM) { return {ShapeKind::Box, halfExtentsM, 0, 0}; }
  /// A vertical cylinder of `radiusM` and full `heightM`.
  static ObstacleShape cylinder(float radiusM, float heightM) { return {ShapeKind::Cylinder, {}, radiusM, heightM}; }
};

/// Where an obstacle is: the centre of its shape (world metres) and its turn about +Y.
struct ObstaclePose {
  Vec3 centerM;      ///< centre of the box / of the cylinder's axis, metres
  float yawRad = 0;  ///< rotation about +Y, radians (x towards z positive)
};

/// The agent an obstacle is cut for (ObstacleConfig holds the same fields).
struct AgentSize {
  float radiusM = 0.5f;  ///< the footprint grows by this in XZ, metres; >= 0
  float heightM = 2.0f;  ///< the footprint reaches this far below the obstacle's bottom, metres; > 0
};

/// Sides of the circumscribed polygon a cylinder's footprint uses.
inline constexpr int kCylinderSides = 12;

/// InvalidInput naming the problem when `shape` or `pose` has a NaN/inf value or a size <= 0.
Status validateObstacle(const ObstacleShape& shape, const ObstaclePose& pose);
/// The footprint of `shape` at `pose` for `agent`: the XZ outline grown by agent.radiusM (a box:
/// the rectangle of half extents + radius, turned by yaw; a cylinder: the 12-gon circumscribing
/// the circle of radius + agent radius), counter-clockwise in (x, z) (positive x*z' - x'*z), and
/// the y range [bottom - agent.heightM, top]: a surface point in it lies where an agent standing
/// there (its body from its feet up to agent.heightM above them) would overlap the obstacle.
/// The inputs must pass validateObstacle.
Footprint obstacleFootprint(const ObstacleShape& shape, const ObstaclePose& pose, const AgentSize& agent);
/// The XZ box of a footprint's outline (y: the footprint's y range).
Aabb footprintBounds(const Footprint& footprint);
/// True when the segment a -> b passes through the inside of `footprint` shrunk by `toleranceM`
/// in XZ (touching its shrunk border does not count) and the part of it inside, its height
/// interpolated along the segment, meets the footprint's y range (a path on a storey or a ramp
/// above the obstacle passes over it). A path that follows a cut edge exactly does not cross.
bool segmentCrossesFootprint(const Vec3& a, const Vec3& b, const Footprint& footprint, float toleranceM);

}  // namespace nav::dynamic
