#pragma once
/// @file recast_solo.h
/// Recast/Detour's solo navmesh bake (one untiled mesh, RecastDemo's Sample_SoloMesh steps) on
/// the triangles navbake imported, for `navbench bake --recast`: a side-by-side comparison on
/// this machine instead of the reference's figures from another one. Uses Debian's
/// librecast-dev when the build found it (NAV_HAVE_RECAST); without it, recastAvailable() is
/// false and bakeRecastSolo() reports that.
///
/// Threading: bakeRecastSolo() is a pure function of its arguments (Recast's solo bake runs
/// on the calling thread); calls from several threads are safe.

#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "nav/bake/input_mesh.h"
#include "nav/format/bake_config.h"
#include "nav/format/result.h"

class dtNavMesh;  // Detour's navmesh (DetourNavMesh.h); declared here so the header needs no Recast

namespace nav::cli {

/// What one Recast solo bake produced and how long it took.
struct RecastSoloResult {
  double bakeMs = 0;             ///< wall time from rcCreateHeightfield to dtCreateNavMeshData's blob, ms
  int64_t polygons = 0;          ///< polygons of the rcPolyMesh
  double walkableAreaM2 = 0;     ///< the polygons' area projected on XZ, m2
  int32_t walkableRadiusCells = 0;  ///< rcConfig.walkableRadius as derived from the config, cells
  int32_t walkableClimbCells = 0;   ///< rcConfig.walkableClimb, cell heights
  int32_t maxEdgeLenCells = 0;      ///< rcConfig.maxEdgeLen, cells
  /// Recast's own step timers under navbake's stage names (voxelize = rcRasterizeTriangles,
  /// filter = the three span filters, compact, erode, distance, regions, contours, polygons,
  /// detail), ms.
  std::map<std::string, double> timingsMs;
};

/// True when navbench was built with Recast/Detour (Debian's librecast-dev).
bool recastAvailable();

/// The library's name and version, for the JSON report ("" when not available).
std::string recastLibrary();

/// Bakes `mesh` with Recast/Detour as RecastDemo's solo mesh sample does, with `config` mapped
/// to rcConfig the way RecastDemo maps its settings (tile size and navbake-only fields unused).
/// Triangles with area kAreaNull are solid but not walkable, the others are marked walkable by
/// slope as rcMarkWalkableTriangles does. Errors: not built with Recast, or a Recast step failed.
Result<RecastSoloResult> bakeRecastSolo(const bake::InputMesh& mesh, const BakeConfig& config);

/// Frees a dtNavMesh with Detour's own dtFreeNavMesh.
struct DetourNavMeshFree {
  /// Frees `mesh` (null is fine).
  void operator()(dtNavMesh* mesh) const;
};
/// An owned Detour navmesh.
using DetourNavMeshPtr = std::unique_ptr<dtNavMesh, DetourNavMeshFree>;

/// Recast's solo bake with its result kept: the same steps and config mapping as bakeRecastSolo,
/// then the navmesh data loaded into a one-tile dtNavMesh (polygon flags 1 on walkable polygons,
/// as the bake writes them). `solo`, when given, gets the bake's figures (its bakeMs excludes
/// the navmesh's creation). Errors: not built with Recast, a Recast step failed, no polygon, or
/// dtNavMesh::init failed.
Result<DetourNavMeshPtr> bakeRecastNavMesh(const bake::InputMesh& mesh, const BakeConfig& config,
                                           RecastSoloResult* solo = nullptr);

}  // namespace nav::cli
