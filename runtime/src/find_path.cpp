/// @file find_path.cpp
/// A* over polygons (Hart, Nilsson, Raphael 1968). A node is a polygon entered at a point of
/// the portal the search crossed, where the line parent -> goal crosses it, kept off the portal
/// ends (the start node at the start point; Detour uses midpoints); an edge costs its 3D
/// length times the area cost of the polygon it runs through, and the goal edge runs from the
/// end polygon's entry point to the end point. The heuristic is the straight-line distance times
/// the filter's cheapest area cost, so it never overestimates. Nodes are re-opened when a
/// cheaper way reaches them (entry points differ per parent, as in Detour's dtNavMeshQuery).
/// When the goal is unreachable (or the node budget runs out) the corridor ends at the reachable
/// (visited) polygon whose closest point lies nearest the goal. When the end polygon lies on
/// another island (islands.h) and the filter accepts the start's whole island, that polygon is
/// found by scanning the island, and the search runs only to it instead of through the island.
/// A PolyCostOverlay (poly_cost.h) adds its extra cost per metre to a polygon's area cost; the
/// extra is >= 0, so the heuristic stays admissible. pathCost costs a given corridor the way the
/// search costs the corridors it builds.

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <optional>
#if defined(__SSE__)
#include <immintrin.h>
#endif

#include "islands.h"
#include "mesh_access.h"
#include "nav/format/assert.h"
#include "nav/runtime/nav_query.h"
#include "nav/runtime/poly_cost.h"
#include "query_scratch.h"

namespace nav::runtime {

namespace {

/// 3D distance (geo::dist), with the square root as the bare SSE instruction where there is one:
/// GCC keeps std::sqrt's errno-setting library call in this file's search loop although a sum of
/// squares is never negative (same correctly rounded result either way).
float distM(const Vec3& a, const Vec3& b) {
  const Vec3 d = geo::sub(a, b);
  const float lengthSq = d.x * d.x + d.y * d.y + d.z * d.z;
#if defined(__SSE__)
  return _mm_cvtss_f32(_mm_sqrt_ss(_mm_set_ss(lengthSq)));
#else
  return std::sqrt(lengthSq);
#endif
}

/// Entry points stay this fraction of the portal's length away from its ends: a point hugging a
/// portal end overstates the next leg when the path must swing out again (docs/benchmarks.md,
/// "Path quality").
constexpr float kEntryMargin = 0.2f;

/// std::clamp(s, kEntryMargin, 1 - kEntryMargin) as two SSE instructions where there are: GCC
/// compiles std::clamp's reference-returning min and max to branches here, and the A* loop
/// mispredicts them often (same value for every finite or infinite s).
float clampToMargin(float s) {
#if defined(__SSE__)
  const __m128 low = _mm_max_ss(_mm_set_ss(s), _mm_set_ss(kEntryMargin));
  return _mm_cvtss_f32(_mm_min_ss(low, _mm_set_ss(1.0f - kEntryMargin)));
#else
  return std::clamp(s, kEntryMargin, 1.0f - kEntryMargin);
#endif
}

/// Where the search enters a polygon across portal a-b coming from `from`: the point where the
/// XZ line from -> goal crosses the portal, clamped into the portal's middle (kEntryMargin).
/// Midpoints overstate the cost of wide portals the path only grazes, so midpoint A* picks
/// longer corridors; any point on the portal keeps g the length of a real path.
Vec3 entryPoint(const Vec3& a, const Vec3& b, const Vec3& from, const Vec3& goal) {
  const float edgeX = b.x - a.x, edgeZ = b.z - a.z;
  const float rayX = goal.x - from.x, rayZ = goal.z - from.z;
  const float denominator = edgeX * rayZ - edgeZ * rayX;  // cross(edge, ray)
  float s = 0;  // parameter along a -> b
  if (std::fabs(denominator) > 1e-9f) {
    s = ((from.x - a.x) * rayZ - (from.z - a.z) * rayX) / denominator;  // cross(from - a, ray) / cross(edge, ray)
  } else {
    s = geo::distSqXZ(a, goal) < geo::distSqXZ(b, goal) ? 0.0f : 1.0f;  // parallel: the end nearer the goal
  }
  return geo::lerp(a, b, clampToMargin(s));
}

/// What the search loop found.
struct SearchOutcome {
  uint32_t lastNode = 0;   // end node, or the node closest to the goal
  bool reached = false;
  bool budgetHit = false;
};

/// One A* search over a snapshot's polygons towards (endRef, endPos), in a SearchPool; with
/// kOverlay, a PolyCostOverlay's extra costs are added (a template parameter, so that the search
/// without one compiles to the same loop as before overlays existed).
/// Not thread-safe (it writes the pool); lives for one findPath call.
template <bool kOverlay>
class PathSearch {
 public:
  PathSearch(const Snapshot& snapshot, SearchPool& pool, const QueryFilter& filter, float heuristicScale,
             PolyRef endRef, const Vec3& endPos, uint32_t maxNodes, const PolyCostOverlay* overlay)
      : snapshot_(snapshot), pool_(pool), filter_(filter), heuristicScale_(heuristicScale), endRef_(endRef),
        endPos_(endPos), maxNodes_(maxNodes), overlay_(overlay),
        endExtraPerM_(kOverlay ? overlay->extraCostPerM(endRef) : 0.0f) {}

