/// @file nav_query.cpp
/// NavQuery: snapshot pinning, and the point queries - nearest polygon (through each tile's BV
/// tree, a depth-first array with subtree-size escape indices as in Detour's dtBVNode), closest
/// point on a polygon, surface height.

#include "nav/runtime/nav_query.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <utility>

#include "islands.h"
#include "mesh_access.h"
#include "nav/format/assert.h"
#include "query_scratch.h"

namespace nav::runtime {

namespace {

/// True when box `a` overlaps the box min..max. Tests x and z before y: the search box is tall
/// (half extents 2, 4, 2 m by default), so most boxes it misses it misses in XZ.
bool overlaps(const Aabb& a, const Vec3& min, const Vec3& max) {
  return a.min.x <= max.x && a.max.x >= min.x && a.min.z <= max.z && a.max.z >= min.z && a.min.y <= max.y &&
         a.max.y >= min.y;
}

/// Box of a polygon's vertices and detail vertices (what a BV leaf holds).
Aabb polyBounds(const TileData& tile, uint32_t polyIndex) {
  const Poly& poly = tile.polys[polyIndex];
  Aabb box;
  for (int i = 0; i < poly.vertCount; ++i) box.expand(tile.verts[poly.verts[i]]);
  if (polyIndex < tile.detailMeshes.size()) {
    const DetailSubMesh& detail = tile.detailMeshes[polyIndex];
    for (uint32_t i = 0; i < detail.vertCount; ++i) box.expand(tile.detailVerts[detail.vertBase + i]);
  }
  return box;
}

/// The best polygon so far of a nearest-polygon search. Polygons the point lies over are measured
/// at once (their distance needs the surface height at the point); polygons it lies beside wait
/// in a short list with their box distance as a lower bound and are measured (closest boundary
/// point, then its height) nearest box first, only while that bound still beats the best:
/// usually a polygon the point lies over wins and none of them is measured.
struct NearestSearch {
  /// A polygon the point lies beside, not measured yet.
  struct Beside {
    uint32_t slot;
    uint32_t polyIndex;
    double lowerBoundSq;  // squared 3D distance to its box: <= its squared distance
    double boxYSq;        // squared height gap to its box: the boundary point's height lies in it
  };
  /// Beside polygons that wait (more are measured at once).
  static constexpr int kMaxBeside = 16;
  /// A point farther than this outside a polygon's box in XZ lies beside it, metres (the
  /// point-in-polygon test's own tolerance is far smaller).
  static constexpr double kOverBoxSlackM = 1e-3;

  NearestSearch(const Snapshot& snapshotIn, const QueryFilter& filterIn, const Vec3& centerIn, const Vec3& halfExtents)
      : snapshot(snapshotIn), filter(filterIn), center(centerIn), min(geo::sub(centerIn, halfExtents)),
        max(geo::madd(centerIn, halfExtents, 1.0f)), climbM(snapshotIn.params().linkClimbM) {}

  const Snapshot& snapshot;
  const QueryFilter& filter;
  Vec3 center, min, max;
  double climbM;  // a height difference within this counts as on a polygon the point lies over
  NearestPoly best;
  double bestDistSq = std::numeric_limits<double>::infinity();
  Beside beside[kMaxBeside];  // beside[0 .. besideCount) wait for finish(); left uninitialised
  int besideCount = 0;

  /// True once a polygon the point lies over within the climb is found: its distance is 0, and
  /// no later polygon replaces an equal best, so the search can stop there with the same answer.
  bool exactHit() const { return bestDistSq <= 0; }

  /// How far the point lies outside a box: squared in XZ, and in height.
  struct BoxGap {
    double xzSq, yM;
  };
  BoxGap gapTo(const Aabb& box) const {
    const double dx = std::max({double{box.min.x} - center.x, 0.0, double{center.x} - box.max.x});
    const double dy = std::max({double{box.min.y} - center.y, 0.0, double{center.y} - box.max.y});
    const double dz = std::max({double{box.min.z} - center.z, 0.0, double{center.z} - box.max.z});
    return BoxGap{dx * dx + dz * dz, dy};
  }

  /// A lower bound of the distance measure below for any polygon inside the box.
  double lowerBoundSq(const BoxGap& gap) const {
    const double aboveM = std::max(0.0, gap.yM - climbM);
    return std::min(gap.xzSq + gap.yM * gap.yM, aboveM * aboveM);
  }

