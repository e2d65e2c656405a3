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
/// Writers (addTile, replaceTile, replaceTiles, removeTile, updateFrom, addTileFromFile) are serialised among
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
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "nav/format/container.h"
#include "nav/format/result.h"
#include "nav/format/tile.h"
#include "nav/runtime/area_state.h"
#include "nav/runtime/poly_ref.h"
#include "nav/runtime/status.h"

namespace nav::runtime {

class SnapshotBuilder;

/// How tiles are located and linked.
struct NavMeshParams {
  TileGrid grid;                 ///< tile grid; tileSizeM 0 = tiles are found by their bounds
  float linkClimbM = 0.5f;       ///< most height difference across a portal, metres (agentClimbM)
  float linkToleranceM = 0.05f;  ///< portal edges this close to the shared boundary match, metres
  std::vector<AreaName> areas;   ///< names of area ids >= 2 (the .nav header's); doors among them (nav/format/doors.h)
};

/// A door of the mesh and whether it is open in a snapshot.
struct DoorState {
  uint8_t id = 0;    ///< the door's id: the area id its polygons carry
  std::string name;  ///< the door's name (the level node's, e.g. "door_main")
  bool open = true;  ///< false once NavMesh::setDoorOpen closed it
};

/// Grid coordinate of a tile.
struct TileKey {
  int32_t x = 0;       ///< tile grid column
  int32_t z = 0;       ///< tile grid row
  uint32_t layer = 0;  ///< layer at (x, z)
  friend constexpr auto operator<=>(const TileKey&, const TileKey&) = default;
};

namespace detail {
struct MeshTile;     // a resident tile and what the runtime derives from it (runtime/src)
struct ReaderSlot;   // a NavQuery's hazard slot (runtime/src)
class SnapshotData;  // a Snapshot's tables (runtime/src)
}  // namespace detail

/// An immutable view of the mesh at one moment: every tile, its links and its generation.
/// Obtained from NavMesh::snapshot() (shared) or NavQuery::snapshot() (pinned); never built or
/// copied by the caller. Threading: immutable, safe to read from any number of threads.
class Snapshot {
 public:
  /// The change counter of the NavMesh when this snapshot was published (starts at 1).
  uint64_t version() const noexcept;
  /// Parameters of the mesh.
  const NavMeshParams& params() const noexcept;
  /// The runtime area changes every query on this snapshot applies (closed doors, switched-off
  /// areas, cost scales).
  const AreaState& areaState() const noexcept;
  /// Number of resident tiles.
  size_t tileCount() const noexcept;
  /// Number of polygons over every resident tile.
  uint32_t polygonCount() const noexcept;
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

 private:
  friend class detail::SnapshotData;  // the only kind of Snapshot there is: it holds the tables
  Snapshot() = default;
  Snapshot(const Snapshot&) = default;
  Snapshot& operator=(const Snapshot&) = default;
  ~Snapshot() = default;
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
  const TileData& data() const noexcept;
  /// The content hash it was prepared with (0 = unknown).
  uint64_t contentHash() const noexcept;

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
  /// Frees every snapshot; no NavQuery or QueryService may still read the mesh.
  ~NavMesh();
  NavMesh(const NavMesh&) = delete;
  NavMesh& operator=(const NavMesh&) = delete;

  /// Params for a mesh holding tiles of `header` (grid and climb from its config).
  static NavMeshParams paramsFor(const NavHeader& header);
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
  /// Replaces (or adds) every tile of `tiles`, published as ONE snapshot: a reader sees all of
  /// the batch or none of it. An empty handle or two tiles at one key reject the whole batch
  /// (nothing changes); an empty batch publishes nothing.
  Status replaceTiles(std::span<const PreparedTile> tiles) noexcept;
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
  /// The mesh's doors (params().areas), in id order, open or closed as in the current snapshot.
  std::vector<DoorState> doors() const;
  /// The id of the door named `name` (0 when there is none).
  uint8_t doorId(std::string_view name) const noexcept;
  /// Opens or closes a door: publishes a snapshot that shares every tile and differs only in its
  /// AreaState (polygon refs stay valid). A closed door is a wall to every query whose filter
  /// has no finite closedDoorCostM. An unknown name or id is an InvalidInput error, nothing changed.
  Status setDoorOpen(std::string_view name, bool open) noexcept;
  /// setDoorOpen by door id (DoorState::id).
  Status setDoorOpen(uint8_t doorId, bool open) noexcept;
  /// Switches area `area` (1 .. kAreaCount-1) off for every query, or back on; published as above.
  Status setAreaEnabled(uint8_t area, bool enabled) noexcept;
  /// Scales every filter's cost of area `area` by `scale` (> 0, finite); published as above.
  Status setAreaCostScale(uint8_t area, float scale) noexcept;
  /// Replaces the whole AreaState (several changes in one snapshot); its doors must be doors of
  /// the mesh and its scales > 0 and finite, else InvalidInput and nothing changed.
  Status setAreaState(const AreaState& state) noexcept;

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
  // Runs `change` on the next snapshot's AreaState under the writer lock (a read-modify-write no
  // other writer can interleave with), validates the result and publishes it.
  Status changeAreaState(const std::function<Status(AreaState&)>& change) noexcept;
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