  /// Searches from startPos on startRef; the nodes stay in the pool. Throws std::bad_alloc when
  /// the pool cannot grow.
  SearchOutcome run(PolyRef startRef, const Vec3& startPos) {
    pool_.beginSearch(snapshot_.polygonCount());
    const uint32_t start = pool_.addNode(detail::dataOf(snapshot_).denseIndexOf(startRef), startRef);
    pool_.nodes[start].pos = startPos;
    pool_.push(start, distM(startPos, endPos_) * heuristicScale_);
    SearchOutcome outcome;
    outcome.lastNode = start;
    while (!pool_.openEmpty() && !budgetHit_) {
      const uint32_t current = pool_.pop();
      if (pool_.nodes[current].ref == endRef_) {
        outcome.lastNode = current;
        outcome.reached = true;
        break;
      }
      expand(current);
    }
    outcome.budgetHit = budgetHit_;
    return outcome;
  }

 private:
  /// The node being expanded, copied out (relaxing may grow the pool and move it), with the
  /// search's constants beside it: a local the compiler can keep in registers, where members
  /// read through `this` are reloaded after every store into the pool.
  struct From {
    Vec3 pos;
    Vec3 goal;          // endPos_
    float costM = 0;
    float costMul = 1;  // area cost of its polygon
    uint8_t area = 0;   // area id of its polygon
    float heuristicScale = 1;
    uint32_t node = 0;
    PolyRef parentRef;  // its parent's polygon (null for the start): never worth going back to
  };

  void expand(uint32_t current) {
    const SearchNode& node = pool_.nodes[current];
    const detail::SlotEntry& entry = detail::dataOf(snapshot_).slots()[slotOf(node.ref)];
    From from;
    from.pos = node.pos;
    from.goal = endPos_;
    from.costM = node.costM;
    from.area = entry.tile->data.polys[polyIndexOf(node.ref)].area;
    from.costMul = filter_.costOf(from.area);
    if constexpr (kOverlay) from.costMul += overlay_->extraCostPerM(node.ref);
    from.heuristicScale = heuristicScale_;
    from.node = current;
    from.parentRef = node.parent != UINT32_MAX ? pool_.nodes[node.parent].ref : PolyRef{};
    forEachNeighbourPoly(snapshot_, entry, node.ref,
                         [this, &from](PolyRef next, const Poly& poly, uint32_t dense, int, const Vec3& a, const Vec3& b) {
                           if (next != from.parentRef && usable(poly)) relax(from, next, poly, dense, a, b);
                         });
  }

  /// filter_.passes(poly) with the two area masks folded into one (worked out once a search).
  bool usable(const Poly& poly) const {
    return poly.area < kAreaCount && ((usableAreas_ >> poly.area) & 1u) != 0 && (poly.flags & filter_.includeFlags) != 0 &&
           (poly.flags & filter_.excludeFlags) == 0;
  }

