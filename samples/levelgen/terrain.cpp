/// @file terrain.cpp
/// The large terrain for the bake's memory check: a heightmap of gentle hills (a sum of two
/// seeded sine products, slopes under about 15 degrees) with box buildings scattered on a block
/// grid. Not committed; tests and benchmarks generate it on demand.

#include <algorithm>
#include <cmath>
#include <numbers>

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

SceneNode heightmap(const Hills& hills, double sizeM) {
  const double step = std::max(terrain::kMinGridStepM, sizeM / terrain::kMaxGridCells);
  const int cells = static_cast<int>(std::ceil(sizeM / step));
  SceneNode node;
  node.name = "terrain";
  auto corner = [&](int i, int j) {
    const double x = std::min(sizeM, i * step);
    const double z = std::min(sizeM, j * step);
    return Vec3{static_cast<float>(x), static_cast<float>(hills.heightAt(x, z)), static_cast<float>(z)};
  };
  for (int j = 0; j < cells; ++j) {
    for (int i = 0; i < cells; ++i) {
      const Vec3 a = corner(i, j), b = corner(i + 1, j), c = corner(i + 1, j + 1), d = corner(i, j + 1);
      addFacing(node.mesh, {a, b, c}, {0, 1, 0});
      addFacing(node.mesh, {a, c, d}, {0, 1, 0});
    }
  }
  return node;
}

/// A building base under a rectangle: 1 m below the lowest of 5 x 5 terrain samples.
double lowestUnder(const Hills& hills, double x0, double z0, double x1, double z1) {
  double lowest = 1e9;
  for (int i = 0; i <= 4; ++i) {
    for (int j = 0; j <= 4; ++j) lowest = std::min(lowest, hills.heightAt(x0 + (x1 - x0) * i / 4, z0 + (z1 - z0) * j / 4));
  }
  return lowest - 1.0;  // sink the base below the sampled minimum so no gap shows
}

SceneNode buildings(const Hills& hills, double sizeM, SplitMix64& random) {
  SceneNode node;
  node.name = "buildings";
  constexpr double kBlockM = 50.0;
  const int blocks = static_cast<int>(sizeM / kBlockM);
  for (int bz = 0; bz < blocks; ++bz) {
    for (int bx = 0; bx < blocks; ++bx) {
      if (random.unit() >= 0.4) continue;  // about 40% of the blocks hold a building
      const double width = 8.0 + 17.0 * random.unit();
      const double depth = 8.0 + 17.0 * random.unit();
      const double height = 4.0 + 11.0 * random.unit();
      const double x0 = bx * kBlockM + (kBlockM - width) * random.unit();
      const double z0 = bz * kBlockM + (kBlockM - depth) * random.unit();
      const double base = lowestUnder(hills, x0, z0, x0 + width, z0 + depth);
      const double top = hills.heightAt(x0 + width / 2, z0 + depth / 2) + height;
      addBox(node.mesh, {{static_cast<float>(x0), static_cast<float>(base), static_cast<float>(z0)},
                         {static_cast<float>(x0 + width), static_cast<float>(top), static_cast<float>(z0 + depth)}});
    }
  }
  return node;
}

}  // namespace

Scene buildTerrain(double sizeM, uint64_t seed) {
  SplitMix64 random(seed);
  Hills hills{};
  for (double& phase : hills.phase) phase = 2 * std::numbers::pi * random.unit();
  Scene scene;
  scene.nodes.push_back(heightmap(hills, sizeM));
  scene.nodes.push_back(buildings(hills, sizeM, random));
  return scene;
}

}  // namespace nav::samples
