#pragma once
/// @file surface_move.h
/// Moving a point along the navmesh surface without crossing a wall: a raycast from the start
/// towards the goal, stopped just short of the first wall, then a slide along that wall by the
/// motion left (a second raycast). The height follows the polygon under the end point.
/// Threading: uses the caller's NavQuery (one per thread).

#include <vector>

#include "nav/format/geometry.h"
#include "nav/runtime/nav_query.h"
#include "nav/runtime/poly_ref.h"
#include "nav/runtime/query_filter.h"

namespace nav::crowd::detail {

/// Where a surface move ended.
struct SurfacePosition {
  bool ok = false;        ///< false when the start polygon is stale or invalid (nothing moved)
  runtime::PolyRef poly;  ///< polygon under the end point
  Vec3 pointM;            ///< end point, on the surface
};

/// Moves from `startM` (on `startPoly`) towards `goalM` in XZ, on the surface. `crossed` is
/// scratch space.
SurfacePosition moveOnSurface(runtime::NavQuery& query, const runtime::QueryFilter& filter, runtime::PolyRef startPoly,
                              const Vec3& startM, const Vec3& goalM, std::vector<runtime::PolyRef>& crossed);

}  // namespace nav::crowd::detail
