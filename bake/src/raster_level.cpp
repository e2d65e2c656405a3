/// @file raster_level.cpp
/// RasterLevel: the level-wide, read-only raster state (one Embree device and scene over all
/// input triangles, per-triangle slope facts, a uniform grid of triangles by XZ bucket) and the
/// per-tile raster sequence: voxelize -> filters -> compact -> erode -> distance -> watershed.

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "door_volumes.h"
#include "raster_pipeline.h"
#include "raster_stages.h"
#include "voxelize.h"
#include "worker_pool.h"

namespace nav::bake {

AgentCells agentCells(const BakeConfig& config) {
  AgentCells cells;
  cells.heightCells = static_cast<int32_t>(std::ceil(config.agentHeightM / config.cellHeightM));
  cells.climbCells = static_cast<int32_t>(std::floor(config.agentClimbM / config.cellHeightM));
  cells.radiusCells = static_cast<int32_t>(std::ceil(config.agentRadiusM / config.cellSizeM));
  return cells;
}

namespace {

/// The world XZ box of tile `rect` with its border, on the grid of cells of `cellSizeM` from
/// the level's bounds min.
BoxXZ tileBoxXZ(const InputMesh& mesh, float cellSizeM, const TileCellRect& rect) {
  BoxXZ box;
  box.minX = mesh.bounds.min.x + static_cast<float>(rect.minCellX - rect.borderCells) * cellSizeM;
  box.minZ = mesh.bounds.min.z + static_cast<float>(rect.minCellZ - rect.borderCells) * cellSizeM;
  box.maxX = box.minX + static_cast<float>(rect.widthCells + 2 * rect.borderCells) * cellSizeM;
  box.maxZ = box.minZ + static_cast<float>(rect.depthCells + 2 * rect.borderCells) * cellSizeM;
  return box;
}

/// Cells per side of one triangle-index bucket.
constexpr int32_t kBucketCells = 32;

/// Levels whose box covers at most this many tiles build no bucket index: each tile's
/// triangles are found by testing every triangle's box, which costs less than building the
/// index, gathering from it and sorting out the duplicates when there are few tiles. The lists
/// are the same either way (ascending, every triangle whose box reaches the tile).
constexpr int64_t kScanAllMaxTiles = 16;

/// Ray triangles per cell of their own projected XZ area from which the Embree scene is built
/// with its fast (Morton) builder instead of the SAH one. The Morton build costs a fraction of
/// the SAH build per triangle and its tree a little more per ray, so it pays off where there are
/// many triangles for the rays to trace: the ray cells go with the projected area of the ray
/// triangles (floors and ceilings), the build cost with their count. The threshold lies between
/// the densities of the reference levels that gain from Morton and those that lose
/// (docs/benchmarks.md, "Measurements behind the bake's constants"). At the default 0.1 m cells
/// there are nine times the cells, so only far denser levels take the Morton builder. The hits
/// a ray collects, and so the output, do not depend on the tree: the same bytes come out with
/// either builder.
constexpr double kMortonTrianglesPerCell = 0.06;

/// Triangles per chunk of the facts pass, which the pool's threads take in turn.
constexpr size_t kFactsChunkTriangles = 4096;

/// Ray triangles from which the Embree scene is built on all of the bake's threads. Below, one
/// thread builds it while another makes the triangle index: a small scene builds no faster on
/// two threads, a large one does (docs/benchmarks.md, "Measurements behind the bake's
/// constants").
constexpr size_t kParallelSceneTriangles = 20000;

/// Sorts triangle ids ascending: an LSD radix sort, three 11-bit digits. The gathered lists
/// hold thousands of ids, where it costs far less than std::sort.
void sortTriangleIds(std::vector<uint32_t>& ids) {
  constexpr int kDigitBits = 11;
  constexpr uint32_t kDigitCount = 1u << kDigitBits;
  if (ids.size() < 64) {
    std::sort(ids.begin(), ids.end());
    return;
  }
  std::vector<uint32_t> buffer(ids.size());
  std::array<uint32_t, kDigitCount> offsets;
  for (int shift = 0; shift < 32; shift += kDigitBits) {
    offsets.fill(0);
    for (const uint32_t id : ids) ++offsets[(id >> shift) & (kDigitCount - 1)];
    uint32_t total = 0;
    for (uint32_t& offset : offsets) total += std::exchange(offset, total);
    for (const uint32_t id : ids) buffer[offsets[(id >> shift) & (kDigitCount - 1)]++] = id;
    ids.swap(buffer);
  }
}

/// The process's Embree device for `threads` build threads, created on first use and kept:
/// Embree recommends one device per application, and creating one (with its thread pool) costs
/// a noticeable part of a small level's bake. Devices are thread-safe; they are never released
/// (the process's exit reclaims them). The map is never destroyed either, so that the devices
/// stay reachable for leak checkers to the end.
RTCDevice sharedDevice(int threads) {
  static std::mutex mutex;
  static auto* const devices = new std::map<int, RTCDevice>();
  const std::lock_guard<std::mutex> lock(mutex);
  RTCDevice& device = (*devices)[threads];
  if (device == nullptr) device = rtcNewDevice(("threads=" + std::to_string(threads)).c_str());
  return device;
}

double elapsedMs(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

class EmbreeRasterLevel final : public RasterLevel {
 public:
  EmbreeRasterLevel(const InputMesh& mesh, const BakeConfig& config) : mesh_(mesh), config_(config) {}
  EmbreeRasterLevel(const EmbreeRasterLevel&) = delete;
  EmbreeRasterLevel& operator=(const EmbreeRasterLevel&) = delete;
  ~EmbreeRasterLevel() override {
    if (scene_ != nullptr) rtcReleaseScene(scene_);
  }

  /// Builds the triangle facts, then, at the same time, the Embree scene and the triangle index
  /// (followed by `sideJob`, if any), on the threads of `pool`: the facts in chunks that the
  /// threads take in turn, then the scene on one thread while another makes the index. On one
  /// thread everything runs in that order. No result depends on the threads.
  Status init(WorkerPool& pool, const std::function<void()>& sideJob) {
    // Every entry is written by the facts pass, so none is initialised first (a large level's
    // tables would be written twice, the first time on one thread).
    triangleInfo_ = std::make_unique_for_overwrite<TriangleInfo[]>(mesh_.triangleCount());
    triangleBoxes_ = std::make_unique_for_overwrite<XZBox[]>(mesh_.triangleCount());
    const TileGrid grid = tileGridFor(mesh_, config_);
    scanAll_ = int64_t{grid.tilesX} * grid.tilesZ <= kScanAllMaxTiles;
    const size_t chunks = (mesh_.triangleCount() + kFactsChunkTriangles - 1) / kFactsChunkTriangles;
    pool.run(chunks, [this](size_t chunk) {
      computeTriangleInfo(chunk * kFactsChunkTriangles,
                          std::min(mesh_.triangleCount(), (chunk + 1) * kFactsChunkTriangles));
    });
    if (const Status sound = meshSoundness(); !sound.ok()) return sound;
    Status built;
    pool.run(2, [&](size_t job) {
      if (job == 0) {
        built = buildScene(pool.threads());
        return;
      }
      // The bucket index, or on a level of a few tiles (no index) every tile's triangle list,
      // which the bake would otherwise gather after the scene.
      if (!scanAll_) {
        buildBuckets();
      } else {
        tileListsGrid_ = grid;
        tileLists_ = listTrianglesOfEveryTile(grid);
      }
      if (sideJob) sideJob();
    });
    return built;
  }

  TileCellRect tileRect(int32_t tileX, int32_t tileZ) const override {
    TileCellRect rect;
    rect.tileX = tileX;
    rect.tileZ = tileZ;
    rect.widthCells = config_.tileSizeCells;
    rect.depthCells = config_.tileSizeCells;
    rect.minCellX = tileX * config_.tileSizeCells;
    rect.minCellZ = tileZ * config_.tileSizeCells;
    rect.borderCells = tileBorderCells(config_);
    return rect;
  }

  std::vector<uint32_t> trianglesInTile(const TileCellRect& rect) const override {
    const TileReach reach = tileReach(rect);
    std::vector<uint32_t> found;
    if (scanAll_) {  // ascending and unique by construction
      for (uint32_t t = 0; t < mesh_.triangleCount(); ++t) {
        if (reaches(triangleBoxes_[t], reach)) found.push_back(t);
      }
      return found;
    }
    for (int32_t bz = reach.bucketZ0; bz <= reach.bucketZ1; ++bz) {
      for (int32_t bx = reach.bucketX0; bx <= reach.bucketX1; ++bx) {
        const size_t b = static_cast<size_t>(bx + bz * bucketsX_);
        for (uint32_t k = bucketStart_[b]; k < bucketStart_[b + 1]; ++k) {
          const uint32_t t = bucketTriangles_[k];
          if (reaches(triangleBoxes_[t], reach)) found.push_back(t);
        }
      }
    }
    sortTriangleIds(found);
    found.erase(std::unique(found.begin(), found.end()), found.end());
    return found;
  }

  std::optional<std::vector<std::vector<uint32_t>>> trianglesOfEveryTile(const TileGrid& grid) const override {
    if (!scanAll_) return std::nullopt;
    if (tileLists_ && grid.tilesX == tileListsGrid_.tilesX && grid.tilesZ == tileListsGrid_.tilesZ) return tileLists_;
    return listTrianglesOfEveryTile(grid);
  }

  size_t triangleCountBound(const TileCellRect& rect) const override {
    const TileReach reach = tileReach(rect);
    size_t count = 0;
    if (scanAll_) {  // the exact count
      for (const XZBox& box : boxes()) count += reaches(box, reach) ? 1 : 0;
      return count;
    }
    for (int32_t bz = reach.bucketZ0; bz <= reach.bucketZ1; ++bz) {
      const size_t rowStart = static_cast<size_t>(bz * bucketsX_);
      count += bucketStart_[rowStart + static_cast<size_t>(reach.bucketX1) + 1] -
               bucketStart_[rowStart + static_cast<size_t>(reach.bucketX0)];
    }
    return count;
  }

  using RasterLevel::rasterizeTile;

  Result<CompactHeightfield> rasterizeTile(const TileCellRect& rect, std::span<const uint32_t> tileTriangles,
                                           RasterTimings& timings, bool visitWholeField) const override {
    const AgentCells agent = agentCells(config_);
    auto start = std::chrono::steady_clock::now();
    SolidHeightfield solid = emptyField(rect);
    VoxelizeInput input;
    input.scene = scene_;
    input.rayTriangles = rayTriangles_;
    input.mesh = &mesh_;
    input.triangles = {triangleInfo_.get(), mesh_.triangleCount()};
    input.triangleBoxes = boxes();
    input.tileTriangles = tileTriangles;
    input.rayOriginY = mesh_.bounds.max.y + 1.0f;
    input.mergeClimbCells = agent.climbCells;
    input.visitWholeField = visitWholeField;
    voxelizeTile(input, solid);
    timings.voxelizeMs += elapsedMs(start);

    start = std::chrono::steady_clock::now();
    if (config_.filterLowHangingObstacles) filterLowHangingObstacles(solid, agent.climbCells);
    // Recast runs the ledge filter before the low-height one. Neither reads an area (each only
    // clears the areas of spans chosen by their heights and their neighbours' heights), so the
    // order changes nothing but the work: low spans cleared first are skipped by the ledge
    // filter, the dearer one (four neighbour columns a span).
    if (config_.filterLowHeightSpans) filterLowHeightSpans(solid, agent.heightCells);
    if (config_.filterLedgeSpans) filterLedgeSpans(solid, agent.heightCells, agent.climbCells);
    timings.filterMs += elapsedMs(start);

    start = std::chrono::steady_clock::now();
    CompactHeightfield compact;
    buildCompactHeightfield(solid, agent, compact);
    timings.compactMs += elapsedMs(start);

    start = std::chrono::steady_clock::now();
    erodeWalkableArea(compact, agent.radiusCells);
    markDoorVolumes(compact, mesh_.doors, doorsInTile(mesh_, config_, rect), config_.agentClimbM);
    timings.erodeMs += elapsedMs(start);

    start = std::chrono::steady_clock::now();
    buildDistanceField(compact);
    timings.distanceMs += elapsedMs(start);

    start = std::chrono::steady_clock::now();
    buildWatershedRegions(compact, config_.regionMinSizeCells * config_.regionMinSizeCells,
                          config_.regionMergeSizeCells * config_.regionMergeSizeCells);
    timings.regionsMs += elapsedMs(start);
    return compact;
  }

 private:
  /// The world XZ box of a tile with its border, and the triangle-index buckets it touches.
  struct TileReach {
    float minX = 0, minZ = 0, maxX = 0, maxZ = 0;  ///< world metres
    int32_t bucketX0 = 0, bucketX1 = 0, bucketZ0 = 0, bucketZ1 = 0;  ///< inclusive bucket range
  };

  /// True when a triangle's box overlaps a tile's reach along x.
  static bool reachesAlongX(const XZBox& box, const TileReach& reach) { return box.maxX >= reach.minX && box.minX <= reach.maxX; }
  /// True when a triangle's box overlaps a tile's reach along z.
  static bool reachesAlongZ(const XZBox& box, const TileReach& reach) { return box.maxZ >= reach.minZ && box.minZ <= reach.maxZ; }
  /// True when a triangle's box overlaps a tile's reach in XZ.
  static bool reaches(const XZBox& box, const TileReach& reach) { return reachesAlongX(box, reach) && reachesAlongZ(box, reach); }

  TileReach tileReach(const TileCellRect& rect) const {
    const BoxXZ box = tileBoxXZ(mesh_, config_.cellSizeM, rect);
    TileReach reach;
    reach.minX = box.minX;
    reach.minZ = box.minZ;
    reach.maxX = box.maxX;
    reach.maxZ = box.maxZ;
    if (scanAll_) return reach;  // no bucket index
    reach.bucketX0 = bucketOf(reach.minX, mesh_.bounds.min.x, bucketsX_);
    reach.bucketX1 = bucketOf(reach.maxX, mesh_.bounds.min.x, bucketsX_);
    reach.bucketZ0 = bucketOf(reach.minZ, mesh_.bounds.min.z, bucketsZ_);
    reach.bucketZ1 = bucketOf(reach.maxZ, mesh_.bounds.min.z, bucketsZ_);
    return reach;
  }

  /// trianglesOfEveryTile's lists, worked out: the reach of a tile along x depends on its
  /// column only, along z on its row only, and reaches() is the conjunction of the two, so each
  /// axis is tested once per column or row.
  std::vector<std::vector<uint32_t>> listTrianglesOfEveryTile(const TileGrid& grid) const {
    std::vector<TileReach> columns, rows;
    for (int32_t tx = 0; tx < grid.tilesX; ++tx) columns.push_back(tileReach(tileRect(tx, 0)));
    for (int32_t tz = 0; tz < grid.tilesZ; ++tz) rows.push_back(tileReach(tileRect(0, tz)));
    std::vector<std::vector<uint32_t>> lists(static_cast<size_t>(grid.tilesX) * static_cast<size_t>(grid.tilesZ));
    for (uint32_t t = 0; t < mesh_.triangleCount(); ++t) {  // ascending by construction
      const XZBox& box = triangleBoxes_[t];
      for (int32_t tz = 0; tz < grid.tilesZ; ++tz) {
        if (!reachesAlongZ(box, rows[static_cast<size_t>(tz)])) continue;
        for (int32_t tx = 0; tx < grid.tilesX; ++tx) {
          if (reachesAlongX(box, columns[static_cast<size_t>(tx)])) {
            lists[static_cast<size_t>(tx) + static_cast<size_t>(tz) * static_cast<size_t>(grid.tilesX)].push_back(t);
          }
        }
      }
    }
    return lists;
  }

  SolidHeightfield emptyField(const TileCellRect& rect) const {
    SolidHeightfield field;
    field.width = rect.widthCells + 2 * rect.borderCells;
    field.depth = rect.depthCells + 2 * rect.borderCells;
    field.borderCells = rect.borderCells;
    field.cellSizeM = config_.cellSizeM;
    field.cellHeightM = config_.cellHeightM;
    field.origin = {mesh_.bounds.min.x + static_cast<float>(rect.minCellX - rect.borderCells) * config_.cellSizeM,
                    mesh_.bounds.min.y,
                    mesh_.bounds.min.z + static_cast<float>(rect.minCellZ - rect.borderCells) * config_.cellSizeM};
    return field;
  }

  /// What the facts pass found wrong with the mesh, as bits of meshFaults_.
  enum MeshFault : uint32_t {
    kIndexOutOfRange = 1u << 0,      ///< a triangle names a vertex that does not exist
    kNonFiniteVertex = 1u << 1,      ///< a triangle's vertex has a NaN or infinite coordinate
    kVertexOutsideBounds = 1u << 2,  ///< a triangle's vertex lies outside mesh.bounds
  };

  /// The faults of vertex `p` (0 when it is finite and inside the mesh bounds).
  uint32_t vertexFaults(const Vec3& p) const {
    const Aabb& b = mesh_.bounds;
    // Inside finite bounds (create() checks they are) means finite: NaN fails every comparison.
    if (p.x >= b.min.x && p.y >= b.min.y && p.z >= b.min.z && p.x <= b.max.x && p.y <= b.max.y && p.z <= b.max.z) {
      return 0;
    }
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) ? kVertexOutsideBounds : kNonFiniteVertex;
  }

  /// Fills triangleInfo_ and triangleBoxes_ (already sized) for triangles [first, last), and
  /// checks their vertex indices and vertices on the way (meshSoundness() reports them). A
  /// triangle with a bad index gets all-false facts.
  void computeTriangleInfo(size_t first, size_t last) {
    const float walkableNormalY = std::cos(config_.maxSlopeDeg * 3.14159265358979f / 180.0f);
    const Vec3& origin = mesh_.bounds.min;
    const size_t vertexCount = mesh_.verts.size();
    uint32_t faults = 0;
    for (size_t t = first; t < last; ++t) {
      const uint32_t* corner = &mesh_.indices[3 * t];
      TriangleInfo& info = triangleInfo_[t];
      XZBox& box = triangleBoxes_[t];
      if (corner[0] >= vertexCount || corner[1] >= vertexCount || corner[2] >= vertexCount) {
        faults |= kIndexOutOfRange;
        info = TriangleInfo{};
        box = XZBox{};
        continue;
      }
      const Vec3& a = mesh_.verts[corner[0]];
      const Vec3& b = mesh_.verts[corner[1]];
      const Vec3& c = mesh_.verts[corner[2]];
      faults |= vertexFaults(a) | vertexFaults(b) | vertexFaults(c);
      const double ex = b.x - a.x, ey = b.y - a.y, ez = b.z - a.z;
      const double fx = c.x - a.x, fy = c.y - a.y, fz = c.z - a.z;
      const double nx = ey * fz - ez * fy, ny = ez * fx - ex * fz, nz = ex * fy - ey * fx;
      const double length = std::sqrt(nx * nx + ny * ny + nz * nz);
      info.normalY = length > 0 ? static_cast<float>(ny / length) : 0.0f;
      info.walkable = info.normalY > walkableNormalY && mesh_.triAreas[t] != kAreaNull;
      // Walls, steep slopes and steep overhangs: vertical rays may miss them. Ceilings flatter
      // than the slope limit face the rays squarely and are left to them.
      info.steep = !info.walkable && info.normalY > -walkableNormalY;
      box.minX = std::min({a.x, b.x, c.x});
      box.maxX = std::max({a.x, b.x, c.x});
      box.minZ = std::min({a.z, b.z, c.z});
      box.maxZ = std::max({a.z, b.z, c.z});
      info.rayReachable = !info.steep && boxHoldsRaySample(box.minX - origin.x, box.maxX - origin.x,
                                                           box.minZ - origin.z, box.maxZ - origin.z,
                                                           config_.cellSizeM);
    }
    if (faults != 0) meshFaults_.fetch_or(faults, std::memory_order_relaxed);
  }

  /// The first of the faults the facts pass found (by kind, whatever the threads' order).
  Status meshSoundness() const {
    const uint32_t faults = meshFaults_.load(std::memory_order_relaxed);
    if ((faults & kIndexOutOfRange) != 0) return makeError(ErrorKind::InvalidInput, "mesh index out of range");
    if ((faults & kNonFiniteVertex) != 0) return makeError(ErrorKind::InvalidInput, "mesh has a NaN or infinite vertex");
    if ((faults & kVertexOutsideBounds) != 0) {
      return makeError(ErrorKind::InvalidInput, "mesh bounds do not contain every vertex");
    }
    return {};
  }

  /// The bucket of a world coordinate along one axis, clamped into [0, bucketCount). Any
  /// monotonic mapping keeps the index conservative (the tile query uses the same one); this
  /// one multiplies by the inverse bucket size and truncates, which equals floor for the
  /// non-negative offsets that are not clamped to 0 anyway.
  int32_t bucketOf(float worldCoord, float gridMin, int32_t bucketCount) const {
    const float bucket = (worldCoord - gridMin) * inverseBucketM_;
    if (!(bucket > 0.0f)) return 0;
    return static_cast<int32_t>(std::min(bucket, static_cast<float>(bucketCount - 1)));
  }

  void buildBuckets() {
    const float bucketM = static_cast<float>(kBucketCells) * config_.cellSizeM;
    inverseBucketM_ = 1.0f / bucketM;
    bucketsX_ = std::max(1, static_cast<int32_t>(std::ceil((mesh_.bounds.max.x - mesh_.bounds.min.x) / bucketM)) + 1);
    bucketsZ_ = std::max(1, static_cast<int32_t>(std::ceil((mesh_.bounds.max.z - mesh_.bounds.min.z) / bucketM)) + 1);
    const size_t bucketCount = static_cast<size_t>(bucketsX_) * static_cast<size_t>(bucketsZ_);
    bucketStart_.assign(bucketCount + 1, 0);
    // Each triangle's bucket range (x0, x1, z0, z1), worked out once for both passes.
    std::vector<std::array<int32_t, 4>> ranges(mesh_.triangleCount());
    for (size_t t = 0; t < mesh_.triangleCount(); ++t) {
      const XZBox& box = triangleBoxes_[t];
      ranges[t] = {bucketOf(box.minX, mesh_.bounds.min.x, bucketsX_), bucketOf(box.maxX, mesh_.bounds.min.x, bucketsX_),
                   bucketOf(box.minZ, mesh_.bounds.min.z, bucketsZ_), bucketOf(box.maxZ, mesh_.bounds.min.z, bucketsZ_)};
    }
    // Two passes (count, then fill) keep the index in two flat arrays.
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<uint32_t> cursor(bucketStart_.begin(), bucketStart_.end() - 1);
      for (size_t t = 0; t < mesh_.triangleCount(); ++t) {
        const auto [bx0, bx1, bz0, bz1] = ranges[t];
        for (int32_t bz = bz0; bz <= bz1; ++bz) {
          for (int32_t bx = bx0; bx <= bx1; ++bx) {
            const size_t b = static_cast<size_t>(bx + bz * bucketsX_);
            if (pass == 0) {
              ++bucketStart_[b + 1];
            } else {
              bucketTriangles_[cursor[b]++] = static_cast<uint32_t>(t);
            }
          }
        }
      }
      if (pass == 0) {
        for (size_t b = 0; b < bucketCount; ++b) bucketStart_[b + 1] += bucketStart_[b];
        bucketTriangles_.resize(bucketStart_[bucketCount]);
      }
    }
  }

