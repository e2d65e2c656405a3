/// @file levelgen_plaza_test.cpp
/// The committed plaza.glb holds the crowd scenarios' contract (samples/levelgen/plaza_layout.h):
/// a 100 m x 100 m ground at y = 0 centred on the origin, a 1.5 m wall round it and eight
/// 2 m x 2 m pillars centred on a 30 m circle, checked on the file as assimp reads it.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "levelgen_support.h"
#include "plaza_layout.h"
#include "test_paths.h"

namespace {

namespace lg = nav::test::levelgen;
namespace pz = nav::samples::plaza;

const lg::Level& plazaLevel() {
  static const lg::Level level = [] {
    std::string error;
    std::optional<lg::Level> loaded = lg::importWithAssimp(nav::test::samplePath("plaza.glb"), &error);
    if (!loaded) FAIL("assimp cannot read plaza.glb: " << error);
    return std::move(*loaded);
  }();
  return level;
}

/// Axis-aligned bounds of one node's triangles.
struct Bounds {
  lg::V3 lo{1e9, 1e9, 1e9};     ///< lowest corner, metres
  lg::V3 hi{-1e9, -1e9, -1e9};  ///< highest corner, metres
};

Bounds boundsOf(const std::string& node) {
  Bounds b;
  for (const lg::Triangle& t : plazaLevel().triangles) {
    if (t.node != node) continue;
    b.lo = {std::min(b.lo.x, t.lo.x), std::min(b.lo.y, t.lo.y), std::min(b.lo.z, t.lo.z)};
    b.hi = {std::max(b.hi.x, t.hi.x), std::max(b.hi.y, t.hi.y), std::max(b.hi.z, t.hi.z)};
  }
  return b;
}

/// Area on the XZ plane of triangle t, square metres.
double areaXZ(const lg::Triangle& t) {
  return std::abs((t.b.x - t.a.x) * (t.c.z - t.a.z) - (t.c.x - t.a.x) * (t.b.z - t.a.z)) / 2;
}

std::string pillarName(int k) { return "pillar_" + std::to_string(k); }

}  // namespace

TEST_CASE("levelgen: plaza.glb has a ground, a perimeter wall and eight pillars", "[bake][samples][levelgen][plaza]") {
  std::vector<std::string> expected = {"ground", "perimeter_walls"};
  for (int k = 0; k < pz::kPillarCount; ++k) expected.push_back(pillarName(k));
  CHECK(plazaLevel().nodeNames == expected);
  CHECK(plazaLevel().extras.empty());
  CHECK(pz::kPillarCount == 8);
}

TEST_CASE("levelgen: the plaza ground spans exactly +-50 m at y = 0 less the pillars' holes",
          "[bake][samples][levelgen][plaza]") {
  const Bounds ground = boundsOf("ground");
  CHECK(ground.lo.x == -50.0);
  CHECK(ground.hi.x == 50.0);
  CHECK(ground.lo.z == -50.0);
  CHECK(ground.hi.z == 50.0);
  CHECK(ground.hi.y == 0.0);
  CHECK(ground.lo.y == Approx(-pz::kGroundThicknessM).margin(1e-6));
  double topAreaM2 = 0;
  for (const lg::Triangle& t : plazaLevel().triangles) {
    if (t.node != "ground" || lg::windingNormal(t).y < 0.5) continue;
    CHECK(t.hi.y == 0.0);  // every up-facing face is the floor at y = 0
    topAreaM2 += areaXZ(t);
  }
  const double pillarFootprintM2 = pz::kPillarSizeM * pz::kPillarSizeM;
  CHECK(topAreaM2 == Approx(100.0 * 100.0 - 8 * pillarFootprintM2).epsilon(1e-6));
}

TEST_CASE("levelgen: the plaza wall stands 1.5 m high just outside the ground", "[bake][samples][levelgen][plaza]") {
  const Bounds walls = boundsOf("perimeter_walls");
  CHECK(walls.hi.y == Approx(1.5).margin(1e-6));
  CHECK(walls.lo.x == Approx(-50.0 - pz::kWallThicknessM).margin(1e-5));
  CHECK(walls.hi.z == Approx(50.0 + pz::kWallThicknessM).margin(1e-5));
  // From inside, 1 m up, every direction meets the wall at the ground's edge (off the pillars' lines).
  const lg::V3 directions[] = {{1, 0, 0}, {-1, 0, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const lg::V3& d : directions) {
    const lg::V3 origin{10.0 * std::abs(d.z), 1.0, 10.0 * std::abs(d.x)};
    const auto hit = lg::castRay(plazaLevel(), origin, d);
    REQUIRE(hit.has_value());
    CHECK(hit->node == "perimeter_walls");
    CHECK(hit->distance == Approx(50.0).margin(1e-4));
  }
  const auto top = lg::castRay(plazaLevel(), {50.0 + pz::kWallThicknessM / 2, 10.0, 0.0}, {0, -1, 0});
  REQUIRE(top.has_value());
  CHECK(top->node == "perimeter_walls");
  CHECK(10.0 - top->distance == Approx(1.5).margin(1e-5));
}

TEST_CASE("levelgen: the plaza pillars are 2 m x 2 m, centred on a 30 m circle every 45 degrees",
          "[bake][samples][levelgen][plaza]") {
  for (int k = 0; k < pz::kPillarCount; ++k) {
    INFO(pillarName(k));
    const Bounds b = boundsOf(pillarName(k));
    CHECK(b.hi.x - b.lo.x == Approx(2.0).margin(1e-5));
    CHECK(b.hi.z - b.lo.z == Approx(2.0).margin(1e-5));
    const double x = (b.lo.x + b.hi.x) / 2, z = (b.lo.z + b.hi.z) / 2;
    CHECK(std::hypot(x, z) == Approx(30.0).margin(1e-4));
    const double angle = k * 45.0 * std::numbers::pi / 180.0;
    CHECK(x == Approx(30.0 * std::cos(angle)).margin(1e-4));
    CHECK(z == Approx(30.0 * std::sin(angle)).margin(1e-4));
    CHECK(pz::kPillarCentres[k].x == Approx(x).margin(1e-5));
    CHECK(pz::kPillarCentres[k].z == Approx(z).margin(1e-5));
    CHECK(b.hi.y == Approx(pz::kPillarRidgeY).margin(1e-5));
    CHECK(b.hi.y > pz::kWallHeightM);
  }
}

TEST_CASE("levelgen: the plaza pillars have steep tops and stand in holes in the ground",
          "[bake][samples][levelgen][plaza]") {
  const double steepestWalkable = std::cos(55.0 * std::numbers::pi / 180.0);  // steeper than any max slope
  for (const lg::Triangle& t : plazaLevel().triangles) {
    if (t.node.rfind("pillar_", 0) != 0) continue;
    const lg::V3 n = lg::windingNormal(t);
    if (n.y > 0.01) CHECK(n.y < steepestWalkable);
  }
  for (int k = 0; k < pz::kPillarCount; ++k) {
    INFO(pillarName(k));
    const nav::samples::Point3& c = pz::kPillarCentres[k];
    const auto roof = lg::castRay(plazaLevel(), {c.x + 0.5, 10.0, c.z}, {0, -1, 0});
    REQUIRE(roof.has_value());
    CHECK(roof->node == pillarName(k));
    CHECK(10.0 - roof->distance > pz::kPillarEaveY);
    // Inside the pillar at floor level, nothing but the pillar is below: the ground has a hole.
    CHECK_FALSE(lg::castRay(plazaLevel(), {c.x, -0.01, c.z}, {0, -1, 0}, 1e6, pillarName(k)).has_value());
  }
}
