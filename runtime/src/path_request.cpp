/// @file path_request.cpp
/// The path pipeline of one request (see path_request.h): nearest polygons, A*, start/end
/// modification, funnel, simplification, smoothing - the seed paper's modifier order.

#include "nav/runtime/path_request.h"

#include "poly_geometry.h"

namespace nav::runtime {
namespace {

PathResponse failed(QueryStatus status, PathResponse response = {}) {
  response.status = status;
  response.points.clear();
  response.polys.clear();
  return response;
}

/// True when the corridor of a search that gave one reaches the end polygon.
bool reachesGoal(const PathResponse& response) { return response.partialReason == PartialReason::None; }

/// Where the path ends: the end polygon when reached, else the point of the corridor's last
/// polygon closest to the goal.
PathPoint pathEnd(NavQuery& query, const NearestPoly& goal, const PathResponse& response) {
  if (reachesGoal(response)) return {goal.point, goal.ref};
  const PolyRef last = response.corridor.back();
  const PolyPoint closest = query.closestPointOnPoly(last, goal.point);
  return {closest.status == QueryStatus::Ok ? closest.point : goal.point, last};
}

/// The funnelled path between the (snapped) end points, heights from the mesh.
QueryStatus funnelPath(NavQuery& query, const PathPoint& start, const PathPoint& end,
                       const PathResponse& response, std::vector<PathPoint>& path) {
  std::vector<PathCorner> corners;
  const StraightPathResult straight = query.findStraightPath(start.pos, end.pos, response.corridor, corners);
  if (straight.status != QueryStatus::Ok) return straight.status;
  path.clear();
  path.reserve(corners.size());
  for (const PathCorner& corner : corners) {
    path.push_back({withSurfaceHeight(query, corner.poly, corner.pos), corner.poly});
  }
  if (!path.empty()) {
    path.front() = start;  // keeps EndpointSnap::Original's off-mesh point
    path.back() = end;
  }
  return QueryStatus::Ok;
}

/// Steps after A*: end points, funnel (or portal midpoints), simplification, smoothing.
QueryStatus postProcess(NavQuery& query, const PathRequest& request, const NearestPoly& from,
                        const NearestPoly& goal, PathResponse& response) {
  const std::vector<PolyRef>& corridor = response.corridor;
  const PolyRef second = corridor.size() > 1 ? corridor[1] : PolyRef{};
  const PolyRef beforeLast = corridor.size() > 1 ? corridor[corridor.size() - 2] : PolyRef{};
  const PathPoint endOnMesh = pathEnd(query, goal, response);
  const PathPoint start = snapEndpoint(query, request.modifiers.startSnap, request.start,
                                       {from.point, from.ref}, second);
  const PathPoint end = snapEndpoint(query, request.modifiers.endSnap,
                                     reachesGoal(response) ? request.end : endOnMesh.pos, endOnMesh, beforeLast);
  std::vector<PathPoint> path;
  if (request.modifiers.funnel) {
    const QueryStatus status = funnelPath(query, start, end, response, path);
    if (status != QueryStatus::Ok) return status;
  } else {
    path = portalMidpointPath(query, corridor, start, end);
  }
  if (request.modifiers.simplify) path = simplifyByRaycast(query, path, request.filter);
  if (request.modifiers.smooth != SmoothQuality::None) {
    path = smoothBezier(query, path, request.modifiers.smooth, request.filter);
  }
  if (path.empty()) return QueryStatus::OutOfMemory;
  for (const PathPoint& p : path) {
    response.points.push_back(p.pos);
    response.polys.push_back(p.poly);
  }
  response.lengthM = polylineLengthM(path);
  return QueryStatus::Ok;
}

PathResponse runOnce(NavQuery& query, const PathRequest& request) {
  PathResponse response;
  if (!geo::finite(request.start) || !geo::finite(request.end) || !geo::finite(request.halfExtents)) {
    return failed(QueryStatus::InvalidInput);
  }
  const NearestPoly from = query.findNearestPoly(request.start, request.halfExtents, request.filter);
  const NearestPoly goal = query.findNearestPoly(request.end, request.halfExtents, request.filter);
  response.meshVersion = query.snapshot()->version();
  if (from.status != QueryStatus::Ok) return failed(from.status, std::move(response));
  response.startPoly = from.ref;
  if (goal.status != QueryStatus::Ok) return failed(goal.status, std::move(response));
  response.endPoly = goal.ref;

  PathOptions options;
  options.maxNodes = request.maxNodes;
  options.optimal = request.optimal;
  options.costOverlay = request.costOverlay.get();
  const PathResult search = query.findPath(from.ref, goal.ref, from.point, goal.point, request.filter,
                                           response.corridor, options);
  response.nodesTouched = search.nodesTouched;
  response.partialReason = search.partialReason;
  if (!hasResult(search.status) || response.corridor.empty()) {
    return failed(hasResult(search.status) ? QueryStatus::NoPath : search.status, std::move(response));
  }
  const QueryStatus post = postProcess(query, request, from, goal, response);
  if (post != QueryStatus::Ok) return failed(post, std::move(response));
  response.status = reachesGoal(response) ? QueryStatus::Ok : QueryStatus::Partial;
  return response;
}

}  // namespace

PathResponse runPathRequest(NavQuery& query, const PathRequest& request) noexcept {
  const SnapshotHold hold(query);  // every step sees the same snapshot, even while tiles are swapped
  try {
    return runOnce(query, request);
  } catch (...) {  // std::bad_alloc from a result vector
    return failed(QueryStatus::OutOfMemory);
  }
}

}  // namespace nav::runtime
