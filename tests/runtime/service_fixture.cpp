/// @file service_fixture.cpp
/// Grid levels for the service tests (see service_fixture.h).

#include "service_fixture.h"

#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include "nav/format/container.h"

namespace nav::test {

bool GridLevel::walkable(int x, int z) const {
  if (z < 0 || z >= static_cast<int>(rows.size()) || x < 0 || x >= static_cast<int>(rows[z].size())) return false;
  return rows[z][x] == '.';
}

float GridLevel::floorY(float x) const {
  const float widthM = static_cast<float>(rows.at(0).size()) * cellM;
  return slopeYPerX * x + humpM * std::sin(std::numbers::pi_v<float> * x / widthM);
}

namespace {

struct TileBuilder {
  const GridLevel& level;
  int tx, tz;
  TileData tile;
  std::map<std::pair<int, int>, uint16_t> vertexAt;  // grid corner -> vertex index

  uint16_t vertex(int cx, int cz) {
    auto [it, fresh] = vertexAt.try_emplace({cx, cz}, static_cast<uint16_t>(tile.verts.size()));
    if (fresh) {
      const float x = static_cast<float>(cx) * level.cellM, z = static_cast<float>(cz) * level.cellM;
      tile.verts.push_back({x, level.floorY(x), z});
      tile.bounds.expand(tile.verts.back());
    }
    return it->second;
  }
  bool inTile(int x, int z) const {
    return x >= tx * level.tileCells && x < (tx + 1) * level.tileCells && z >= tz * level.tileCells &&
           z < (tz + 1) * level.tileCells;
  }
};

}  // namespace

TileData buildGridTile(const GridLevel& level, int tx, int tz) {
  TileBuilder b{level, tx, tz, {}, {}};
  b.tile.x = tx;
  b.tile.z = tz;
  std::map<std::pair<int, int>, uint32_t> polyAt;
  for (int z = tz * level.tileCells; z < (tz + 1) * level.tileCells; ++z) {
    for (int x = tx * level.tileCells; x < (tx + 1) * level.tileCells; ++x) {
      if (level.walkable(x, z)) polyAt[{x, z}] = static_cast<uint32_t>(polyAt.size());
    }
  }
  b.tile.polys.resize(polyAt.size());
  // Counter-clockwise in (x, z): edge 0 faces -z, 1 faces +x, 2 faces +z, 3 faces -x.
  const int dx[4] = {0, 1, 0, -1}, dz[4] = {-1, 0, 1, 0};
  const TileSide sides[4] = {TileSide::NegZ, TileSide::PosX, TileSide::PosZ, TileSide::NegX};
  for (const auto& [cell, index] : polyAt) {
    const auto [x, z] = cell;
    Poly& poly = b.tile.polys[index];
    poly.vertCount = 4;
    poly.verts[0] = b.vertex(x, z);
    poly.verts[1] = b.vertex(x + 1, z);
    poly.verts[2] = b.vertex(x + 1, z + 1);
    poly.verts[3] = b.vertex(x, z + 1);
    for (int e = 0; e < 4; ++e) {
      const int nx = x + dx[e], nz = z + dz[e];
      if (!level.walkable(nx, nz)) {
        poly.neighbours[e] = kEdgeWall;
      } else if (b.inTile(nx, nz)) {
        poly.neighbours[e] = edgeToPoly(polyAt.at({nx, nz}));
      } else {
        poly.neighbours[e] = edgeToPortal(sides[e]);
      }
    }
  }
  return b.tile;
}

runtime::NavMeshParams gridParams(const GridLevel& level) {
  runtime::NavMeshParams params;
  params.grid.tileSizeM = level.cellM * static_cast<float>(level.tileCells);
  params.grid.tilesX = level.tilesX();
  params.grid.tilesZ = level.tilesZ();
  params.linkClimbM = 0.5f;
  return params;
}

std::unique_ptr<runtime::NavMesh> buildGridMesh(const GridLevel& level) {
  auto mesh = std::make_unique<runtime::NavMesh>(gridParams(level));
  for (int tz = 0; tz < level.tilesZ(); ++tz) {
    for (int tx = 0; tx < level.tilesX(); ++tx) {
      TileData tile = buildGridTile(level, tx, tz);
      if (tile.polys.empty()) continue;
      if (!mesh->addTile(std::move(tile)).ok()) return nullptr;
    }
  }
  return mesh;
}

bool writeGridNav(const GridLevel& level, const std::filesystem::path& path) {
  NavHeader header;
  header.grid = gridParams(level).grid;
  std::vector<EncodedTile> tiles;
  for (int tz = 0; tz < level.tilesZ(); ++tz) {
    for (int tx = 0; tx < level.tilesX(); ++tx) {
      const TileData tile = buildGridTile(level, tx, tz);
      if (tile.polys.empty()) continue;
      header.worldBounds.expand(tile.bounds);
      tiles.push_back(compressTile(tile, 0));
    }
  }
  Result<std::vector<uint8_t>> bytes = encodeNavFile(header, tiles);
  return bytes.ok() && writeFileAtomic(path, bytes.value()).ok();
}

Vec3 cellCenter(const GridLevel& level, int x, int z) {
  const float cx = (static_cast<float>(x) + 0.5f) * level.cellM, cz = (static_cast<float>(z) + 0.5f) * level.cellM;
  return {cx, level.floorY(cx), cz};
}

}  // namespace nav::test
