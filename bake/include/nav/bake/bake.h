#pragma once
/// @file bake.h
/// The tiled, parallel, deterministic bake: InputMesh + BakeConfig -> tiles of a .nav file.
///
/// Threading: bakeLevel() is safe to call from any thread; it runs its own worker threads
/// (BakeOptions::threads) and calls `progress` from them, serialized (one call at a time).

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "nav/bake/input_mesh.h"
#include "nav/format/bake_config.h"
#include "nav/format/container.h"
#include "nav/format/result.h"

namespace nav::bake {

/// How to run a bake (never changes its output).
struct BakeOptions {
  int threads = 0;  ///< worker threads; 0 = every core
  /// Called after each tile with (tiles done, tiles total); may be empty.
  std::function<void(int32_t done, int32_t total)> progress;
  /// A previous bake of the same level: tiles whose input hash matches are reused (incremental).
  const NavFile* previous = nullptr;
};

/// What a bake did, for --stats-json.
struct BakeStats {
  int32_t tilesTotal = 0;        ///< tiles in the grid that hold geometry
  int32_t tilesBaked = 0;        ///< tiles baked this run
  int32_t tilesReused = 0;       ///< tiles copied from BakeOptions::previous
  int32_t threads = 0;           ///< worker threads used
  int64_t polygons = 0;          ///< polygons over all tiles
  double walkableAreaM2 = 0;     ///< walkable area over all tiles, XZ-projected, m^2
  int64_t droppedTriangles = 0;  ///< input triangles dropped (NaN/Inf, zero area)
  std::vector<std::string> warnings;       ///< everything the bake gave up on, one line each
  /// "bake" (wall), "scene" (the level-wide Embree scene and triangle index, wall) and one entry
  /// per tile stage summed over tiles, ms.
  std::map<std::string, double> timingsMs;
  /// Wall time of the slowest baked tile (gathering its triangles to its compressed blob), ms:
  /// with "bake" it shows how far one tile bounds a many-threaded bake.
  double slowestTileMs = 0;
};

/// A finished bake: the header and the encoded tiles, sorted by (z, x, layer).
struct BakeResult {
  NavHeader header;                ///< header to write
  std::vector<EncodedTile> tiles;  ///< compressed tiles
  BakeStats stats;                 ///< what happened
};

/// Bakes every tile of `mesh`. The output bytes depend only on mesh and config.
Result<BakeResult> bakeLevel(const InputMesh& mesh, const BakeConfig& config, const BakeOptions& options);

}  // namespace nav::bake
