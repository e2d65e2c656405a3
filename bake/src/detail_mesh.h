#pragma once
/// @file detail_mesh.h
/// Internal to nav::bake: pipeline stage "detail". For each convex polygon, a finer triangle mesh
/// that follows the heightfield within detailMaxErrorCellHeights, so that the runtime's point
/// heights are accurate on slopes and uneven floors.
///
/// Threading: pure function of its inputs; call from any thread with its own output.

#include <cstdint>
#include <string>
#include <vector>

#include "compact_heightfield.h"
#include "nav/format/tile.h"
#include "poly_mesh.h"

namespace nav::bake {

/// The detail triangles of every polygon of a PolyMesh, laid out as TileData stores them.
struct DetailMesh {
  std::vector<DetailSubMesh> subMeshes;  ///< one per polygon, same order
  std::vector<Vec3> verts;               ///< extra detail vertices, world space, metres
  std::vector<DetailTri> tris;           ///< detail triangles, counter-clockwise seen from above
};

/// Parameters of the detail stage.
struct DetailParams {
  float sampleDistCells = 6.0f;         ///< spacing of height samples, cells (0 = polygon vertices only)
  float maxErrorCellHeights = 1.0f;     ///< largest allowed height error at a sample, cell heights
};

/// World position of a polygon-mesh vertex of `chf`'s tile.
Vec3 meshVertexToWorld(const CompactHeightfield& chf, const MeshVertex& v);

/// Builds the detail mesh of every polygon of `mesh`. Polygons whose detail triangulation failed
/// get a plain fan and a line in `warnings`.
DetailMesh buildDetailMesh(const PolyMesh& mesh, const CompactHeightfield& chf, const DetailParams& params,
                           std::vector<std::string>& warnings);

}  // namespace nav::bake
