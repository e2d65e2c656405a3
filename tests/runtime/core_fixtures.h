#pragma once
/// @file core_fixtures.h
/// Hand-made tiles for the runtime core tests: square-cell grids (optionally with holes, area
/// ids and heights), their BV trees, and a small helper to query a path end to end.

#include <cmath>
#include <functional>
#include <vector>

#include "nav/format/tile.h"
#include "nav/runtime/nav_mesh.h"
#include "nav/runtime/nav_query.h"

namespace nav::test {

/// A square-cell grid tile: cell (i, j) covers x in [x0 + i, x0 + i + 1] * cellM (same for z).
struct GridSpec {
  int32_t tileX = 0, tileZ = 0;   ///< tile grid coordinate
  int cells = 8;                  ///< cells per side
  float cellM = 1.0f;             ///< cell size, metres
  bool withBvTree = true;         ///< build a two-level BV tree (root, rows, leaves)
  std::function<bool(int, int)> walkable = [](int, int) { return true; };        ///< cell present
  std::function<uint8_t(int, int)> area = [](int, int) { return kAreaGround; };  ///< cell area id
  std::function<float(float, float)> height = [](float, float) { return 0.0f; };  ///< y(x, z)
};

/// The default GridSpec (a flat, fully walkable 8 x 8 tile) at tile grid coordinate (x, z).
inline GridSpec gridSpecAt(int32_t x, int32_t z = 0) {
  GridSpec spec;
  spec.tileX = x;
  spec.tileZ = z;
  return spec;
}

/// Builds the grid tile; boundary edges of the tile are portals, edges to missing cells walls.
inline TileData makeGridTile(const GridSpec& spec) {
  TileData tile;
  tile.x = spec.tileX;
  tile.z = spec.tileZ;
  const int n = spec.cells;
  const float tileSizeM = static_cast<float>(n) * spec.cellM;
  const float x0 = static_cast<float>(spec.tileX) * tileSizeM, z0 = static_cast<float>(spec.tileZ) * tileSizeM;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const float x = x0 + static_cast<float>(i) * spec.cellM, z = z0 + static_cast<float>(j) * spec.cellM;
      tile.verts.push_back({x, spec.height(x, z), z});
      tile.bounds.expand(tile.verts.back());
    }
  }
  std::vector<int> polyOfCell(static_cast<size_t>(n * n), -1);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      if (!spec.walkable(i, j)) continue;
      polyOfCell[j * n + i] = static_cast<int>(tile.polys.size());
      tile.polys.emplace_back();
    }
  }
  auto vertex = [&](int i, int j) { return static_cast<uint16_t>(j * (n + 1) + i); };
  auto neighbour = [&](int i, int j, TileSide side) -> uint16_t {
    if (i < 0 || j < 0 || i >= n || j >= n) return edgeToPortal(side);
    const int poly = polyOfCell[j * n + i];
    return poly < 0 ? kEdgeWall : edgeToPoly(static_cast<uint32_t>(poly));
  };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int index = polyOfCell[j * n + i];
      if (index < 0) continue;
      Poly& poly = tile.polys[index];
      poly.vertCount = 4;  // counter-clockwise in (x, z): (i,j) (i+1,j) (i+1,j+1) (i,j+1)
      poly.verts[0] = vertex(i, j);
      poly.verts[1] = vertex(i + 1, j);
      poly.verts[2] = vertex(i + 1, j + 1);
      poly.verts[3] = vertex(i, j + 1);
      poly.neighbours[0] = neighbour(i, j - 1, TileSide::NegZ);
      poly.neighbours[1] = neighbour(i + 1, j, TileSide::PosX);
      poly.neighbours[2] = neighbour(i, j + 1, TileSide::PosZ);
      poly.neighbours[3] = neighbour(i - 1, j, TileSide::NegX);
      poly.area = spec.area(i, j);
    }
  }
  if (!spec.withBvTree || tile.polys.empty()) return tile;
  auto polyBox = [&](const Poly& poly) {
    Aabb box;
    for (int v = 0; v < poly.vertCount; ++v) box.expand(tile.verts[poly.verts[v]]);
    return box;
  };
  tile.bvTree.push_back({tile.bounds, 0});
  for (int j = 0; j < n; ++j) {
    const size_t rowNode = tile.bvTree.size();
    tile.bvTree.push_back({Aabb{}, 0});
    for (int i = 0; i < n; ++i) {
      const int index = polyOfCell[j * n + i];
      if (index < 0) continue;
      tile.bvTree.push_back({polyBox(tile.polys[index]), index});
      tile.bvTree[rowNode].bounds.expand(tile.bvTree.back().bounds);
    }
    const auto rowSize = static_cast<int32_t>(tile.bvTree.size() - rowNode);
    if (rowSize == 1) {
      tile.bvTree.pop_back();  // empty row
    } else {
      tile.bvTree[rowNode].index = -rowSize;
    }
  }
  tile.bvTree[0].index = -static_cast<int32_t>(tile.bvTree.size());
  return tile;
}

