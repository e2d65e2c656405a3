/// @file levelgen_layout_test.cpp
/// Every point of samples/levelgen/courtyard_layout.h lies on (or, for "no polygon" points,
/// away from) the geometry it describes in the committed courtyard.glb, checked with brute-force
/// rays: the bake and runtime tests that use these points can then trust them.

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "courtyard_layout.h"
#include "levelgen_support.h"
#include "test_paths.h"

namespace {

namespace lg = nav::test::levelgen;
namespace cy = nav::samples::courtyard;
using nav::samples::Point3;

const lg::Level& courtyard() {
  static const lg::Level level = [] {
    std::string error;
    std::optional<lg::Level> loaded = lg::importWithAssimp(nav::test::samplePath("courtyard.glb"), &error);
    if (!loaded) FAIL("assimp cannot read courtyard.glb: " << error);
    return std::move(*loaded);
  }();
  return level;
}

constexpr double kProbeM = 0.5;  // rays start this far above a point: below every ceiling

lg::V3 at(const Point3& p, double dy = 0) { return {p.x, p.y + dy, p.z}; }

/// The first surface under `p` (from kProbeM above it).
std::optional<lg::Hit> surfaceUnder(const Point3& p, const std::string& skipNode = "") {
  return lg::castRay(courtyard(), at(p, kProbeM), {0, -1, 0}, 1e6, skipNode);
}

/// Height of the first surface under `p` (-1e9 when there is none).
double surfaceHeight(const Point3& p) {
  const auto hit = surfaceUnder(p);
  return hit ? p.y + kProbeM - hit->distance : -1e9;
}

/// The first surface above `p` (from 1 cm above it).
std::optional<lg::Hit> ceilingOver(const Point3& p) { return lg::castRay(courtyard(), at(p, 0.01), {0, 1, 0}); }

struct FloorPoint {
  const char* what;
  Point3 point;
  const char* node;  // the node whose top face the point lies on
};

const std::vector<FloorPoint>& floorPoints() {
  static const std::vector<FloorPoint> points = {
      {"kCourtyardCentre", cy::kCourtyardCentre, "ground"},
      {"kDoor08Inside", cy::kDoor08Inside, "ground"},
      {"kDoor08Outside", cy::kDoor08Outside, "ground"},
      {"kDoor16Inside", cy::kDoor16Inside, "ground"},
      {"kDoor16Outside", cy::kDoor16Outside, "ground"},
      {"kTunnel15Inside", cy::kTunnel15Inside, "ground"},
      {"kTunnel15Middle", cy::kTunnel15Middle, "ground"},
      {"kTunnel15Outside", cy::kTunnel15Outside, "ground"},
      {"kTunnel24Inside", cy::kTunnel24Inside, "ground"},
      {"kTunnel24Middle", cy::kTunnel24Middle, "ground"},
      {"kTunnel24Outside", cy::kTunnel24Outside, "ground"},
      {"kThinWallInside", cy::kThinWallInside, "ground"},
      {"kThinWallOutside", cy::kThinWallOutside, "ground"},
      {"kOneSidedWallInside", cy::kOneSidedWallInside, "ground"},
      {"kOneSidedWallOutside", cy::kOneSidedWallOutside, "ground"},
      {"kRamp15Foot", cy::kRamp15Foot, "ground"},
      {"kRamp15Middle", cy::kRamp15Middle, "ramp_15deg"},
      {"kRamp15Top", cy::kRamp15Top, "landing_15deg"},
      {"kRamp25Foot", cy::kRamp25Foot, "ground"},
      {"kRamp25Middle", cy::kRamp25Middle, "ramp_25deg"},
      {"kRamp25Top", cy::kRamp25Top, "landing_25deg"},
      {"kRamp35Foot", cy::kRamp35Foot, "ground"},
      {"kRamp35Middle", cy::kRamp35Middle, "ramp_35deg"},
      {"kRamp35Top", cy::kRamp35Top, "landing_35deg"},
      {"kStep04Top", cy::kStep04Top, "step_0.4m"},
      {"kStep04Beside", cy::kStep04Beside, "ground"},
      {"kStep07Top", cy::kStep07Top, "step_0.7m"},
      {"kStep07Beside", cy::kStep07Beside, "ground"},
      {"kExcludedCentre", cy::kExcludedCentre, "nav_exclude"},
      {"kBesideExcluded", cy::kBesideExcluded, "ground"},
      {"kWaterCentre", cy::kWaterCentre, "water"},
      {"kBesideWater", cy::kBesideWater, "ground"},
      {"kStairsFoot", cy::kStairsFoot, "ground"},
      {"kStairsTop", cy::kStairsTop, "upper_slab_b"},
      {"kUpperB", cy::kUpperB, "upper_slab_b"},
      {"kOnBridge", cy::kOnBridge, "bridge"},
      {"kUnderBridge", cy::kUnderBridge, "ground"},
      {"kWalkwayNorth", cy::kWalkwayNorth, "ground"},
      {"kWalkwaySouth", cy::kWalkwaySouth, "ground"},
      {"kUpperA", cy::kUpperA, "upper_slab_a"},
      {"kBelowHole", cy::kBelowHole, "ground"},
      {"kUnderSlabA", cy::kUnderSlabA, "ground"},
  };
  return points;
}

/// Horizontal distance from `p` along `direction` to the first surface at height `y`.
double reach(const Point3& p, double y, lg::V3 direction) {
  const auto hit = lg::castRay(courtyard(), {p.x, y, p.z}, direction);
  return hit ? hit->distance : 1e9;
}

}  // namespace

