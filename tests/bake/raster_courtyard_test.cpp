/// @file raster_courtyard_test.cpp
/// samples/levels/courtyard.glb through import + the raster half (default paper config, one
/// tile over the whole level), probed at the test points of samples/levelgen/courtyard_layout.h:
/// walkable spans where the layout says so, nothing where it says "no polygon", and
/// connectivity through the span links exactly where an agent can pass.

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "courtyard_layout.h"
#include "nav/bake/import.h"
#include "raster_scene.h"
#include "test_paths.h"

namespace cy = nav::samples::courtyard;

namespace {

nav::Vec3 toVec(const nav::samples::Point3& p) {
  return {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)};
}

struct Courtyard {
  nav::bake::ImportedLevel level;
  nav::test::RasterizedScene raster;

  bool walkable(const nav::samples::Point3& p) const {
    return raster.walkable(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z));
  }
  bool connected(const nav::samples::Point3& a, const nav::samples::Point3& b) const {
    return raster.connected(toVec(a), toVec(b));
  }
};

/// Imports and rasterizes the courtyard once for every test case here.
const Courtyard* courtyard() {
  static const Courtyard* loaded = [] () -> const Courtyard* {
    const auto path = nav::test::samplePath("courtyard.glb");
    if (!std::filesystem::exists(path)) return nullptr;
    auto imported = nav::bake::importLevel(path);
    if (!imported.ok()) return nullptr;
    auto* c = new Courtyard{std::move(imported).value(), {}};
    nav::BakeConfig config;
    config.tileSizeCells = 512;  // one tile over the 42 m x 40 m level
    c->raster = nav::test::rasterize(c->level.mesh, config);
    return c;
  }();
  return loaded;
}

}  // namespace

TEST_CASE("courtyard: doorways, tunnels and walls", "[bake][raster][courtyard]") {
  const Courtyard* c = courtyard();
  if (c == nullptr) {
    WARN("skipped: samples/levels/courtyard.glb absent");
    return;
  }
  REQUIRE(c->raster.level);
  CHECK(c->walkable(cy::kDoor08Inside));
  CHECK(c->walkable(cy::kDoor08Outside));
  CHECK_FALSE(c->connected(cy::kDoor08Inside, cy::kDoor08Outside));  // 0.8 m < 2 x 0.5 m radius
  CHECK(c->connected(cy::kDoor16Inside, cy::kDoor16Outside));

  CHECK_FALSE(c->walkable(cy::kTunnel15Middle));
  CHECK_FALSE(c->connected(cy::kTunnel15Inside, cy::kTunnel15Outside));
  CHECK(c->walkable(cy::kTunnel24Middle));
  CHECK(c->connected(cy::kTunnel24Inside, cy::kTunnel24Outside));

  CHECK(c->walkable(cy::kThinWallInside));
  CHECK(c->walkable(cy::kThinWallOutside));
  CHECK_FALSE(c->connected(cy::kThinWallInside, cy::kThinWallOutside));
  CHECK(c->walkable(cy::kOneSidedWallInside));
  CHECK(c->walkable(cy::kOneSidedWallOutside));
  CHECK_FALSE(c->connected(cy::kOneSidedWallInside, cy::kOneSidedWallOutside));
}

TEST_CASE("courtyard: ramps and steps", "[bake][raster][courtyard]") {
  const Courtyard* c = courtyard();
  if (c == nullptr) {
    WARN("skipped: samples/levels/courtyard.glb absent");
    return;
  }
  CHECK(c->walkable(cy::kRamp15Middle));
  CHECK(c->connected(cy::kRamp15Foot, cy::kRamp15Top));
  CHECK(c->walkable(cy::kRamp25Middle));
  CHECK(c->connected(cy::kRamp25Foot, cy::kRamp25Top));
  CHECK_FALSE(c->walkable(cy::kRamp35Middle));
  CHECK(c->walkable(cy::kRamp35Top));
  CHECK_FALSE(c->connected(cy::kRamp35Foot, cy::kRamp35Top));

  CHECK(c->connected(cy::kStep04Beside, cy::kStep04Top));
  CHECK(c->walkable(cy::kStep07Top));
  CHECK_FALSE(c->connected(cy::kStep07Beside, cy::kStep07Top));
}

TEST_CASE("courtyard: excluded geometry, water area, upper storey", "[bake][raster][courtyard]") {
  const Courtyard* c = courtyard();
  if (c == nullptr) {
    WARN("skipped: samples/levels/courtyard.glb absent");
    return;
  }
  CHECK(c->level.stats.excluded > 0);
  CHECK_FALSE(c->walkable(cy::kExcludedCentre));
  CHECK_FALSE(c->walkable({cy::kExcludedCentre.x, 0.0, cy::kExcludedCentre.z}));
  CHECK(c->walkable(cy::kBesideExcluded));

  uint8_t waterId = 0;
  for (const nav::AreaName& area : c->level.mesh.areaNames) {
    if (area.name == "water") waterId = area.id;
  }
  REQUIRE(waterId >= 2);
  const auto water = c->raster.walkableSpanAt(6.0f, 0.0f, 34.0f);
  REQUIRE(water);
  CHECK(c->raster.field.areas[*water] == waterId);
  const auto beside = c->raster.walkableSpanAt(12.0f, 0.0f, 34.0f);
  REQUIRE(beside);
  CHECK(c->raster.field.areas[*beside] == nav::kAreaGround);

  CHECK(c->connected(cy::kStairsFoot, cy::kStairsTop));
  CHECK(c->connected(cy::kUpperB, cy::kOnBridge));
  CHECK(c->connected(cy::kOnBridge, cy::kUpperA));
  CHECK(c->walkable(cy::kUnderBridge));
  CHECK(c->connected(cy::kWalkwayNorth, cy::kWalkwaySouth));
  CHECK_FALSE(c->walkable(cy::kHoleCentre));
  CHECK(c->walkable(cy::kBelowHole));
  CHECK(c->walkable(cy::kUnderSlabA));
}