  /// True when the ray triangles are at least kMortonTrianglesPerCell per cell of their
  /// projected XZ area.
  bool denseTriangles() const {
    double projectedM2 = 0;
    for (const uint32_t t : rayTriangles_) {
      const Vec3& a = mesh_.verts[mesh_.indices[3 * t]];
      const Vec3& b = mesh_.verts[mesh_.indices[3 * t + 1]];
      const Vec3& c = mesh_.verts[mesh_.indices[3 * t + 2]];
      projectedM2 += std::abs(double(b.x - a.x) * double(c.z - a.z) - double(b.z - a.z) * double(c.x - a.x)) / 2;
    }
    const double cells = projectedM2 / (double(config_.cellSizeM) * config_.cellSizeM);
    return double(rayTriangles_.size()) >= kMortonTrianglesPerCell * cells;
  }

  /// Builds scene_ over the ray-reachable triangles, on `threads` Embree threads when they are
  /// kParallelSceneTriangles or more, else on one.
  Status buildScene(int threads) {
    // Steep triangles are captured by the conservative raster; the rays only need the rest,
    // and of those only the ones a ray sample can reach (the others lie between the sample
    // points, too small to be hit).
    for (uint32_t t = 0; t < mesh_.triangleCount(); ++t) {
      if (triangleInfo_[t].rayReachable) rayTriangles_.push_back(t);
    }
    device_ = sharedDevice(rayTriangles_.size() >= kParallelSceneTriangles ? threads : 1);
    if (device_ == nullptr) return makeError(ErrorKind::Internal, "embree: cannot create a device");
    scene_ = rtcNewScene(device_);
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
    const RTCBuildQuality quality = denseTriangles() ? RTC_BUILD_QUALITY_LOW : RTC_BUILD_QUALITY_HIGH;
    rtcSetSceneBuildQuality(scene_, quality);
    if (rayTriangles_.empty()) {
      rtcCommitScene(scene_);
      return {};
    }
    RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetGeometryBuildQuality(geometry, quality);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh_.verts.size()));
    auto* indices = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t), rayTriangles_.size()));
    if (vertices == nullptr || indices == nullptr) {
      rtcReleaseGeometry(geometry);
      return makeError(ErrorKind::Internal, "embree: cannot allocate geometry buffers");
    }
    for (size_t v = 0; v < mesh_.verts.size(); ++v) {
      vertices[3 * v] = mesh_.verts[v].x;
      vertices[3 * v + 1] = mesh_.verts[v].y;
      vertices[3 * v + 2] = mesh_.verts[v].z;
    }
    for (size_t p = 0; p < rayTriangles_.size(); ++p) {
      std::copy_n(mesh_.indices.begin() + 3 * static_cast<std::ptrdiff_t>(rayTriangles_[p]), 3, indices + 3 * p);
    }
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(scene_, geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(scene_);
    if (rtcGetDeviceError(device_) != RTC_ERROR_NONE) return makeError(ErrorKind::Internal, "embree: scene build failed");
    return {};
  }

  const InputMesh& mesh_;
  BakeConfig config_;
  RTCDevice device_ = nullptr;  ///< sharedDevice()'s, not owned
  RTCScene scene_ = nullptr;
  /// Every triangle's XZ box, by input index.
  std::span<const XZBox> boxes() const { return {triangleBoxes_.get(), mesh_.triangleCount()}; }

  std::unique_ptr<TriangleInfo[]> triangleInfo_;  ///< per input triangle
  std::vector<uint32_t> rayTriangles_;     ///< Embree primID -> input triangle
  std::unique_ptr<XZBox[]> triangleBoxes_;  ///< per input triangle
  std::atomic<uint32_t> meshFaults_{0};     ///< MeshFault bits found by the facts pass
  bool scanAll_ = false;                   ///< no bucket index: tiles test every triangle (kScanAllMaxTiles)
  int32_t bucketsX_ = 1, bucketsZ_ = 1;
  float inverseBucketM_ = 1.0f;           ///< 1 / bucket size, 1/m
  std::vector<uint32_t> bucketStart_;      ///< per bucket, offset into bucketTriangles_
  std::vector<uint32_t> bucketTriangles_;  ///< triangle ids, bucket by bucket, ascending
  /// Every tile's list, worked out during a multi-threaded init on a level of a few tiles.
  std::optional<std::vector<std::vector<uint32_t>>> tileLists_;
  TileGrid tileListsGrid_;                 ///< the grid tileLists_ was made for
};

}  // namespace