  /// Offers polygon `next` (its Poly and dense index), entered across a-b from the node `from`
  /// being expanded: a new node, or a cheaper way to a known one.
  void relax(const From& from, PolyRef next, const Poly& poly, uint32_t dense, const Vec3& a, const Vec3& b) {
    if (budgetHit_) return;
    const uint32_t node = pool_.nodeOf(dense);
    // Every way through `from` costs at least from.costM (edge costs are >= 0): a node reached
    // as cheaply already (e.g. one expanded before `from`) needs no entry point worked out.
    if (node != UINT32_MAX && pool_.nodes[node].costM <= from.costM) return;
    const Vec3 entry = entryPoint(a, b, from.pos, from.goal);
    float costM = from.costM + distM(from.pos, entry) * from.costMul;
    if (entryCostAreas_ != 0) costM += filter_.entryCostOf(from.area, poly.area);
    const float toGoalM = distM(entry, from.goal);
    float heuristicM = toGoalM * from.heuristicScale;
    if (next == endRef_) {
      if constexpr (kOverlay) {
        costM += toGoalM * (filter_.costOf(poly.area) + endExtraPerM_);
      } else {
        costM += toGoalM * filter_.costOf(poly.area);
      }
      heuristicM = 0;
    }
    if (node == UINT32_MAX) {
      if (maxNodes_ != 0 && pool_.nodes.size() >= maxNodes_) {
        budgetHit_ = true;
        return;
      }
      pool_.push(pool_.addNode(dense, SearchNode{entry, costM, next, from.node, UINT32_MAX}), costM + heuristicM);
      return;
    }
    if (costM >= pool_.nodes[node].costM) return;
    SearchNode& target = pool_.nodes[node];
    target.pos = entry;
    target.costM = costM;
    target.parent = from.node;
    if (target.heapIndex == UINT32_MAX) {
      pool_.push(node, costM + heuristicM);
    } else {
      pool_.decreased(node, costM + heuristicM);
    }
  }

