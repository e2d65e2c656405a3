/// @file mesh_support.cpp
/// Helpers of the mesh-half tests: heightfields from functions, generated meshes, tile probes.

#include "mesh_support.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace nav::test {
namespace {

using bake::CompactHeightfield;

uint16_t borderRegionOf(const CompactHeightfield& chf, int32_t cx, int32_t cz) {
  const int32_t b = chf.borderCells;
  if (cx < b) return bake::kBorderRegionBit | 1;
  if (cx >= chf.width - b) return bake::kBorderRegionBit | 2;
  if (cz < b) return bake::kBorderRegionBit | 3;
  if (cz >= chf.depth - b) return bake::kBorderRegionBit | 4;
  return 0;
}

/// Interior regions from spec.region (one span per cell, global cell = local - border + tile origin).
void assignGivenRegions(CompactHeightfield& chf, const FieldSpec& spec) {
  chf.regions.assign(chf.spans.size(), bake::kNoRegion);
  const int32_t gx0 = spec.tileX * spec.tileSizeCells - spec.borderCells;
  const int32_t gz0 = spec.tileZ * spec.tileSizeCells - spec.borderCells;
  for (int32_t cz = 0; cz < chf.depth; ++cz) {
    for (int32_t cx = 0; cx < chf.width; ++cx) {
      const bake::CompactCell& cell = chf.cells[chf.cellIndex(cx, cz)];
      if (cell.spanCount == 0) continue;
      const uint16_t border = borderRegionOf(chf, cx, cz);
      chf.regions[cell.firstSpan] = border != 0 ? border : spec.region(gx0 + cx, gz0 + cz);
      chf.regionCount = std::max<uint16_t>(chf.regionCount, chf.regions[cell.firstSpan] & 0x7fff);
    }
  }
}

/// Interior regions: 4-connected flood fill over linked spans, ids in scan order.
void assignRegions(CompactHeightfield& chf) {
  chf.regions.assign(chf.spans.size(), bake::kNoRegion);
  uint16_t next = 1;
  for (int32_t cz = 0; cz < chf.depth; ++cz) {
    for (int32_t cx = 0; cx < chf.width; ++cx) {
      const bake::CompactCell& cell = chf.cells[chf.cellIndex(cx, cz)];
      if (cell.spanCount == 0) continue;
      const uint16_t border = borderRegionOf(chf, cx, cz);
      if (border != 0) { chf.regions[cell.firstSpan] = border; continue; }
      if (chf.regions[cell.firstSpan] != bake::kNoRegion) continue;
      std::vector<std::pair<int32_t, int32_t>> stack = {{cx, cz}};
      chf.regions[cell.firstSpan] = next;
      while (!stack.empty()) {
        const auto [x, z] = stack.back();
        stack.pop_back();
        const uint32_t s = chf.cells[chf.cellIndex(x, z)].firstSpan;
        for (int dir = 0; dir < 4; ++dir) {
          const int64_t n = chf.neighbourSpan(x, z, s, dir);
          const int32_t nx = x + bake::kDirOffsetX[dir], nz = z + bake::kDirOffsetZ[dir];
          if (n < 0 || borderRegionOf(chf, nx, nz) != 0 || chf.regions[n] != bake::kNoRegion) continue;
          if (chf.areas[n] != chf.areas[s]) continue;
          chf.regions[n] = next;
          stack.push_back({nx, nz});
        }
      }
      ++next;
    }
  }
  chf.regionCount = uint16_t(next - 1);
}

}  // namespace

BakeConfig configFor(const FieldSpec& spec) {
  BakeConfig config;
  config.cellSizeM = spec.cellSizeM;
  config.cellHeightM = spec.cellHeightM;
  config.tileSizeCells = spec.tileSizeCells;
  return config;
}

bake::TileCellRect rectOf(const FieldSpec& spec) {
  bake::TileCellRect rect;
  rect.tileX = spec.tileX;
  rect.tileZ = spec.tileZ;
  rect.minCellX = spec.tileX * spec.tileSizeCells;
  rect.minCellZ = spec.tileZ * spec.tileSizeCells;
  rect.widthCells = rect.depthCells = spec.tileSizeCells;
  rect.borderCells = spec.borderCells;
  return rect;
}

