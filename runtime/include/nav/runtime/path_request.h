#pragma once
/// @file path_request.h
/// One path request from end to end: nearest polygons of the two points, start/end
/// modification, A* over polygons, the funnel, raycast simplification and Bezier smoothing
/// (path_modifiers.h). This is what the QueryService runs on its workers and what the tools and
/// the sample call directly.
///
/// Threading: runPathRequest uses the caller's NavQuery (one per thread); PathRequest and
/// PathResponse are plain values. Never throws.

#include <cstdint>
#include <vector>

#include "nav/format/geometry.h"
#include "nav/runtime/nav_query.h"
#include "nav/runtime/path_modifiers.h"
#include "nav/runtime/poly_ref.h"
#include "nav/runtime/query_filter.h"
#include "nav/runtime/status.h"

namespace nav::runtime {

/// Which modifiers run after A*, each optional.
struct PathModifiers {
  EndpointSnap startSnap = EndpointSnap::Surface;  ///< where the path starts
  EndpointSnap endSnap = EndpointSnap::Surface;    ///< where the path ends
  bool funnel = true;      ///< string pulling; false: the path runs through portal midpoints
  bool simplify = false;   ///< raycast simplification after the funnel
  SmoothQuality smooth = SmoothQuality::None;  ///< Bezier smoothing last
};

/// A path search for one agent.
struct PathRequest {
  uint64_t agentId = 0;  ///< the agent asking; a newer request of the same non-zero id supersedes this one
  Vec3 start;            ///< where the agent is, metres
  Vec3 end;              ///< where it wants to go, metres
  Vec3 halfExtents = kDefaultHalfExtents;  ///< nearest-polygon search box half size, metres
  QueryFilter filter;        ///< polygons the agent may use and their costs
  PathModifiers modifiers;   ///< post-processing
  uint32_t maxNodes = 0;     ///< A* node budget, 0 = unlimited (hit: a partial path)
};

/// What a path request produced.
struct PathResponse {
  QueryStatus status = QueryStatus::InvalidInput;  ///< Ok, Partial (not complete), NotFound (no start or end polygon), or an error
  bool cancelled = false;  ///< the request was cancelled or superseded before it ran (status NoPath)
  bool found = false;      ///< start and end polygons were found
  bool complete = false;   ///< the path reaches the end polygon
  std::vector<Vec3> points;       ///< the path, start to end, metres (heights from the mesh)
  std::vector<PolyRef> polys;     ///< a polygon under each point (same size as points)
  std::vector<PolyRef> corridor;  ///< the A* corridor, start polygon to last polygon
  uint32_t nodesTouched = 0;      ///< A* nodes touched
  double lengthM = 0;             ///< 3D length of points, metres
  uint64_t meshVersion = 0;       ///< version of the NavMesh snapshot the request ran on
};

/// Runs `request` on `query`. Every step runs on the snapshot current when the request starts
/// (NavQuery::hold), so a tile swap meanwhile never mixes two meshes; the query is unheld after.
PathResponse runPathRequest(NavQuery& query, const PathRequest& request) noexcept;

}  // namespace nav::runtime
