/// @file tiled_bake.cpp
/// bakeLevel(): lays the tile grid over the level, then a pool of workers pulls tile indices from
/// an atomic counter and bakes (or, for an incremental bake, reuses) each tile. Results are stored
/// by tile index, so the output order and bytes never depend on the thread count or on timing.
/// A worker holds one tile's heightfield at a time, so memory is bounded by the tiles in flight.

#include "tiled_bake.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

#include "nav/format/hash.h"
#include "tile_pipeline.h"

namespace nav::bake {
namespace {

/// murmur3's 64-bit finaliser (fmix64): a bijection in which every input bit reaches every output bit.
uint64_t mix64(uint64_t x) {
  x ^= x >> 33;
  x *= 0xff51afd7ed558ccdull;
  x ^= x >> 33;
  x *= 0xc4ceb9fe1a85ec53ull;
  x ^= x >> 33;
  return x;
}

/// Two 32-bit values as one 64-bit word (a's bits low).
uint64_t pack(uint32_t a, uint32_t b) { return uint64_t{a} | (uint64_t{b} << 32); }

/// The bit pattern of a float.
uint32_t bitsOf(float value) {
  uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

/// A 64-bit hash of triangle t's record: its three vertices' coordinates (bit patterns) and its
/// area id, as five 64-bit words each folded in through mix64.
uint64_t triangleRecordHash(const InputMesh& mesh, uint32_t t) {
  uint32_t words[10];
  for (int k = 0; k < 3; ++k) {
    const Vec3& v = mesh.verts[mesh.indices[3 * size_t(t) + size_t(k)]];
    words[3 * k] = bitsOf(v.x);
    words[3 * k + 1] = bitsOf(v.y);
    words[3 * k + 2] = bitsOf(v.z);
  }
  words[9] = mesh.triAreas[t];
  uint64_t h = 0x9e3779b97f4a7c15ull;
  for (int w = 0; w < 10; w += 2) h = mix64(h ^ pack(words[w], words[w + 1]));
  return h;
}

/// A 64-bit hash of door volume `door`: its area id, its y range and its hull's corners (bit
/// patterns), through mix64.
uint64_t doorRecordHash(const DoorVolume& door) {
  Hasher h;
  h.value(door.areaId);
  h.value(door.minY);
  h.value(door.maxY);
  h.value(uint64_t(door.hullXZ.size()));
  for (const PointXZ& p : door.hullXZ) {
    h.value(p.x);
    h.value(p.z);
  }
  return mix64(h.digest());
}

using Clock = std::chrono::steady_clock;

/// Bumped whenever the mesh half's output for the same input changes, or the hash itself does
/// (2: triangle records hashed once per level, then combined per tile, instead of FNV-1a over
/// every record of every tile; 3: one floor-edge sub-sample per side instead of two, so an
/// incremental bake re-bakes the tiles an older navbake wrote).
constexpr uint32_t kInputHashVersion = 3;

/// zstd level of the tile blobs. Level 3 compresses about 3x faster than 9 on our tiles for
/// files a few percent larger (docs/benchmarks.md,
/// "Measurements behind the bake's constants").
constexpr int kZstdLevel = 3;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// What one grid cell of the tile grid produced.
struct TileOutcome {
  bool hasGeometry = false;               ///< some triangle reaches the tile
  bool reused = false;                    ///< copied from the previous file
  std::optional<EncodedTile> encoded;     ///< the tile, also one with no polygons (absent: no geometry, or an error)
  std::vector<std::string> warnings;      ///< from the stages
  TileTimings timings;                    ///< per-stage times (baked tiles only)
  double compressMs = 0;                  ///< compressTile time
  double totalMs = 0;                     ///< the whole tile, gathering to compression (baked tiles only)
  std::optional<Error> error;             ///< a stage failed
  /// Polygons of each area id in the tile; counted only when the level has doors.
  std::array<uint32_t, kAreaCount> polygonsByArea{};
};

/// Adds the polygons of `tile` to `byArea`, by area id.
void countPolygonsByArea(const TileData& tile, std::array<uint32_t, kAreaCount>& byArea) {
  for (const Poly& poly : tile.polys) ++byArea[poly.area % kAreaCount];
}

/// The polygons by area of the previous file's tile `tile` reuses (zero when it does not load).
void countReusedPolygonsByArea(const NavFile& previous, const EncodedTile& tile,
                               std::array<uint32_t, kAreaCount>& byArea) {
  const int64_t index = previous.findTile(tile.record.x, tile.record.z, tile.record.layer);
  if (index < 0) return;
  const Result<TileData> data = previous.loadTile(size_t(index));
  if (data.ok()) countPolygonsByArea(data.value(), byArea);
}

/// One warning per door volume none of whose polygons made it into the output.
void warnAboutEmptyDoors(const InputMesh& mesh, const std::array<uint32_t, kAreaCount>& polygonsByArea,
                         std::vector<std::string>& warnings) {
  for (const DoorVolume& door : mesh.doors) {
    if (polygonsByArea[door.areaId % kAreaCount] > 0) continue;
    warnings.push_back("door node \"" + door.nodeName + "\" (door \"" + door.name +
                       "\"): no walkable polygon inside its volume; its area id " + std::to_string(door.areaId) +
                       " stays in the area table");
  }
}

void hashConfig(Hasher& h, const BakeConfig& c) {
  const std::vector<uint8_t> bytes = encodeBakeConfig(c);
  h.bytes(bytes.data(), bytes.size());
}

/// The previous file's tile at the same place, if its input hash and checksum still match.
std::optional<EncodedTile> reusableTile(const NavFile* previous, bool configMatches, const TileCellRect& rect,
                                        uint64_t inputHash) {
  if (previous == nullptr || !configMatches) return std::nullopt;
  const int64_t index = previous->findTile(rect.tileX, rect.tileZ, 0);
  if (index < 0) return std::nullopt;
  const TileRecord& record = previous->tiles[size_t(index)];
  if (record.inputHash != inputHash) return std::nullopt;
  const std::span<const uint8_t> blob = previous->compressedBlob(size_t(index));
  if (hashBytes(blob) != record.blobChecksum) return std::nullopt;
  EncodedTile tile;
  tile.record = record;
  tile.record.offset = 0;
  tile.compressed.assign(blob.begin(), blob.end());
  return tile;
}

/// What the planning pass learns about a grid tile before anything is baked.
struct TilePlan {
  TileCellRect rect;              ///< cells of the tile
  size_t triangleCountBound = 0;  ///< RasterLevel::triangleCountBound, or the list's size (0 = nothing to bake)
  std::optional<std::vector<uint32_t>> triangles;  ///< the tile's list when the level gave all at once
};

/// Gathers the tile's triangles (unless the plan has them), then bakes or reuses it. A tile no
/// triangle reaches has no geometry (the plan's bound only over-estimates).
TileOutcome processTile(const RasterLevel& level, const InputMesh& mesh, std::span<const uint64_t> triangleHashes,
                        const BakeConfig& config, const BakeOptions& options, bool configMatches,
                        TilePlan& plan) {
  const auto tileStart = Clock::now();
  const TileCellRect& rect = plan.rect;
  TileOutcome out;
  const std::vector<uint32_t> triangles = plan.triangles ? std::move(*plan.triangles) : level.trianglesInTile(rect);
  if (triangles.empty()) return out;
  out.hasGeometry = true;
  const uint64_t inputHash = tileInputHash(mesh, config, rect, triangles, triangleHashes);
  if (std::optional<EncodedTile> reused = reusableTile(options.previous, configMatches, rect, inputHash)) {
    out.reused = true;
    if (!mesh.doors.empty()) countReusedPolygonsByArea(*options.previous, *reused, out.polygonsByArea);
    out.encoded = std::move(reused);
    return out;
  }
  Result<BakedTile> baked = bakeTile(level, rect, triangles, config);
  if (!baked.ok()) {
    out.error = baked.error();
    return out;
  }
  out.warnings = std::move(baked.value().warnings);
  out.timings = baked.value().timings;
  const TileData& tile = baked.value().tile;
  if (!mesh.doors.empty()) countPolygonsByArea(tile, out.polygonsByArea);
  if (Status valid = validateTile(tile); !valid.ok()) {
    out.error = makeError(ErrorKind::Internal, "tile (" + std::to_string(tile.x) + ", " + std::to_string(tile.z) +
                                                   ") failed validation: " + valid.error().message);
    return out;
  }
  // A tile with geometry but no polygon is written too (a few dozen bytes): its input hash lets
  // the next incremental bake reuse it instead of baking it again.
  const auto start = Clock::now();
  out.encoded = compressTile(tile, inputHash, kZstdLevel);
  out.compressMs = millisecondsSince(start);
  out.totalMs = millisecondsSince(tileStart);
  return out;
}

int workerCount(const BakeOptions& options, size_t tileCount) {
  int threads = options.threads > 0 ? options.threads : int(std::thread::hardware_concurrency());
  threads = std::max(threads, 1);
  return int(std::min<size_t>(size_t(threads), std::max<size_t>(tileCount, 1)));
}

/// Calls job(k) for k in [0, count) on `threads` threads (the caller's included), each pulling the
/// next k from a shared counter. Stops handing out work once `stop` is set.
template <class Job>
void parallelFor(size_t count, int threads, const std::atomic<bool>& stop, const Job& job) {
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t k = next++; k < count && !stop; k = next++) job(k);
  };
  std::vector<std::thread> workers;
  for (int t = 1; t < threads; ++t) workers.emplace_back(work);
  work();
  for (std::thread& w : workers) w.join();
}

/// Plans every grid tile, then bakes the tiles with geometry, the most triangles first (so that
/// a big tile does not start last and leave the other workers idle). Results by grid index;
/// `planMs`: the wall time before the first tile starts (the lists, the order, the hashes).
std::vector<TileOutcome> runWorkers(const RasterLevel& level, const InputMesh& mesh, const BakeConfig& config,
                                    const BakeOptions& options, const TileGrid& grid, WorkerPool& pool,
                                    std::vector<uint64_t> triangleHashes, double& planMs) {
  const auto start = Clock::now();
  const size_t tileCount = size_t(grid.tilesX) * size_t(grid.tilesZ);
  const bool configMatches = options.previous != nullptr && options.previous->header.config == config;
  std::atomic<bool> failed{false};
  std::vector<TilePlan> plans(tileCount);
  std::vector<size_t> order;
  std::optional<std::vector<std::vector<uint32_t>>> lists = level.trianglesOfEveryTile(grid);
  for (size_t index = 0; index < tileCount; ++index) {
    TilePlan& plan = plans[index];
    plan.rect = level.tileRect(int32_t(index % size_t(grid.tilesX)), int32_t(index / size_t(grid.tilesX)));
    if (lists) {
      plan.triangleCountBound = (*lists)[index].size();
      plan.triangles = std::move((*lists)[index]);
    } else {
      plan.triangleCountBound = level.triangleCountBound(plan.rect);
    }
    if (plan.triangleCountBound > 0) order.push_back(index);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return plans[a].triangleCountBound > plans[b].triangleCountBound; });