  /// Makes `point` on polygon `polyIndex` of `slot` the best when it is nearer than the best.
  void offer(uint32_t slot, uint32_t polyIndex, const Vec3& point, bool overPoly) {
    const double dx = double{point.x} - center.x, dy = double{point.y} - center.y, dz = double{point.z} - center.z;
    // Over a polygon, a height difference within the climb counts as on it (as Detour does).
    const double aboveM = std::max(0.0, std::fabs(dy) - climbM);
    const double distSq = overPoly ? aboveM * aboveM : dx * dx + dy * dy + dz * dz;
    if (distSq >= bestDistSq) return;
    bestDistSq = distSq;
    const detail::SlotEntry& entry = detail::dataOf(snapshot).slots()[slot];
    best = NearestPoly{QueryStatus::Ok, encodePolyRef(entry.salt, slot, polyIndex), point, overPoly};
  }

  /// Measures a polygon the point lies beside: its closest boundary point, and that point's
  /// surface height when the XZ distance alone does not rule it out.
  void measureBeside(uint32_t slot, uint32_t polyIndex, double boxYSq) {
    const detail::MeshTile& meshTile = *detail::dataOf(snapshot).slots()[slot].tile;
    const TileData& tile = meshTile.data;
    Vec3 verts[geo::kMaxVerts];
    const int count = geo::polyVerts(tile, tile.polys[polyIndex], verts);
    Vec3 point = geo::closestOnPolyBoundaryXZ(verts, count, center);
    const double bx = double{point.x} - center.x, bz = double{point.z} - center.z;
    if (bx * bx + bz * bz + boxYSq >= bestDistSq) return;  // cannot win, whatever its height in the box
    float heightM = 0;
    if (geo::surfaceHeight(tile, polyIndex, point.x, point.z, heightM, &meshTile.detailLookup)) point.y = heightM;
    offer(slot, polyIndex, point, false);
  }

  /// Considers polygon `polyIndex` of `slot`, whose box (polygon and detail vertices) is `box`.
  void consider(uint32_t slot, uint32_t polyIndex, const Aabb& box) {
    const BoxGap gap = gapTo(box);
    if (lowerBoundSq(gap) >= bestDistSq) return;  // cannot win: skip its geometry
    const detail::SlotEntry& entry = detail::dataOf(snapshot).slots()[slot];
    const TileData& tile = entry.tile->data;
    const Poly& poly = tile.polys[polyIndex];
    if (!filter.passes(poly)) return;
    if (gap.xzSq <= kOverBoxSlackM * kOverBoxSlackM) {  // the point may lie over the polygon
      float heightM = 0;
      if (geo::pointInPolyXZ(tile, poly, entry.tile->winding[polyIndex], center) &&
          geo::surfaceHeight(tile, polyIndex, center.x, center.z, heightM, &entry.tile->detailLookup)) {
        offer(slot, polyIndex, Vec3{center.x, heightM, center.z}, true);
        return;
      }
    }
    const double boxYSq = gap.yM * gap.yM;
    const double boxDistSq = gap.xzSq + boxYSq;  // beside: its distance is at least its box's
    if (boxDistSq >= bestDistSq) return;
    if (besideCount == kMaxBeside) {
      measureBeside(slot, polyIndex, boxYSq);
      return;
    }
    // Insertion keeps the list sorted by bound (stable: equal bounds stay in search order).
    int i = besideCount++;
    for (; i > 0 && beside[i - 1].lowerBoundSq > boxDistSq; --i) beside[i] = beside[i - 1];
    beside[i] = Beside{slot, polyIndex, boxDistSq, boxYSq};
  }

  /// Measures the waiting beside polygons, nearest box first, while they can still win.
  void finish() {
    for (int i = 0; i < besideCount && beside[i].lowerBoundSq < bestDistSq; ++i) {
      const Beside& b = beside[i];
      measureBeside(b.slot, b.polyIndex, b.boxYSq);
    }
    besideCount = 0;
  }