int32_t tileBorderCells(const BakeConfig& config) { return agentCells(config).radiusCells + 3; }

std::vector<uint32_t> doorsInTile(const InputMesh& mesh, const BakeConfig& config, const TileCellRect& rect) {
  if (mesh.doors.empty()) return {};
  return doorsReachingBox(mesh, tileBoxXZ(mesh, config.cellSizeM, rect));
}

TileGrid tileGridFor(const InputMesh& mesh, const BakeConfig& config) {
  TileGrid grid;
  grid.originX = mesh.bounds.min.x;
  grid.originZ = mesh.bounds.min.z;
  grid.tileSizeM = float(config.tileSizeCells) * config.cellSizeM;
  auto tilesAlong = [&](float extentM) {
    const double cells = std::max(1.0, std::ceil(double(extentM) / config.cellSizeM));
    return int32_t(std::min(1e9, std::ceil(cells / config.tileSizeCells)));
  };
  grid.tilesX = tilesAlong(mesh.bounds.max.x - mesh.bounds.min.x);
  grid.tilesZ = tilesAlong(mesh.bounds.max.z - mesh.bounds.min.z);
  return grid;
}

Result<std::unique_ptr<RasterLevel>> RasterLevel::create(const InputMesh& mesh, const BakeConfig& config,
                                                         int buildThreads) {
  WorkerPool pool(std::max(buildThreads, 1));
  return create(mesh, config, pool, {});
}

Result<std::unique_ptr<RasterLevel>> RasterLevel::create(const InputMesh& mesh, const BakeConfig& config,
                                                         WorkerPool& pool, const std::function<void()>& sideJob) {
  if (mesh.triangleCount() == 0) return makeError(ErrorKind::InvalidInput, "no triangles to bake");
  if (mesh.triAreas.size() != mesh.triangleCount()) {
    return makeError(ErrorKind::InvalidInput, "mesh has " + std::to_string(mesh.triAreas.size()) + " area ids for " +
                                                  std::to_string(mesh.triangleCount()) + " triangles");
  }
  // The indices and the vertices the triangles use are checked in the (parallel) facts pass.
  const Aabb& b = mesh.bounds;
  for (const float bound : {b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z}) {
    if (!std::isfinite(bound)) return makeError(ErrorKind::InvalidInput, "mesh bounds are not finite");
  }
  const Status valid = validate(config);
  if (!valid.ok()) return valid.error();
  auto level = std::make_unique<EmbreeRasterLevel>(mesh, config);
  const Status built = level->init(pool, sideJob);
  if (!built.ok()) return built.error();
  return std::unique_ptr<RasterLevel>(std::move(level));
}

}  // namespace nav::bake
