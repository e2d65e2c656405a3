/// @file maze.cpp
/// maze.glb: a perfect maze (one route between any two open cells) carved by an iterative
/// randomized depth-first search ("recursive backtracker") on a grid whose odd cells are rooms,
/// driven by splitmix64 so the bytes are the same with every compiler and standard library.

#include <array>
#include <vector>

#include "courtyard_layout.h"
#include "levels.h"

namespace nav::samples {
namespace {

constexpr int kN = maze::kGridCells;

/// true = wall cell. Index: z * kN + x.
using WallGrid = std::vector<bool>;

WallGrid carveMaze(uint64_t seed) {
  WallGrid wall(kN * kN, true);
  SplitMix64 random(seed);
  struct Cell {
    int x, z;
  };
  std::vector<Cell> stack = {{1, 1}};
  wall[1 * kN + 1] = false;
  constexpr std::array<Cell, 4> kSteps = {{{2, 0}, {-2, 0}, {0, 2}, {0, -2}}};
  while (!stack.empty()) {
    const Cell here = stack.back();
    std::array<Cell, 4> options{};
    uint32_t count = 0;
    for (const Cell step : kSteps) {
      const Cell next{here.x + step.x, here.z + step.z};
      if (next.x > 0 && next.x < kN - 1 && next.z > 0 && next.z < kN - 1 && wall[next.z * kN + next.x]) {
        options[count++] = next;
      }
    }
    if (count == 0) {
      stack.pop_back();
      continue;
    }
    const Cell next = options[random.below(count)];
    wall[((here.z + next.z) / 2) * kN + (here.x + next.x) / 2] = false;  // the wall between them
    wall[next.z * kN + next.x] = false;
    stack.push_back(next);
  }
  return wall;
}

/// The wall cells as boxes, one per run of wall cells along x, from `bottomY` to the wall height.
std::vector<Box> wallRuns(const WallGrid& wall, float bottomY) {
  const auto cell = static_cast<float>(maze::kCellSizeM);
  const auto height = static_cast<float>(maze::kWallHeightM);
  std::vector<Box> runs;
  for (int z = 0; z < kN; ++z) {
    int x = 0;
    while (x < kN) {
      if (!wall[z * kN + x]) {
        ++x;
        continue;
      }
      const int runStart = x;
      while (x < kN && wall[z * kN + x]) ++x;
      runs.push_back({{cell * static_cast<float>(runStart), bottomY, cell * static_cast<float>(z)},
                      {cell * static_cast<float>(x), height, cell * static_cast<float>(z + 1)}});
    }
  }
  return runs;
}

}  // namespace

Scene buildMaze(uint64_t seed) {
  const auto floorBottom = static_cast<float>(-maze::kFloorThicknessM);
  const std::vector<Box> runs = wallRuns(carveMaze(seed), floorBottom);
  // The walls stand in holes cut in the floor and reach its underside, so no floor is left
  // enclosed inside a wall block (a voxelizer would see it as walkable: 2.5 m of clearance).
  SceneNode floor;
  floor.name = "floor";
  const auto extent = static_cast<float>(maze::kCellSizeM * kN);
  addSlabWithHoles(floor.mesh, {{0, floorBottom, 0}, {extent, 0, extent}}, runs);
  SceneNode walls;
  walls.name = "maze_walls";
  for (const Box& run : runs) addBox(walls.mesh, run);
  Scene scene;
  scene.nodes.push_back(std::move(floor));
  scene.nodes.push_back(std::move(walls));
  return scene;
}

}  // namespace nav::samples