  /// Considers every polygon of the tile in `slot` whose box overlaps the search box, in BV-tree
  /// order; stops at an exact hit.
  void searchTile(uint32_t slot) {
    const TileData& tile = detail::dataOf(snapshot).slots()[slot].tile->data;
    if (!overlaps(tile.bounds, min, max)) return;
    if (tile.bvTree.empty()) {
      for (uint32_t p = 0; p < tile.polys.size() && !exactHit(); ++p) {
        const Aabb box = polyBounds(tile, p);
        if (overlaps(box, min, max)) consider(slot, p, box);
      }
      return;
    }
    const BvNode* nodes = tile.bvTree.data();
    const size_t count = tile.bvTree.size();
    for (size_t i = 0; i < count;) {
      const BvNode& node = nodes[i];
      const bool hit = overlaps(node.bounds, min, max);
      if (node.index >= 0) {
        if (hit) {
          consider(slot, static_cast<uint32_t>(node.index), node.bounds);
          if (exactHit()) return;
        }
        ++i;
      } else {
        i += hit ? 1 : static_cast<size_t>(-static_cast<int64_t>(node.index));
      }
    }
  }
};

/// floor(v), for |v| <= 1e9 (exact: a double holds every integer of that range). Inline, where
/// std::floor is a library call unless the target has SSE4.1.
double floorSmall(double v) {
  const auto truncated = static_cast<double>(static_cast<int64_t>(v));
  return truncated > v ? truncated - 1 : truncated;
}

/// Calls fn(slot) for every tile whose grid cell the box touches (or every tile, when the mesh
/// has no grid or the box spans more cells than there are tiles), until fn returns false.
template <class Fn>
void forEachTileIn(const Snapshot& snapshot, const Vec3& min, const Vec3& max, std::vector<uint32_t>& slots, Fn&& fn) {
  const TileGrid& grid = snapshot.params().grid;
  if (grid.tileSizeM > 0) {
    // Tile coordinates are int32: clamp before converting (a far or huge box must not overflow).
    auto cell = [&](float v, float origin) {
      return floorSmall(std::clamp((double{v} - origin) / grid.tileSizeM, -1e9, 1e9));
    };
    const double x0 = cell(min.x, grid.originX), x1 = cell(max.x, grid.originX);
    const double z0 = cell(min.z, grid.originZ), z1 = cell(max.z, grid.originZ);
    if ((x1 - x0 + 1) * (z1 - z0 + 1) <= static_cast<double>(snapshot.tileCount())) {
      for (auto z = static_cast<int32_t>(z0); z <= static_cast<int32_t>(z1); ++z) {
        for (auto x = static_cast<int32_t>(x0); x <= static_cast<int32_t>(x1); ++x) {
          slots.clear();
          detail::dataOf(snapshot).slotsAt(x, z, slots);
          for (const uint32_t slot : slots) {
            if (!fn(slot)) return;
          }
        }
      }
      return;
    }
  }
  for (const detail::TileIndexEntry& entry : detail::dataOf(snapshot).index()) {
    if (!fn(entry.slot)) return;
  }
}

}  // namespace

NavQuery::NavQuery(const NavMesh& mesh) noexcept
    : mesh_(&mesh), slot_(mesh.registerReader()), scratch_(new (std::nothrow) Scratch) {}

NavQuery::~NavQuery() { mesh_->unregisterReader(slot_); }

const Snapshot& NavQuery::acquire() noexcept {
  if (snapshot_ != nullptr && (holds_ > 0 || snapshot_->version() == mesh_->version())) return *snapshot_;
  if (slot_ != nullptr) {
    snapshot_ = mesh_->pinCurrent(*slot_);  // lock-free: a hazard slot the writers respect
  } else {
    fallback_ = mesh_->snapshot();  // no slot (out of memory at construction): a shared copy
    snapshot_ = fallback_.get();
  }
  return *snapshot_;
}

void NavQuery::release() noexcept {
  if (slot_ != nullptr) slot_->reading.store(nullptr);
  fallback_.reset();
  snapshot_ = nullptr;
}

SnapshotHold::SnapshotHold(NavQuery& query) noexcept : query_(&query) {
  query.acquire();
  ++query.holds_;
}

SnapshotHold::~SnapshotHold() { end(); }

SnapshotHold::SnapshotHold(SnapshotHold&& other) noexcept : query_(std::exchange(other.query_, nullptr)) {}

SnapshotHold& SnapshotHold::operator=(SnapshotHold&& other) noexcept {
  if (this != &other) {
    end();
    query_ = std::exchange(other.query_, nullptr);
  }
  return *this;
}

void SnapshotHold::end() noexcept {
  if (query_ == nullptr) return;
  NAV_ASSERT(query_->holds_ > 0);
  --query_->holds_;
  query_ = nullptr;
}

bool NavQuery::isValid(PolyRef ref) noexcept { return acquire().isValid(ref); }

const QueryFilter& NavQuery::underAreaState(const Snapshot& snapshot, const QueryFilter& filter) noexcept {
  if (&filter == &areaFiltered_ || detail::dataOf(snapshot).areaStateNeutral())
    return filter;  // applied, or nothing to apply
  areaFiltered_ = snapshot.areaState().apply(filter);
  return areaFiltered_;
}

NearestPoly NavQuery::findNearestPoly(const Vec3& center, const Vec3& halfExtents,
                                      const QueryFilter& callerFilter) noexcept {
  if (!geo::finite(center) || !geo::finite(halfExtents) || halfExtents.x < 0 || halfExtents.y < 0 || halfExtents.z < 0) {
    return NearestPoly{QueryStatus::InvalidInput, {}, {}, false};
  }
  if (!scratch_) return NearestPoly{QueryStatus::OutOfMemory, {}, {}, false};
  const Snapshot& snapshot = acquire();
  const QueryFilter& filter = underAreaState(snapshot, callerFilter);
  NearestSearch search(snapshot, filter, center, halfExtents);
  try {
    forEachTileIn(snapshot, search.min, search.max, scratch_->work, [&](uint32_t slot) {
      search.searchTile(slot);
      return !search.exactHit();
    });
    search.finish();
  } catch (const std::bad_alloc&) {
    return NearestPoly{QueryStatus::OutOfMemory, {}, {}, false};
  }
  if (search.best.status == QueryStatus::Ok) rememberSurfacePoint(search.best.ref, search.best.point);
  return search.best;
}

void NavQuery::rememberSurfacePoint(PolyRef ref, const Vec3& point) noexcept {
  surfacePoints_[nextSurfacePoint_] = SurfacePoint{ref, point};
  nextSurfacePoint_ ^= 1u;
}

bool NavQuery::isSurfacePoint(PolyRef ref, const Vec3& point) const noexcept {
  for (const SurfacePoint& known : surfacePoints_) {
    if (known.ref == ref && known.point == point) return true;
  }
  return false;
}

PolyPoint NavQuery::closestPointOnPoly(PolyRef ref, const Vec3& pos) noexcept {
  if (!geo::finite(pos)) return PolyPoint{QueryStatus::InvalidInput, {}, false};
  const Snapshot& snapshot = acquire();
  if (const QueryStatus s = snapshot.check(ref); s != QueryStatus::Ok) return PolyPoint{s, {}, false};
  PolyPoint result{QueryStatus::Ok, {}, false};
  result.point = closestPointOn(view(snapshot, ref), pos, result.overPoly);
  return result;
}

Connection NavQuery::areConnected(PolyRef a, PolyRef b) noexcept {
  const Snapshot& snapshot = acquire();
  for (const PolyRef ref : {a, b}) {
    if (const QueryStatus s = snapshot.check(ref); s != QueryStatus::Ok) return Connection{s, false};
  }
  const detail::IslandTable* islands = detail::dataOf(snapshot).islands();  // set in every snapshot that holds a tile
  const bool connected = islands != nullptr && islands->islandOf(snapshot, a) == islands->islandOf(snapshot, b);
  return Connection{QueryStatus::Ok, connected};
}

PolyHeight NavQuery::getPolyHeight(PolyRef ref, const Vec3& pos) noexcept {
  if (!geo::finite(pos)) return PolyHeight{QueryStatus::InvalidInput, 0};
  const Snapshot& snapshot = acquire();
  if (const QueryStatus s = snapshot.check(ref); s != QueryStatus::Ok) return PolyHeight{s, 0};
  const PolyView p = view(snapshot, ref);
  Vec3 verts[geo::kMaxVerts];
  const int count = geo::polyVerts(*p.tile, *p.poly, verts);
  float heightM = 0;
  if (!geo::pointInPolyXZ(verts, count, p.winding, pos)) return PolyHeight{QueryStatus::NotFound, 0};
  if (!geo::surfaceHeight(*p.tile, p.index, pos.x, pos.z, heightM, p.detailLookup)) heightM = heightOn(p, pos);
  return PolyHeight{QueryStatus::Ok, heightM};
}

}  // namespace nav::runtime