  if (triangleHashes.empty()) triangleHashes = triangleRecordHashes(mesh, pool.threads());
  planMs = millisecondsSince(start);
  std::vector<TileOutcome> outcomes(tileCount);
  std::mutex progressMutex;
  int32_t done = 0;
  pool.run(
      order.size(),
      [&](size_t k) {
        const size_t index = order[k];
        outcomes[index] = processTile(level, mesh, triangleHashes, config, options, configMatches, plans[index]);
        if (outcomes[index].error) failed = true;
        if (options.progress) {
          std::lock_guard<std::mutex> lock(progressMutex);
          options.progress(++done, int32_t(order.size()));
        }
      },
      failed);
  return outcomes;
}

void addTimings(std::map<std::string, double>& ms, const TileOutcome& o) {
  const TileTimings& t = o.timings;
  ms["voxelize"] += t.raster.voxelizeMs;
  ms["filter"] += t.raster.filterMs;
  ms["compact"] += t.raster.compactMs;
  ms["erode"] += t.raster.erodeMs;
  ms["distance"] += t.raster.distanceMs;
  ms["regions"] += t.raster.regionsMs;
  ms["contours"] += t.contoursMs;
  ms["polygons"] += t.polygonsMs;
  ms["detail"] += t.detailMs;
  ms["assemble"] += t.assembleMs;
  ms["compress"] += o.compressMs;
}

