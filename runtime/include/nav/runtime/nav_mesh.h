#pragma once
/// @file nav_mesh.h
/// NavMesh: the tile store a game shares between threads, with hot-swap.
///
/// Tiles are immutable once added. Cross-tile links (portal edges matched to the adjacent tile's
/// polygons) live in small per-tile link tables; adding, replacing or removing a tile rebuilds
/// only the tables of that tile and its 4 neighbours. Every change builds a complete new
/// Snapshot (sharing every untouched tile and link table with the old one) and publishes it in
/// one step; readers keep whatever Snapshot they hold, so they never see half an update.
/// docs/runtime.md explains the mechanism and its memory cost.
///
/// Threading: every NavMesh member function is safe to call from any thread at any time.
/// Writers (addTile, replaceTile, removeTile, updateFrom, addTileFromFile) are serialised among
/// themselves. A NavQuery never waits for a writer: it pins the current snapshot lock-free,
/// through a per-query hazard slot (an atomic pointer the writers read before freeing). The
/// shared_ptr snapshot() (for holders outside NavQuery) copies a pointer under a short critical
/// section. A Snapshot is immutable and may be read by any number of threads. Readers never
/// free tile memory: a replaced snapshot is retired to a list that only writers walk, and a
/// writer frees each retired snapshot (with the tiles and link tables only it held) once no
/// reader holds or pins it any more: on its next change, or in reclaim().

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <span>
#include <utility>
#include <vector>

#include "nav/format/container.h"
#include "nav/format/result.h"
#include "nav/format/tile.h"
#include "nav/runtime/poly_ref.h"
#include "nav/runtime/status.h"

