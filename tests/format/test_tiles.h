#pragma once
/// @file test_tiles.h
/// Hand-made tiles and .nav files for the format and inspector tests (and the golden v1 file).
/// A grid tile is `cells` x `cells` square polygons of `cellM` metres on a flat floor, with
/// internal neighbour links, portals on all four sides, a detail mesh (two triangles a quad,
/// four with an extra centre vertex on every third quad) and a BV tree (root + one leaf a quad).

#include <cstdint>
#include <string>
#include <vector>

#include "nav/format/container.h"

namespace nav::test {

/// How to build one grid tile.
struct GridTileSpec {
  int32_t x = 0;            ///< tile column
  int32_t z = 0;            ///< tile row
  uint32_t layer = 0;       ///< layer
  int cells = 3;            ///< polygons along each axis
  float tileSizeM = 6.0f;   ///< tile width and depth, metres
  float floorY = 0.0f;      ///< floor height, metres
  uint8_t waterArea = 0;    ///< when > 1, the centre polygon carries this area id
  bool dropLastPoly = false;  ///< leaves out the last polygon (a changed tile)
};

/// A rich grid tile per `spec`; passes validateTile().
TileData makeGridTile(const GridTileSpec& spec);
/// The header the test files use: default config, a "water" area (id 2), a 2 x 2 grid.
NavHeader makeTestHeader();
/// Encodes `tiles` (compressed at level 9, input hash = 1000 + index) into .nav bytes.
std::vector<uint8_t> makeNavBytes(const NavHeader& header, const std::vector<TileData>& tiles);
/// The tiles of the golden v1 file: four tiles of a 2 x 2 grid, one with water, one on layer 1.
std::vector<TileData> goldenTiles();

}  // namespace nav::test
