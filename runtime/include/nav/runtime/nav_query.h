#pragma once
/// @file nav_query.h
/// NavQuery: the path queries over a NavMesh - nearest polygon, A* over polygons, straight path
/// (funnel), raycast along the surface, polygon height, seeded random points.
///
/// Threading: a NavQuery is NOT thread-safe: use one per thread (it owns its scratch memory: the
/// node pool and open list, which grow as needed and are reused, so there is no allocation per
/// query after warm-up). Any number of NavQuery objects may share one NavMesh, also while tiles
/// are swapped. Each call reads the snapshot current when the call starts and keeps it pinned
/// until a later call sees a newer version (or release() is called); snapshot() names it, and a
/// SnapshotHold keeps every call on one snapshot while it lives. The pin takes no lock and never
/// waits for a writer (a hazard slot the mesh's writers respect before they free a replaced
/// snapshot; one slot a NavQuery, taken at construction). A ref
/// from an older snapshot whose tile was replaced or removed is rejected with StaleRef.
/// No member function throws; every one validates its input (NaN/Inf -> InvalidInput).

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "nav/format/geometry.h"
#include "nav/runtime/nav_mesh.h"
#include "nav/runtime/poly_cost.h"
#include "nav/runtime/poly_ref.h"
#include "nav/runtime/query_filter.h"
#include "nav/runtime/status.h"

namespace nav::runtime {

/// Default half extents of the nearest-polygon search box, metres (x, y, z).
inline constexpr Vec3 kDefaultHalfExtents{2.0f, 4.0f, 2.0f};

/// Result of findNearestPoly.
struct NearestPoly {
  QueryStatus status = QueryStatus::NotFound;  ///< Ok, NotFound (nothing in the box), InvalidInput
  PolyRef ref;                                 ///< nearest polygon passing the filter
  Vec3 point;                                  ///< closest point on it (detail-mesh height)
  bool overPoly = false;                       ///< the query point lies over the polygon in XZ
};

/// A point on a polygon (closestPointOnPoly).
struct PolyPoint {
  QueryStatus status = QueryStatus::InvalidInput;  ///< Ok, StaleRef, InvalidInput
  Vec3 point;                                      ///< closest point on the polygon
  bool overPoly = false;                           ///< the input lies over the polygon in XZ
};

/// Result of getPolyHeight.
struct PolyHeight {
  QueryStatus status = QueryStatus::InvalidInput;  ///< Ok; NotFound when outside the polygon in XZ
  float heightM = 0;                               ///< surface height (detail mesh) at (x, z)
};

/// Result of areConnected.
struct Connection {
  QueryStatus status = QueryStatus::InvalidInput;  ///< Ok, StaleRef, InvalidInput
  bool connected = false;  ///< the two polygons lie on one island (see areConnected)
};

/// Options of findPath.
struct PathOptions {
  uint32_t maxNodes = 0;  ///< node budget: 0 = unlimited; when hit the result is Partial
  /// Extra cost per metre per polygon on top of the filter's area costs (poly_cost.h); null =
  /// area costs only. Read during the call only: the caller keeps it alive until findPath returns.
  const PolyCostOverlay* costOverlay = nullptr;
  /// The truly shortest any-angle path (XZ length) instead of A*'s corridor: findPath returns
  /// the corridor of the shortest path over the polygons the filter passes, and
  /// findStraightPath on it gives that path (docs/runtime.md, "Optimal paths"). Uniform costs
  /// only: when the usable areas' costs differ, closed doors carry an entry cost or costOverlay
  /// is non-empty, the default search runs instead (PathResult::optimal tells). maxNodes counts
  /// the optimal search's nodes (interval nodes, several per polygon).
  bool optimal = false;
};

/// Result of findPath; the corridor (polygons start .. last) is in the caller's buffer.
struct PathResult {
  /// Ok (the corridor reaches the end polygon), Partial (it ends short: see partialReason),
  /// BufferTooSmall (either of those, cut to the buffer), or an error (no corridor).
  QueryStatus status = QueryStatus::InvalidInput;
  /// Why the corridor ends short of the end polygon; None when it reaches it or on an error.
  PartialReason partialReason = PartialReason::None;
  size_t polyCount = 0;       ///< corridor polygons written (a prefix when BufferTooSmall)
  size_t polysNeeded = 0;     ///< corridor length the full result needs
  uint32_t nodesTouched = 0;  ///< A* nodes created (the work done)
  /// True when PathOptions::optimal ran the optimal search (false: the default A* ran, also when
  /// optimal was asked for under non-uniform costs).
  bool optimal = false;