/// Fails fast (before any allocation scaled to the level) when the grid exceeds the file limit.
Status checkGridLimit(const TileGrid& grid) {
  if (uint64_t(grid.tilesX) * uint64_t(grid.tilesZ) <= kMaxTilesPerFile) return {};
  return makeError(ErrorKind::Limit, "the level needs " + std::to_string(grid.tilesX) + " x " +
                                         std::to_string(grid.tilesZ) + " tiles, more than " +
                                         std::to_string(kMaxTilesPerFile) +
                                         " a .nav may hold; raise the cell size or the tile size");
}

}  // namespace

uint64_t tileInputHash(const InputMesh& mesh, const BakeConfig& config, const TileCellRect& rect,
                       std::span<const uint32_t> triangles, std::span<const uint64_t> triangleHashes) {
  Hasher h;
  h.value(kInputHashVersion);
  hashConfig(h, config);
  // The grid frame: heights are quantized from bounds.min.y, rays start above bounds.max.y.
  h.value(mesh.bounds.min.x);
  h.value(mesh.bounds.min.y);
  h.value(mesh.bounds.min.z);
  h.value(mesh.bounds.max.y);
  for (int32_t v : {rect.tileX, rect.tileZ, rect.minCellX, rect.minCellZ, rect.widthCells, rect.depthCells,
                    rect.borderCells}) {
    h.value(v);
  }
  h.value(uint64_t(triangles.size()));
  // One multiply a triangle over its record's hash (each hash well mixed by mix64); every step
  // is a bijection of the state, and the result goes through mix64 once more.
  uint64_t state = h.digest();
  for (uint32_t t : triangles) state = (state ^ triangleHashes[t]) * 0x100000001b3ull;
  // The door volumes reaching the tile, folded in the same way (a level without doors hashes
  // as before): moving a door rebakes the tiles it reaches.
  for (uint32_t d : doorsInTile(mesh, config, rect)) state = (state ^ doorRecordHash(mesh.doors[d])) * 0x100000001b3ull;
  return mix64(state);
}