  const Snapshot& snapshot_;
  SearchPool& pool_;
  const QueryFilter& filter_;
  const float heuristicScale_;
  const PolyRef endRef_;
  const Vec3 endPos_;
  const uint32_t maxNodes_;
  const uint64_t usableAreas_ = filter_.usableAreaMask();  // worked out once a search
  const uint64_t entryCostAreas_ = filter_.entryCostAreaMask;
  bool budgetHit_ = false;
  const PolyCostOverlay* const overlay_;  // non-null with kOverlay
  const float endExtraPerM_;              // the overlay's extra cost of the end polygon
};

/// Runs a PathSearch, with the overlay's costs when there is one.
SearchOutcome runSearch(const Snapshot& snapshot, SearchPool& pool, const QueryFilter& filter, float heuristicScale,
                        PolyRef endRef, const Vec3& endPos, PolyRef startRef, const Vec3& startPos,
                        const PathOptions& options) {
  if (options.costOverlay != nullptr && !options.costOverlay->empty()) {
    PathSearch<true> search(snapshot, pool, filter, heuristicScale, endRef, endPos, options.maxNodes,
                            options.costOverlay);
    return search.run(startRef, startPos);
  }
  PathSearch<false> search(snapshot, pool, filter, heuristicScale, endRef, endPos, options.maxNodes, nullptr);
  return search.run(startRef, startPos);
}

/// Why a search's corridor ends short of the end polygon (None: it reaches it). The budget stops
/// the search before the end is reached, so a search that hit it never reached the end.
PartialReason partialReasonOf(const SearchOutcome& outcome, bool endReachable) {
  NAV_ASSERT(!(outcome.budgetHit && outcome.reached));
  if (outcome.budgetHit) return PartialReason::NodeBudget;
  return outcome.reached && endReachable ? PartialReason::None : PartialReason::Unreachable;
}

/// Walks parents back from `last` and writes the corridor from the start (a prefix when the
/// span is too small).
void writeCorridor(const std::vector<SearchNode>& nodes, std::vector<uint32_t>& chain, uint32_t last,
                   std::span<PolyRef> corridor, PathResult& result) {
  chain.clear();
  for (uint32_t node = last; node != UINT32_MAX; node = nodes[node].parent) {
    NAV_ASSERT(chain.size() < nodes.size());  // parents never form a cycle
    chain.push_back(node);
  }
  result.polysNeeded = chain.size();
  result.polyCount = std::min(chain.size(), corridor.size());
  for (size_t i = 0; i < result.polyCount; ++i) corridor[i] = nodes[chain[chain.size() - 1 - i]].ref;
}

/// True when every node on the way back from `last` was entered on the XZ line start -> end
/// (within 0.1 mm a metre): the corridor then holds the straight path already.
bool enteredOnStraightLine(const std::vector<SearchNode>& nodes, uint32_t last, const Vec3& startPos,
                           const Vec3& endPos) {
  const float lengthSq = geo::distSqXZ(startPos, endPos);
  const float limitSq = 1e-8f * lengthSq * lengthSq;  // (|line| x 1e-4 |line|)^2
  for (uint32_t node = last; node != UINT32_MAX; node = nodes[node].parent) {
    const float offLine = geo::orient(startPos, endPos, nodes[node].pos);  // |line| x distance off it
    if (offLine * offLine > limitSq) return false;
  }
  return true;
}

/// The dearest cost per metre (area cost + the overlay's extra) of the polygons in `polys`.
float maxCostMulWithOverlay(const Snapshot& snapshot, std::span<const PolyRef> polys, const QueryFilter& filter,
                            const PolyCostOverlay& overlay) {
  float maxCostMul = 0;
  for (const PolyRef ref : polys) {
    maxCostMul = std::max(maxCostMul, filter.costOf(view(snapshot, ref).poly->area) + overlay.extraCostPerM(ref));
  }
  return maxCostMul;
}

/// The entry costs (closed doors planned through) of walking `polys` in order.
float entryCostsOf(const Snapshot& snapshot, std::span<const PolyRef> polys, const QueryFilter& filter) {
  if (filter.entryCostAreaMask == 0) return 0;
  float costM = 0;
  for (size_t i = 1; i < polys.size(); ++i) {
    costM += filter.entryCostOf(view(snapshot, polys[i - 1]).poly->area, view(snapshot, polys[i]).poly->area);
  }
  return costM;
}

/// The straight segment start->end over the mesh: when it stays on the mesh (no wall, no polygon
/// the filter rejects) and reaches the end polygon, `out` holds the polygons it crosses and the
/// result is its cost, its 3D length times the dearest area cost it crosses; else INFINITY.
float straightSegmentCost(const Snapshot& snapshot, PolyRef startRef, PolyRef endRef, const Vec3& startPos,
                          const Vec3& endPos, const QueryFilter& filter, std::vector<PolyRef>& out) {
  if (startRef == endRef) return INFINITY;
  out.resize(std::max<size_t>(out.size(), 64));
  float maxCostMul = 0;
  RaycastResult ray = raycastOn(snapshot, startRef, startPos, endPos, filter, out, &maxCostMul, HitHeight::OnSegment);
  if (ray.status == QueryStatus::BufferTooSmall) {
    out.resize(ray.polysNeeded);
    ray = raycastOn(snapshot, startRef, startPos, endPos, filter, out, &maxCostMul, HitHeight::OnSegment);
  }
  if (ray.status != QueryStatus::Ok || ray.hit || ray.lastPoly != endRef) return INFINITY;
  out.resize(ray.polyCount);
  return geo::dist(startPos, endPos) * maxCostMul + entryCostsOf(snapshot, out, filter);
}

/// Lower bounds are shrunk by this factor before they skip a polygon, so that float rounding
/// in a bound never skips the polygon that ties or wins.
constexpr float kBoundSlack = 0.9999f;

/// Squared 3D distance from `pos` to `box` (0 inside): a lower bound of the squared distance to
/// any point of the box.
[[gnu::always_inline]] inline float boxDistSq(const Aabb& box, const Vec3& pos) {
  const float gapX = std::max(std::max(box.min.x - pos.x, pos.x - box.max.x), 0.0f);
  const float gapY = std::max(std::max(box.min.y - pos.y, pos.y - box.max.y), 0.0f);
  const float gapZ = std::max(std::max(box.min.z - pos.z, pos.z - box.max.z), 0.0f);
  return gapX * gapX + gapY * gapY + gapZ * gapZ;
}

/// Keeps, among the candidate polygons offered, the one whose closest point lies nearest `goal`
/// (3D); ties go to the lower candidate index. A seed candidate likely to lie near is measured
/// first, so that its distance lets lower bounds skip most other candidates before their closest
/// point is worked out: first the distance to the polygon's surface box (worked out when its
/// tile was added), then its shape in XZ (surfaceDistSqBound).
class NearestToGoal {
 public:
  NearestToGoal(const Snapshot& snapshot, const Vec3& goal, PolyRef seedRef, uint32_t seedIndex)
      : snapshot_(snapshot), goal_(goal), seed_(seedIndex), best_(seedIndex) {
    bestDistSq_ = distSqOf(view(snapshot, seedRef), bestPoint_);
  }

