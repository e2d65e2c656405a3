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
#include <memory>
#include <vector>

#include "nav/format/geometry.h"
#include "nav/runtime/nav_query.h"
#include "nav/runtime/path_modifiers.h"
#include "nav/runtime/poly_cost.h"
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
  bool optimal = false;      ///< the shortest any-angle path (PathOptions::optimal)
  /// Extra cost per metre per polygon for A* (poly_cost.h); null = area costs only. Shared and
  /// immutable, so a request carries it to a QueryService worker safely.
  std::shared_ptr<const PolyCostOverlay> costOverlay;
};

/// What a path request produced.
struct PathResponse {
  /// Ok (the path reaches the end polygon), Partial (it ends short: see partialReason),
  /// NotFound (no start or end polygon in the search box), Cancelled (cancelled or superseded
  /// before it ran), or another error.
  QueryStatus status = QueryStatus::InvalidInput;
  /// Why the A* corridor ends short of the end polygon (None when it reaches it, or no search ran).
  PartialReason partialReason = PartialReason::None;
  PolyRef startPoly;              ///< the polygon nearest the start (null when none was found)
  PolyRef endPoly;                ///< the polygon nearest the end (null when none was found)
  std::vector<Vec3> points;       ///< the path, start to end, metres (heights from the mesh)
  std::vector<PolyRef> polys;     ///< a polygon under each point (same size as points)
  std::vector<PolyRef> corridor;  ///< the A* corridor, start polygon to last polygon
  uint32_t nodesTouched = 0;      ///< A* nodes touched
  double lengthM = 0;             ///< 3D length of points, metres
  uint64_t meshVersion = 0;       ///< version of the NavMesh snapshot the request ran on

  /// True when the request was cancelled or superseded before it ran.
  bool cancelled() const noexcept { return status == QueryStatus::Cancelled; }
  /// True when both the start and the end polygon were found.
  bool found() const noexcept { return startPoly && endPoly; }
  /// True when the A* corridor reaches the end polygon: status Ok, unless a step after the search
  /// failed (then the status names that failure).
  bool complete() const noexcept { return found() && !corridor.empty() && partialReason == PartialReason::None; }
};

/// Runs `request` on `query`. Every step runs on the snapshot current when the request starts
/// (a SnapshotHold for the request's length), so a tile swap meanwhile never mixes two meshes.
PathResponse runPathRequest(NavQuery& query, const PathRequest& request) noexcept;

}  // namespace nav::runtime
