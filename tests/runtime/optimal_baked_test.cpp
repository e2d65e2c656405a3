/// @file optimal_baked_test.cpp
/// PathOptions::optimal against an exact visibility-graph shortest path on baked levels: a flat
/// floor with random rotated prisms (polygonal obstacles), baked in memory into several tiles.
/// The visibility graph: the start, the goal and every polygon vertex; an edge where the segment
/// stays on the union of the polygons (split at every polygon edge it meets, each part's
/// midpoint on some polygon); Dijkstra. Pairs the default search finds unconnected are left out
/// (polygons that touch at a corner, or across a tile border without a link, join the union).

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "core_fixtures.h"
#include "nav/bake/bake.h"

using namespace nav;
using namespace nav::runtime;

namespace {

struct Q {
  double x, z;
};

double crossQ(Q o, Q a, Q b) { return (a.x - o.x) * (b.z - o.z) - (a.z - o.z) * (b.x - o.x); }

/// The polygons of a baked level in XZ, with their boxes.
struct Region {
  struct Polygon {
    std::vector<Q> corners;
    double minX, maxX, minZ, maxZ;
  };
  std::vector<Polygon> polygons;
  std::vector<Q> vertices;  // every corner once

  /// p lies on some polygon (within 1e-6 m).
  bool contains(Q p) const {
    for (const Polygon& poly : polygons) {
      if (p.x < poly.minX - 1e-6 || p.x > poly.maxX + 1e-6 || p.z < poly.minZ - 1e-6 || p.z > poly.maxZ + 1e-6)
        continue;
      double sign = 0;
      bool inside = true;
      for (size_t i = 0; i < poly.corners.size() && inside; ++i) {
        const Q a = poly.corners[i], b = poly.corners[(i + 1) % poly.corners.size()];
        const double side = crossQ(a, b, p) / std::max(1e-12, std::hypot(b.x - a.x, b.z - a.z));  // signed distance
        if (std::fabs(side) <= 1e-6) continue;
        if (sign == 0) sign = side;
        inside = side * sign > 0;
      }
      if (inside) return true;
    }
    return false;
  }