std::vector<uint64_t> triangleRecordHashes(const InputMesh& mesh, int threads) {
  std::vector<uint64_t> hashes(mesh.triangleCount());
  constexpr size_t kChunk = 4096;
  const size_t chunks = (hashes.size() + kChunk - 1) / kChunk;
  const std::atomic<bool> never{false};
  parallelFor(chunks, std::max(1, std::min<int>(threads, int(chunks))), never, [&](size_t chunk) {
    const size_t end = std::min(hashes.size(), (chunk + 1) * kChunk);
    for (size_t t = chunk * kChunk; t < end; ++t) hashes[t] = triangleRecordHash(mesh, uint32_t(t));
  });
  return hashes;
}

Result<BakeResult> bakeTiles(const RasterLevel& level, const InputMesh& mesh, const BakeConfig& config,
                             const BakeOptions& options, std::vector<uint64_t> triangleHashes, WorkerPool* pool) {
  const auto start = Clock::now();
  BakeResult result;
  result.header.formatVersion = kNavFormatVersion;
  result.header.config = config;
  result.header.worldBounds = mesh.bounds;
  result.header.grid = tileGridFor(mesh, config);
  result.header.areas = mesh.areaNames;
  const TileGrid& grid = result.header.grid;
  if (Status limit = checkGridLimit(grid); !limit.ok()) return limit.error();
  const size_t tileCount = size_t(grid.tilesX) * size_t(grid.tilesZ);
  std::optional<WorkerPool> ownPool;
  if (pool == nullptr) pool = &ownPool.emplace(workerCount(options, tileCount));
  const int threads = pool->threads();
  double planMs = 0;
  std::vector<TileOutcome> outcomes =
      runWorkers(level, mesh, config, options, grid, *pool, std::move(triangleHashes), planMs);

  BakeStats& stats = result.stats;
  stats.threads = threads;
  stats.timingsMs["plan"] = planMs;
  for (const char* key : {"voxelize", "filter", "compact", "erode", "distance", "regions", "contours", "polygons",
                          "detail", "assemble", "compress"}) {
    stats.timingsMs[key] = 0;
  }
  std::array<uint32_t, kAreaCount> polygonsByArea{};
  for (size_t index = 0; index < outcomes.size(); ++index) {
    TileOutcome& o = outcomes[index];
    if (o.error) return *o.error;
    if (!o.hasGeometry) continue;
    for (int area = 0; area < kAreaCount; ++area) polygonsByArea[size_t(area)] += o.polygonsByArea[size_t(area)];
    ++stats.tilesTotal;
    if (o.reused) ++stats.tilesReused;
    else ++stats.tilesBaked;
    addTimings(stats.timingsMs, o);
    stats.slowestTileMs = std::max(stats.slowestTileMs, o.totalMs);
    const std::string where = "tile (" + std::to_string(index % size_t(grid.tilesX)) + ", " +
                              std::to_string(index / size_t(grid.tilesX)) + "): ";
    for (const std::string& w : o.warnings) stats.warnings.push_back(where + w);
    if (!o.encoded) continue;
    stats.polygons += o.encoded->record.polygonCount;
    stats.walkableAreaM2 += o.encoded->record.walkableAreaM2;
    result.tiles.push_back(std::move(*o.encoded));
  }
  warnAboutEmptyDoors(mesh, polygonsByArea, stats.warnings);
  // Grid order is (z, x) already; keep the documented (z, x, layer) sort explicit.
  std::stable_sort(result.tiles.begin(), result.tiles.end(), [](const EncodedTile& a, const EncodedTile& b) {
    if (a.record.z != b.record.z) return a.record.z < b.record.z;
    if (a.record.x != b.record.x) return a.record.x < b.record.x;
    return a.record.layer < b.record.layer;
  });
  stats.timingsMs["bake"] = millisecondsSince(start);
  return result;
}

