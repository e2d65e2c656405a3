#pragma once
/// @file service_fixture.h
/// Hand-made navmeshes for the service and modifier tests: a level drawn as a character grid
/// ('.' walkable cell, '#' wall), one square polygon a walkable cell, cut into square tiles
/// with portal edges between them. Row 0 of the drawing is z = 0; column 0 is x = 0.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "nav/format/tile.h"
#include "nav/runtime/nav_mesh.h"

namespace nav::test {

/// A grid level to build tiles from.
struct GridLevel {
  std::vector<std::string> rows;  ///< rows[z][x]: '.' walkable, anything else not
  float cellM = 1.0f;             ///< cell width, metres
  int tileCells = 4;              ///< tile width in cells
  float slopeYPerX = 0.0f;        ///< floor height = slopeYPerX * x (a ramp along +x), metres
  float humpM = 0.0f;             ///< plus a hill along x: humpM * sin(pi * x / level width), metres

  /// Floor height at x (it depends on x only, so every cell's quad stays planar), metres.
  float floorY(float x) const;

  /// Columns and rows of tiles covering the drawing.
  int tilesX() const { return (static_cast<int>(rows.at(0).size()) + tileCells - 1) / tileCells; }
  int tilesZ() const { return (static_cast<int>(rows.size()) + tileCells - 1) / tileCells; }
  /// True for a walkable cell inside the drawing.
  bool walkable(int x, int z) const;
};

/// The tile (tx, tz) of `level` (validated by the format's validateTile in the tests).
TileData buildGridTile(const GridLevel& level, int tx, int tz);
/// The mesh parameters of `level`'s tile grid.
runtime::NavMeshParams gridParams(const GridLevel& level);
/// A mesh holding every tile of `level` that has a walkable cell.
std::unique_ptr<runtime::NavMesh> buildGridMesh(const GridLevel& level);
/// Writes every tile of `level` (with a walkable cell) as a .nav file; false when writing failed.
bool writeGridNav(const GridLevel& level, const std::filesystem::path& path);
/// The world position of the centre of cell (x, z), on the floor.
Vec3 cellCenter(const GridLevel& level, int x, int z);

}  // namespace nav::test
