/// @file golden_test.cpp
/// The committed golden v1 file (tests/format/golden/v1.nav, written by nav_make_golden_v1):
/// proves that files written by earlier builds still load, with exactly the contents they had.

#include <catch2/catch.hpp>

#include "nav/format/container.h"
#include "nav/format/hash.h"
#include "test_paths.h"
#include "test_tiles.h"

using namespace nav;

TEST_CASE("golden v1 file loads with exactly its original contents", "[format][golden]") {
  const std::filesystem::path path = test::sourceDir() / "tests" / "format" / "golden" / "v1.nav";
  Result<NavFile> parsed = readNavFile(path);
  REQUIRE(parsed.ok());
  const NavFile& file = parsed.value();
  CHECK(file.header.formatVersion == 1);
  CHECK(file.header == test::makeTestHeader());
  CHECK(file.header.config == paperPreset());
  REQUIRE(file.header.areas.size() == 1);
  CHECK(file.header.areas[0].name == "water");

  const std::vector<TileData> expected = test::goldenTiles();
  REQUIRE(file.tiles.size() == expected.size());
  const int32_t coords[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 1}};
  const uint32_t polygons[4] = {9, 9, 4, 8};
  for (size_t i = 0; i < expected.size(); ++i) {
    INFO("tile " << i);
    const TileRecord& r = file.tiles[i];
    CHECK(r.x == coords[i][0]);
    CHECK(r.z == coords[i][1]);
    CHECK(r.layer == static_cast<uint32_t>(coords[i][2]));
    CHECK(r.polygonCount == polygons[i]);
    CHECK(r.inputHash == 1000 + i);
    // The raw tile bytes of this build equal those the golden file holds: the tile encoding is stable.
    CHECK(r.contentHash == hashBytes(encodeTile(expected[i])));
    Result<TileData> tile = file.loadTile(i);
    REQUIRE(tile.ok());
    CHECK(tile.value() == expected[i]);
  }
  CHECK(file.tiles[0].walkableAreaM2 == Approx(36.0f));
  CHECK(file.tiles[3].walkableAreaM2 == Approx(32.0f));
  CHECK(file.tiles[3].bounds.min.y == 2.5f);
  CHECK(file.tiles[1].contentHash != file.tiles[0].contentHash);  // water polygon and x differ
}
