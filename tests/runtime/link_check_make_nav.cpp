/// @file link_check_make_nav.cpp
/// Writes a small .nav (a 12 x 12 m grid level over 3 x 3 tiles, built by hand) for the runtime
/// example's link check, so that the check needs no baker: link_check_make_nav OUTPUT.nav

#include <cstdio>
#include <vector>

#include "nav/format/container.h"
#include "service_fixture.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTPUT.nav\n", argv[0]);
    return 2;
  }
  nav::test::GridLevel level;
  for (int z = 0; z < 12; ++z) level.rows.push_back(z >= 4 && z < 8 ? "....####...." : "............");
  nav::NavHeader header;
  header.grid.tileSizeM = level.cellM * static_cast<float>(level.tileCells);
  header.grid.tilesX = level.tilesX();
  header.grid.tilesZ = level.tilesZ();
  std::vector<nav::EncodedTile> tiles;
  for (int tz = 0; tz < level.tilesZ(); ++tz) {
    for (int tx = 0; tx < level.tilesX(); ++tx) {
      const nav::TileData tile = nav::test::buildGridTile(level, tx, tz);
      header.worldBounds.expand(tile.bounds);
      tiles.push_back(nav::compressTile(tile, 0));
    }
  }
  nav::Result<std::vector<uint8_t>> bytes = nav::encodeNavFile(header, tiles);
  if (!bytes.ok()) {
    std::fprintf(stderr, "%s\n", bytes.error().message.c_str());
    return 1;
  }
  const nav::Status written = nav::writeFileAtomic(argv[1], bytes.value());
  if (!written.ok()) {
    std::fprintf(stderr, "%s\n", written.error().message.c_str());
    return 1;
  }
  return 0;
}
