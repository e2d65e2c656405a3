/// @file e2e_probe_test.cpp
/// Tests of the end-to-end tests' own navmesh reader (e2e_navmesh_probe): point location with
/// heights, and connectivity through internal edges and cross-tile portals.

#include <catch2/catch.hpp>

#include "e2e_navmesh_probe.h"

namespace {

/// A tile (x, 0) holding one unit square polygon over [x, x+1] x [0, 1] at height y.
/// Edges: 0 on x = x0 (NegX), 1 on z = 1 (PosZ), 2 on x = x0+1 (PosX), 3 on z = 0 (NegZ).
nav::TileData squareTile(int32_t x, float y, uint16_t negXCode, uint16_t posXCode) {
  nav::TileData tile;
  tile.x = x;
  const float x0 = static_cast<float>(x);
  tile.verts = {{x0, y, 0}, {x0, y, 1}, {x0 + 1, y, 1}, {x0 + 1, y, 0}};
  for (const nav::Vec3& v : tile.verts) tile.bounds.expand(v);
  nav::Poly poly;
  poly.vertCount = 4;
  for (uint16_t i = 0; i < 4; ++i) poly.verts[i] = i;
  poly.neighbours[0] = negXCode;
  poly.neighbours[2] = posXCode;
  tile.polys.push_back(poly);
  return tile;
}

nav::test::ProbeMesh meshOf(const std::vector<nav::TileData>& tiles) {
  nav::NavHeader header;
  header.grid = {0, 0, 1.0f, static_cast<int32_t>(tiles.size()), 1};
  std::vector<nav::EncodedTile> encoded;
  for (const nav::TileData& tile : tiles) {
    encoded.push_back(nav::compressTile(tile, 0));
    header.worldBounds.expand(tile.bounds);
  }
  nav::Result<std::vector<uint8_t>> bytes = nav::encodeNavFile(header, encoded);
  REQUIRE(bytes.ok());
  nav::Result<nav::test::ProbeMesh> mesh = nav::test::loadProbeMesh(std::move(bytes).value());
  REQUIRE(mesh.ok());
  return std::move(mesh).value();
}

const uint16_t kPortalPosX = nav::edgeToPortal(nav::TileSide::PosX);
const uint16_t kPortalNegX = nav::edgeToPortal(nav::TileSide::NegX);

}  // namespace

TEST_CASE("probe: a point finds its polygon only near the polygon's height", "[bake][e2e][probe]") {
  const nav::test::ProbeMesh mesh = meshOf({squareTile(0, 2.0f, nav::kEdgeWall, nav::kEdgeWall)});
  CHECK(nav::test::polygonAt(mesh, {0.5f, 2.0f, 0.5f}).has_value());
  CHECK(nav::test::polygonAt(mesh, {0.5f, 2.3f, 0.5f}).has_value());
  CHECK_FALSE(nav::test::polygonAt(mesh, {0.5f, 0.0f, 0.5f}).has_value());  // 2 m below the floor
  CHECK_FALSE(nav::test::polygonAt(mesh, {1.5f, 2.0f, 0.5f}).has_value());  // beside it
}

TEST_CASE("probe: portals on a shared tile boundary connect tiles", "[bake][e2e][probe]") {
  const nav::test::ProbeMesh mesh =
      meshOf({squareTile(0, 0.0f, nav::kEdgeWall, kPortalPosX), squareTile(1, 0.2f, kPortalNegX, nav::kEdgeWall)});
  CHECK(nav::test::connected(mesh, {0.5f, 0, 0.5f}, {1.5f, 0.2f, 0.5f}));
}

TEST_CASE("probe: walls, missing portals and large height gaps disconnect", "[bake][e2e][probe]") {
  SECTION("a wall edge on one side") {
    const nav::test::ProbeMesh mesh =
        meshOf({squareTile(0, 0.0f, nav::kEdgeWall, nav::kEdgeWall), squareTile(1, 0.0f, kPortalNegX, nav::kEdgeWall)});
    CHECK_FALSE(nav::test::connected(mesh, {0.5f, 0, 0.5f}, {1.5f, 0, 0.5f}));
  }
  SECTION("portals 3 m apart in height") {
    const nav::test::ProbeMesh mesh =
        meshOf({squareTile(0, 0.0f, nav::kEdgeWall, kPortalPosX), squareTile(1, 3.0f, kPortalNegX, nav::kEdgeWall)});
    CHECK_FALSE(nav::test::connected(mesh, {0.5f, 0, 0.5f}, {1.5f, 3.0f, 0.5f}));
  }
}
