#pragma once
/// @file path_modifiers.h
/// The seed paper's path modifiers, applied after A* and the funnel, each optional per request:
/// - start/end modification: where the path's end points go (the request's point, the closest
///   point on the polygon's surface, or the closest point of the connection to the next polygon);
/// - raycast simplification: a waypoint is dropped when the segment that skips it stays on the
///   mesh (checked with NavQuery::raycast);
/// - quadratic Bezier smoothing (bezier.h) with a quality level setting the subdivision; every
///   smoothed segment is checked with the raycast; where the curve would leave the mesh it is
///   pulled in towards the polyline, and the original corner is kept when even that fails.
/// Output heights come from the mesh (NavQuery::getPolyHeight).
///
/// Threading: free functions over a caller's NavQuery; they are as thread-safe as that NavQuery
/// (one per thread). They allocate only the vectors they return. They never throw.

#include <cstdint>
#include <span>
#include <vector>

#include "nav/format/geometry.h"
#include "nav/runtime/nav_query.h"
#include "nav/runtime/poly_ref.h"
#include "nav/runtime/query_filter.h"

namespace nav::runtime {

/// Where a path's start (or end) point is placed.
enum class EndpointSnap : uint8_t {
  Original = 0,  ///< the point the caller asked for, as given
  Surface,       ///< the closest point on the nearest polygon, at the surface height (default)
  Connection,    ///< the closest point on the edge the path leaves (enters) that polygon through
};

/// Bezier smoothing quality: how many segments each curve piece is cut into.
enum class SmoothQuality : uint8_t {
  None = 0,  ///< no smoothing
  Low,       ///< 4 segments a piece
  Medium,    ///< 8 segments a piece
  High,      ///< 16 segments a piece
};

/// Segments a Bezier piece is cut into at `quality` (0 for None).
int bezierSegmentsFor(SmoothQuality quality) noexcept;

/// A waypoint and the polygon under it.
struct PathPoint {
  Vec3 pos;      ///< position, metres
  PolyRef poly;  ///< a polygon containing pos (in XZ) on the path's surface
};

/// `pos` with its height on polygon `poly`'s surface (the detail mesh; at the closest point's
/// height when pos is a hair outside the polygon in XZ).
Vec3 withSurfaceHeight(NavQuery& query, PolyRef poly, Vec3 pos) noexcept;

/// The point an end of the path snaps to. `requested` is the caller's point, `onPoly` the
/// closest point on `poly` (from findNearestPoly), `next` the neighbouring corridor polygon
/// (null when the corridor has one polygon: Connection then falls back to Surface).
PathPoint snapEndpoint(NavQuery& query, EndpointSnap mode, const Vec3& requested, PathPoint onPoly,
                       PolyRef next) noexcept;

/// The path from `start` through the midpoints of the portals between consecutive `corridor`
/// polygons to `end`: the path when the funnel is off.
std::vector<PathPoint> portalMidpointPath(NavQuery& query, std::span<const PolyRef> corridor,
                                          const PathPoint& start, const PathPoint& end) noexcept;

/// The polyline with every waypoint removed whose neighbours see each other over the mesh
/// (raycast clear and landing on the far point's surface). First and last points always stay.
/// Empty only when memory ran out.
std::vector<PathPoint> simplifyByRaycast(NavQuery& query, std::span<const PathPoint> path,
                                         const QueryFilter& filter) noexcept;

/// Statistics of one smoothing pass (for tests and tools).
struct SmoothStats {
  uint32_t piecesSmoothed = 0;  ///< curved Bezier pieces in the output (two per curved span)
  std::vector<uint32_t> keptCorners;  ///< indices into the input path of the corners kept sharp
                                      ///< (handle 0: every rounded version left the mesh)
};

/// Rounds the corners of `path` with a C1 quadratic Bezier spline (bezier.h) through every point
/// of `path`, bulging to the open side of each turn, sampled at `quality` (segments per piece).
/// Every emitted segment is walked with the raycast; a span that leaves the mesh has its handles
/// halved (up to 4 times), then set to 0, which keeps its corners sharp (the input polyline
/// there). Heights of the returned points come from the mesh; the input points are kept exactly.
/// Empty only when memory ran out.
std::vector<PathPoint> smoothBezier(NavQuery& query, std::span<const PathPoint> path,
                                    SmoothQuality quality, const QueryFilter& filter,
                                    SmoothStats* stats = nullptr) noexcept;

/// 3D length of a polyline, metres.
double polylineLengthM(std::span<const PathPoint> path) noexcept;

}  // namespace nav::runtime