/// Mesh params for grid tiles of `spec`'s size.
inline runtime::NavMeshParams gridParams(const GridSpec& spec) {
  runtime::NavMeshParams params;
  params.grid.tileSizeM = static_cast<float>(spec.cells) * spec.cellM;
  params.grid.tilesX = 4;
  params.grid.tilesZ = 4;
  return params;
}

/// Sum of 3D segment lengths of a straight path.
inline float pathLength(const std::vector<runtime::PathCorner>& corners) {
  float length = 0;
  for (size_t i = 1; i < corners.size(); ++i) {
    const Vec3 a = corners[i - 1].pos, b = corners[i].pos;
    length += std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
  }
  return length;
}

/// Nearest polygons + A* + straight path, as a game would run them.
struct PathQueryResult {
  runtime::QueryStatus nearestStart = runtime::QueryStatus::NotFound, nearestEnd = runtime::QueryStatus::NotFound;
  runtime::PathResult path;                ///< A* result
  std::vector<runtime::PolyRef> corridor;  ///< polygons
  std::vector<runtime::PathCorner> corners;  ///< straight path
  runtime::StraightPathResult straight;    ///< funnel result
  float lengthM = 0;                       ///< straight path length
};

/// Runs nearest + path + straight path from a to b.
inline PathQueryResult queryPath(runtime::NavQuery& query, const Vec3& a, const Vec3& b,
                                 const runtime::QueryFilter& filter = {}) {
  PathQueryResult out;
  const runtime::NearestPoly start = query.findNearestPoly(a, filter);
  const runtime::NearestPoly end = query.findNearestPoly(b, filter);
  out.nearestStart = start.status;
  out.nearestEnd = end.status;
  if (start.status != runtime::QueryStatus::Ok || end.status != runtime::QueryStatus::Ok) return out;
  out.path = query.findPath(start.ref, end.ref, start.point, end.point, filter, out.corridor);
  if (!runtime::hasResult(out.path.status)) return out;
  out.straight = query.findStraightPath(start.point, end.point, out.corridor, out.corners);
  out.lengthM = pathLength(out.corners);
  return out;
}

/// A 10 x 10 grid of 1 m cells split by a wall column at x 5..6 whose only opening is the door
/// cell (5, 4), of area `doorArea`; with `farGap`, the cell (5, 9) is open ground too (a way
/// round, about 5 m longer from (0.5, 4.5) to (9.5, 4.5)).
inline GridSpec doorGridSpec(uint8_t doorArea, bool farGap) {
  GridSpec spec;
  spec.cells = 10;
  spec.walkable = [farGap](int i, int j) { return i != 5 || j == 4 || (farGap && j == 9); };
  spec.area = [doorArea](int i, int j) { return i == 5 && j == 4 ? doorArea : kAreaGround; };
  return spec;
}

}  // namespace nav::test
