/// @file recast_solo.cpp
/// Recast/Detour's solo bake for `navbench bake --recast`; see recast_solo.h. The steps and the
/// mapping of the config follow RecastDemo's solo mesh sample (the reference's "solo_bake_ms"),
/// written against the library's public API.

#include "recast_solo.h"

#include <chrono>

#if NAV_HAVE_RECAST
#include <DetourAlloc.h>
#include <DetourNavMesh.h>
#include <DetourNavMeshBuilder.h>
#include <Recast.h>

#include <array>
#include <cmath>
#include <memory>
#include <vector>
#endif

namespace nav::cli {

#if NAV_HAVE_RECAST

namespace {

static_assert(sizeof(Vec3) == 3 * sizeof(float), "Recast reads the vertices as packed floats");

/// Owners of Recast's objects, freed with the library's own functions.
struct RecastFree {
  void operator()(rcHeightfield* p) const { rcFreeHeightField(p); }
  void operator()(rcCompactHeightfield* p) const { rcFreeCompactHeightfield(p); }
  void operator()(rcContourSet* p) const { rcFreeContourSet(p); }
  void operator()(rcPolyMesh* p) const { rcFreePolyMesh(p); }
  void operator()(rcPolyMeshDetail* p) const { rcFreePolyMeshDetail(p); }
};
template <class T>
using RecastPtr = std::unique_ptr<T, RecastFree>;

/// An rcContext whose step timers work (the base class's do nothing), as RecastDemo's does.
class TimingContext final : public rcContext {
 public:
  TimingContext() : rcContext(true) {}

  /// Recast's timers summed into navbake's stage names, ms.
  std::map<std::string, double> stagesMs() const {
    const auto ms = [this](rcTimerLabel label) { return accumulatedMs_[label]; };
    return {{"voxelize", ms(RC_TIMER_RASTERIZE_TRIANGLES)},
            {"filter", ms(RC_TIMER_FILTER_LOW_OBSTACLES) + ms(RC_TIMER_FILTER_BORDER) + ms(RC_TIMER_FILTER_WALKABLE)},
            {"compact", ms(RC_TIMER_BUILD_COMPACTHEIGHTFIELD)},
            {"erode", ms(RC_TIMER_ERODE_AREA)},
            {"distance", ms(RC_TIMER_BUILD_DISTANCEFIELD)},
            {"regions", ms(RC_TIMER_BUILD_REGIONS)},
            {"contours", ms(RC_TIMER_BUILD_CONTOURS)},
            {"polygons", ms(RC_TIMER_BUILD_POLYMESH)},
            {"detail", ms(RC_TIMER_BUILD_POLYMESHDETAIL)}};
  }

 private:
  using Clock = std::chrono::steady_clock;
  void doResetTimers() override { accumulatedMs_.fill(0); }
  void doStartTimer(const rcTimerLabel label) override { started_[label] = Clock::now(); }
  void doStopTimer(const rcTimerLabel label) override {
    accumulatedMs_[label] += std::chrono::duration<double, std::milli>(Clock::now() - started_[label]).count();
  }
  int doGetAccumulatedTime(const rcTimerLabel label) const override {
    return static_cast<int>(accumulatedMs_[label] * 1000);  // microseconds, as Recast's API has it
  }