  /// Segment p-q stays on the polygons.
  bool visible(Q p, Q q) const {
    std::vector<double> ts{0.0, 1.0};
    const double minX = std::min(p.x, q.x), maxX = std::max(p.x, q.x), minZ = std::min(p.z, q.z),
                 maxZ = std::max(p.z, q.z);
    for (const Polygon& poly : polygons) {
      if (poly.maxX < minX || poly.minX > maxX || poly.maxZ < minZ || poly.minZ > maxZ) continue;
      for (size_t i = 0; i < poly.corners.size(); ++i) {
        const Q a = poly.corners[i], b = poly.corners[(i + 1) % poly.corners.size()];
        const double denom = (q.x - p.x) * (b.z - a.z) - (q.z - p.z) * (b.x - a.x);
        if (std::fabs(denom) < 1e-12) continue;  // parallel: its ends split the segment via other edges
        const double t = ((a.x - p.x) * (b.z - a.z) - (a.z - p.z) * (b.x - a.x)) / denom;
        const double u = ((a.x - p.x) * (q.z - p.z) - (a.z - p.z) * (q.x - p.x)) / denom;
        if (t > 0 && t < 1 && u >= -1e-9 && u <= 1 + 1e-9) ts.push_back(t);
      }
    }
    std::sort(ts.begin(), ts.end());
    for (size_t k = 1; k < ts.size(); ++k) {
      if (ts[k] - ts[k - 1] < 1e-9) continue;
      const double t = (ts[k] + ts[k - 1]) / 2;
      if (!contains({p.x + (q.x - p.x) * t, p.z + (q.z - p.z) * t})) return false;
    }
    return true;
  }
};

/// Adds triangle a-b-c.
void addTriangle(bake::InputMesh& mesh, const Vec3& a, const Vec3& b, const Vec3& c) {
  for (const Vec3& v : {a, b, c}) {
    mesh.indices.push_back(static_cast<uint32_t>(mesh.verts.size()));
    mesh.verts.push_back(v);
    mesh.bounds.expand(v);
  }
  mesh.triAreas.push_back(kAreaGround);
}

/// A floor of sizeM x sizeM at y 0 and `count` random rotated boxes 3 m high standing on it.
bake::InputMesh prismLevel(std::mt19937& rng, float sizeM, int count) {
  bake::InputMesh mesh;
  // Seen from +Y with +X east and +Z south, (0,0) -> (0,s) -> (s,s) counter-clockwise faces up.
  addTriangle(mesh, {0, 0, 0}, {0, 0, sizeM}, {sizeM, 0, sizeM});
  addTriangle(mesh, {0, 0, 0}, {sizeM, 0, sizeM}, {sizeM, 0, 0});
  std::uniform_real_distribution<float> pos(3, sizeM - 3), half(0.5f, 2.5f), angle(0, 3.14159f);
  for (int k = 0; k < count; ++k) {
    const float cx = pos(rng), cz = pos(rng), hx = half(rng), hz = half(rng), turn = angle(rng);
    const float c = std::cos(turn), s = std::sin(turn);
    Vec3 low[4], high[4];
    const float ox[4] = {-hx, -hx, hx, hx}, oz[4] = {-hz, hz, hz, -hz};  // the floor's winding
    for (int i = 0; i < 4; ++i) {
      const float x = cx + ox[i] * c - oz[i] * s, z = cz + ox[i] * s + oz[i] * c;
      low[i] = {x, 0, z};
      high[i] = {x, 3, z};
    }
    addTriangle(mesh, high[0], high[1], high[2]);  // top, facing up
    addTriangle(mesh, high[0], high[2], high[3]);
    for (int i = 0; i < 4; ++i) {  // sides (both windings: always walls)
      const int j = (i + 1) % 4;
      addTriangle(mesh, low[i], high[i], high[j]);
      addTriangle(mesh, low[i], high[j], low[j]);
      addTriangle(mesh, low[i], high[j], high[i]);
      addTriangle(mesh, low[i], low[j], high[j]);
    }
  }
  return mesh;
}

/// The exact shortest path from s to g over `region` (INFINITY: none); `seen` caches the
/// vertex-to-vertex visibility.
double visibilityGraphLength(const Region& region, const std::vector<std::vector<uint8_t>>& seen, Q s, Q g) {
  const size_t n = region.vertices.size();
  std::vector<double> best(n + 2, INFINITY);
  std::vector<uint8_t> done(n + 2, 0);
  auto at = [&](size_t i) { return i < n ? region.vertices[i] : i == n ? s : g; };
  auto sees = [&](size_t i, size_t j) {
    if (i < n && j < n) return seen[i][j] != 0;
    return region.visible(at(i), at(j));
  };
  best[n] = 0;
  for (size_t round = 0; round < n + 2; ++round) {
    size_t u = n + 2;
    for (size_t i = 0; i < n + 2; ++i)
      if (!done[i] && best[i] < INFINITY && (u == n + 2 || best[i] < best[u])) u = i;
    if (u == n + 2) break;
    if (u == n + 1) return best[u];
    done[u] = 1;
    for (size_t v = 0; v < n + 2; ++v) {
      if (done[v]) continue;
      const double length = std::hypot(at(v).x - at(u).x, at(v).z - at(u).z);
      if (best[u] + length < best[v] && sees(u, v)) best[v] = best[u] + length;
    }
  }
  return best[n + 1];
}

}  // namespace