  /// Offers candidate `index`, polygon `ref` with surface box `box` (surfaceBoxOf; the seed is
  /// skipped: it was measured first). True when it became the nearest.
  bool offer(PolyRef ref, const Aabb& box, uint32_t index) {
    if (index == seed_ || cannotWin(boxDistSq(box, goal_), index)) return false;
    const PolyView p = view(snapshot_, ref);
    if (cannotWin(surfaceDistSqBound(p, box, goal_, bestDistSq_ / kBoundSlack), index)) return false;
    Vec3 point;
    const float distSq = distSqOf(p, point);
    if (distSq < bestDistSq_ || (distSq == bestDistSq_ && index < best_)) {
      bestDistSq_ = distSq;
      best_ = index;
      bestPoint_ = point;
      return true;
    }
    return false;
  }
  /// The index of the nearest candidate offered so far.
  uint32_t best() const { return best_; }
  /// Its closest point to the goal.
  const Vec3& bestPoint() const { return bestPoint_; }
  /// False when no candidate at a squared distance >= lowerBoundSq and an index >= firstIndex
  /// can win any more.
  bool mayWin(float lowerBoundSq, uint32_t firstIndex) const { return !cannotWin(lowerBoundSq, firstIndex); }

 private:
  float distSqOf(const PolyView& p, Vec3& point) const {
    bool overPoly = false;
    point = closestPointOn(p, goal_, overPoly);
    const Vec3 d = geo::sub(point, goal_);
    return d.x * d.x + d.y * d.y + d.z * d.z;
  }
  bool cannotWin(float lowerBoundSq, uint32_t index) const {
    lowerBoundSq *= kBoundSlack;
    return lowerBoundSq > bestDistSq_ || (lowerBoundSq == bestDistSq_ && index > best_);
  }

