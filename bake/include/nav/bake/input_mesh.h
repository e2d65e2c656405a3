#pragma once
/// @file input_mesh.h
/// InputMesh: the triangle soup a bake consumes, in world space (metres, +Y up), with one
/// area id per triangle. The importer produces it; tests and generators may build one directly.

#include <cstdint>
#include <string>
#include <vector>

#include "nav/format/container.h"
#include "nav/format/geometry.h"

namespace nav::bake {

/// Triangles with per-triangle area ids. Counter-clockwise triangles face outwards.
struct InputMesh {
  std::vector<Vec3> verts;          ///< vertex positions, metres
  std::vector<uint32_t> indices;    ///< three per triangle, into verts
  std::vector<uint8_t> triAreas;    ///< one per triangle: kAreaGround, a named area id (>= 2)
  std::vector<AreaName> areaNames;  ///< names of the area ids >= 2 used in triAreas
  Aabb bounds;                      ///< box of every vertex

  /// Number of triangles.
  size_t triangleCount() const { return indices.size() / 3; }
};

}  // namespace nav::bake
