#pragma once
/// @file tiled_bake.h
/// Internal to nav::bake: the tiled, parallel bake over an existing RasterLevel (bakeLevel() creates
/// the Embree one; tests may pass their own), and the per-tile input hash of incremental bakes.
///
/// Threading: bakeTiles() runs its tiles on the threads of a WorkerPool against the (read-only)
/// RasterLevel.

#include <cstdint>
#include <span>
#include <vector>

#include "nav/bake/bake.h"
#include "raster_pipeline.h"
#include "worker_pool.h"

namespace nav::bake {

/// Per triangle of `mesh`, a 64-bit hash of its record (the bit patterns of its vertex coordinates,
/// and its area id), worked out on `threads` threads; the same on any thread count.
std::vector<uint64_t> triangleRecordHashes(const InputMesh& mesh, int threads);

/// Hash of everything a tile's bake depends on: the config, the level's grid frame, the tile's rect
/// and the exact triangles (vertex coordinates and area) that reach the tile and its border, in
/// order, through their record hashes (`triangleHashes`, from triangleRecordHashes), and the door
/// volumes that reach it (doorsInTile; none on a level without doors, whose hash is unchanged).
uint64_t tileInputHash(const InputMesh& mesh, const BakeConfig& config, const TileCellRect& rect,
                       std::span<const uint32_t> triangles, std::span<const uint64_t> triangleHashes);

/// bakeLevel() after RasterLevel::create: bakes (or reuses) every tile of the grid on `level`.
/// `triangleHashes` is triangleRecordHashes(mesh, ...) when the caller has worked it out already,
/// else empty (it is worked out here). The tiles run on the threads of `pool`, or when it is
/// null on a pool of their own (BakeOptions::threads, at most one per tile).
Result<BakeResult> bakeTiles(const RasterLevel& level, const InputMesh& mesh, const BakeConfig& config,
                             const BakeOptions& options, std::vector<uint64_t> triangleHashes = {},
                             WorkerPool* pool = nullptr);

}  // namespace nav::bake