  const Snapshot& snapshot_;
  const Vec3 goal_;
  const uint32_t seed_;
  uint32_t best_;
  float bestDistSq_ = INFINITY;
  Vec3 bestPoint_;
};

/// The node whose polygon lies closest (3D, closest point) to the goal: where a partial path ends
/// (ties: the lower node index). The seed is the node whose entry point lies nearest the goal.
uint32_t closestToGoal(const Snapshot& snapshot, const std::vector<SearchNode>& nodes, const Vec3& goal) {
  uint32_t seed = 0;
  float seedDistSq = INFINITY;
  for (uint32_t i = 0; i < nodes.size(); ++i) {
    const Vec3 d = geo::sub(nodes[i].pos, goal);
    const float distSq = d.x * d.x + d.y * d.y + d.z * d.z;
    if (distSq < seedDistSq || i == 0) seed = i, seedDistSq = distSq;
  }
  NearestToGoal nearest(snapshot, goal, nodes[seed].ref, seed);
  for (uint32_t i = 0; i < nodes.size(); ++i) nearest.offer(nodes[i].ref, surfaceBoxOf(snapshot, nodes[i].ref), i);
  return nearest.best();
}

/// Where a search that cannot reach the end polygon must go instead: the end of the partial path.
struct PartialTarget {
  PolyRef ref;  ///< the reachable polygon whose closest point lies nearest the goal
  Vec3 pos;     ///< that closest point
};

/// When the end polygon lies on another island than the start (islands.h), no path reaches it,
/// whatever the filter. When the filter also accepts every polygon of the start's island, every
/// one of them is reachable, so the partial path's end is found by scanning the island (ties: the
/// first in forEachIslandPoly's order) and the search needs to run only to it, not through the
/// whole island; parts whose box lies too far are skipped whole. `firstIndex` is scratch.
/// Nothing when the end may be reachable, or when the filter leaves out part of the island (then
/// only the search knows what it can reach).
std::optional<PartialTarget> partialTargetByIsland(const Snapshot& snapshot, PolyRef startRef, PolyRef endRef,
                                                   const Vec3& endPos, const QueryFilter& filter,
                                                   std::vector<uint32_t>& firstIndex) {
  const detail::IslandTable* islands = detail::dataOf(snapshot).islands();
  if (islands == nullptr) return std::nullopt;
  const uint32_t island = islands->islandOf(snapshot, startRef);
  if (island == islands->islandOf(snapshot, endRef)) return std::nullopt;
  if (!islands->acceptsAll(island, filter.usableAreaMask(), filter.includeFlags, filter.excludeFlags)) return std::nullopt;
  // Seed: in the part whose box lies nearest, the polygon whose surface box lies nearest.
  const std::span<const detail::PartAt> parts = islands->partsOf(island);
  const std::span<const Aabb> partBoxes = islands->partBoxesOf(island);
  firstIndex.resize(parts.size());  // per part: the island polygon order index of its first polygon
  uint32_t seedPart = 0, polys = 0;
  float seedPartDistSq = INFINITY;
  for (uint32_t k = 0; k < parts.size(); ++k) {
    firstIndex[k] = polys;
    polys += detail::partSize(snapshot, parts[k]);
    const float distSq = boxDistSq(partBoxes[k], endPos);
    if (distSq < seedPartDistSq || k == 0) seedPart = k, seedPartDistSq = distSq;
  }
  PolyRef seedRef;
  uint32_t seed = 0, i = firstIndex[seedPart];
  float seedDistSq = INFINITY;
  detail::forEachPartPoly(snapshot, parts[seedPart], [&](PolyRef ref, const Aabb& box) {
    const float distSq = boxDistSq(box, endPos);
    if (distSq < seedDistSq || !seedRef) seedRef = ref, seed = i, seedDistSq = distSq;
    ++i;
  });
  // Then every part whose box may still hold a polygon as near (lower bound: its box), polygon by polygon.
  NearestToGoal nearest(snapshot, endPos, seedRef, seed);
  PolyRef ref = seedRef;
  for (uint32_t k = 0; k < parts.size(); ++k) {
    if (!nearest.mayWin(boxDistSq(partBoxes[k], endPos), firstIndex[k])) continue;
    i = firstIndex[k];
    detail::forEachPartPoly(snapshot, parts[k], [&](PolyRef candidate, const Aabb& box) {
      if (nearest.offer(candidate, box, i++)) ref = candidate;
    });
  }
  return PartialTarget{ref, nearest.bestPoint()};
}

}  // namespace

PathResult NavQuery::findPath(PolyRef startRef, PolyRef endRef, const Vec3& startPos, const Vec3& endPos,
                              const QueryFilter& callerFilter, std::span<PolyRef> corridor,
                              const PathOptions& options) noexcept {
  PathResult result;
  if (!geo::finite(startPos) || !geo::finite(endPos)) return result;
  if (!scratch_) {
    result.status = QueryStatus::OutOfMemory;
    return result;
  }
  Scratch& scratch = *scratch_;
  if (!scratch.termsOf(callerFilter).costsValid) return result;
  const Snapshot& snapshot = acquire();
  const QueryFilter& filter = underAreaState(snapshot, callerFilter);
  const FilterTerms& terms = scratch.termsOf(filter);
  for (const PolyRef ref : {startRef, endRef}) {
    if (const QueryStatus s = snapshot.check(ref); s != QueryStatus::Ok) {
      result.status = s;
      return result;
    }
  }
  if (!filter.passes(*view(snapshot, startRef).poly)) {
    result.status = QueryStatus::NoPath;
    return result;
  }
  if (options.optimal)
    return findOptimalPath(snapshot, callerFilter, filter, startRef, endRef, startPos, endPos, corridor, options);
  SearchOutcome outcome;
  bool endReachable = true;
  uint32_t nodesTouched = 0;  // no search: 0
  try {
    // An end on another island: search towards the partial path's end instead (when known).
    const std::optional<PartialTarget> partial = partialTargetByIsland(snapshot, startRef, endRef, endPos, filter, scratch.work);
    endReachable = !partial;
    if (partial) lastProjection_ = Projection{partial->ref, endPos, partial->pos};
    const PolyRef targetRef = partial ? partial->ref : endRef;
    const Vec3 targetPos = partial ? partial->pos : endPos;
    // Every path costs at least its 3D length times the cheapest usable area cost, and is at
    // least as long as the straight segment: a segment that stays on the mesh and crosses no
    // dearer area is the cheapest path there is, and no search is needed. Otherwise A* runs, and
    // its corridor still gives way to the segment when that costs no more: midpoint-style A* may
    // pick one of many equal-cost corridors whose funnelled path bends where a straight line would do.
    float straightCostM =
        straightSegmentCost(snapshot, startRef, targetRef, startPos, targetPos, filter, scratch.shortcut);
    if (options.costOverlay != nullptr && !options.costOverlay->empty() && straightCostM != INFINITY) {
      // With an overlay the segment costs its length times the dearest area cost + extra it crosses.
      straightCostM = geo::dist(startPos, targetPos) *
                          maxCostMulWithOverlay(snapshot, scratch.shortcut, filter, *options.costOverlay) +
                      entryCostsOf(snapshot, scratch.shortcut, filter);
    }
    bool straight = straightCostM <= geo::dist(startPos, targetPos) * terms.heuristicScale;
    if (straight) {
      outcome.reached = true;
    } else {
      outcome =
          runSearch(snapshot, scratch, filter, terms.heuristicScale, targetRef, targetPos, startRef, startPos, options);
      if (!outcome.reached) outcome.lastNode = closestToGoal(snapshot, scratch.nodes, endPos);
      nodesTouched = static_cast<uint32_t>(scratch.nodes.size());
      straight = outcome.reached && straightCostM <= scratch.nodes[outcome.lastNode].costM &&
                 !enteredOnStraightLine(scratch.nodes, outcome.lastNode, startPos, targetPos);
    }
    if (straight) {
      result.polysNeeded = scratch.shortcut.size();
      result.polyCount = std::min(scratch.shortcut.size(), corridor.size());
      std::copy_n(scratch.shortcut.begin(), result.polyCount, corridor.begin());
    } else {
      writeCorridor(scratch.nodes, scratch.work, outcome.lastNode, corridor, result);
    }
  } catch (const std::bad_alloc&) {
    result.status = QueryStatus::OutOfMemory;
    return result;
  }
  result.partialReason = partialReasonOf(outcome, endReachable);
  result.nodesTouched = nodesTouched;
  if (result.polyCount < result.polysNeeded) {
    result.status = QueryStatus::BufferTooSmall;
  } else {
    result.status = result.partialReason == PartialReason::None ? QueryStatus::Ok : QueryStatus::Partial;
  }
  return result;
}

PathResult NavQuery::findPath(PolyRef startRef, PolyRef endRef, const Vec3& startPos, const Vec3& endPos,
                              const QueryFilter& filter, std::vector<PolyRef>& corridor,
                              const PathOptions& options) noexcept {
  if (!scratch_) return findPath(startRef, endRef, startPos, endPos, filter, std::span<PolyRef>{}, options);
  try {
    // The search writes into a scratch buffer that keeps its size between calls, so a warm call
    // does not fill the caller's vector with null refs first; the corridor is copied over once.
    std::vector<PolyRef>& buffer = scratch_->corridor;
    if (buffer.size() < 256) buffer.resize(256);
    PathResult result = findPath(startRef, endRef, startPos, endPos, filter, std::span<PolyRef>(buffer), options);
    if (result.status == QueryStatus::BufferTooSmall) {
      buffer.resize(result.polysNeeded);
      result = findPath(startRef, endRef, startPos, endPos, filter, std::span<PolyRef>(buffer), options);
    }
    corridor.assign(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(result.polyCount));
    // findPath(span) checked its two refs and walked the rest from them on snapshot_.
    const bool written = result.status == QueryStatus::Ok || result.status == QueryStatus::Partial;
    scratch_->corridorVersion = written && snapshot_ ? snapshot_->version() : 0;
    scratch_->corridorCount = result.polyCount;
    return result;
  } catch (const std::bad_alloc&) {
    PathResult result;
    result.status = QueryStatus::OutOfMemory;
    return result;
  }
}

namespace {

/// The cost per metre of walking through `ref` (valid): area cost plus the overlay's extra.
float costPerMOf(const Snapshot& snapshot, PolyRef ref, const QueryFilter& filter, const PolyCostOverlay* overlay) {
  const float areaCost = filter.costOf(view(snapshot, ref).poly->area);
  return overlay != nullptr ? areaCost + overlay->extraCostPerM(ref) : areaCost;
}

/// The portal from `from` (valid) to its neighbour `to`, as the search sees it (the first
/// neighbour link to `to`). False when `to` is no neighbour.
bool searchPortal(const Snapshot& snapshot, PolyRef from, PolyRef to, Vec3& a, Vec3& b) {
  bool found = false;
  forEachNeighbourPoly(snapshot, detail::dataOf(snapshot).slots()[slotOf(from)], from,
                       [&](PolyRef next, const Poly&, uint32_t, int, const Vec3& portalA, const Vec3& portalB) {
                         if (found || next != to) return;
                         found = true;
                         a = portalA;
                         b = portalB;
                       });
  return found;
}

}  // namespace

PathCostResult NavQuery::pathCost(std::span<const PolyRef> corridor, const Vec3& startPos, const Vec3& endPos,
                                  const QueryFilter& callerFilter, const PolyCostOverlay* overlay) noexcept {
  PathCostResult result;
  if (corridor.empty() || !geo::finite(startPos) || !geo::finite(endPos)) return result;
  if (!scratch_) {
    result.status = QueryStatus::OutOfMemory;
    return result;
  }
  if (!scratch_->termsOf(callerFilter).costsValid) return result;
  const Snapshot& snapshot = acquire();
  const QueryFilter& filter = underAreaState(snapshot, callerFilter);
  for (const PolyRef ref : corridor) {
    if (const QueryStatus s = snapshot.check(ref); s != QueryStatus::Ok) {
      result.status = s;
      return result;
    }
  }
  Vec3 pos = startPos;
  float cost = 0;
  for (size_t i = 0; i + 1 < corridor.size(); ++i) {
    Vec3 a, b;
    if (!searchPortal(snapshot, corridor[i], corridor[i + 1], a, b)) return result;
    const Vec3 entry = entryPoint(a, b, pos, endPos);
    cost += distM(pos, entry) * costPerMOf(snapshot, corridor[i], filter, overlay);
    pos = entry;
  }
  cost += distM(pos, endPos) * costPerMOf(snapshot, corridor.back(), filter, overlay);
  result.status = QueryStatus::Ok;
  result.cost = cost + entryCostsOf(snapshot, corridor, filter);
  return result;
}

}  // namespace nav::runtime
