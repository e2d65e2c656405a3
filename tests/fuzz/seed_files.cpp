/// @file seed_files.cpp
/// Hand-made tiles: a gently sloped grid of quads per tile, with detail triangles and a BV tree,
/// so that every section of the tile blob and every field of the container carries data.

#include "seed_files.h"

#include <algorithm>
#include <numeric>

#include "nav/format/bake_config.h"

namespace nav::seed {
namespace {

constexpr int32_t kSeedTileSizeCells = 32;
constexpr uint8_t kSeedWaterArea = 2;

/// Floor height of the hand-made level at (x, z): a gentle slope, continuous across tiles.
float floorHeightM(float x, float z) { return 0.02f * x + 0.01f * z; }

Vec3 floorPoint(float x, float z) { return {x, floorHeightM(x, z), z}; }

/// Neighbour code of quad edge `side` for quad (qx, qz) of tile (tileX, tileZ).
uint16_t quadEdgeCode(const SeedShape& shape, int32_t tileX, int32_t tileZ, int32_t qx, int32_t qz,
                      TileSide side) {
  const int32_t n = shape.quadsPerSide;
  int32_t nx = qx, nz = qz;
  bool hasTileNeighbour = false;
  switch (side) {
    case TileSide::NegX: nx = qx - 1; hasTileNeighbour = tileX > 0; break;
    case TileSide::PosZ: nz = qz + 1; hasTileNeighbour = tileZ + 1 < shape.tilesZ; break;
    case TileSide::PosX: nx = qx + 1; hasTileNeighbour = tileX + 1 < shape.tilesX; break;
    case TileSide::NegZ: nz = qz - 1; hasTileNeighbour = tileZ > 0; break;
  }
  if (nx >= 0 && nx < n && nz >= 0 && nz < n) return edgeToPoly(static_cast<uint32_t>(nz * n + nx));
  return hasTileNeighbour ? edgeToPortal(side) : kEdgeWall;
}

/// Adds the 4 fan triangles of a quad around one raised centre detail vertex.
void addQuadDetail(TileData& tile, const Poly& poly) {
  DetailSubMesh sub;
  sub.vertBase = static_cast<uint32_t>(tile.detailVerts.size());
  sub.triBase = static_cast<uint32_t>(tile.detailTris.size());
  sub.vertCount = 1;
  sub.triCount = 4;
  Vec3 centre{};
  for (int i = 0; i < 4; ++i) {
    const Vec3& v = tile.verts[poly.verts[i]];
    centre = {centre.x + v.x / 4, centre.y + v.y / 4, centre.z + v.z / 4};
  }
  centre.y += 0.05f;
  tile.detailVerts.push_back(centre);
  for (uint8_t i = 0; i < 4; ++i) {
    // v[0] -> v[1] is the polygon's edge i: on the boundary (flag bit 0).
    tile.detailTris.push_back(DetailTri{{i, static_cast<uint8_t>((i + 1) % 4), 4}, 1});
  }
  tile.detailMeshes.push_back(sub);
}

Aabb polyBounds(const TileData& tile, size_t polyIndex) {
  Aabb box;
  const Poly& poly = tile.polys[polyIndex];
  for (int i = 0; i < poly.vertCount; ++i) box.expand(tile.verts[poly.verts[i]]);
  return box;
}

/// Appends a median-split subtree over polys[first, last) in depth-first order.
void buildBvSubtree(TileData& tile, std::vector<int32_t>& polys, size_t first, size_t last) {
  Aabb box;
  for (size_t i = first; i < last; ++i) box.expand(polyBounds(tile, static_cast<size_t>(polys[i])));
  if (last - first == 1) {
    tile.bvTree.push_back(BvNode{box, polys[first]});
    return;
  }
  const size_t nodeIndex = tile.bvTree.size();
  tile.bvTree.push_back(BvNode{box, 0});
  const bool splitX = box.max.x - box.min.x >= box.max.z - box.min.z;
  auto centre = [&](int32_t p) {
    const Aabb b = polyBounds(tile, static_cast<size_t>(p));
    return splitX ? b.min.x + b.max.x : b.min.z + b.max.z;
  };
  std::sort(polys.begin() + static_cast<std::ptrdiff_t>(first), polys.begin() + static_cast<std::ptrdiff_t>(last),
            [&](int32_t a, int32_t b) { return centre(a) < centre(b) || (centre(a) == centre(b) && a < b); });
  const size_t middle = first + (last - first) / 2;
  buildBvSubtree(tile, polys, first, middle);
  buildBvSubtree(tile, polys, middle, last);
  tile.bvTree[nodeIndex].index = -static_cast<int32_t>(tile.bvTree.size() - nodeIndex);
}

}  // namespace

NavHeader makeSeedHeader(const SeedShape& shape) {
  NavHeader header;
  header.config = paperPreset();
  header.config.cellSizeM = shape.cellSizeM;
  header.config.tileSizeCells = kSeedTileSizeCells;
  header.grid.tileSizeM = static_cast<float>(kSeedTileSizeCells) * shape.cellSizeM;
  header.grid.tilesX = shape.tilesX;
  header.grid.tilesZ = shape.tilesZ;
  header.areas.push_back(AreaName{kSeedWaterArea, "water"});
  return header;
}

TileData makeSeedTile(const SeedShape& shape, int32_t tileX, int32_t tileZ) {
  const NavHeader header = makeSeedHeader(shape);
  const int32_t n = shape.quadsPerSide;
  const float quadM = header.grid.tileSizeM / static_cast<float>(n);
  const float x0 = header.grid.originX + static_cast<float>(tileX) * header.grid.tileSizeM;
  const float z0 = header.grid.originZ + static_cast<float>(tileZ) * header.grid.tileSizeM;
  TileData tile;
  tile.x = tileX;
  tile.z = tileZ;
  for (int32_t vz = 0; vz <= n; ++vz) {
    for (int32_t vx = 0; vx <= n; ++vx) {
      tile.verts.push_back(floorPoint(x0 + static_cast<float>(vx) * quadM, z0 + static_cast<float>(vz) * quadM));
    }
  }
  auto vertIndex = [n](int32_t vx, int32_t vz) { return static_cast<uint16_t>(vz * (n + 1) + vx); };
  for (int32_t qz = 0; qz < n; ++qz) {
    for (int32_t qx = 0; qx < n; ++qx) {
      Poly poly;
      poly.vertCount = 4;
      // Counter-clockwise seen from above (+Y): -x edge, +z edge, +x edge, -z edge.
      const uint16_t corners[4] = {vertIndex(qx, qz), vertIndex(qx, qz + 1), vertIndex(qx + 1, qz + 1),
                                   vertIndex(qx + 1, qz)};
      const TileSide sides[4] = {TileSide::NegX, TileSide::PosZ, TileSide::PosX, TileSide::NegZ};
      for (int i = 0; i < 4; ++i) {
        poly.verts[i] = corners[i];
        poly.neighbours[i] = quadEdgeCode(shape, tileX, tileZ, qx, qz, sides[i]);
      }
      if ((qz * n + qx) % 5 == 4) poly.area = kSeedWaterArea;
      tile.polys.push_back(poly);
      if (shape.withDetail) addQuadDetail(tile, poly);
    }
  }
  if (shape.withBvTree) {
    std::vector<int32_t> polys(tile.polys.size());
    std::iota(polys.begin(), polys.end(), 0);
    buildBvSubtree(tile, polys, 0, polys.size());
  }
  for (const Vec3& v : tile.verts) tile.bounds.expand(v);
  for (const Vec3& v : tile.detailVerts) tile.bounds.expand(v);
  return tile;
}

Result<std::vector<uint8_t>> makeSeedNavFile(const SeedShape& shape) {
  NavHeader header = makeSeedHeader(shape);
  std::vector<EncodedTile> tiles;
  for (int32_t z = 0; z < shape.tilesZ; ++z) {
    for (int32_t x = 0; x < shape.tilesX; ++x) {
      const TileData tile = makeSeedTile(shape, x, z);
      header.worldBounds.expand(tile.bounds);
      const uint64_t inputHash = 0x5eed0000ull + static_cast<uint64_t>(z * shape.tilesX + x);
      tiles.push_back(compressTile(tile, inputHash));
    }
  }
  return encodeNavFile(header, tiles);
}

std::vector<SeedFile> seedCorpus() {
  const SeedShape shapes[] = {
      {1, 1, 1, 0.25f, false, false},
      {2, 2, 4, 0.25f, true, true},
      {3, 1, 2, 0.5f, false, true},
      {1, 2, 8, 0.1f, true, false},
  };
  std::vector<SeedFile> corpus;
  for (const SeedShape& shape : shapes) {
    const std::string suffix = std::to_string(shape.tilesX) + "x" + std::to_string(shape.tilesZ) + "-quads" +
                               std::to_string(shape.quadsPerSide) + (shape.withDetail ? "-detail" : "") +
                               (shape.withBvTree ? "-bv" : "");
    Result<std::vector<uint8_t>> nav = makeSeedNavFile(shape);
    corpus.push_back({SeedKind::NavFile, "nav-" + suffix + ".nav", nav.ok() ? std::move(nav.value()) : std::vector<uint8_t>{}});
    corpus.push_back({SeedKind::TileBlob, "tile-" + suffix + ".tile", encodeTile(makeSeedTile(shape, 0, 0))});
  }
  return corpus;
}

}  // namespace nav::seed