Result<BakeResult> bakeLevel(const InputMesh& mesh, const BakeConfig& config, const BakeOptions& options) {
  const auto start = Clock::now();
  if (Status valid = validate(config); !valid.ok()) return valid.error();
  if (mesh.triangleCount() == 0) return makeError(ErrorKind::InvalidInput, "the level has no triangles to bake");
  if (mesh.triAreas.size() != mesh.triangleCount()) {
    return makeError(ErrorKind::InvalidInput, "the level's area list does not match its triangle count");
  }
  const TileGrid grid = tileGridFor(mesh, config);
  if (Status limit = checkGridLimit(grid); !limit.ok()) return limit.error();
  const int threads = workerCount(options, size_t(grid.tilesX) * size_t(grid.tilesZ));
  // The bake's threads start here, once: the prepare and the tiles share them.
  WorkerPool pool(threads);
  // With two or more threads, the triangle records are hashed (for the tiles' input hashes)
  // during the prepare, on another thread than the Embree build, instead of after it. On one,
  // bakeTiles hashes them.
  std::vector<uint64_t> triangleHashes;
  std::function<void()> hashRecords;
  if (threads >= 2) hashRecords = [&] { triangleHashes = triangleRecordHashes(mesh, 1); };
  Result<std::unique_ptr<RasterLevel>> level = RasterLevel::create(mesh, config, pool, hashRecords);
  if (!level.ok()) return level.error();
  const double sceneMs = millisecondsSince(start);
  Result<BakeResult> result = bakeTiles(*level.value(), mesh, config, options, std::move(triangleHashes), &pool);
  if (!result.ok()) return result;
  result.value().stats.timingsMs["scene"] = sceneMs;
  result.value().stats.timingsMs["bake"] = millisecondsSince(start);
  return result;
}

}  // namespace nav::bake
