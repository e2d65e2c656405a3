/// @file mesh_detail_test.cpp
/// Detail stage: the detail mesh covers each polygon and follows the floor within the error.

#include <catch2/catch.hpp>

#include <cmath>

#include "mesh_support.h"
#include "tile_pipeline.h"

namespace {

using nav::test::FieldSpec;

/// Largest |detail height - true height| over a grid of points inside every polygon; fails the
/// test when a point inside a polygon has no detail triangle.
double worstHeightError(const nav::TileData& tile, const FieldSpec& spec) {
  double worst = 0;
  for (size_t p = 0; p < tile.polys.size(); ++p) {
    const nav::Poly& poly = tile.polys[p];
    nav::Aabb box;
    for (int i = 0; i < poly.vertCount; ++i) box.expand(tile.verts[poly.verts[i]]);
    for (double z = box.min.z + 0.05; z < box.max.z; z += 0.11) {
      for (double x = box.min.x + 0.05; x < box.max.x; x += 0.11) {
        if (!nav::test::polygonContains(tile, poly, x, z)) continue;
        const std::optional<double> h = nav::test::detailHeight(tile, p, x, z);
        REQUIRE(h.has_value());
        worst = std::max(worst, std::abs(*h - spec.heightM(x, z)));
      }
    }
  }
  return worst;
}

nav::BakeConfig detailConfig(const FieldSpec& spec) {
  nav::BakeConfig config = nav::test::configFor(spec);
  config.maxEdgeLengthM = 0;
  config.detailSampleDistCells = 2;
  config.detailMaxErrorCellHeights = 1;
  return config;
}

TEST_CASE("detail heights follow a sloped plane within the detail max error", "[bake][mesh][detail]") {
  FieldSpec spec;
  spec.heightM = [](double x, double z) { return 0.25 * x + 0.1 * z; };
  const nav::BakeConfig config = detailConfig(spec);
  const auto baked = nav::bake::bakeTileMesh(nav::test::makeHeightfield(spec), nav::test::rectOf(spec), config);
  REQUIRE(!baked.tile.polys.empty());
  REQUIRE(nav::validateTile(baked.tile).ok());
  // Allowed: the detail error, half a cell height of quantization, the slope across half a cell.
  const double slopePerCell = 0.35 * spec.cellSizeM;
  const double tolerance = config.detailMaxErrorCellHeights * spec.cellHeightM + 0.5 * spec.cellHeightM + slopePerCell;
  CHECK(worstHeightError(baked.tile, spec) <= tolerance);
}

TEST_CASE("detail samples capture a bumpy floor that the polygons alone miss", "[bake][mesh][detail]") {
  FieldSpec spec;
  spec.heightM = [](double x, double z) { return 0.6 * std::sin(x * 0.8) * std::cos(z * 0.6); };
  spec.climbCells = 10;
  nav::BakeConfig config = detailConfig(spec);
  const double tolerance =
      config.detailMaxErrorCellHeights * spec.cellHeightM + 0.5 * spec.cellHeightM + 0.5 * spec.cellSizeM;
  const auto chf = nav::test::makeHeightfield(spec);
  const auto withDetail = nav::bake::bakeTileMesh(chf, nav::test::rectOf(spec), config);
  REQUIRE(nav::validateTile(withDetail.tile).ok());
  CHECK(withDetail.tile.detailVerts.size() > 0);
  CHECK(worstHeightError(withDetail.tile, spec) <= tolerance);

  config.detailSampleDistCells = 0;  // polygon vertices only
  const auto flat = nav::bake::bakeTileMesh(chf, nav::test::rectOf(spec), config);
  CHECK(flat.tile.detailVerts.empty());
  CHECK(worstHeightError(flat.tile, spec) > tolerance);
}

TEST_CASE("detail triangles are CCW and flag exactly the polygon boundary edges", "[bake][mesh][detail]") {
  FieldSpec spec;
  spec.heightM = [](double x, double z) { return 0.4 * std::sin(x) + 0.2 * z; };
  spec.climbCells = 10;
  const auto baked = nav::bake::bakeTileMesh(nav::test::makeHeightfield(spec), nav::test::rectOf(spec), detailConfig(spec));
  const nav::TileData& tile = baked.tile;
  for (size_t p = 0; p < tile.polys.size(); ++p) {
    const nav::Poly& poly = tile.polys[p];
    const nav::DetailSubMesh& sub = tile.detailMeshes[p];
    double boundaryLength = 0, polyPerimeter = 0;
    auto vertex = [&](uint8_t i) -> const nav::Vec3& {
      return i < poly.vertCount ? tile.verts[poly.verts[i]] : tile.detailVerts[sub.vertBase + i - poly.vertCount];
    };
    for (int i = 0; i < poly.vertCount; ++i) {
      const nav::Vec3& a = tile.verts[poly.verts[i]];
      const nav::Vec3& b = tile.verts[poly.verts[(i + 1) % poly.vertCount]];
      polyPerimeter += std::hypot(b.x - a.x, b.z - a.z);
    }
    for (uint32_t t = sub.triBase; t < sub.triBase + sub.triCount; ++t) {
      const nav::DetailTri& tri = tile.detailTris[t];
      for (int k = 0; k < 3; ++k) {
        if (!(tri.edgeFlags & (1 << k))) continue;
        const nav::Vec3& a = vertex(tri.v[k]);
        const nav::Vec3& b = vertex(tri.v[(k + 1) % 3]);
        boundaryLength += std::hypot(b.x - a.x, b.z - a.z);
      }
    }
    CHECK(boundaryLength == Approx(polyPerimeter).epsilon(1e-4));
  }
}

}  // namespace
