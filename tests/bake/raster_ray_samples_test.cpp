/// @file raster_ray_samples_test.cpp
/// boxHoldsRaySample, which decides the triangles the Embree scene holds: a triangle whose XZ
/// box holds no ray sample point (a cell's centre or one of its four floor-edge sub-samples)
/// cannot be hit and is left out. Checked against a brute-force search of the sample points.

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "raster_stages.h"

using nav::bake::boxHoldsRaySample;

namespace {

constexpr float kCellM = 0.3f;

/// The sample points of a cell, fractions of a cell (voxelize.cpp: the centre, then the middle
/// of each side inset by 5 %).
constexpr double kSamples[5][2] = {{0.5, 0.5}, {0.05, 0.5}, {0.5, 0.95}, {0.95, 0.5}, {0.5, 0.05}};

/// True when a sample point lies in the box (cells), widened by `slackCells`, by trying every
/// sample of every cell the box reaches.
bool bruteForce(double x0, double x1, double z0, double z1, double slackCells) {
  for (int cx = int(std::floor(x0)) - 1; cx <= int(std::floor(x1)) + 1; ++cx) {
    for (int cz = int(std::floor(z0)) - 1; cz <= int(std::floor(z1)) + 1; ++cz) {
      for (const auto& s : kSamples) {
        const double px = cx + s[0], pz = cz + s[1];
        if (px >= x0 - slackCells && px <= x1 + slackCells && pz >= z0 - slackCells && pz <= z1 + slackCells) return true;
      }
    }
  }
  return false;
}

/// boxHoldsRaySample for a box given in cells.
bool holds(double x0, double x1, double z0, double z1) {
  return boxHoldsRaySample(float(x0 * kCellM), float(x1 * kCellM), float(z0 * kCellM), float(z1 * kCellM), kCellM);
}

}  // namespace

TEST_CASE("ray samples: boxes around and between the sample points", "[bake][raster][rays]") {
  CHECK(holds(0.4, 0.6, 0.4, 0.6));       // the centre
  CHECK(holds(0.0, 0.1, 0.45, 0.55));     // only the sub-sample at the middle of the -x side
  CHECK(holds(0.45, 0.55, 0.9, 0.99));    // only the one at the middle of the +z side
  CHECK(holds(3.9, 4.0, 7.4, 7.6));       // the +x side's, cells away from the origin
  CHECK_FALSE(holds(0.6, 0.9, 0.6, 0.9));   // a quarter of the cell between its samples
  CHECK_FALSE(holds(0.6, 0.9, 0.4, 0.6));   // on the middle row, between the centre and the +x sample
  CHECK_FALSE(holds(0.6, 0.9, 0.0, 3.0));   // a strip across z between x = 0.5 and 0.95
  CHECK_FALSE(holds(0.1, 0.4, 0.1, 0.4));   // the -x, -z quarter, short of every sample
  CHECK(holds(0.6, 0.945, 0.4, 0.6));     // within the rounding slack of the +x sample
  CHECK(holds(0.6, 1.1, 0.4, 0.6));       // reaches the next cell's -x sub-sample
}

TEST_CASE("ray samples: random small boxes agree with a search of the sample points", "[bake][raster][rays]") {
  std::mt19937 random(20261213);
  std::uniform_real_distribution<double> position(-5.0, 5.0), size(0.0, 1.2);
  int held = 0, empty = 0;
  for (int i = 0; i < 20000; ++i) {
    const double x0 = position(random), z0 = position(random);
    const double x1 = x0 + size(random), z1 = z0 + size(random);
    const bool answer = holds(x0, x1, z0, z1);
    INFO("box x " << x0 << ".." << x1 << " z " << z0 << ".." << z1);
    // Never a miss: a box holding a sample point is kept...
    if (bruteForce(x0, x1, z0, z1, 0.0)) REQUIRE(answer);
    // ...and a box with no sample within twice the slack is left out.
    if (!bruteForce(x0, x1, z0, z1, 0.02)) REQUIRE_FALSE(answer);
    (answer ? held : empty) += 1;
  }
  // Both answers occur among boxes up to 1.2 cells wide.
  CHECK(held > 1000);
  CHECK(empty > 1000);
}
