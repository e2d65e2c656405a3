/// @file e2e_courtyard_test.cpp
/// The analytic must-holds (docs/baking.md, Tests) on samples/levels/courtyard.glb with the default (paper)
/// preset, at the points samples/levelgen/courtyard_layout.h names: slopes, steps, thin and
/// one-sided walls, ceilings, doorways, a floor hole, nav_exclude and the water area.

#include <catch2/catch.hpp>

#include "courtyard_layout.h"
#include "e2e_navmesh_probe.h"
#include "e2e_support.h"

namespace {

namespace layout = nav::samples::courtyard;
using nav::test::ProbeMesh;

nav::Vec3 toVec(const nav::samples::Point3& p) {
  return {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)};
}

/// The courtyard baked once per test process with the paper preset.
const ProbeMesh& courtyardMesh() {
  static const ProbeMesh mesh = [] {
    const std::vector<uint8_t> bytes = nav::test::bakeToNavBytes(nav::test::courtyardLevel().mesh, nav::paperPreset());
    nav::Result<ProbeMesh> loaded = nav::test::loadProbeMesh(bytes);
    if (!loaded.ok()) FAIL("baked courtyard does not decode: " << loaded.error().message);
    return std::move(loaded).value();
  }();
  return mesh;
}

bool walkable(const nav::samples::Point3& p) { return nav::test::polygonAt(courtyardMesh(), toVec(p)).has_value(); }

bool linked(const nav::samples::Point3& a, const nav::samples::Point3& b) {
  return nav::test::connected(courtyardMesh(), toVec(a), toVec(b));
}

}  // namespace

TEST_CASE("courtyard: the open ground is walkable and the mesh is non-trivial", "[bake][e2e][courtyard]") {
  CHECK(walkable(layout::kCourtyardCentre));
  CHECK(courtyardMesh().tiles.size() > 1);  // 42 m x 40 m at 0.1 m cells spans several 128-cell tiles
}

TEST_CASE("courtyard: a 25 degree ramp is walkable, a 35 degree one is not", "[bake][e2e][courtyard][slope]") {
  CHECK(walkable(layout::kRamp15Middle));
  CHECK(linked(layout::kRamp15Foot, layout::kRamp15Top));
  CHECK(walkable(layout::kRamp25Middle));
  CHECK(linked(layout::kRamp25Foot, layout::kRamp25Top));
  CHECK_FALSE(walkable(layout::kRamp35Middle));
  CHECK(walkable(layout::kRamp35Foot));
  CHECK(walkable(layout::kRamp35Top));  // the landing itself is flat ...
  CHECK_FALSE(linked(layout::kRamp35Foot, layout::kRamp35Top));  // ... but out of reach
}

TEST_CASE("courtyard: a 0.4 m step is climbable, a 0.7 m one is not", "[bake][e2e][courtyard][step]") {
  CHECK(linked(layout::kStep04Beside, layout::kStep04Top));
  CHECK(walkable(layout::kStep07Top));
  CHECK(walkable(layout::kStep07Beside));
  CHECK_FALSE(linked(layout::kStep07Beside, layout::kStep07Top));
}

TEST_CASE("courtyard: a 5 cm wall and a one-sided wall block", "[bake][e2e][courtyard][wall]") {
  CHECK(walkable(layout::kThinWallInside));
  CHECK(walkable(layout::kThinWallOutside));
  CHECK_FALSE(linked(layout::kThinWallInside, layout::kThinWallOutside));
  CHECK(walkable(layout::kOneSidedWallInside));
  CHECK(walkable(layout::kOneSidedWallOutside));
  CHECK_FALSE(linked(layout::kOneSidedWallInside, layout::kOneSidedWallOutside));
}

TEST_CASE("courtyard: a 1.5 m ceiling blocks, a 2.4 m one does not", "[bake][e2e][courtyard][ceiling]") {
  CHECK_FALSE(walkable(layout::kTunnel15Middle));
  CHECK(walkable(layout::kTunnel15Inside));
  CHECK_FALSE(linked(layout::kTunnel15Inside, layout::kTunnel15Outside));
  CHECK(walkable(layout::kTunnel24Middle));
  CHECK(linked(layout::kTunnel24Inside, layout::kTunnel24Outside));
  CHECK(walkable(layout::kUnderBridge));  // 2.7 m under the bridge
  CHECK(linked(layout::kWalkwayNorth, layout::kWalkwaySouth));
}

TEST_CASE("courtyard: a 0.8 m doorway blocks a 0.5 m agent, 1.6 m does not", "[bake][e2e][courtyard][doorway]") {
  CHECK(walkable(layout::kDoor08Inside));
  CHECK_FALSE(linked(layout::kDoor08Inside, layout::kDoor08Outside));
  CHECK(linked(layout::kDoor16Inside, layout::kDoor16Outside));
}

TEST_CASE("courtyard: a hole in a floor is not walkable", "[bake][e2e][courtyard][hole]") {
  CHECK(walkable(layout::kUpperA));
  CHECK_FALSE(walkable(layout::kHoleCentre));
  CHECK(walkable(layout::kBelowHole));
  CHECK(walkable(layout::kUnderSlabA));
}

TEST_CASE("courtyard: stairs and the bridge join the upper storey", "[bake][e2e][courtyard][stairs]") {
  CHECK(linked(layout::kStairsFoot, layout::kStairsTop));
  CHECK(linked(layout::kUpperB, layout::kOnBridge));
  CHECK(linked(layout::kOnBridge, layout::kUpperA));
}

TEST_CASE("courtyard: nav_exclude geometry is absent", "[bake][e2e][courtyard][area]") {
  CHECK(walkable(layout::kBesideExcluded));
  // Nothing at any height over the excluded platform (it fills a hole in the ground).
  CHECK_FALSE(nav::test::polygonAt(courtyardMesh(), toVec(layout::kExcludedCentre), 100.0f).has_value());
  CHECK(nav::test::areaIdNamed(courtyardMesh(), "nav_exclude") == std::nullopt);
}

TEST_CASE("courtyard: water polygons carry the water area id", "[bake][e2e][courtyard][area]") {
  const std::optional<uint8_t> waterId = nav::test::areaIdNamed(courtyardMesh(), "water");
  REQUIRE(waterId.has_value());
  CHECK(*waterId >= 2);
  const auto inWater = nav::test::polygonAt(courtyardMesh(), toVec(layout::kWaterCentre));
  REQUIRE(inWater.has_value());
  CHECK(nav::test::areaOf(courtyardMesh(), *inWater) == *waterId);
  const auto beside = nav::test::polygonAt(courtyardMesh(), toVec(layout::kBesideWater));
  REQUIRE(beside.has_value());
  CHECK(nav::test::areaOf(courtyardMesh(), *beside) == nav::kAreaGround);
}
