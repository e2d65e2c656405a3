/// @file e2e_incremental_test.cpp
/// Incremental bake (BakeOptions::previous): an unchanged input reuses every tile; moving one box
/// rebakes only the tile it touches; either way the bytes equal a full bake of the new input.

#include <catch2/catch.hpp>

#include "e2e_support.h"

namespace {

// A 25 m square floor on 64-cell tiles (6.4 m at 0.1 m cells): a 4 x 4 grid. The crate sits
// well inside tile (1, 1) (x, z in 6.4 .. 12.8), more than 2 m from its edges, so no other
// tile's border reaches it.
constexpr float kFloorSizeM = 25.0f;

nav::BakeConfig smallTileConfig() {
  nav::BakeConfig config = nav::paperPreset();
  config.tileSizeCells = 64;
  return config;
}

nav::bake::InputMesh floorWithCrate(float crateMinX) {
  nav::bake::InputMesh mesh;
  nav::test::addFloor(mesh, 0, 0, kFloorSizeM, kFloorSizeM, 0);
  nav::test::addBox(mesh, {crateMinX, 0, 9.1f}, {crateMinX + 1.0f, 1.0f, 10.1f});
  return mesh;
}

nav::NavFile parsed(std::vector<uint8_t> bytes) {
  nav::Result<nav::NavFile> file = nav::parseNavFile(std::move(bytes));
  if (!file.ok()) FAIL("baked file does not parse: " << file.error().message);
  return std::move(file).value();
}

}  // namespace

TEST_CASE("incremental: an unchanged input reuses every tile, same bytes", "[bake][e2e][incremental]") {
  const nav::bake::InputMesh mesh = floorWithCrate(9.1f);
  nav::bake::BakeStats fullStats, incrementalStats;
  const std::vector<uint8_t> full = nav::test::bakeToNavBytes(mesh, smallTileConfig(), {}, &fullStats);
  const nav::NavFile previous = parsed(full);
  nav::bake::BakeOptions options;
  options.previous = &previous;
  const std::vector<uint8_t> again = nav::test::bakeToNavBytes(mesh, smallTileConfig(), options, &incrementalStats);
  CHECK(fullStats.tilesTotal == 16);
  CHECK(fullStats.tilesReused == 0);
  CHECK(incrementalStats.tilesTotal == 16);
  CHECK(incrementalStats.tilesReused == 16);
  CHECK(incrementalStats.tilesBaked == 0);
  CHECK(again == full);
}

TEST_CASE("incremental: moving a crate rebakes only its tile and equals a full bake", "[bake][e2e][incremental]") {
  const nav::NavFile before = parsed(nav::test::bakeToNavBytes(floorWithCrate(9.1f), smallTileConfig()));
  const nav::bake::InputMesh moved = floorWithCrate(9.4f);
  nav::bake::BakeOptions options;
  options.previous = &before;
  nav::bake::BakeStats stats;
  const std::vector<uint8_t> incremental = nav::test::bakeToNavBytes(moved, smallTileConfig(), options, &stats);
  const std::vector<uint8_t> full = nav::test::bakeToNavBytes(moved, smallTileConfig());
  CHECK(stats.tilesBaked == 1);
  CHECK(stats.tilesReused == 15);
  CHECK(stats.tilesBaked + stats.tilesReused == stats.tilesTotal);
  CHECK(incremental == full);

  // The rebaked tile is (1, 1) and its content changed; every other tile kept its content hash.
  const nav::NavFile after = parsed(incremental);
  REQUIRE(after.tiles.size() == before.tiles.size());
  for (const nav::TileRecord& tile : after.tiles) {
    const int64_t old = before.findTile(tile.x, tile.z, tile.layer);
    REQUIRE(old >= 0);
    const bool isCrateTile = tile.x == 1 && tile.z == 1;
    INFO("tile " << tile.x << "," << tile.z);
    CHECK((before.tiles[old].inputHash != tile.inputHash) == isCrateTile);
  }
}

TEST_CASE("incremental: a previous bake with another config is not reused", "[bake][e2e][incremental]") {
  const nav::bake::InputMesh mesh = floorWithCrate(9.1f);
  nav::BakeConfig other = smallTileConfig();
  other.agentRadiusM = 0.6f;
  const nav::NavFile previous = parsed(nav::test::bakeToNavBytes(mesh, other));
  nav::bake::BakeOptions options;
  options.previous = &previous;
  nav::bake::BakeStats stats;
  const std::vector<uint8_t> incremental = nav::test::bakeToNavBytes(mesh, smallTileConfig(), options, &stats);
  CHECK(stats.tilesReused == 0);
  CHECK(incremental == nav::test::bakeToNavBytes(mesh, smallTileConfig()));
}
