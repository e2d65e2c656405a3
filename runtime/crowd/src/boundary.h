#pragma once
/// @file boundary.h
/// The navmesh walls near an agent, as obstacle segments for the avoidance solver. Threading:
/// reads one immutable Snapshot; safe from any thread.

#include <span>
#include <vector>

#include "nav/crowd/avoidance.h"
#include "nav/runtime/nav_mesh.h"
#include "nav/runtime/poly_ref.h"

namespace nav::crowd::detail {

/// Appends to `out` the wall edges (neighbour code kEdgeWall) within `rangeM` of `centerM` (XZ)
/// of the polygons around the agent: `seeds` (its polygon and the first corridor polygons) and
/// the polygons reached from them through internal edges of their tiles while they lie within
/// `rangeM`. Portal edges between tiles are not walls. Stale or null seeds are skipped; each
/// polygon is visited once, in a deterministic order.
void collectWallSegments(const runtime::Snapshot& snapshot, std::span<const runtime::PolyRef> seeds, Vec2 centerM,
                         float rangeM, std::vector<AvoidanceSegment>& out);
/// collectWallSegments with the caller's scratch for the visited polygons (no allocation once
/// `visited` has grown).
void collectWallSegments(const runtime::Snapshot& snapshot, std::span<const runtime::PolyRef> seeds, Vec2 centerM,
                         float rangeM, std::vector<AvoidanceSegment>& out, std::vector<runtime::PolyRef>& visited);

/// Distance from `pointM` to the segment a-b in XZ, metres.
float distanceToSegmentM(Vec2 pointM, Vec2 aM, Vec2 bM);

/// Moves each of `segments` `byM` farther from `centerM`, along its normal: the agent may then
/// come that much closer to the wall than its radius (its feet point stays on the mesh). A
/// segment whose line passes through `centerM` is left where it is.
void moveSegmentsAway(std::span<AvoidanceSegment> segments, Vec2 centerM, float byM);

}  // namespace nav::crowd::detail
