/// @file detail_ranges_test.cpp
/// geo::surfaceHeight with a tile's detail lookup (MeshTile::detailLookup: every detail
/// triangle's range, and a grid for each large sub-mesh) reads only the triangles that may hold
/// the point. It must give exactly the answer of the plain lookup, found or not and bit for bit,
/// also for points on triangle edges and vertices, just outside them, and on slivers.

#include <catch2/catch.hpp>

#include <bit>
#include <cstdint>
#include <random>
#include <vector>

#include "core_fixtures.h"
#include "poly_geometry.h"

using nav::DetailTri;
using nav::TileData;
using nav::Vec3;

namespace {

/// One square polygon of `sizeM` whose detail mesh is a jittered n x n grid of vertices (heights
/// random), split into triangles along alternating diagonals, some of them slivers.
TileData jitteredDetailTile(std::mt19937& rng, int n, float sizeM) {
  nav::test::GridSpec spec;
  spec.cells = 1;
  spec.cellM = sizeM;
  spec.withBvTree = false;
  TileData tile = nav::test::makeGridTile(spec);
  std::uniform_real_distribution<float> jitter(-0.45f, 0.45f), height(-1.0f, 1.0f);
  const float step = sizeM / static_cast<float>(n);
  std::vector<uint8_t> indexOf((n + 1) * (n + 1));
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      uint8_t& index = indexOf[j * (n + 1) + i];
      const bool corner = (i == 0 || i == n) && (j == 0 || j == n);
      if (corner) {
        index = static_cast<uint8_t>(i == 0 ? (j == 0 ? 0 : 3) : (j == 0 ? 1 : 2));  // the polygon's corners
        continue;
      }
      const bool edgeX = i == 0 || i == n, edgeZ = j == 0 || j == n;
      const float x = static_cast<float>(i) * step + (edgeX ? 0 : jitter(rng) * step);
      const float z = static_cast<float>(j) * step + (edgeZ ? 0 : jitter(rng) * step);
      index = static_cast<uint8_t>(4 + tile.detailVerts.size());
      tile.detailVerts.push_back({x, height(rng), z});
    }
  }
  auto at = [&](int i, int j) { return indexOf[j * (n + 1) + i]; };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      if ((i + j) % 2 == 0) {
        tile.detailTris.push_back(DetailTri{{at(i, j), at(i + 1, j), at(i + 1, j + 1)}, 0});
        tile.detailTris.push_back(DetailTri{{at(i, j), at(i + 1, j + 1), at(i, j + 1)}, 0});
      } else {
        tile.detailTris.push_back(DetailTri{{at(i, j), at(i + 1, j), at(i, j + 1)}, 0});
        tile.detailTris.push_back(DetailTri{{at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)}, 0});
      }
    }
  }
  tile.detailMeshes.push_back({0, 0, static_cast<uint16_t>(tile.detailVerts.size()),
                               static_cast<uint16_t>(tile.detailTris.size())});
  return tile;
}

/// The vertex `index` of detail triangle corners (polygon vertices first, then detail vertices).
Vec3 detailVertex(const TileData& tile, uint8_t index) {
  return index < 4 ? tile.verts[tile.polys[0].verts[index]] : tile.detailVerts[index - 4u];
}

}  // namespace

TEST_CASE("surface lookups with detail-triangle ranges answer exactly as without them",
          "[runtime][geometry][ranges]") {
  std::mt19937 rng(20261213);
  int found = 0, missed = 0;
  for (const int n : {2, 5, 9}) {
    const TileData tile = jitteredDetailTile(rng, n, 6.0f);
    const nav::runtime::detail::DetailLookup lookup = nav::runtime::geo::buildDetailLookup(tile);
    REQUIRE(lookup.ranges.size() == tile.detailTris.size());
    // n = 2 (8 triangles) tests every range; 5 and 9 (50 and 162) use a grid.
    REQUIRE((lookup.grids[0].cellsX > 0) == (tile.detailTris.size() >= nav::runtime::geo::kDetailGridMinTris));
    // Points: random over and around the polygon, every detail vertex, edge midpoints, and
    // points nudged a few float steps off them.
    std::vector<std::pair<float, float>> points;
    std::uniform_real_distribution<float> over(-0.5f, 6.5f);
    for (int k = 0; k < 4000; ++k) points.emplace_back(over(rng), over(rng));
    for (const DetailTri& tri : tile.detailTris) {
      for (int e = 0; e < 3; ++e) {
        const Vec3 a = detailVertex(tile, tri.v[e]), b = detailVertex(tile, tri.v[(e + 1) % 3]);
        for (const float t : {0.0f, 0.5f, 1e-3f}) points.emplace_back(a.x + (b.x - a.x) * t, a.z + (b.z - a.z) * t);
      }
    }
    const size_t exact = points.size();
    for (size_t k = 0; k < exact; ++k) {
      for (const float d : {1e-6f, -1e-6f, 1e-4f, -1e-4f}) points.emplace_back(points[k].first + d, points[k].second - d);
    }
    for (const auto& [x, z] : points) {
      float plain = -99, ranged = -99;
      const bool a = nav::runtime::geo::surfaceHeight(tile, 0, x, z, plain);
      const bool b = nav::runtime::geo::surfaceHeight(tile, 0, x, z, ranged, &lookup);
      INFO("n " << n << " at " << x << ", " << z);
      REQUIRE(a == b);
      if (a) REQUIRE(plain == ranged);  // the same triangle, so the same float
      (a ? found : missed) += 1;
    }
  }
  CHECK(found > 10000);  // both outcomes were exercised
  CHECK(missed > 1000);
}

TEST_CASE("a sub-mesh too wide for a grid is looked up range by range", "[runtime][geometry][ranges]") {
  // A detail sub-mesh spanning more than the float range (its width overflows to infinity) gets
  // no grid; its lookups still answer exactly as the plain one.
  std::mt19937 rng(7);
  TileData tile = jitteredDetailTile(rng, 5, 6.0f);
  const auto stretch = [](Vec3& v) { v.x = v.x * 6e37f - 1.8e38f; };
  for (Vec3& v : tile.verts) stretch(v);
  for (Vec3& v : tile.detailVerts) stretch(v);
  const nav::runtime::detail::DetailLookup lookup = nav::runtime::geo::buildDetailLookup(tile);
  REQUIRE(tile.detailTris.size() >= nav::runtime::geo::kDetailGridMinTris);
  CHECK(lookup.grids[0].cellsX == 0);
  std::uniform_real_distribution<float> x(-1.9e38f, 1.9e38f), z(-0.5f, 6.5f);
  int found = 0;
  for (int k = 0; k < 2000; ++k) {
    const float px = x(rng), pz = z(rng);
    float plain = -99, looked = -99;
    const bool a = nav::runtime::geo::surfaceHeight(tile, 0, px, pz, plain);
    const bool b = nav::runtime::geo::surfaceHeight(tile, 0, px, pz, looked, &lookup);
    REQUIRE(a == b);
    // Bit for bit (at these magnitudes the height itself may overflow to NaN in both).
    if (a) REQUIRE(std::bit_cast<uint32_t>(plain) == std::bit_cast<uint32_t>(looked));
    found += a ? 1 : 0;
  }
  CHECK(found > 100);
}
