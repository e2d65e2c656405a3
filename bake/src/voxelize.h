#pragma once
/// @file voxelize.h
/// Internal to nav::bake: the Embree voxelizer of one tile (vertical rays per cell collecting
/// every hit, plus conservative rasterization of non-walkable triangles).
///
/// Threading: voxelizeTile() only reads the committed Embree scene and the mesh; any number of
/// threads may call it at once, each with its own output heightfield. Each calling thread keeps
/// its scratch buffers (thread_local) for reuse by its next tile; they are freed at thread exit.

#include <embree3/rtcore.h>

#include <span>

#include "raster_stages.h"

namespace nav::bake {

/// What the voxelizer reads; all of it is shared and read-only.
struct VoxelizeInput {
  RTCScene scene = nullptr;                    ///< committed scene over the ray triangles
  std::span<const uint32_t> rayTriangles;      ///< Embree primID -> input triangle (every ray-reachable one)
  const InputMesh* mesh = nullptr;             ///< the input triangles
  std::span<const TriangleInfo> triangles;     ///< per-triangle facts
  std::span<const XZBox> triangleBoxes;        ///< per-triangle XZ boxes
  std::span<const uint32_t> tileTriangles;     ///< triangles overlapping the tile and its border
  float rayOriginY = 0;                        ///< world height the rays start from (above everything)
  int32_t mergeClimbCells = 0;                 ///< span merge threshold for areas (agent climb)
  /// Visit every cell, cast rays in every one and leave SolidHeightfield::occupied unset,
  /// instead of casting them only where a ray triangle's box holds a sample point and visiting
  /// only the box of the cells that rays or wall pieces reach (tests compare the two; the output
  /// is the same).
  bool visitWholeField = false;
};

/// Fills `field` (dimensions, origin and cell sizes already set) with merged solid spans.
void voxelizeTile(const VoxelizeInput& input, SolidHeightfield& field);

}  // namespace nav::bake