  /// True when the corridor (the full one, when BufferTooSmall) reaches the end polygon.
  bool complete() const noexcept { return hasResult(status) && partialReason == PartialReason::None; }
  /// True when PathOptions::maxNodes stopped the search.
  bool budgetHit() const noexcept { return partialReason == PartialReason::NodeBudget; }
};

/// Result of pathCost.
struct PathCostResult {
  /// Ok; InvalidInput (empty corridor, polygons that are not neighbours, a NaN point, area costs
  /// that are not positive and finite, a null ref), StaleRef, OutOfMemory.
  QueryStatus status = QueryStatus::InvalidInput;
  float cost = 0;  ///< the corridor's cost: metres x cost per metre (area cost + overlay extra)
};

/// Flags of one straight-path corner.
enum CornerFlags : uint8_t {
  kCornerStart = 1,  ///< the path's start point
  kCornerEnd = 2,    ///< the path's end point
};

/// One corner of a straight path.
struct PathCorner {
  Vec3 pos;           ///< corner position, metres
  PolyRef poly;       ///< corridor polygon the path enters at this corner
  uint8_t flags = 0;  ///< CornerFlags
};

/// Result of findStraightPath; corners are in the caller's buffer.
struct StraightPathResult {
  QueryStatus status = QueryStatus::InvalidInput;  ///< Ok, BufferTooSmall, or an error
  size_t cornerCount = 0;   ///< corners written (a prefix when BufferTooSmall)
  size_t cornersNeeded = 0; ///< corners the full result needs
};

/// Result of raycast; crossed polygons are in the caller's buffer.
struct RaycastResult {
  QueryStatus status = QueryStatus::InvalidInput;  ///< Ok, BufferTooSmall, or an error
  bool hit = false;     ///< a wall (or a filtered polygon) stops the ray before the end
  float t = 1.0f;       ///< fraction of start->end reached, 0..1 (1 when not hit)
  Vec3 hitPoint;        ///< start + t * (end - start), y on the surface
  Vec3 hitNormal;       ///< normal of the wall edge that was hit, in XZ, unit (0 when not hit)
  size_t polyCount = 0;     ///< polygons crossed, written to the buffer (prefix when too small)
  size_t polysNeeded = 0;   ///< polygons crossed in total
  PolyRef lastPoly;         ///< polygon the ray ends in (or hits the wall of)
};

/// Result of the random point queries.
struct RandomPoint {
  QueryStatus status = QueryStatus::NotFound;  ///< Ok, NotFound (no polygon passes), or an error
  PolyRef ref;                                 ///< polygon holding the point
  Vec3 point;                                  ///< the point, on the detail surface
};

/// One thread's query context over a shared NavMesh (which must outlive it).
class NavQuery {
 public:
  /// A query context reading `mesh`.
  explicit NavQuery(const NavMesh& mesh) noexcept;
  ~NavQuery();
  NavQuery(const NavQuery&) = delete;
  NavQuery& operator=(const NavQuery&) = delete;

  /// The polygon nearest to `center` inside the box center +- halfExtents that passes `filter`.
  NearestPoly findNearestPoly(const Vec3& center, const Vec3& halfExtents, const QueryFilter& filter) noexcept;
  /// findNearestPoly with kDefaultHalfExtents.
  NearestPoly findNearestPoly(const Vec3& center, const QueryFilter& filter) noexcept {
    return findNearestPoly(center, kDefaultHalfExtents, filter);
  }
  /// The point of polygon `ref` closest to `pos` (inside: pos at the detail-mesh height).
  PolyPoint closestPointOnPoly(PolyRef ref, const Vec3& pos) noexcept;
  /// The detail-mesh height of polygon `ref` at (pos.x, pos.z).
  PolyHeight getPolyHeight(PolyRef ref, const Vec3& pos) noexcept;
  /// Whether some path may join polygons a and b, in O(1): `connected` is true when they lie on
  /// one island (joined through internal and cross-tile links, whatever a filter allows: a
  /// filter that excludes areas between them may still cut them apart), false when no path joins
  /// them under any filter (findPath would return Partial). Islands are labelled with each snapshot.
  Connection areConnected(PolyRef a, PolyRef b) noexcept;