CompactHeightfield makeHeightfield(const FieldSpec& spec) {
  CompactHeightfield chf;
  chf.width = chf.depth = spec.tileSizeCells + 2 * spec.borderCells;
  chf.borderCells = spec.borderCells;
  chf.cellSizeM = spec.cellSizeM;
  chf.cellHeightM = spec.cellHeightM;
  const int32_t gx0 = spec.tileX * spec.tileSizeCells - spec.borderCells;
  const int32_t gz0 = spec.tileZ * spec.tileSizeCells - spec.borderCells;
  chf.origin = {float(gx0) * spec.cellSizeM, 0.0f, float(gz0) * spec.cellSizeM};
  chf.walkableHeightCells = 20;
  chf.walkableClimbCells = spec.climbCells;
  chf.cells.resize(size_t(chf.width) * chf.depth);
  for (int32_t cz = 0; cz < chf.depth; ++cz) {
    for (int32_t cx = 0; cx < chf.width; ++cx) {
      bake::CompactCell& cell = chf.cells[chf.cellIndex(cx, cz)];
      cell.firstSpan = uint32_t(chf.spans.size());
      if (!spec.walkable(gx0 + cx, gz0 + cz)) continue;
      const double x = (gx0 + cx + 0.5) * spec.cellSizeM, z = (gz0 + cz + 0.5) * spec.cellSizeM;
      bake::CompactSpan span;
      span.floorY = int32_t(std::lround(spec.heightM(x, z) / spec.cellHeightM));
      span.clearance = 1000;
      chf.spans.push_back(span);
      chf.areas.push_back(spec.area ? spec.area(gx0 + cx, gz0 + cz) : kAreaGround);
      cell.spanCount = 1;
    }
  }
  for (int32_t cz = 0; cz < chf.depth; ++cz) {
    for (int32_t cx = 0; cx < chf.width; ++cx) {
      const bake::CompactCell& cell = chf.cells[chf.cellIndex(cx, cz)];
      if (cell.spanCount == 0) continue;
      bake::CompactSpan& span = chf.spans[cell.firstSpan];
      for (int dir = 0; dir < 4; ++dir) {
        const int32_t nx = cx + bake::kDirOffsetX[dir], nz = cz + bake::kDirOffsetZ[dir];
        if (nx < 0 || nz < 0 || nx >= chf.width || nz >= chf.depth) continue;
        const bake::CompactCell& other = chf.cells[chf.cellIndex(nx, nz)];
        if (other.spanCount == 0) continue;
        if (std::abs(chf.spans[other.firstSpan].floorY - span.floorY) <= spec.climbCells) span.neighbourLayer[dir] = 0;
      }
    }
  }
  chf.distances.assign(chf.spans.size(), 0);
  if (spec.region) assignGivenRegions(chf, spec);
  else assignRegions(chf);
  return chf;
}

bake::InputMesh makeFloorMesh(float sizeM, int32_t quads) {
  bake::InputMesh mesh;
  auto triangle = [&](Vec3 a, Vec3 b, Vec3 c) {
    for (const Vec3& p : {a, b, c}) {
      mesh.indices.push_back(uint32_t(mesh.verts.size()));
      mesh.verts.push_back(p);
      mesh.bounds.expand(p);
    }
    mesh.triAreas.push_back(kAreaGround);
  };
  const float step = sizeM / float(quads);
  for (int32_t qz = 0; qz < quads; ++qz) {
    for (int32_t qx = 0; qx < quads; ++qx) {
      const float x0 = float(qx) * step, z0 = float(qz) * step, x1 = x0 + step, z1 = z0 + step;
      // Counter-clockwise seen from above: normal +Y.
      triangle({x0, 0, z0}, {x0, 0, z1}, {x1, 0, z1});
      triangle({x0, 0, z0}, {x1, 0, z1}, {x1, 0, z0});
    }
  }
  // A thin pillar face at the far corner so bounds.max.y is not the floor itself.
  const float p = sizeM - 0.05f;
  triangle({p, 0, p}, {sizeM, 3, p}, {sizeM, 0, p});
  return mesh;
}

double polygonAreaCcw(const TileData& tile, const Poly& p) {
  double twice = 0;
  for (int i = 0; i < p.vertCount; ++i) {
    const Vec3& a = tile.verts[p.verts[i]];
    const Vec3& b = tile.verts[p.verts[(i + 1) % p.vertCount]];
    twice += double(b.x) * a.z - double(a.x) * b.z;  // negated shoelace: CCW seen from above is positive
  }
  return twice * 0.5;
}

bool polygonContains(const TileData& tile, const Poly& p, double x, double z) {
  for (int i = 0; i < p.vertCount; ++i) {
    const Vec3& a = tile.verts[p.verts[i]];
    const Vec3& b = tile.verts[p.verts[(i + 1) % p.vertCount]];
    const double cross = (x - a.x) * (double(b.z) - a.z) - (double(b.x) - a.x) * (z - a.z);
    if (cross < 0) return false;
  }
  return true;
}

std::optional<double> detailHeight(const TileData& tile, size_t polyIndex, double x, double z) {
  const Poly& poly = tile.polys[polyIndex];
  const DetailSubMesh& sub = tile.detailMeshes[polyIndex];
  auto vertex = [&](uint8_t i) -> const Vec3& {
    return i < poly.vertCount ? tile.verts[poly.verts[i]] : tile.detailVerts[sub.vertBase + i - poly.vertCount];
  };
  for (uint32_t t = sub.triBase; t < sub.triBase + sub.triCount; ++t) {
    const DetailTri& tri = tile.detailTris[t];
    const Vec3& a = vertex(tri.v[0]);
    const Vec3& b = vertex(tri.v[1]);
    const Vec3& c = vertex(tri.v[2]);
    auto edge = [](const Vec3& p, const Vec3& q, double px, double pz) {
      return (px - p.x) * (double(q.z) - p.z) - (double(q.x) - p.x) * (pz - p.z);
    };
    const double area = edge(a, b, c.x, c.z);
    if (area <= 0) continue;
    const double wc = edge(a, b, x, z) / area, wa = edge(b, c, x, z) / area, wb = edge(c, a, x, z) / area;
    if (wa < -1e-6 || wb < -1e-6 || wc < -1e-6) continue;
    return wa * a.y + wb * b.y + wc * c.y;
  }
  return std::nullopt;
}

}  // namespace nav::test
