/// @file tile_cut_assemble.cpp
/// The last stage of a cut: compact the vertex table to the used vertices, write the polygons
/// with their codes, the detail meshes, the bounds and the BV tree (nav/format/bv_tree.h), and
/// check the result against the format's validation.

#include "tile_cut_assemble.h"

#include <string>

#include "cut_detail.h"
#include "nav/format/bv_tree.h"

namespace nav::dynamic::detail {

namespace {

/// Per vertex of the table, its index in the output (kUnused when no polygon uses it).
constexpr uint32_t kUnused = 0xffffffffu;

std::vector<uint32_t> compactVertices(const CutMesh& mesh, std::vector<Vec3>& out) {
  std::vector<uint32_t> remap(mesh.verts.size(), kUnused);
  for (const CutPoly& poly : mesh.polys) {
    for (uint32_t v : poly.verts) remap[v] = 0;
  }
  for (size_t v = 0; v < mesh.verts.size(); ++v) {
    if (remap[v] == kUnused) continue;
    remap[v] = static_cast<uint32_t>(out.size());
    out.push_back(mesh.verts[v]);
  }
  return remap;
}

Poly cookPoly(const CutPoly& cut, const std::vector<uint16_t>& codes, const std::vector<uint32_t>& remap,
              const Poly& source) {
  Poly poly;
  poly.vertCount = static_cast<uint8_t>(cut.verts.size());
  for (size_t i = 0; i < cut.verts.size(); ++i) {
    poly.verts[i] = static_cast<uint16_t>(remap[cut.verts[i]]);
    poly.neighbours[i] = codes[i];
  }
  poly.area = source.area;
  poly.flags = source.flags;
  return poly;
}

}  // namespace

Result<TileData> assembleCutTile(const CutMesh& mesh, const std::vector<std::vector<uint16_t>>& codes,
                                 const TileData& original) {
  if (mesh.polys.size() > kMaxTilePolys) {
    return makeError(ErrorKind::Limit, "cutTile: the cut tile would hold " + std::to_string(mesh.polys.size()) +
                                           " polygons (at most " + std::to_string(kMaxTilePolys) + ")");
  }
  TileData tile;
  tile.x = original.x;
  tile.z = original.z;
  tile.layer = original.layer;
  tile.bounds = original.bounds;
  const std::vector<uint32_t> remap = compactVertices(mesh, tile.verts);
  if (tile.verts.size() > kMaxTileVerts) {
    return makeError(ErrorKind::Limit, "cutTile: the cut tile would hold " + std::to_string(tile.verts.size()) +
                                           " vertices (at most " + std::to_string(kMaxTileVerts) + ")");
  }
  tile.polys.reserve(mesh.polys.size());
  for (size_t p = 0; p < mesh.polys.size(); ++p) {
    tile.polys.push_back(cookPoly(mesh.polys[p], codes[p], remap, original.polys[mesh.polys[p].source]));
  }
  buildDetailMeshes(mesh, original, tile);
  growBoundsAndBuildBvTree(tile);
  if (Status s = validateTile(tile); !s.ok()) {
    return makeError(ErrorKind::Internal, "cutTile: the cut tile fails validation: " + s.error().message);
  }
  return tile;
}

}  // namespace nav::dynamic::detail
