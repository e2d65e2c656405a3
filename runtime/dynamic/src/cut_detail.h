#pragma once
/// @file cut_detail.h
/// Internal to nav::dynamic: surface heights of the input polygons, and the detail meshes of the
/// cut polygons.
///
/// Threading: pure functions.

#include <cstdint>

#include "cut_mesh.h"
#include "nav/format/tile.h"

namespace nav::dynamic::detail {

/// Height of input polygon `poly`'s surface at (x, z): its detail triangles, else its own fan.
/// False when (x, z) lies outside every triangle (y unchanged).
bool sourceSurfaceHeight(const TileData& tile, uint32_t poly, double x, double z, double& y);

/// Appends the detail mesh of every polygon of `mesh` to `out` (nothing when `original` has no
/// detail meshes): Copy and Remap polygons reuse their source's triangles and detail vertices;
/// Fan polygons get a fan from a strict corner, split at each of the source's detail vertices
/// lying inside them (at most kMaxPieceDetailVerts), so their heights stay on the surface there.
void buildDetailMeshes(const CutMesh& mesh, const TileData& original, TileData& out);

}  // namespace nav::dynamic::detail
