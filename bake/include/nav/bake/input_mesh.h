#pragma once
/// @file input_mesh.h
/// InputMesh: the triangle soup a bake consumes, in world space (metres, +Y up), with one
/// area id per triangle, and the door volumes whose walkable floor becomes a door's own area
/// (docs/baking.md, "Doors"). The importer produces it; tests and generators may build one
/// directly.
///
/// Threading: plain data; a bake only reads it (any number of bakes may share one).

#include <cstdint>
#include <string>
#include <vector>

#include "nav/format/container.h"
#include "nav/format/geometry.h"

namespace nav::bake {

/// A point on the XZ plane, metres.
struct PointXZ {
  float x = 0;  ///< metres
  float z = 0;  ///< metres
  friend bool operator==(const PointXZ&, const PointXZ&) = default;
};

/// A door volume: the walkable spans whose floor lies in [minY - agentClimbM, maxY] and whose
/// cell centre lies inside hullXZ get areaId after erosion, so the door becomes its own polygons.
struct DoorVolume {
  std::string name;             ///< the door's name; its area is nav::doorAreaName(name)
  std::string nodeName;         ///< the level node it was read from (for messages)
  uint8_t areaId = 0;           ///< the id of doorAreaName(name) in InputMesh::areaNames (>= 2)
  std::vector<PointXZ> hullXZ;  ///< convex polygon on XZ, corners in order around it (either way), metres
  float minY = 0;               ///< bottom of the volume, metres
  float maxY = 0;               ///< top of the volume, metres
};

/// A waypoint node of the level (docs/point-graphs.md, "From a level"): its name and where it is:
/// the bottom centre of its marker triangles (its own and its children's), or its origin when it
/// has none.
struct Waypoint {
  std::string name;  ///< the node's name
  Vec3 posM;         ///< world space, metres
};

/// Triangles with per-triangle area ids. Counter-clockwise triangles face outwards.
struct InputMesh {
  std::vector<Vec3> verts;          ///< vertex positions, metres
  std::vector<uint32_t> indices;    ///< three per triangle, into verts
  std::vector<uint8_t> triAreas;    ///< one per triangle: kAreaGround, a named area id (>= 2)
  std::vector<AreaName> areaNames;  ///< names of the area ids >= 2 used in triAreas or doors
  std::vector<DoorVolume> doors;    ///< door volumes (never rasterized), each with its own area id
  std::vector<Waypoint> waypoints;  ///< waypoint nodes, sorted by name (never rasterized)
  Aabb bounds;                      ///< box of every vertex

  /// Number of triangles.
  size_t triangleCount() const { return indices.size() / 3; }
};

}  // namespace nav::bake
