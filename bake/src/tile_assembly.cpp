/// @file tile_assembly.cpp
/// Pipeline stage "assemble": the cooked TileData, with its BV tree (nav/format/bv_tree.h).

#include "tile_assembly.h"

#include "nav/format/bv_tree.h"

namespace nav::bake {
namespace {

Poly cookPoly(const MeshPoly& in) {
  Poly out;
  for (int i = 0; i < in.vertCount; ++i) {
    out.verts[i] = in.verts[size_t(i)];
    out.neighbours[i] = in.neighbours[size_t(i)];
  }
  out.vertCount = in.vertCount;
  out.area = in.area;
  out.flags = kPolyFlagWalk;
  return out;
}

}  // namespace

TileData assembleTile(int32_t tileX, int32_t tileZ, const PolyMesh& mesh, const DetailMesh& detail,
                      const CompactHeightfield& chf) {
  TileData tile;
  tile.x = tileX;
  tile.z = tileZ;
  tile.layer = 0;
  tile.verts.reserve(mesh.verts.size());
  for (const MeshVertex& v : mesh.verts) tile.verts.push_back(meshVertexToWorld(chf, v));
  tile.polys.reserve(mesh.polys.size());
  for (const MeshPoly& p : mesh.polys) tile.polys.push_back(cookPoly(p));
  tile.detailMeshes = detail.subMeshes;
  tile.detailVerts = detail.verts;
  tile.detailTris = detail.tris;
  growBoundsAndBuildBvTree(tile);
  return tile;
}

}  // namespace nav::bake