  std::array<Clock::time_point, RC_MAX_TIMERS> started_{};
  std::array<double, RC_MAX_TIMERS> accumulatedMs_{};
};

/// RecastDemo's mapping of its settings (metres, degrees) to rcConfig (cells).
rcConfig recastConfig(const bake::InputMesh& mesh, const BakeConfig& config) {
  rcConfig cfg{};
  cfg.cs = config.cellSizeM;
  cfg.ch = config.cellHeightM;
  cfg.walkableSlopeAngle = config.maxSlopeDeg;
  cfg.walkableHeight = static_cast<int>(std::ceil(config.agentHeightM / cfg.ch));
  cfg.walkableClimb = static_cast<int>(std::floor(config.agentClimbM / cfg.ch));
  cfg.walkableRadius = static_cast<int>(std::ceil(config.agentRadiusM / cfg.cs));
  cfg.maxEdgeLen = static_cast<int>(config.maxEdgeLengthM / cfg.cs);
  cfg.maxSimplificationError = config.maxEdgeErrorCells;
  cfg.minRegionArea = config.regionMinSizeCells * config.regionMinSizeCells;
  cfg.mergeRegionArea = config.regionMergeSizeCells * config.regionMergeSizeCells;
  cfg.maxVertsPerPoly = config.maxVertsPerPoly;
  cfg.detailSampleDist = config.detailSampleDistCells < 0.9f ? 0 : cfg.cs * config.detailSampleDistCells;
  cfg.detailSampleMaxError = cfg.ch * config.detailMaxErrorCellHeights;
  cfg.bmin[0] = mesh.bounds.min.x;
  cfg.bmin[1] = mesh.bounds.min.y;
  cfg.bmin[2] = mesh.bounds.min.z;
  cfg.bmax[0] = mesh.bounds.max.x;
  cfg.bmax[1] = mesh.bounds.max.y;
  cfg.bmax[2] = mesh.bounds.max.z;
  rcCalcGridSize(cfg.bmin, cfg.bmax, cfg.cs, &cfg.width, &cfg.height);
  return cfg;
}

/// Area of the polygon mesh's polygons projected on XZ, m2 (vertices are in cells).
double projectedAreaM2(const rcPolyMesh& pmesh) {
  double total = 0;
  for (int p = 0; p < pmesh.npolys; ++p) {
    const unsigned short* poly = &pmesh.polys[p * 2 * pmesh.nvp];
    int count = 0;
    while (count < pmesh.nvp && poly[count] != RC_MESH_NULL_IDX) ++count;
    double twiceArea = 0;
    for (int i = 0; i < count; ++i) {
      const unsigned short* a = &pmesh.verts[3 * poly[i]];
      const unsigned short* b = &pmesh.verts[3 * poly[(i + 1) % count]];
      twiceArea += double(a[0]) * double(b[2]) - double(b[0]) * double(a[2]);
    }
    total += std::abs(twiceArea) / 2 * double(pmesh.cs) * double(pmesh.cs);
  }
  return total;
}

Error stepFailed(const char* step) {
  return makeError(ErrorKind::Internal, std::string("recast: ") + step + " failed");
}

/// Detour's navmesh data, allocated by Detour and freed with dtFree.
struct DetourDataFree {
  void operator()(unsigned char* data) const { dtFree(data); }
};
/// One tile's navmesh data as dtCreateNavMeshData wrote it.
struct DetourBlob {
  std::unique_ptr<unsigned char, DetourDataFree> data;
  int sizeBytes = 0;
};

/// Detour's navmesh data from the polygon and detail meshes (RecastDemo's last step); an empty
/// blob when dtCreateNavMeshData fails.
DetourBlob createDetourData(const rcConfig& cfg, const BakeConfig& config, rcPolyMesh& pmesh,
                            const rcPolyMeshDetail& dmesh) {
  std::vector<unsigned short> flags(static_cast<size_t>(pmesh.npolys));
  for (int p = 0; p < pmesh.npolys; ++p) flags[static_cast<size_t>(p)] = pmesh.areas[p] == RC_WALKABLE_AREA ? 1 : 0;
  dtNavMeshCreateParams params{};
  params.verts = pmesh.verts;
  params.vertCount = pmesh.nverts;
  params.polys = pmesh.polys;
  params.polyAreas = pmesh.areas;
  params.polyFlags = flags.data();
  params.polyCount = pmesh.npolys;
  params.nvp = pmesh.nvp;
  params.detailMeshes = dmesh.meshes;
  params.detailVerts = dmesh.verts;
  params.detailVertsCount = dmesh.nverts;
  params.detailTris = dmesh.tris;
  params.detailTriCount = dmesh.ntris;
  params.walkableHeight = config.agentHeightM;
  params.walkableRadius = config.agentRadiusM;
  params.walkableClimb = config.agentClimbM;
  rcVcopy(params.bmin, pmesh.bmin);
  rcVcopy(params.bmax, pmesh.bmax);
  params.cs = cfg.cs;
  params.ch = cfg.ch;
  params.buildBvTree = true;
  unsigned char* data = nullptr;
  int size = 0;
  if (!dtCreateNavMeshData(&params, &data, &size)) return {};
  return {std::unique_ptr<unsigned char, DetourDataFree>(data), size};
}

/// Recast's solo bake of `mesh`; the navmesh data goes to `keep` when given, else it is freed
/// inside the timed part (only its cost counts).
Result<RecastSoloResult> soloBake(const bake::InputMesh& mesh, const BakeConfig& config, DetourBlob* keep) {
  const rcConfig cfg = recastConfig(mesh, config);
  const auto* verts = reinterpret_cast<const float*>(mesh.verts.data());
  const auto* tris = reinterpret_cast<const int*>(mesh.indices.data());
  const int vertCount = static_cast<int>(mesh.verts.size());
  const int triCount = static_cast<int>(mesh.triangleCount());
  TimingContext ctx;

  const auto start = std::chrono::steady_clock::now();
  RecastPtr<rcHeightfield> solid(rcAllocHeightfield());
  if (!solid || !rcCreateHeightfield(&ctx, *solid, cfg.width, cfg.height, cfg.bmin, cfg.bmax, cfg.cs, cfg.ch)) {
    return stepFailed("rcCreateHeightfield");
  }
  std::vector<unsigned char> areas(static_cast<size_t>(triCount), RC_NULL_AREA);
  rcMarkWalkableTriangles(&ctx, cfg.walkableSlopeAngle, verts, vertCount, tris, triCount, areas.data());
  for (size_t t = 0; t < areas.size(); ++t) {
    if (mesh.triAreas[t] == kAreaNull) areas[t] = RC_NULL_AREA;
  }
  if (!rcRasterizeTriangles(&ctx, verts, vertCount, tris, areas.data(), triCount, *solid, cfg.walkableClimb)) {
    return stepFailed("rcRasterizeTriangles");
  }
  if (config.filterLowHangingObstacles) rcFilterLowHangingWalkableObstacles(&ctx, cfg.walkableClimb, *solid);
  if (config.filterLedgeSpans) rcFilterLedgeSpans(&ctx, cfg.walkableHeight, cfg.walkableClimb, *solid);
  if (config.filterLowHeightSpans) rcFilterWalkableLowHeightSpans(&ctx, cfg.walkableHeight, *solid);

  RecastPtr<rcCompactHeightfield> chf(rcAllocCompactHeightfield());
  if (!chf || !rcBuildCompactHeightfield(&ctx, cfg.walkableHeight, cfg.walkableClimb, *solid, *chf)) {
    return stepFailed("rcBuildCompactHeightfield");
  }
  solid.reset();
  if (!rcErodeWalkableArea(&ctx, cfg.walkableRadius, *chf)) return stepFailed("rcErodeWalkableArea");
  if (!rcBuildDistanceField(&ctx, *chf)) return stepFailed("rcBuildDistanceField");
  if (!rcBuildRegions(&ctx, *chf, 0, cfg.minRegionArea, cfg.mergeRegionArea)) return stepFailed("rcBuildRegions");

  RecastPtr<rcContourSet> contours(rcAllocContourSet());
  if (!contours || !rcBuildContours(&ctx, *chf, cfg.maxSimplificationError, cfg.maxEdgeLen, *contours)) {
    return stepFailed("rcBuildContours");
  }
  RecastPtr<rcPolyMesh> pmesh(rcAllocPolyMesh());
  if (!pmesh || !rcBuildPolyMesh(&ctx, *contours, cfg.maxVertsPerPoly, *pmesh)) return stepFailed("rcBuildPolyMesh");
  RecastPtr<rcPolyMeshDetail> dmesh(rcAllocPolyMeshDetail());
  if (!dmesh ||
      !rcBuildPolyMeshDetail(&ctx, *pmesh, *chf, cfg.detailSampleDist, cfg.detailSampleMaxError, *dmesh)) {
    return stepFailed("rcBuildPolyMeshDetail");
  }
  chf.reset();
  contours.reset();
  if (pmesh->npolys > 0) {
    DetourBlob blob = createDetourData(cfg, config, *pmesh, *dmesh);
    if (!blob.data) return stepFailed("dtCreateNavMeshData");
    if (keep != nullptr) *keep = std::move(blob);
  }
  const double bakeMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  RecastSoloResult result;
  result.bakeMs = bakeMs;
  result.polygons = pmesh->npolys;
  result.walkableAreaM2 = projectedAreaM2(*pmesh);
  result.walkableRadiusCells = cfg.walkableRadius;
  result.walkableClimbCells = cfg.walkableClimb;
  result.maxEdgeLenCells = cfg.maxEdgeLen;
  result.timingsMs = ctx.stagesMs();
  return result;
}

}  // namespace

bool recastAvailable() { return true; }

std::string recastLibrary() { return std::string("librecast-dev ") + NAV_RECAST_VERSION; }

Result<RecastSoloResult> bakeRecastSolo(const bake::InputMesh& mesh, const BakeConfig& config) {
  return soloBake(mesh, config, nullptr);
}

void DetourNavMeshFree::operator()(dtNavMesh* mesh) const { dtFreeNavMesh(mesh); }

Result<DetourNavMeshPtr> bakeRecastNavMesh(const bake::InputMesh& mesh, const BakeConfig& config,
                                           RecastSoloResult* solo) {
  DetourBlob blob;
  Result<RecastSoloResult> baked = soloBake(mesh, config, &blob);
  if (!baked.ok()) return baked.error();
  if (!blob.data) return makeError(ErrorKind::InvalidInput, "recast: the solo bake made no walkable polygon");
  DetourNavMeshPtr navMesh(dtAllocNavMesh());
  if (!navMesh) return stepFailed("dtAllocNavMesh");
  // With DT_TILE_FREE_DATA the navmesh owns the data from here on, also when init fails.
  if (dtStatusFailed(navMesh->init(blob.data.release(), blob.sizeBytes, DT_TILE_FREE_DATA))) {
    return stepFailed("dtNavMesh::init");
  }
  if (solo != nullptr) *solo = baked.value();
  return navMesh;
}

#else  // built without librecast-dev

bool recastAvailable() { return false; }

std::string recastLibrary() { return ""; }

Result<RecastSoloResult> bakeRecastSolo(const bake::InputMesh&, const BakeConfig&) {
  return makeError(ErrorKind::InvalidInput,
                   "--recast: navbench was built without Recast/Detour (install librecast-dev and rebuild)");
}

void DetourNavMeshFree::operator()(dtNavMesh*) const {}

Result<DetourNavMeshPtr> bakeRecastNavMesh(const bake::InputMesh&, const BakeConfig&, RecastSoloResult*) {
  return makeError(ErrorKind::InvalidInput,
                   "navbench was built without Recast/Detour (install librecast-dev and rebuild)");
}

#endif

}  // namespace nav::cli
