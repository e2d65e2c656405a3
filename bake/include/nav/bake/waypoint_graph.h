#pragma once
/// @file waypoint_graph.h
/// The point graph of a level's waypoint nodes (docs/point-graphs.md, "From a level"): a node at
/// each waypoint's origin, an edge between every two waypoints that see each other (no triangle
/// of the level crosses the segment between them, both lifted by liftM), written in the point
/// graph file format that nav::runtime::PointGraph reads.
///
/// Threading: safe to call from any thread (its own Embree device and scene).

#include <string>
#include <utility>
#include <vector>

#include "nav/bake/input_mesh.h"
#include "nav/format/result.h"

namespace nav::bake {

/// How waypoints are joined.
struct WaypointGraphParams {
  float liftM = 1.0f;     ///< both ends of a sight line are this far above the waypoints, metres (> 0)
  float maxEdgeM = 0.0f;  ///< longest edge, metres; 0 = any length
};

/// The pairs (i < j, indices into mesh.waypoints) that see each other, sorted.
Result<std::vector<std::pair<uint32_t, uint32_t>>> visibleWaypointPairs(const InputMesh& mesh,
                                                                        const WaypointGraphParams& params);
/// The point graph file of mesh.waypoints: {"names", "nodes", "edges", "bidirectional": true}.
Result<std::string> waypointGraphJson(const InputMesh& mesh, const WaypointGraphParams& params);

}  // namespace nav::bake