TEST_CASE("levelgen: each layout floor point lies on its node's up-facing surface", "[bake][samples][levelgen]") {
  for (const FloorPoint& entry : floorPoints()) {
    INFO(entry.what << " expected on " << entry.node);
    const auto hit = surfaceUnder(entry.point);
    REQUIRE(hit.has_value());
    CHECK(hit->node == entry.node);
    CHECK(hit->distance == Approx(kProbeM).margin(1e-3));  // the surface is at the point's y
    CHECK(hit->normal.y > 0.8);                            // facing up (ramps tilt by up to 35 deg)
  }
}

TEST_CASE("levelgen: the hole and the excluded platform leave nothing behind", "[bake][samples][levelgen]") {
  // Through the hole in slab A the first surface is the ground 3 m below.
  const auto throughHole = surfaceUnder(cy::kHoleCentre);
  REQUIRE(throughHole.has_value());
  CHECK(throughHole->node == "ground");
  CHECK(throughHole->distance == Approx(kProbeM + cy::kUpperFloorY).margin(1e-3));
  CHECK_FALSE(ceilingOver(cy::kBelowHole).has_value());  // open sky through the hole
  // The excluded platform fills a hole in the ground: without it there is nothing underneath.
  CHECK_FALSE(surfaceUnder(cy::kExcludedCentre, "nav_exclude").has_value());
  // The pool is flush with the ground.
  CHECK(surfaceHeight(cy::kWaterCentre) == Approx(surfaceHeight(cy::kBesideWater)).margin(1e-6));
}

TEST_CASE("levelgen: ceilings over the tunnels and under the bridge are where the layout says", "[bake][samples][levelgen]") {
  const auto low = ceilingOver(cy::kTunnel15Middle);
  REQUIRE(low.has_value());
  CHECK(low->node == "tunnel_1.5m");
  CHECK(low->distance + 0.01 == Approx(cy::kTunnelLowHeightM).margin(1e-4));
  const auto high = ceilingOver(cy::kTunnel24Middle);
  REQUIRE(high.has_value());
  CHECK(high->node == "tunnel_2.4m");
  CHECK(high->distance + 0.01 == Approx(cy::kTunnelHighHeightM).margin(1e-4));
  const auto bridge = ceilingOver(cy::kUnderBridge);
  REQUIRE(bridge.has_value());
  CHECK(bridge->node == "bridge");
  CHECK(bridge->distance + 0.01 == Approx(cy::kUnderSlabClearanceM).margin(1e-4));
  CHECK(bridge->distance + 0.01 > 2.4);
  const auto slab = ceilingOver(cy::kUnderSlabA);
  REQUIRE(slab.has_value());
  CHECK(slab->node == "upper_slab_a");
  CHECK(slab->distance + 0.01 > 2.4);
  CHECK_FALSE(ceilingOver(cy::kCourtyardCentre).has_value());
}

TEST_CASE("levelgen: the tunnel roofs have no flat top", "[bake][samples][levelgen]") {
  for (const Point3& middle : {cy::kTunnel15Middle, cy::kTunnel24Middle}) {
    for (const double dx : {-1.2, -0.6, 0.0, 0.6, 1.2}) {
      const auto hit = lg::castRay(courtyard(), {middle.x + dx, 10.0, middle.z}, {0, -1, 0});
      REQUIRE(hit.has_value());
      CHECK(hit->normal.y < std::cos(55.0 * 3.14159265358979 / 180.0));  // steeper than any max slope
      CHECK(10.0 - hit->distance > cy::kWallHeightM - 1e-4);
    }
  }
}

TEST_CASE("levelgen: doorways have their clear widths", "[bake][samples][levelgen]") {
  const double y = 1.0;
  const Point3 narrow{cy::kDoor08Inside.x, 0, cy::kRoomSouthWallZ};
  CHECK(reach(narrow, y, {-1, 0, 0}) + reach(narrow, y, {1, 0, 0}) == Approx(cy::kDoorwayNarrowM).margin(1e-4));
  const Point3 wide{cy::kDoor16Inside.x, 0, cy::kRoomSouthWallZ};
  CHECK(reach(wide, y, {-1, 0, 0}) + reach(wide, y, {1, 0, 0}) == Approx(cy::kDoorwayWideM).margin(1e-4));
  for (const Point3& tunnel : {Point3{cy::kTunnel15Middle}, Point3{cy::kTunnel24Middle}}) {
    CHECK(reach(tunnel, y, {-1, 0, 0}) + reach(tunnel, y, {1, 0, 0}) == Approx(cy::kTunnelClearWidthM).margin(1e-4));
  }
}