  /// A* from startRef to endRef; startPos/endPos lie on those polygons. When the goal cannot be
  /// reached, the corridor leads to the reachable polygon closest to endPos (Partial).
  PathResult findPath(PolyRef startRef, PolyRef endRef, const Vec3& startPos, const Vec3& endPos,
                      const QueryFilter& filter, std::span<PolyRef> corridor,
                      const PathOptions& options = {}) noexcept;
  /// findPath into a vector (resized to the corridor).
  PathResult findPath(PolyRef startRef, PolyRef endRef, const Vec3& startPos, const Vec3& endPos,
                      const QueryFilter& filter, std::vector<PolyRef>& corridor,
                      const PathOptions& options = {}) noexcept;

  /// The cost of walking `corridor` (adjacent polygons, e.g. a findPath result or what is left of
  /// one) from startPos to endPos under findPath's metric: the path enters each next polygon
  /// where the XZ line from its last entry point to endPos crosses the portal (kept off the
  /// portal's ends, as the search does), each leg costs its 3D length x (area cost + the
  /// overlay's extra) of the polygon it runs through, and the last leg runs to endPos. Two
  /// corridors costed with the same filter, overlay and end points compare like the search's
  /// costs (a one-polygon corridor costs its straight leg).
  PathCostResult pathCost(std::span<const PolyRef> corridor, const Vec3& startPos, const Vec3& endPos,
                          const QueryFilter& filter, const PolyCostOverlay* overlay = nullptr) noexcept;

  /// String pulling (funnel) through `corridor` from startPos to endPos (clamped onto the first
  /// and last polygons).
  StraightPathResult findStraightPath(const Vec3& startPos, const Vec3& endPos,
                                      std::span<const PolyRef> corridor,
                                      std::span<PathCorner> corners) noexcept;
  /// findStraightPath into a vector (resized to the corners).
  StraightPathResult findStraightPath(const Vec3& startPos, const Vec3& endPos,
                                      std::span<const PolyRef> corridor,
                                      std::vector<PathCorner>& corners) noexcept;

  /// Walks the surface from startPos (on startRef) towards endPos in XZ; stops at the first wall
  /// edge or polygon rejected by `filter`.
  RaycastResult raycast(PolyRef startRef, const Vec3& startPos, const Vec3& endPos,
                        const QueryFilter& filter, std::span<PolyRef> crossed) noexcept;
  /// raycast into a vector (resized to the crossed polygons).
  RaycastResult raycast(PolyRef startRef, const Vec3& startPos, const Vec3& endPos,
                        const QueryFilter& filter, std::vector<PolyRef>& crossed) noexcept;
  /// raycast without the crossed polygons.
  RaycastResult raycast(PolyRef startRef, const Vec3& startPos, const Vec3& endPos,
                        const QueryFilter& filter) noexcept {
    return raycast(startRef, startPos, endPos, filter, std::span<PolyRef>{});
  }

  /// A random point on the mesh, uniform by XZ area over the polygons passing `filter`.
  /// `rngState` is the caller's generator state (any value; advanced by the call): the same
  /// state on the same mesh gives the same point.
  RandomPoint findRandomPoint(const QueryFilter& filter, uint64_t& rngState) noexcept;
  /// A random point within radiusM of `center` (XZ), on a polygon connected to startRef,
  /// area-weighted over the polygons the circle touches.
  RandomPoint findRandomPointAround(PolyRef startRef, const Vec3& center, float radiusM,
                                    const QueryFilter& filter, uint64_t& rngState) noexcept;

  /// True when `ref` is valid in the mesh's current snapshot.
  bool isValid(PolyRef ref) noexcept;
  /// The snapshot the last call read (null before the first call and after release()); it stays
  /// valid until the next call that moves on to a newer snapshot, release() or destruction.
  const Snapshot* snapshot() const noexcept { return snapshot_; }
  /// Drops the pinned snapshot (so swapped-out tiles can be freed) until the next call. While a
  /// SnapshotHold lives, the next call pins the then current snapshot and the hold keeps that.
  void release() noexcept;

