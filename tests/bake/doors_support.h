#pragma once
/// @file doors_support.h
/// What the door tests read from a bake: the polygons of a .nav (with their corners, world
/// space) and paths through the runtime, so that a door's polygons and the way through it can
/// be checked against the volume that made them.
///
/// Threading: plain data and free functions; each call works on its own arguments.

#include <cstdint>
#include <memory>
#include <vector>

#include "nav/format/container.h"
#include "nav/runtime/nav_mesh.h"
#include "nav/runtime/query_filter.h"

namespace nav::test {

/// One polygon of a baked file: its area and corners.
struct BakedPolygon {
  uint8_t area = 0;           ///< area id
  std::vector<Vec3> corners;  ///< world space, metres
  /// The mean of the corners.
  Vec3 centroid() const;
};

/// A baked file, parsed, with every tile loaded into a runtime mesh.
struct BakedNav {
  NavFile file;                            ///< header and tiles
  std::unique_ptr<runtime::NavMesh> mesh;  ///< the runtime's view of the tiles
  std::vector<BakedPolygon> polygons;      ///< every polygon of every tile
};

/// Parses `bytes` and loads every tile (REQUIREs success).
BakedNav loadBaked(std::vector<uint8_t> bytes);

/// The result of one findPath between two points.
struct PathOutcome {
  bool found = false;                  ///< both points lie on polygons the filter passes and a corridor came back
  bool complete = false;               ///< the corridor reaches the end polygon
  Vec3 lastCorner;                     ///< the straight path's last corner (where a partial path ends)
  std::vector<uint8_t> corridorAreas;  ///< the area of each corridor polygon, in order
};

/// findPath from `start` to `end` under `filter`, and the straight path along it.
PathOutcome pathBetween(const BakedNav& nav, const Vec3& start, const Vec3& end, const runtime::QueryFilter& filter);

/// The box of the corners of the polygons of `nav` with area `area` (empty when there are none).
Aabb boundsOfArea(const BakedNav& nav, uint8_t area);

}  // namespace nav::test
