/// @file find_path_optimal.cpp
/// findPath with PathOptions::optimal: the cost model check (uniform costs, else the default
/// search), the optimal search (optimal_search.h) to the end polygon, and partial paths: when
/// the end lies on another island or the filter cuts it off, the default search names the
/// reachable polygon nearest the goal and the optimal search runs to its closest point.

#include <algorithm>
#include <new>

#include "islands.h"
#include "mesh_access.h"
#include "nav/runtime/nav_query.h"
#include "optimal_search.h"
#include "query_scratch.h"

namespace nav::runtime {

namespace {

/// True when every path's cost under `filter` and `options` is its length times one constant:
/// the usable areas cost alike, no entry costs, no overlay extra.
bool uniformCosts(const QueryFilter& filter, const PathOptions& options) {
  if (options.costOverlay != nullptr && !options.costOverlay->empty()) return false;
  if (filter.entryCostAreaMask != 0 && filter.entryCostM > 0) return false;
  const uint64_t usable = filter.usableAreaMask();
  float cost = -1;
  for (uint32_t area = 0; area < kAreaCount; ++area) {
    if (((usable >> area) & 1u) == 0) continue;
    if (cost >= 0 && filter.areaCost[area] != cost) return false;
    cost = filter.areaCost[area];
  }
  return true;
}

/// False when a and b lie on different islands (no path joins them under any filter).
bool mayConnect(const Snapshot& snapshot, PolyRef a, PolyRef b) {
  const detail::IslandTable* islands = detail::dataOf(snapshot).islands();
  return islands == nullptr || islands->islandOf(snapshot, a) == islands->islandOf(snapshot, b);
}

/// The point of polygon `ref` (valid) closest to `pos`.
Vec3 closestOn(const Snapshot& snapshot, PolyRef ref, const Vec3& pos) {
  bool overPoly = false;
  return closestPointOn(view(snapshot, ref), pos, overPoly);
}

/// True when the straight segment start -> end stays on the polygons the filter passes and reaches
/// endRef (the shortest path there is): `polys` then holds the polygons it crosses.
bool straightSegment(const Snapshot& snapshot, PolyRef startRef, PolyRef endRef, const Vec3& start, const Vec3& end,
                     const QueryFilter& filter, std::vector<PolyRef>& polys) {
  polys.resize(std::max<size_t>(polys.size(), 64));
  RaycastResult ray = raycastOn(snapshot, startRef, start, end, filter, polys, nullptr, HitHeight::OnSegment);
  if (ray.status == QueryStatus::BufferTooSmall) {
    polys.resize(ray.polysNeeded);
    ray = raycastOn(snapshot, startRef, start, end, filter, polys, nullptr, HitHeight::OnSegment);
  }
  if (ray.status != QueryStatus::Ok || ray.hit || ray.lastPoly != endRef) return false;
  polys.resize(ray.polyCount);
  return true;
}

/// Copies `polys` into the caller's span and sets the counts and the status.
void writeResult(const std::vector<PolyRef>& polys, std::span<PolyRef> corridor, PathResult& result) {
  result.polysNeeded = polys.size();
  result.polyCount = std::min(polys.size(), corridor.size());
  std::copy_n(polys.begin(), result.polyCount, corridor.begin());
  if (result.polyCount < result.polysNeeded) {
    result.status = QueryStatus::BufferTooSmall;
  } else {
    result.status = result.partialReason == PartialReason::None ? QueryStatus::Ok : QueryStatus::Partial;
  }
}

}  // namespace

PathResult NavQuery::findOptimalPath(const Snapshot& snapshot, const QueryFilter& callerFilter,
                                     const QueryFilter& filter, PolyRef startRef, PolyRef endRef, const Vec3& startPos,
                                     const Vec3& endPos, std::span<PolyRef> corridor, const PathOptions& options) {
  PathOptions fallback = options;
  fallback.optimal = false;
  if (!uniformCosts(filter, options))
    return findPath(startRef, endRef, startPos, endPos, callerFilter, corridor, fallback);
  Scratch& scratch = *scratch_;
  PathResult result;
  result.optimal = true;
  try {
    std::vector<PolyRef>& polys = scratch.optimalCorridor;
    const Vec3 start = closestOn(snapshot, startRef, startPos);
    OptimalOutcome outcome;
    const bool mayReach = mayConnect(snapshot, startRef, endRef);
    if (startRef == endRef) {
      polys.assign(1, startRef);
      outcome.reached = true;
    } else if (mayReach && filter.passes(*view(snapshot, endRef).poly)) {
      const Vec3 end = closestOn(snapshot, endRef, endPos);
      outcome.reached = straightSegment(snapshot, startRef, endRef, start, end, filter, polys);
      if (!outcome.reached) {
        outcome =
            searchOptimal(snapshot, scratch.optimal, filter, startRef, start, endRef, end, options.maxNodes, polys);
      }
    }
    result.nodesTouched = outcome.nodes;
    if (outcome.budgetHit) result.partialReason = PartialReason::NodeBudget;
    if (!outcome.reached && !outcome.budgetHit) {
      // Unreachable: the default search names the reachable polygon nearest the goal.
      std::vector<PolyRef>& partial = scratch.fallbackCorridor;
      if (partial.size() < 256) partial.resize(256);
      PathResult known =
          findPath(startRef, endRef, startPos, endPos, callerFilter, std::span<PolyRef>(partial), fallback);
      if (known.status == QueryStatus::BufferTooSmall) {
        partial.resize(known.polysNeeded);
        known = findPath(startRef, endRef, startPos, endPos, callerFilter, std::span<PolyRef>(partial), fallback);
      }
      if (!hasResult(known.status) || known.polyCount == 0) return known;
      result.partialReason =
          known.partialReason == PartialReason::None ? PartialReason::Unreachable : known.partialReason;
      const PolyRef lastRef = partial[known.polyCount - 1];
      if (lastRef == startRef) {
        polys.assign(1, startRef);
      } else {
        const OptimalOutcome toLast = searchOptimal(snapshot, scratch.optimal, filter, startRef, start, lastRef,
                                                    closestOn(snapshot, lastRef, endPos), options.maxNodes, polys);
        result.nodesTouched += toLast.nodes;
        if (!toLast.reached)
          polys.assign(partial.begin(), partial.begin() + static_cast<std::ptrdiff_t>(known.polyCount));
      }
    }
    writeResult(polys, corridor, result);
  } catch (const std::bad_alloc&) {
    result.status = QueryStatus::OutOfMemory;
  }
  return result;
}

}  // namespace nav::runtime