 private:
  friend class SnapshotHold;
  struct Scratch;
  const Snapshot& acquire() noexcept;
  /// findPath with PathOptions::optimal, after findPath checked its input (find_path_optimal.cpp).
  /// `callerFilter` is findPath's argument, `filter` that under the snapshot's area state.
  PathResult findOptimalPath(const Snapshot& snapshot, const QueryFilter& callerFilter, const QueryFilter& filter,
                             PolyRef startRef, PolyRef endRef, const Vec3& startPos, const Vec3& endPos,
                             std::span<PolyRef> corridor, const PathOptions& options);
  /// `filter` under the area state of `snapshot` (closed doors, switched-off areas, cost
  /// scales): `filter` itself when the state changes nothing, else a copy kept in this query.
  const QueryFilter& underAreaState(const Snapshot& snapshot, const QueryFilter& filter) noexcept;

  /// A point findNearestPoly returned: on its polygon, at the surface height, so its own closest
  /// point on the polygon. Tiles are immutable and a replaced tile's refs go stale,
  /// so the pair stays true while `ref` is valid.
  struct SurfacePoint {
    PolyRef ref;  // the polygon (null = empty entry)
    Vec3 point;   // a point of the polygon's surface
  };
  /// Remembers a point on the surface of `ref` (findNearestPoly's result).
  void rememberSurfacePoint(PolyRef ref, const Vec3& point) noexcept;
  /// True when `point` is one of the last two remembered points of `ref` (a valid ref).
  bool isSurfacePoint(PolyRef ref, const Vec3& point) const noexcept;
  /// The last point findPath projected onto a polygon: a partial path's goal `from` and its
  /// closest point `to` on the polygon `ref` where the path ends (true while `ref` is valid, as
  /// for SurfacePoint), so that findStraightPath need not project the same goal again.
  struct Projection {
    PolyRef ref;  // the polygon (null = none)
    Vec3 from;    // the goal
    Vec3 to;      // closestPointOn(ref, from)
  };

  const NavMesh* mesh_;
  detail::ReaderSlot* slot_;          // this query's hazard slot in mesh_ (null: out of memory)
  const Snapshot* snapshot_ = nullptr;  // pinned in slot_ (or held by fallback_)
  std::shared_ptr<const Snapshot> fallback_;  // holds snapshot_ when there is no slot
  std::unique_ptr<Scratch> scratch_;
  QueryFilter areaFiltered_;       // the last filter underAreaState applied a non-neutral state to
  uint32_t holds_ = 0;             // live SnapshotHolds: while > 0, acquire() keeps snapshot_
  SurfacePoint surfacePoints_[2];  // the last two nearest-polygon results (a path's start and end)
  uint8_t nextSurfacePoint_ = 0;   // the entry of surfacePoints_ written next
  Projection lastProjection_;      // findPath's last partial-path end (see Projection)
  std::vector<PathCorner> cornerScratch_;  // findStraightPath into a vector: funnel output, kept
};

/// Keeps every call of one NavQuery on the snapshot current when the hold starts, for as long as
/// the hold lives, so that a request of several calls sees one mesh even while tiles are
/// swapped (tiles swapped out meanwhile are not freed until it ends). Holds nest: the query
/// moves on to newer snapshots again once the last of them ends.
///
/// Threading: a SnapshotHold belongs to its NavQuery's thread, like the NavQuery itself; it must
/// end before the query is destroyed. Non-copyable; moving it hands the hold over (the
/// moved-from object holds nothing).
class [[nodiscard]] SnapshotHold {
 public:
  /// Pins the current snapshot in `query` (unless it is held already) and holds it.
  explicit SnapshotHold(NavQuery& query) noexcept;
  /// Ends the hold.
  ~SnapshotHold();
  SnapshotHold(const SnapshotHold&) = delete;
  SnapshotHold& operator=(const SnapshotHold&) = delete;
  /// Takes over `other`'s hold.
  SnapshotHold(SnapshotHold&& other) noexcept;
  /// Ends this hold, then takes over `other`'s.
  SnapshotHold& operator=(SnapshotHold&& other) noexcept;

 private:
  void end() noexcept;
  NavQuery* query_;  // null: moved from
};

}  // namespace nav::runtime
