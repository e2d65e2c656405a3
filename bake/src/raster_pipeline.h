#pragma once
/// @file raster_pipeline.h
/// Internal to nav::bake: the raster half of the per-tile pipeline (voxelize with Embree rays,
/// filter, compact, erode, mark areas, distance field, watershed regions). The mesh half
/// (contours .. tile blob) consumes the CompactHeightfield it returns.
///
/// Threading: a RasterLevel is built once per bake and is then read-only; any number of threads
/// may call rasterizeTile() on the same RasterLevel concurrently, each with its own output.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "compact_heightfield.h"
#include "nav/bake/input_mesh.h"
#include "nav/format/bake_config.h"
#include "nav/format/container.h"
#include "nav/format/result.h"
#include "worker_pool.h"

namespace nav::bake {

/// The cells a tile covers on the level's global cell grid (border excluded).
struct TileCellRect {
  int32_t tileX = 0;       ///< tile grid column
  int32_t tileZ = 0;       ///< tile grid row
  int32_t minCellX = 0;    ///< first cell column of the tile (global grid)
  int32_t minCellZ = 0;    ///< first cell row of the tile (global grid)
  int32_t widthCells = 0;  ///< tile width, cells (== config.tileSizeCells)
  int32_t depthCells = 0;  ///< tile depth, cells (== config.tileSizeCells)
  int32_t borderCells = 0; ///< extra cells baked on each side so tiles join seamlessly
};

/// Wall-clock time of each raster stage, summed over tiles by the caller, milliseconds.
struct RasterTimings {
  double voxelizeMs = 0;  ///< Embree rays + conservative solid capture
  double filterMs = 0;    ///< low-hanging, ledge and low-height filters
  double compactMs = 0;   ///< compact heightfield and neighbour links
  double erodeMs = 0;     ///< erosion by agent radius and area marking
  double distanceMs = 0;  ///< distance field
  double regionsMs = 0;   ///< watershed, small-region removal and merging
};

/// The tile grid bakeLevel() lays over `mesh` (origin = bounds min x/z, ceil(extent / tile size)).
TileGrid tileGridFor(const InputMesh& mesh, const BakeConfig& config);

/// The border every tile is voxelized with beyond its own cells on each side: the agent radius
/// in cells (rounded up) plus 3, so that erosion and the filters see the neighbours' cells.
int32_t tileBorderCells(const BakeConfig& config);

/// Indices into mesh.doors of the door volumes whose XZ box overlaps tile `rect` with its
/// border (the box the tile's triangles are gathered from), ascending.
std::vector<uint32_t> doorsInTile(const InputMesh& mesh, const BakeConfig& config, const TileCellRect& rect);

/// Level-wide, read-only raster state: the Embree scene over the input triangles, the global cell
/// grid (origin = input bounds min x/z; y base = input bounds min y) and a spatial index of
/// triangles. Created once per bake.
class RasterLevel {
 public:
  /// Builds the Embree scene and triangle index for `mesh` (which must outlive the RasterLevel),
  /// on up to `buildThreads` threads (the result is the same for any count).
  static Result<std::unique_ptr<RasterLevel>> create(const InputMesh& mesh, const BakeConfig& config,
                                                     int buildThreads = 1);
  /// The same on the threads of `pool`. `sideJob`, if given, runs once before create() returns,
  /// on another thread than the Embree build when the pool has two or more: the bake hashes
  /// the triangle records there. It must not touch the RasterLevel, and does not run when
  /// create() fails validation.
  static Result<std::unique_ptr<RasterLevel>> create(const InputMesh& mesh, const BakeConfig& config,
                                                     WorkerPool& pool, const std::function<void()>& sideJob);
  virtual ~RasterLevel() = default;
  /// The cell rect of tile (tileX, tileZ), border from the config (agent radius + 3 cells).
  virtual TileCellRect tileRect(int32_t tileX, int32_t tileZ) const = 0;
  /// Indices of the triangles that overlap the tile including its border, ascending
  /// (the input hash of an incremental bake is computed over these). Overlap is tested on the
  /// triangles' XZ bounding boxes (conservative: a few triangles just outside may be listed).
  virtual std::vector<uint32_t> trianglesInTile(const TileCellRect& rect) const = 0;
  /// The triangle lists of every tile of `grid` (tileGridFor), by grid index (tileX + tileZ *
  /// tilesX), each equal to trianglesInTile(tileRect(tileX, tileZ)); or nothing on a level that
  /// gathers its lists one tile at a time from a bucket index (more than 16 tiles), where holding
  /// every list at once would cost memory and a serial pass. A level of a few tiles fills all its
  /// lists in one pass over the triangles: each box is tested against the tile columns and rows
  /// it may reach, instead of every tile testing every box (once for its bound, once for its list).
  virtual std::optional<std::vector<std::vector<uint32_t>>> trianglesOfEveryTile(const TileGrid& grid) const = 0;
  /// An upper bound of trianglesInTile(rect).size(): 0 means the tile has no triangle. From the
  /// triangle index alone (no per-triangle test, no sort), or the exact count on a level of a
  /// few tiles, which has no index. Cheap enough to call for every tile when ordering them by
  /// expected cost.
  virtual size_t triangleCountBound(const TileCellRect& rect) const = 0;
  /// Runs voxelize .. watershed for one tile on `tileTriangles` (== trianglesInTile(rect), which
  /// the caller has already gathered). Deterministic: the result depends only on the mesh, the
  /// config and the rect. The stages visit only the box of cells that the tile's rays and wall
  /// pieces reach; `visitWholeField` makes them visit every cell and cast rays in every cell
  /// (for tests: the result is the same, except that CompactHeightfield::occupied stays unset).
  virtual Result<CompactHeightfield> rasterizeTile(const TileCellRect& rect, std::span<const uint32_t> tileTriangles,
                                                   RasterTimings& timings, bool visitWholeField = false) const = 0;
  /// Runs voxelize .. watershed for one tile, gathering its triangles first.
  Result<CompactHeightfield> rasterizeTile(const TileCellRect& rect, RasterTimings& timings,
                                           bool visitWholeField = false) const {
    const std::vector<uint32_t> tileTriangles = trianglesInTile(rect);
    return rasterizeTile(rect, tileTriangles, timings, visitWholeField);
  }
};

}  // namespace nav::bake