TEST_CASE("optimal: lengths equal the visibility graph's on baked levels with polygonal obstacles",
          "[runtime][optimal][baked]") {
  std::mt19937 rng(2017);
  int compared = 0;
  for (int levelIndex = 0; levelIndex < 6; ++levelIndex) {
    const bake::InputMesh input = prismLevel(rng, 24.0f, 9);
    BakeConfig config;
    config.tileSizeCells = 64;  // several tiles: cross-tile portals
    bake::BakeOptions options;
    options.threads = 2;
    Result<bake::BakeResult> baked = bake::bakeLevel(input, config, options);
    REQUIRE(baked.ok());
    Result<std::vector<uint8_t>> bytes = encodeNavFile(baked.value().header, baked.value().tiles);
    REQUIRE(bytes.ok());
    Result<NavFile> file = parseNavFile(std::move(bytes).value(), "prisms");
    REQUIRE(file.ok());
    Result<std::unique_ptr<NavMesh>> mesh = NavMesh::fromNavFile(file.value());
    REQUIRE(mesh.ok());
    Region region;
    for (size_t t = 0; t < file.value().tiles.size(); ++t) {
      Result<TileData> tile = file.value().loadTile(t);
      REQUIRE(tile.ok());
      for (const Poly& poly : tile.value().polys) {
        Region::Polygon polygon{{}, INFINITY, -INFINITY, INFINITY, -INFINITY};
        for (int v = 0; v < poly.vertCount; ++v) {
          const Vec3& p = tile.value().verts[poly.verts[v]];
          polygon.corners.push_back({p.x, p.z});
          polygon.minX = std::min(polygon.minX, double(p.x)), polygon.maxX = std::max(polygon.maxX, double(p.x));
          polygon.minZ = std::min(polygon.minZ, double(p.z)), polygon.maxZ = std::max(polygon.maxZ, double(p.z));
          region.vertices.push_back({p.x, p.z});
        }
        region.polygons.push_back(std::move(polygon));
      }
    }
    std::sort(region.vertices.begin(), region.vertices.end(),
              [](Q a, Q b) { return a.x < b.x || (a.x == b.x && a.z < b.z); });
    region.vertices.erase(std::unique(region.vertices.begin(), region.vertices.end(),
                                      [](Q a, Q b) { return std::hypot(a.x - b.x, a.z - b.z) < 1e-6; }),
                          region.vertices.end());
    const size_t n = region.vertices.size();
    std::vector<std::vector<uint8_t>> seen(n, std::vector<uint8_t>(n, 0));
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i + 1; j < n; ++j)
        seen[i][j] = seen[j][i] = region.visible(region.vertices[i], region.vertices[j]);

    NavQuery query(*mesh.value());
    uint64_t seed = 99 + levelIndex;
    for (int pair = 0; pair < 40; ++pair) {
      const RandomPoint a = query.findRandomPoint({}, seed), b = query.findRandomPoint({}, seed);
      REQUIRE(a.status == QueryStatus::Ok);
      REQUIRE(b.status == QueryStatus::Ok);
      PathOptions optimal;
      optimal.optimal = true;
      std::vector<PolyRef> corridor;
      const PathResult path = query.findPath(a.ref, b.ref, a.point, b.point, {}, corridor, optimal);
      const double exact = visibilityGraphLength(region, seen, {a.point.x, a.point.z}, {b.point.x, b.point.z});
      INFO("level " << levelIndex << " pair " << pair << " " << a.point.x << "," << a.point.z << " -> " << b.point.x
                    << "," << b.point.z << " exact " << exact);
      std::vector<PolyRef> normalCorridor;
      const PathResult normal = query.findPath(a.ref, b.ref, a.point, b.point, {}, normalCorridor);
      INFO("optimal status " << int(path.status) << " reason " << int(path.partialReason) << " default complete "
                             << normal.complete());
      CHECK(path.complete() == normal.complete());
      if (!normal.complete()) {  // the union of the polygons may join what the mesh's links do not
        CHECK(path.status == QueryStatus::Partial);
        continue;
      }
      REQUIRE(exact < INFINITY);
      std::vector<PathCorner> corners;
      REQUIRE(query.findStraightPath(a.point, b.point, corridor, corners).status == QueryStatus::Ok);
      double length = 0;
      for (size_t k = 1; k < corners.size(); ++k) {
        length += std::hypot(corners[k].pos.x - corners[k - 1].pos.x, corners[k].pos.z - corners[k - 1].pos.z);
      }
      CHECK(std::fabs(length - exact) <= 1e-4 * std::max(1.0, exact));
      ++compared;
    }
  }
  WARN("optimal = visibility graph on " << compared << " pairs of 6 baked levels");
  CHECK(compared > 150);
}
