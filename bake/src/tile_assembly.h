#pragma once
/// @file tile_assembly.h
/// Internal to nav::bake: pipeline stage "assemble". Turns a tile's polygon mesh and detail mesh
/// into a TileData: world-space vertices, polygons with area and flags, detail triangles, the
/// tile bounds and a BV tree over the polygons.
///
/// Threading: pure functions; call from any thread with its own output.

#include <cstdint>
#include <vector>

#include "compact_heightfield.h"
#include "detail_mesh.h"
#include "nav/format/tile.h"
#include "poly_mesh.h"

namespace nav::bake {

/// Builds the cooked tile (tileX, tileZ, layer 0) of `mesh` and `detail` baked on `chf`.
TileData assembleTile(int32_t tileX, int32_t tileZ, const PolyMesh& mesh, const DetailMesh& detail,
                      const CompactHeightfield& chf);

}  // namespace nav::bake