namespace nav::runtime {

class SnapshotBuilder;
class Snapshot;

/// How tiles are located and linked.
struct NavMeshParams {
  TileGrid grid;                 ///< tile grid; tileSizeM 0 = tiles are found by their bounds
  float linkClimbM = 0.5f;       ///< most height difference across a portal, metres (agentClimbM)
  float linkToleranceM = 0.05f;  ///< portal edges this close to the shared boundary match, metres
};

/// Grid coordinate of a tile.
struct TileKey {
  int32_t x = 0;       ///< tile grid column
  int32_t z = 0;       ///< tile grid row
  uint32_t layer = 0;  ///< layer at (x, z)
  friend constexpr auto operator<=>(const TileKey&, const TileKey&) = default;
};

namespace detail {
/// One cross-tile link: the part [tMin, tMax] of a polygon's portal edge that opens onto `target`.
/// t runs along the source edge from verts[edge] (0) to verts[edge + 1] (1).
struct CrossLink {
  PolyRef target;      ///< polygon in the adjacent tile
  uint32_t edge = 0;   ///< edge index in the source polygon
  float tMin = 0;      ///< start of the shared part along the source edge, 0..1
  float tMax = 1;      ///< end of the shared part along the source edge, 0..1
};
/// The cross-tile links of one tile: polygon p's links are links[firstByPoly[p] .. firstByPoly[p+1]).
struct TileLinks {
  std::vector<uint32_t> firstByPoly;  ///< polygon count + 1 offsets into links
  std::vector<CrossLink> links;       ///< every link of the tile, grouped by polygon
};
/// One internal neighbour of a polygon: the A* inner loop's compact copy of a neighbour code
/// (walls and portal edges left out), with the shared edge's vertex indices.
struct InternalLink {
  uint16_t poly = 0;   ///< neighbour polygon index in the same tile
  uint16_t vertA = 0;  ///< the shared edge runs TileData::verts[vertA] -> verts[vertB] (its own direction)
  uint16_t vertB = 0;  ///< see vertA
  uint8_t edge = 0;    ///< edge index in the source polygon
};
/// Where one polygon's InternalLinks lie, and whether it has a portal edge.
struct PolyLinks {
  uint32_t first = 0;      ///< index of its first InternalLink (they follow in edge order)
  uint8_t count = 0;       ///< number of InternalLinks
  bool hasPortal = false;  ///< some edge is a portal edge (cross-tile links may leave it)
};
/// What a set of polygons holds, for deciding whether a filter accepts all of them.
struct PolySetSummary {
  uint64_t areaMask = 0;       ///< bit a set when a polygon has area a (< kAreaCount)
  uint16_t flagsAll = 0xffff;  ///< the flag bits every polygon has
  uint16_t flagsAny = 0;       ///< the flag bits some polygon has
  bool oddArea = false;        ///< some polygon's area id is >= kAreaCount
  /// Adds one polygon.
  void add(const Poly& poly) noexcept {
    if (poly.area < kAreaCount) areaMask |= 1ull << poly.area;
    else oddArea = true;
    flagsAll &= poly.flags;
    flagsAny |= poly.flags;
  }
  /// Adds every polygon of another set.
  void add(const PolySetSummary& other) noexcept {
    areaMask |= other.areaMask;
    flagsAll &= other.flagsAll;
    flagsAny |= other.flagsAny;
    oddArea = oddArea || other.oddArea;
  }
};
/// A tile's parts: the connected components of its polygons over its internal links alone.
/// A snapshot's islands join parts across tiles (runtime/src/islands.h), so a swap relabels
/// parts, not polygons.
struct TileParts {
  std::vector<uint16_t> partOf;         ///< per polygon: its part
  std::vector<uint32_t> firstByPart;    ///< part count + 1 offsets into polys and boxes
  std::vector<uint16_t> polys;          ///< polygon indices grouped by part (flood-fill order)
  std::vector<Aabb> boxes;              ///< the surface box of each of polys
  std::vector<Aabb> partBoxes;          ///< per part: the union of its polygons' surface boxes
  std::vector<PolySetSummary> summary;  ///< per part
  /// Number of parts.
  uint32_t count() const noexcept { return static_cast<uint32_t>(summary.size()); }
};
/// The XZ range a point must lie in for a detail triangle's inside test to accept it: the
/// triangle's own range widened by that test's tolerance (and rounding). A point outside it
/// lies outside the triangle, so a surface lookup skips the triangle without reading it.
struct DetailTriRange {
  float minX, maxX, minZ, maxZ;  ///< metres
};
/// A uniform XZ grid over one polygon's detail triangles: each cell lists, in triangle order, the
/// triangles whose DetailTriRange overlaps it, so a lookup reads one short list, not every range.
struct DetailTriGrid {
  float minX = 0, minZ = 0;              ///< the grid's corner (the union of its triangles' ranges), metres
  float cellsPerMX = 0, cellsPerMZ = 0;  ///< inverse cell size along x and z, 1/m
  uint16_t cellsX = 0, cellsZ = 0;       ///< cells along x and z; 0: no grid (a small sub-mesh)
  uint32_t firstCell = 0;                ///< its first cell in DetailLookup::cellStart
};
/// What a resident tile keeps to find the detail triangle under a point fast (see
/// geo::buildDetailLookup): every triangle's range, and a grid for each large sub-mesh.
struct DetailLookup {
  std::vector<DetailTriRange> ranges;  ///< per detail triangle, in TileData::detailTris order
  std::vector<DetailTriGrid> grids;    ///< per polygon
  std::vector<uint32_t> cellStart;     ///< every grid's cells in turn, then one end: offsets into cellTris
  std::vector<uint16_t> cellTris;      ///< per cell: triangle indices within the sub-mesh, ascending
};
/// A resident tile: immutable geometry plus what the runtime derives from it once.
struct MeshTile {
  TileData data;             ///< the cooked tile
  uint64_t contentHash = 0;  ///< content hash it was added with (0 = unknown)
  /// (polygon, edge) of every portal edge, by TileSide: what the neighbours link against.
  std::vector<std::pair<uint16_t, uint8_t>> portalEdges[4];
  /// Per polygon: +1 when its vertices run counter-clockwise in the (x, z) frame, else -1.
  std::vector<int8_t> winding;
  /// Per polygon: the box of its vertices and its detail vertices (the surface it can return a
  /// point on); the partial-path goal search bounds distances with it.
  std::vector<Aabb> surfaceBoxes;
  /// Per polygon: its range of internalLinks (neighbour iteration reads no wall edge).
  std::vector<PolyLinks> polyLinks;
  /// Every polygon's internal neighbours, grouped by polygon, in edge order.
  std::vector<InternalLink> internalLinks;
  /// The connected components of its polygons within the tile.
  TileParts parts;
  /// The detail triangles' ranges and grids, which surface lookups read first.
  DetailLookup detailLookup;
};
/// A slot of the snapshot's tile table (raw pointers into the owners kept by the Snapshot).
struct SlotEntry {
  const MeshTile* tile = nullptr;    ///< null: empty slot
  const TileLinks* links = nullptr;  ///< cross-tile links of this tile (never null when tile is set)
  uint32_t salt = 0;                 ///< current generation of the slot
  uint32_t polyBase = 0;             ///< sum of polygon counts of lower slots (dense poly index)
};
/// A NavQuery's hazard slot: the snapshot it is reading (null: none). Only its NavQuery stores to
/// `reading`; writers load it before freeing a retired snapshot, and free none a slot names.
struct ReaderSlot {
  std::atomic<const Snapshot*> reading{nullptr};  ///< the pinned snapshot
  bool inUse = false;                             ///< owned by a live NavQuery (NavMesh::readersMutex_)
};
/// Sorted (x, z, layer) -> slot index entry.
struct TileIndexEntry {
  TileKey key;        ///< grid coordinate
  uint32_t slot = 0;  ///< slot holding the tile
};
struct IslandTable;  // runtime/src/islands.h: connected components of the polygons
}  // namespace detail

/// An immutable view of the mesh at one moment: every tile, its links and its generation.
/// Obtained from NavMesh::snapshot(); cheap to hold, safe to read from any number of threads.
class Snapshot {
 public:
  /// The change counter of the NavMesh when this snapshot was published (starts at 1).
  uint64_t version() const noexcept { return version_; }
  /// Parameters of the mesh.
  const NavMeshParams& params() const noexcept { return params_; }
  /// Number of resident tiles.
  size_t tileCount() const noexcept { return index_.size(); }
  /// Number of polygons over every resident tile.
  uint32_t polygonCount() const noexcept { return totalPolys_; }
  /// Grid coordinates of every resident tile, sorted by (x, z, layer).
  std::vector<TileKey> tileKeys() const;
  /// The tile at `key`, or null.
  const TileData* tileAt(const TileKey& key) const noexcept;
  /// The content hash the tile at `key` was added with (0 when absent or unknown).
  uint64_t contentHashAt(const TileKey& key) const noexcept;
  /// Ref of polygon `polyIndex` of the tile at `key`; null when absent or out of range.
  PolyRef polyRef(const TileKey& key, uint32_t polyIndex) const noexcept;
  /// Ok for a ref into this snapshot; StaleRef for a replaced/removed tile; InvalidInput for null
  /// or out-of-range refs.
  QueryStatus check(PolyRef ref) const noexcept;
  /// True when `ref` names a polygon of this snapshot.
  bool isValid(PolyRef ref) const noexcept { return check(ref) == QueryStatus::Ok; }
  /// The polygon and its tile for a valid ref, else {nullptr, nullptr}.
  std::pair<const TileData*, const Poly*> polyOf(PolyRef ref) const noexcept;
  /// Internal: dense index 0 .. polygonCount()-1 of a ref check() accepted (for per-polygon
  /// scratch arrays; no check of its own).
  uint32_t denseIndexOf(PolyRef ref) const noexcept {
    return slots_[slotOf(ref)].polyBase + polyIndexOf(ref);
  }
  /// The cross-tile links of the polygon of `ref` (empty when the ref is not valid here).
  std::span<const detail::CrossLink> crossLinksOf(PolyRef ref) const noexcept;

