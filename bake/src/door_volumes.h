#pragma once
/// @file door_volumes.h
/// Internal to nav::bake: the geometry of door volumes (docs/baking.md, "Doors"): which node
/// names mark a door, the convex hull of a door's vertices on XZ, the point-in-hull test the
/// marking stage uses, and which doors reach a tile.
///
/// Threading: pure functions of their arguments; safe from any thread.

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "nav/bake/input_mesh.h"

namespace nav::bake {

/// True when a level node called `nodeName` is a door volume: its name starts with "door" in
/// any case ("door_main", "Door01", "doorway"; not "backdoor"), and it is not one of assimp's
/// FBX pivot helpers (a name holding "$AssimpFbx$", whose child is the door node).
bool isDoorNodeName(std::string_view nodeName);
/// True when a level node called `nodeName` is a waypoint: its name starts with "waypoint" in any
/// case ("waypoint_03", "Waypoint.A", "waypoints_east"), FBX helpers excepted as above.
bool isWaypointNodeName(std::string_view nodeName);

/// The convex hull of `points` on XZ (Andrew's monotone chain), counter-clockwise in (x, z),
/// without repeated or collinear corners; fewer than 3 corners when the points span no area.
std::vector<PointXZ> convexHullXZ(std::vector<PointXZ> points);

/// True when (x, z) lies inside or on the convex polygon `hull` (corners in order, either way).
bool insideConvexXZ(std::span<const PointXZ> hull, float x, float z);

/// A box on the XZ plane, world metres (bounds inclusive).
struct BoxXZ {
  float minX = 0, minZ = 0, maxX = 0, maxZ = 0;  ///< metres
};

/// Indices into mesh.doors of the door volumes whose hull's box overlaps `box`, ascending.
std::vector<uint32_t> doorsReachingBox(const InputMesh& mesh, const BoxXZ& box);

}  // namespace nav::bake
