#pragma once
/// @file obstacle_world.h
/// ObstacleWorld: runtime dynamic obstacles (boxes and vertical cylinders) cut into a NavMesh's
/// tiles (docs/dynamic.md, Dynamic obstacles). Each affected tile is recut from its ORIGINAL
/// (the tile as it was resident when an obstacle first touched it) with every obstacle over it,
/// and each update publishes all its recut tiles with one NavMesh::replaceTiles: queries see
/// the obstacles of one update or of the next, never a mix. Removing every obstacle of a tile
/// puts back the original PreparedTile (same bytes, same content hash).
///
/// Threading: ONE thread drives an ObstacleWorld (addObstacle, moveObstacle, removeObstacle,
/// update, flush and the getters): it is not thread-safe itself. Queries on other threads never
/// wait for it: they read NavMesh snapshots (NavQuery), which the world only replaces. The mesh
/// must outlive the world; other writers of the same tiles (e.g. streaming) must not run while
/// the world has obstacles over them (the world would put its cut of the original back).

#include <cstdint>
#include <map>
#include <vector>

#include "nav/dynamic/obstacle_shape.h"
#include "nav/dynamic/tile_cut.h"
#include "nav/format/container.h"
#include "nav/format/result.h"
#include "nav/runtime/nav_mesh.h"

namespace nav::dynamic {

/// How obstacles are cut and how often changes are published.
struct ObstacleConfig {
  float agentRadiusM = 0.5f;   ///< footprints grow by this in XZ, metres (the bake's agentRadiusM); >= 0
  float agentHeightM = 2.0f;   ///< footprints reach this far below an obstacle, metres (agentHeightM); > 0
  float agentClimbM = 0.5f;    ///< the bake's agentClimbM, metres (recorded; the cut keeps links as baked); >= 0
  int maxVertsPerPoly = 6;     ///< most vertices of a cut polygon (the bake's maxVertsPerPoly), 3 .. 8
  double updateIntervalS = 0;  ///< pending changes are applied at most once per this, seconds; 0 = every update
  /// The level's box: an obstacle whose footprint is wider (x) or deeper (z) than it is rejected.
  /// Empty (min > max, the default) = the mesh's tile grid.
  Aabb levelBounds;
  /// The defaults of a mesh baked with `header`: agent size, polygon limit, world bounds.
  static ObstacleConfig fromHeader(const NavHeader& header) noexcept;
  /// InvalidInput naming the field when a value is out of its limits or not finite.
  Status validate() const;
};

/// A generational obstacle handle: a removed obstacle's id stays rejected (its slot's
/// generation moves on). Generation 0 is never issued: a default id is null.
struct ObstacleId {
  uint32_t index = 0;       ///< slot
  uint32_t generation = 0;  ///< the slot's generation when the id was issued
  friend bool operator==(const ObstacleId&, const ObstacleId&) = default;
};

/// What one update (or flush) did.
struct UpdateStats {
  Status status;              ///< not ok when a tile could not be cut (nothing published; still pending)
  uint32_t tilesRebuilt = 0;  ///< tiles recut (or put back to their original) and published
  double milliseconds = 0;    ///< wall time of the apply (0 when nothing was applied)
  bool published = false;     ///< a new snapshot was published
  uint64_t version = 0;       ///< the mesh's version after the call
};

/// Memory the obstacles hold, bytes (memory()).
struct ObstacleMemory {
  size_t obstacles = 0;          ///< live obstacles
  size_t recordBytes = 0;        ///< obstacle records: slot, footprint outline, tile list
  size_t originalTileBytes = 0;  ///< the originals kept of the tiles obstacles touch
  size_t cutTileBytes = 0;       ///< the cut tiles resident in the mesh in their place
  size_t tilesHeld = 0;          ///< tiles an obstacle touches
  /// Everything above per live obstacle (0 without obstacles).
  double bytesPerObstacle() const noexcept;
};

/// Dynamic obstacles over one NavMesh. See the file comment for the threading contract.
class ObstacleWorld {
 public:
  /// A world cutting into `mesh` (which must outlive it) with `config`.
  ObstacleWorld(runtime::NavMesh& mesh, const ObstacleConfig& config);

  /// Adds an obstacle (applied by the next update); InvalidInput naming the problem for a NaN/inf
  /// or non-positive size or pose, a footprint wider or deeper than the level, a footprint over
  /// no resident tile, or an invalid config; nothing changes then.
  Result<ObstacleId> addObstacle(const ObstacleShape& shape, const ObstaclePose& pose);
  /// Moves an obstacle: the next update recuts the union of the tiles under its old and new
  /// footprints once. Bad input (as addObstacle) or a stale id: InvalidInput, nothing changes.
  Status moveObstacle(ObstacleId id, const ObstaclePose& pose);
  /// Removes an obstacle (its tiles are recut, or put back, by the next update); a stale id is
  /// InvalidInput and nothing changes.
  Status removeObstacle(ObstacleId id);
  /// Applies the pending changes when there are any and updateIntervalS has passed since the
  /// last apply (`nowS` is the caller's clock, seconds; the first apply happens at once).
  UpdateStats update(double nowS);
  /// Applies the pending changes now, whatever the interval.
  UpdateStats flush();

  /// True when an id names a live obstacle.
  bool contains(ObstacleId id) const noexcept;
  /// Live obstacles.
  size_t obstacleCount() const noexcept { return liveCount_; }
  /// True when changes wait for an update.
  bool pending() const noexcept { return !dirty_.empty(); }
  /// The footprint a live obstacle cuts (null for a stale id).
  const Footprint* footprint(ObstacleId id) const noexcept;
  /// The footprints of every live obstacle as the world holds them now.
  std::vector<Footprint> footprints() const;
  /// The memory obstacles hold now (see ObstacleMemory).
  ObstacleMemory memory() const;
  /// The config.
  const ObstacleConfig& config() const noexcept { return config_; }

 private:
  struct Obstacle {
    ObstacleShape shape;
    ObstaclePose pose;
    Footprint footprint;
    std::vector<runtime::TileKey> tiles;  // tiles under the footprint (every layer)
    uint32_t generation = 1;
    bool live = false;
  };
  struct TileState {
    runtime::PreparedTile original;   // as resident before any obstacle touched it
    runtime::PreparedTile current;    // what the world published last (the original when uncut)
    std::vector<uint32_t> obstacles;  // slots over it
  };

  Status checkAdmissible(const Footprint& footprint) const;
  Result<std::vector<runtime::TileKey>> tilesUnder(const Footprint& footprint) const;
  Obstacle* live(ObstacleId id) noexcept;
  Status captureOriginals(const std::vector<runtime::TileKey>& tiles);
  void attach(uint32_t slot, const std::vector<runtime::TileKey>& tiles);
  void detach(uint32_t slot, const std::vector<runtime::TileKey>& tiles);
  Result<runtime::PreparedTile> cutOne(const runtime::TileKey& key, const TileState& state) const;
  UpdateStats apply();

  runtime::NavMesh& mesh_;
  ObstacleConfig config_;
  Aabb levelBounds_;
  std::vector<Obstacle> slots_;
  std::vector<uint32_t> freeSlots_;
  size_t liveCount_ = 0;
  std::map<runtime::TileKey, TileState> tiles_;
  std::vector<runtime::TileKey> dirty_;  // sorted, unique
  double lastApplyS_ = 0;
  bool appliedOnce_ = false;
};

}  // namespace nav::dynamic