  /// Internal: the slot table (valid refs index it).
  std::span<const detail::SlotEntry> slots() const noexcept { return slots_; }
  /// Internal: sorted tile index.
  std::span<const detail::TileIndexEntry> index() const noexcept { return index_; }
  /// Internal: slots of every layer at (x, z) appended to `out`.
  void slotsAt(int32_t x, int32_t z, std::vector<uint32_t>& out) const;
  /// Internal: the islands (connected components) of the polygons across tiles; null in an
  /// empty mesh's first snapshot.
  const detail::IslandTable* islands() const noexcept { return islands_.get(); }

 private:
  friend class NavMesh;
  friend class SnapshotBuilder;
  uint64_t version_ = 0;
  NavMeshParams params_;
  uint32_t totalPolys_ = 0;
  std::vector<detail::SlotEntry> slots_;
  std::vector<std::shared_ptr<const detail::MeshTile>> tileOwners_;    // by slot
  std::vector<std::shared_ptr<const detail::TileLinks>> linkOwners_;   // by slot
  std::vector<detail::TileIndexEntry> index_;                          // sorted by key
  std::vector<uint32_t> freeSlots_;  // empty slots whose salt was bumped, reused LIFO
  std::shared_ptr<const detail::IslandTable> islands_;  // rebuilt by every SnapshotBuilder::finish
};

/// A tile validated and cooked for the runtime (its derived data built) once, ready to be put
/// into a NavMesh any number of times: e.g. a streaming thread prepares tiles off the writer
/// lock, or a door's open and closed versions of a tile are prepared once and swapped back and
/// forth. Immutable and cheap to copy (shared ownership); safe to share between threads.
class PreparedTile {
 public:
  /// An empty handle (valid() is false).
  PreparedTile() = default;
  /// True when it holds a tile.
  bool valid() const noexcept { return tile_ != nullptr; }
  /// The tile (only when valid()).
  const TileData& data() const noexcept { return tile_->data; }
  /// The content hash it was prepared with (0 = unknown).
  uint64_t contentHash() const noexcept { return tile_->contentHash; }

