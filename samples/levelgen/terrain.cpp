/// @file terrain.cpp
/// The large terrain for the bake's memory check: a heightmap of gentle hills (a sum of two
/// seeded sine products, slopes under about 15 degrees) with box buildings scattered on a block
/// grid. Buildings stand on whole grid cells and the terrain is cut out under them, so no
/// terrain surface is enclosed inside a building. Not committed; tests and benchmarks generate
/// it on demand.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "courtyard_layout.h"
#include "levels.h"

namespace nav::samples {
namespace {

/// Two octaves of hills: 6 m over 300 m wavelengths and 2 m over 90 m.
struct Hills {
  double phase[4];  ///< radians, from the seed

  double heightAt(double x, double z) const {
    constexpr double kTwoPi = 2 * std::numbers::pi;
    return 6.0 * std::sin(kTwoPi * x / 300.0 + phase[0]) * std::cos(kTwoPi * z / 340.0 + phase[1]) +
           2.0 * std::sin(kTwoPi * x / 90.0 + phase[2]) * std::sin(kTwoPi * z / 110.0 + phase[3]);
  }
};

/// The heightmap's square grid of cells; vertex (i, j) is at x = i * stepM, z = j * stepM
/// (clamped to the terrain's edge).
struct Grid {
  double sizeM;  ///< terrain edge, metres
  double stepM;  ///< cell edge, metres
  int cells;     ///< cells per side

  Vec3 vertex(const Hills& hills, int i, int j) const {
    const double x = std::min(sizeM, i * stepM);
    const double z = std::min(sizeM, j * stepM);
    return {static_cast<float>(x), static_cast<float>(hills.heightAt(x, z)), static_cast<float>(z)};
  }
};

/// A building's footprint in grid cells [i0, i1) x [j0, j1).
struct Footprint {
  int i0, j0, i1, j1;  ///< cell indices
};

/// Two triangles a cell, skipping the cells under buildings (so no terrain lies inside one).
SceneNode heightmap(const Hills& hills, const Grid& grid, const std::vector<bool>& underBuilding) {
  SceneNode node;
  node.name = "terrain";
  for (int j = 0; j < grid.cells; ++j) {
    for (int i = 0; i < grid.cells; ++i) {
      if (underBuilding[static_cast<size_t>(j) * grid.cells + i]) continue;
      const Vec3 a = grid.vertex(hills, i, j), b = grid.vertex(hills, i + 1, j);
      const Vec3 c = grid.vertex(hills, i + 1, j + 1), d = grid.vertex(hills, i, j + 1);
      addFacing(node.mesh, {a, b, c}, {0, 1, 0});
      addFacing(node.mesh, {a, c, d}, {0, 1, 0});
    }
  }
  return node;
}

/// The lowest and highest terrain vertex on a footprint (the terrain is planar between vertices).
std::pair<float, float> heightRange(const Hills& hills, const Grid& grid, const Footprint& f) {
  float lowest = 1e9f;
  float highest = -1e9f;
  for (int j = f.j0; j <= f.j1; ++j) {
    for (int i = f.i0; i <= f.i1; ++i) {
      const float y = grid.vertex(hills, i, j).y;
      lowest = std::min(lowest, y);
      highest = std::max(highest, y);
    }
  }
  return {lowest, highest};
}

/// One building on about 40% of the 50 m blocks: 8..25 m footprints on the grid, 4..15 m tall.
std::vector<Footprint> placeBuildings(const Grid& grid, SplitMix64& random) {
  const int blockCells = std::max(4, static_cast<int>(std::lround(50.0 / grid.stepM)));
  auto cellsFor = [&](double metres) {
    return std::clamp(static_cast<int>(std::lround(metres / grid.stepM)), 1, blockCells - 2);
  };
  std::vector<Footprint> footprints;
  for (int bz = 0; bz + blockCells <= grid.cells; bz += blockCells) {
    for (int bx = 0; bx + blockCells <= grid.cells; bx += blockCells) {
      if (random.unit() >= 0.4) continue;
      const int width = cellsFor(8.0 + 17.0 * random.unit());
      const int depth = cellsFor(8.0 + 17.0 * random.unit());
      const int i0 = bx + 1 + static_cast<int>(random.below(static_cast<uint32_t>(blockCells - width - 1)));
      const int j0 = bz + 1 + static_cast<int>(random.below(static_cast<uint32_t>(blockCells - depth - 1)));
      footprints.push_back({i0, j0, i0 + width, j0 + depth});
    }
  }
  return footprints;
}

/// Closed boxes on the footprints, their bases 1 m below the lowest terrain vertex so the
/// walls close the hole cut in the terrain.
SceneNode buildings(const Hills& hills, const Grid& grid, const std::vector<Footprint>& footprints,
                    SplitMix64& random) {
  SceneNode node;
  node.name = "buildings";
  for (const Footprint& f : footprints) {
    const Vec3 lo = grid.vertex(hills, f.i0, f.j0);
    const Vec3 hi = grid.vertex(hills, f.i1, f.j1);
    const auto [lowest, highest] = heightRange(hills, grid, f);
    const float base = lowest - 1.0f;
    const float top = highest + static_cast<float>(4.0 + 11.0 * random.unit());
    addBox(node.mesh, {{lo.x, base, lo.z}, {hi.x, top, hi.z}});
  }
  return node;
}

}  // namespace

Scene buildTerrain(double sizeM, uint64_t seed) {
  SplitMix64 random(seed);
  Hills hills{};
  for (double& phase : hills.phase) phase = 2 * std::numbers::pi * random.unit();
  const double stepM = std::max(terrain::kMinGridStepM, sizeM / terrain::kMaxGridCells);
  const Grid grid{sizeM, stepM, static_cast<int>(std::ceil(sizeM / stepM))};
  const std::vector<Footprint> footprints = placeBuildings(grid, random);
  std::vector<bool> underBuilding(static_cast<size_t>(grid.cells) * grid.cells, false);
  for (const Footprint& f : footprints) {
    for (int j = f.j0; j < f.j1; ++j) {
      for (int i = f.i0; i < f.i1; ++i) underBuilding[static_cast<size_t>(j) * grid.cells + i] = true;
    }
  }
  Scene scene;
  scene.nodes.push_back(heightmap(hills, grid, underBuilding));
  scene.nodes.push_back(buildings(hills, grid, footprints, random));
  return scene;
}

}  // namespace nav::samples