TEST_CASE("levelgen: each room's feature is the only thing between its two points", "[bake][samples][levelgen]") {
  struct Pair {
    Point3 inside, outside;
    const char* blocker;  // node hit at 1 m height going from inside to outside, "" for none
  };
  const Pair pairs[] = {
      {cy::kDoor08Inside, cy::kDoor08Outside, ""},        {cy::kDoor16Inside, cy::kDoor16Outside, ""},
      {cy::kTunnel15Inside, cy::kTunnel15Outside, ""},    {cy::kTunnel24Inside, cy::kTunnel24Outside, ""},
      {cy::kThinWallInside, cy::kThinWallOutside, "wall_5cm"},
      {cy::kOneSidedWallInside, cy::kOneSidedWallOutside, "wall_one_sided"},
  };
  for (const Pair& pair : pairs) {
    INFO("inside x = " << pair.inside.x);
    const double length = pair.outside.z - pair.inside.z;
    const auto forward = lg::castRay(courtyard(), at(pair.inside, 1.0), {0, 0, 1}, length);
    const auto backward = lg::castRay(courtyard(), at(pair.outside, 1.0), {0, 0, -1}, length);
    if (std::string(pair.blocker).empty()) {
      CHECK_FALSE(forward.has_value());
      CHECK_FALSE(backward.has_value());
    } else {
      REQUIRE(forward.has_value());
      REQUIRE(backward.has_value());
      CHECK(forward->node == pair.blocker);
      CHECK(backward->node == pair.blocker);
    }
    // Each room is closed to the east and west at 1 m by walls.
    CHECK(reach(pair.inside, 1.0, {-1, 0, 0}) < cy::kRoomWidthM);
    CHECK(reach(pair.inside, 1.0, {1, 0, 0}) < cy::kRoomWidthM);
  }
  // The thin wall is 5 cm thick: rays from both sides stop 5 cm apart.
  const auto north = lg::castRay(courtyard(), at(cy::kThinWallInside, 1.0), {0, 0, 1});
  const auto south = lg::castRay(courtyard(), at(cy::kThinWallOutside, 1.0), {0, 0, -1});
  REQUIRE((north && south));
  const double gap = (cy::kThinWallOutside.z - cy::kThinWallInside.z) - north->distance - south->distance;
  CHECK(gap == Approx(cy::kThinWallThicknessM).margin(1e-4));
}

TEST_CASE("levelgen: stairs rise 0.2 m a step from the ground to slab B", "[bake][samples][levelgen]") {
  const double x = (cy::kStairsRect.minX + cy::kStairsRect.maxX) / 2;
  double previous = 0.0;
  for (int k = 1; k <= cy::kStairSteps; ++k) {
    const double z = cy::kStairsRect.minZ + cy::kStairTreadM * (k - 0.5);
    const auto hit = lg::castRay(courtyard(), {x, 10.0, z}, {0, -1, 0});
    REQUIRE(hit.has_value());
    const double height = 10.0 - hit->distance;
    CHECK(height - previous == Approx(cy::kStairRiserM).margin(1e-4));
    previous = height;
  }
  CHECK(previous == Approx(cy::kUpperFloorY).margin(1e-4));
}

TEST_CASE("levelgen: step platforms and ramp landings stand at their heights", "[bake][samples][levelgen]") {
  CHECK(surfaceHeight(cy::kStep04Top) - surfaceHeight(cy::kStep04Beside) == Approx(cy::kStep04HeightM).margin(1e-4));
  CHECK(surfaceHeight(cy::kStep07Top) - surfaceHeight(cy::kStep07Beside) == Approx(cy::kStep07HeightM).margin(1e-4));
  // Each landing is a tower: seen from the north, south and east, at the foot and just under its
  // top, its sides are full-height walls; only its west side meets the ramp.
  const std::pair<Point3, const char*> landings[] = {
      {cy::kRamp15Top, "landing_15deg"}, {cy::kRamp25Top, "landing_25deg"}, {cy::kRamp35Top, "landing_35deg"}};
  const lg::V3 inwards[] = {{0, 0, 1}, {0, 0, -1}, {-1, 0, 0}};
  for (const auto& [top, node] : landings) {
    for (const lg::V3& direction : inwards) {
      for (const double y : {0.1, cy::kUpperFloorY - 0.1}) {
        INFO(node << " from direction (" << direction.x << ", " << direction.z << ") at y " << y);
        const lg::V3 origin{top.x - 3.0 * direction.x, y, top.z - 3.0 * direction.z};
        const auto hit = lg::castRay(courtyard(), origin, direction, 3.0);
        REQUIRE(hit.has_value());
        CHECK(hit->node == node);
        CHECK(hit->distance == Approx(cy::kLandingLengthM / 2).margin(1e-4));
      }
    }
  }
}

TEST_CASE("levelgen: no floor is enclosed inside a solid under a walkable-height ceiling", "[bake][samples][levelgen]") {
  CHECK(lg::enclosedFloorColumns(courtyard(), cy::kGround.maxX, cy::kGround.maxZ) == 0);
}