 private:
  friend class NavMesh;
  std::shared_ptr<const detail::MeshTile> tile_;
};

/// What NavMesh::updateFrom did, tile by tile.
struct UpdateReport {
  std::vector<TileKey> added;     ///< tiles that were not resident
  std::vector<TileKey> replaced;  ///< tiles whose content hash differed
  std::vector<TileKey> removed;   ///< resident tiles the newer file no longer has
  size_t unchanged = 0;           ///< tiles kept as they were
};

/// The shared tile store. Construct it empty with params, or load a .nav with fromNavFile().
class NavMesh {
 public:
  /// An empty mesh.
  explicit NavMesh(const NavMeshParams& params = {});
  NavMesh(const NavMesh&) = delete;
  NavMesh& operator=(const NavMesh&) = delete;

  /// Params for a mesh holding tiles of `header` (grid and climb from its config).
  static NavMeshParams paramsFor(const NavHeader& header) noexcept;
  /// A mesh holding every tile of `file`; the error names the tile that failed to load.
  static Result<std::unique_ptr<NavMesh>> fromNavFile(const NavFile& file);

  /// The current snapshot (never null; empty before the first tile), shared: it stays valid as
  /// long as the caller holds it. Copies a pointer under a short critical section (NavQuery
  /// pins snapshots without it).
  std::shared_ptr<const Snapshot> snapshot() const noexcept;
  /// The version of the current snapshot; changes on every publish. Wait-free.
  uint64_t version() const noexcept;
  /// Parameters.
  const NavMeshParams& params() const noexcept { return params_; }

  /// Validates `tile` and builds what the runtime derives from it, without touching any mesh.
  /// The error names the tile and the problem.
  static Result<PreparedTile> prepareTile(TileData tile, uint64_t contentHash = 0) noexcept;

  /// Adds a tile that is not resident yet (validated; links to its neighbours).
  Status addTile(TileData tile, uint64_t contentHash = 0) noexcept;
  /// Adds a prepared tile that is not resident yet (no validation or copying left to do).
  Status addTile(const PreparedTile& tile) noexcept;
  /// Replaces the resident tile at the prepared tile's (x, z, layer) (or adds it).
  Status replaceTile(const PreparedTile& tile) noexcept;
  /// Replaces the resident tile at the same (x, z, layer) (or adds it): refs into the old tile
  /// become stale.
  Status replaceTile(TileData tile, uint64_t contentHash = 0) noexcept;
  /// Removes the tile at (x, z, layer); refs into it become stale.
  Status removeTile(int32_t x, int32_t z, uint32_t layer) noexcept;
  /// Loads tile `index` of `file` and adds or replaces it.
  Status addTileFromFile(const NavFile& file, size_t index) noexcept;
  /// Makes the mesh match `newer`: replaces exactly the tiles whose content hash differs, adds
  /// new ones, removes missing ones, all published as one snapshot.
  Result<UpdateReport> updateFrom(const NavFile& newer) noexcept;
  /// Frees every retired snapshot no reader holds any more (writers also do this on each
  /// change); returns how many retired snapshots readers still hold. Serialised with writers.
  size_t reclaim() noexcept;

 private:
  friend class NavQuery;
  // A hazard slot for a new NavQuery (null when out of memory); thread-safe.
  detail::ReaderSlot* registerReader() const noexcept;
  // Gives back a NavQuery's slot (clears its pin); thread-safe.
  void unregisterReader(detail::ReaderSlot* slot) const noexcept;
  // Pins the current snapshot in `slot` and returns it, without a lock: it stays valid until the
  // slot pins another or is cleared. Only the slot's NavQuery calls this.
  const Snapshot* pinCurrent(detail::ReaderSlot& slot) const noexcept;
  // True when a reader slot pins `snapshot` (a writer holding writerMutex_ asks).
  bool pinned(const Snapshot* snapshot) const noexcept;
  // Runs `change` on a builder of the next snapshot under the writer lock; publishes on success.
  Status edit(const std::function<Status(SnapshotBuilder&)>& change) noexcept;
  // Frees the retired snapshots only retired_ holds; caller holds writerMutex_.
  size_t reclaimLocked() noexcept;

  NavMeshParams params_;
  std::mutex writerMutex_;               // serialises writers (held while building)
  mutable std::mutex publishMutex_;      // guards current_ (held for a pointer copy only)
  std::shared_ptr<const Snapshot> current_;
  std::atomic<const Snapshot*> currentRaw_{nullptr};      // current_.get(), for lock-free pins
  std::vector<std::shared_ptr<const Snapshot>> retired_;  // replaced snapshots (writerMutex_)
  std::atomic<uint64_t> version_{1};
  mutable std::mutex readersMutex_;                                // guards readers_ (never held by a query)
  mutable std::vector<std::unique_ptr<detail::ReaderSlot>> readers_;  // hazard slots, reused
};

}  // namespace nav::runtime
