/// @file test_tiles.cpp
/// Hand-made tiles for tests; see test_tiles.h.

#include "test_tiles.h"

#include <stdexcept>

namespace nav::test {

namespace {

// Neighbour code across edge `edge` of quad (i, j) in a cells x cells grid (edge order: -x, +z, +x, -z).
uint16_t quadNeighbour(int i, int j, int edge, int cells, const std::vector<int>& polyOfQuad) {
  const int di[4] = {-1, 0, 1, 0};
  const int dj[4] = {0, 1, 0, -1};
  const TileSide sides[4] = {TileSide::NegX, TileSide::PosZ, TileSide::PosX, TileSide::NegZ};
  int ni = i + di[edge];
  int nj = j + dj[edge];
  if (ni < 0 || nj < 0 || ni >= cells || nj >= cells) return edgeToPortal(sides[edge]);
  int other = polyOfQuad[static_cast<size_t>(nj * cells + ni)];
  return other < 0 ? kEdgeWall : edgeToPoly(static_cast<uint32_t>(other));
}

void addDetail(TileData& tile, size_t polyIndex, bool withCentre) {
  const Poly& poly = tile.polys[polyIndex];
  DetailSubMesh mesh;
  mesh.vertBase = static_cast<uint32_t>(tile.detailVerts.size());
  mesh.triBase = static_cast<uint32_t>(tile.detailTris.size());
  if (withCentre) {
    Vec3 centre;
    for (int k = 0; k < 4; ++k) {
      const Vec3& v = tile.verts[poly.verts[k]];
      centre = {centre.x + v.x / 4, centre.y + v.y / 4, centre.z + v.z / 4};
    }
    tile.detailVerts.push_back(centre);
    mesh.vertCount = 1;
    for (uint8_t k = 0; k < 4; ++k) tile.detailTris.push_back({{k, static_cast<uint8_t>((k + 1) % 4), 4}, 1});
    mesh.triCount = 4;
  } else {
    tile.detailTris.push_back({{0, 1, 2}, 3});
    tile.detailTris.push_back({{0, 2, 3}, 6});
    mesh.triCount = 2;
  }
  tile.detailMeshes.push_back(mesh);
}

void addBvTree(TileData& tile) {
  BvNode root;
  root.index = -static_cast<int32_t>(tile.polys.size() + 1);
  root.bounds = tile.bounds;
  tile.bvTree.push_back(root);
  for (size_t p = 0; p < tile.polys.size(); ++p) {
    BvNode leaf;
    leaf.index = static_cast<int32_t>(p);
    for (int k = 0; k < tile.polys[p].vertCount; ++k) leaf.bounds.expand(tile.verts[tile.polys[p].verts[k]]);
    tile.bvTree.push_back(leaf);
  }
}

}  // namespace

TileData makeGridTile(const GridTileSpec& spec) {
  TileData tile;
  tile.x = spec.x;
  tile.z = spec.z;
  tile.layer = spec.layer;
  const int n = spec.cells;
  const float cellM = spec.tileSizeM / static_cast<float>(n);
  const float originX = static_cast<float>(spec.x) * spec.tileSizeM;
  const float originZ = static_cast<float>(spec.z) * spec.tileSizeM;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      tile.verts.push_back({originX + static_cast<float>(i) * cellM, spec.floorY, originZ + static_cast<float>(j) * cellM});
    }
  }
  std::vector<int> polyOfQuad(static_cast<size_t>(n * n), -1);
  int polyCount = spec.dropLastPoly ? n * n - 1 : n * n;
  for (int q = 0; q < polyCount; ++q) polyOfQuad[static_cast<size_t>(q)] = q;
  auto vertIndex = [n](int i, int j) { return static_cast<uint16_t>(j * (n + 1) + i); };
  for (int q = 0; q < polyCount; ++q) {
    int i = q % n;
    int j = q / n;
    Poly poly;
    poly.vertCount = 4;
    poly.verts[0] = vertIndex(i, j);
    poly.verts[1] = vertIndex(i, j + 1);
    poly.verts[2] = vertIndex(i + 1, j + 1);
    poly.verts[3] = vertIndex(i + 1, j);
    for (int e = 0; e < 4; ++e) poly.neighbours[e] = quadNeighbour(i, j, e, n, polyOfQuad);
    if (spec.waterArea > 1 && q == (n * n) / 2) poly.area = spec.waterArea;
    poly.flags = static_cast<uint16_t>(kPolyFlagWalk | (q % 2 == 0 ? 0x10 : 0));
    tile.polys.push_back(poly);
  }
  for (const Vec3& v : tile.verts) tile.bounds.expand(v);
  for (size_t p = 0; p < tile.polys.size(); ++p) addDetail(tile, p, p % 3 == 0);
  addBvTree(tile);
  if (Status s = validateTile(tile); !s.ok()) throw std::logic_error("test tile invalid: " + s.error().message);
  return tile;
}

NavHeader makeTestHeader() {
  NavHeader header;
  header.config = paperPreset();
  header.worldBounds = {{0, -1, 0}, {12, 3, 12}};
  header.grid = {0.0f, 0.0f, 6.0f, 2, 2};
  header.areas = {{2, "water"}};
  return header;
}

std::vector<uint8_t> makeNavBytes(const NavHeader& header, const std::vector<TileData>& tiles) {
  std::vector<EncodedTile> encoded;
  for (size_t i = 0; i < tiles.size(); ++i) encoded.push_back(compressTile(tiles[i], 1000 + i, 9));
  Result<std::vector<uint8_t>> bytes = encodeNavFile(header, encoded);
  if (!bytes.ok()) throw std::logic_error("test file not encodable: " + bytes.error().message);
  return std::move(bytes).value();
}

std::vector<TileData> goldenTiles() {
  GridTileSpec a;
  GridTileSpec b;
  b.x = 1;
  b.waterArea = 2;
  GridTileSpec c;
  c.z = 1;
  c.cells = 2;
  c.floorY = 0.5f;
  GridTileSpec d;
  d.x = 1;
  d.z = 1;
  d.layer = 1;
  d.floorY = 2.5f;
  d.dropLastPoly = true;
  return {makeGridTile(a), makeGridTile(b), makeGridTile(c), makeGridTile(d)};
}

}  // namespace nav::test
