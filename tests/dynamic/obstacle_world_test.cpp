/// @file obstacle_world_test.cpp
/// ObstacleWorld on the baked plaza (samples/levels/plaza.glb: 100 m x 100 m of flat ground
/// round the origin, pillars on a 30 m circle): a box and a cylinder in open ground send paths
/// round their footprints, a move frees the old place and blocks the new one, removing every
/// obstacle puts back the original tiles byte for byte, stale ids and bad input change nothing,
/// the update interval bounds the publishes, and query threads never see a path through an
/// obstacle of their snapshot while 8 obstacles move ([concurrency]).

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "nav/dynamic/obstacle_world.h"
#include "obstacle_fixture.h"
#include "obstacle_run.h"

using namespace nav;
using namespace nav::dynamic;
using nav::runtime::NavQuery;
using nav::runtime::PathCorner;

namespace {

constexpr Vec3 kCubeHalf{0.5f, 0.5f, 0.5f};  ///< a 1 m cube

const test::BakedLevel& plaza() { return test::bakedSample("plaza.glb"); }

ObstacleConfig plazaConfig(double intervalS = 0) {
  ObstacleConfig config = ObstacleConfig::fromHeader(plaza().file.header);
  config.updateIntervalS = intervalS;
  return config;
}

/// A cube standing on the plaza's ground (top at y = 0) centred on (x, z).
ObstaclePose onGround(float x, float z, float yawRad = 0) { return {{x, 0.5f, z}, yawRad}; }

bool crossesAny(const std::vector<PathCorner>& corners, const std::vector<Footprint>& footprints) {
  return cli::pathCrosses(corners, footprints);
}

}  // namespace

TEST_CASE("a box in open ground: the path goes round its grown footprint", "[dynamic][obstacles]") {
  std::unique_ptr<runtime::NavMesh> mesh = test::loadMesh(plaza());
  ObstacleWorld world(*mesh, plazaConfig());
  NavQuery query(*mesh);
  const Vec3 west{-8, 0, 0.2f}, east{8, 0, -0.2f};
  const Footprint box = obstacleFootprint(ObstacleShape::box({1, 0.5f, 2}), onGround(0, 0, 0.3f), {0.5f, 2.0f});
  REQUIRE(crossesAny(test::straightPath(query, west, east), {box}));  // straight across before
  Result<ObstacleId> id = world.addObstacle(ObstacleShape::box({1, 0.5f, 2}), onGround(0, 0, 0.3f));
  REQUIRE(id.ok());
  CHECK(world.pending());
  const UpdateStats stats = world.flush();
  INFO((stats.status.ok() ? std::string() : stats.status.error().message));
  REQUIRE(stats.status.ok());
  CHECK(stats.published);
  CHECK(stats.tilesRebuilt >= 1);
  CHECK(stats.version == mesh->version());
  bool complete = false;
  const std::vector<PathCorner> around = test::straightPath(query, west, east, &complete);
  CHECK(complete);
  CHECK(around.size() > 2);
  CHECK_FALSE(crossesAny(around, world.footprints()));
  CHECK_FALSE(test::walkableAt(query, {0, 0, 0}));
  CHECK(test::walkableAt(query, {0, 0, 4}));
}

TEST_CASE("a cylinder cuts a 12-gon of radius + agent radius", "[dynamic][obstacles]") {
  std::unique_ptr<runtime::NavMesh> mesh = test::loadMesh(plaza());
  ObstacleWorld world(*mesh, plazaConfig());
  NavQuery query(*mesh);
  REQUIRE(world.addObstacle(ObstacleShape::cylinder(1.0f, 2.0f), {{5, 1.0f, 5}, 0}).ok());
  REQUIRE(world.flush().published);
  REQUIRE(world.footprints().size() == 1);
  CHECK(world.footprints()[0].outline.size() == kCylinderSides);
  CHECK(world.footprints()[0].minYM == Approx(-2.0f));  // bottom 0 - agent height 2
  CHECK(world.footprints()[0].maxYM == Approx(2.0f));
  bool complete = false;
  const std::vector<PathCorner> around = test::straightPath(query, {0, 0, 5}, {10, 0, 5}, &complete);
  CHECK(complete);
  CHECK_FALSE(crossesAny(around, world.footprints()));
  CHECK_FALSE(test::walkableAt(query, {5, 0, 5}));
}

TEST_CASE("moving a box frees its old place and blocks the new one, in one recut", "[dynamic][obstacles]") {
  std::unique_ptr<runtime::NavMesh> mesh = test::loadMesh(plaza());
  ObstacleWorld world(*mesh, plazaConfig());
  NavQuery query(*mesh);
  Result<ObstacleId> id = world.addObstacle(ObstacleShape::box(kCubeHalf), onGround(0, 0));
  REQUIRE(id.ok());
  REQUIRE(world.flush().published);
  REQUIRE_FALSE(test::walkableAt(query, {0, 0, 0}));
  const uint64_t before = mesh->version();
  REQUIRE(world.moveObstacle(id.value(), onGround(12, 12)).ok());
  const UpdateStats moved = world.flush();
  REQUIRE(moved.published);
  CHECK(mesh->version() == before + 1);  // one publish for the old and the new tiles
  CHECK(test::walkableAt(query, {0, 0, 0}));
  CHECK_FALSE(test::walkableAt(query, {12, 0, 12}));
  bool complete = false;
  CHECK_FALSE(crossesAny(test::straightPath(query, {4, 0, 12}, {20, 0, 12}, &complete), world.footprints()));
  CHECK(complete);
  CHECK(test::straightPath(query, {-4, 0, 0}, {4, 0, 0}).size() == 2);  // straight again
}

TEST_CASE("removing every obstacle puts back the original tiles, byte for byte", "[dynamic][obstacles]") {
  std::unique_ptr<runtime::NavMesh> mesh = test::loadMesh(plaza());
  ObstacleWorld world(*mesh, plazaConfig());
  const TileGrid& grid = mesh->params().grid;
  const float seamX = grid.originX + grid.tileSizeM * static_cast<float>(grid.tilesX / 2);  // a tile edge
  const float seamZ = grid.originZ + grid.tileSizeM * static_cast<float>(grid.tilesZ / 2);
  std::vector<ObstacleId> ids;
  for (const ObstaclePose& pose : {onGround(seamX, seamZ, 0.5f), onGround(-20, 10), onGround(10, -20)}) {
    Result<ObstacleId> id = world.addObstacle(ObstacleShape::box(kCubeHalf), pose);
    REQUIRE(id.ok());
    ids.push_back(id.value());
  }
  Result<ObstacleId> cylinder = world.addObstacle(ObstacleShape::cylinder(0.8f, 1.5f), {{seamX, 0.75f, seamZ + 1}, 0});
  REQUIRE(cylinder.ok());
  ids.push_back(cylinder.value());
  const UpdateStats added = world.flush();
  REQUIRE(added.published);
  CHECK(added.tilesRebuilt >= 4);  // the seam obstacle alone touches the 4 tiles round the corner
  CHECK_FALSE(test::matchesOriginal(*mesh, plaza()));
  const ObstacleMemory memory = world.memory();
  CHECK(memory.obstacles == 4);
  CHECK(memory.cutTileBytes > 0);
  CHECK(memory.bytesPerObstacle() > 0);
  REQUIRE(world.moveObstacle(ids[1], onGround(-21, 11)).ok());
  REQUIRE(world.flush().published);
  for (const ObstacleId& id : ids) REQUIRE(world.removeObstacle(id).ok());
  REQUIRE(world.flush().published);
  CHECK(test::matchesOriginal(*mesh, plaza()));
  CHECK(world.memory().tilesHeld == 0);
  CHECK(world.obstacleCount() == 0);
}

TEST_CASE("a removed obstacle's id is stale: rejected, nothing changes", "[dynamic][obstacles]") {
  std::unique_ptr<runtime::NavMesh> mesh = test::loadMesh(plaza());
  ObstacleWorld world(*mesh, plazaConfig());
  Result<ObstacleId> first = world.addObstacle(ObstacleShape::box(kCubeHalf), onGround(0, 0));
  REQUIRE(first.ok());
  REQUIRE(world.removeObstacle(first.value()).ok());
  REQUIRE(world.flush().published);
  const uint64_t version = mesh->version();
  CHECK_FALSE(world.contains(first.value()));
  CHECK_FALSE(world.removeObstacle(first.value()).ok());
  const Status move = world.moveObstacle(first.value(), onGround(5, 5));
  REQUIRE_FALSE(move.ok());
  CHECK(move.error().message.find("stale") != std::string::npos);
  CHECK_FALSE(world.pending());
  Result<ObstacleId> second = world.addObstacle(ObstacleShape::box(kCubeHalf), onGround(3, 3));
  REQUIRE(second.ok());
  CHECK(second.value().index == first.value().index);            // the slot is reused ...
  CHECK(second.value().generation != first.value().generation);  // ... under a new generation
  CHECK_FALSE(world.removeObstacle(first.value()).ok());
  CHECK(world.contains(second.value()));
  CHECK_FALSE(world.moveObstacle(ObstacleId{}, onGround(1, 1)).ok());  // the null id
  CHECK(mesh->version() == version);
}

TEST_CASE("bad obstacles and poses are rejected with nothing changed", "[dynamic][obstacles]") {
  std::unique_ptr<runtime::NavMesh> mesh = test::loadMesh(plaza());
  ObstacleWorld world(*mesh, plazaConfig());
  Result<ObstacleId> kept = world.addObstacle(ObstacleShape::box(kCubeHalf), onGround(0, 0));
  REQUIRE(kept.ok());
  REQUIRE(world.flush().published);
  const uint64_t version = mesh->version();
  const Footprint keptFootprint = *world.footprint(kept.value());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const std::vector<std::pair<ObstacleShape, ObstaclePose>> bad = {
      {ObstacleShape::box(kCubeHalf), {{nan, 0.5f, 0}, 0}},
      {ObstacleShape::box(kCubeHalf), {{0, inf, 0}, 0}},
      {ObstacleShape::box(kCubeHalf), {{0, 0.5f, 0}, nan}},
      {ObstacleShape::box({0, 0.5f, 0.5f}), onGround(5, 5)},
      {ObstacleShape::box({0.5f, -1, 0.5f}), onGround(5, 5)},
      {ObstacleShape::box({0.5f, nan, 0.5f}), onGround(5, 5)},
      {ObstacleShape::cylinder(0, 1), onGround(5, 5)},
      {ObstacleShape::cylinder(1, -1), onGround(5, 5)},
      {ObstacleShape::cylinder(inf, 1), onGround(5, 5)},
      {ObstacleShape::box({60, 0.5f, 0.5f}), onGround(0, 0)},  // wider than the 101 m level
      {ObstacleShape::cylinder(55, 1), onGround(0, 0)},        // deeper and wider
      {ObstacleShape::box(kCubeHalf), onGround(1000, 1000)},   // touches no tile
      {ObstacleShape::box(kCubeHalf), {{0, 500, 0}, 0}},       // far above every layer
  };
  for (const auto& [shape, pose] : bad) {
    INFO("pose " << pose.centerM.x << ", " << pose.centerM.y << ", " << pose.centerM.z << " yaw " << pose.yawRad);
    Result<ObstacleId> added = world.addObstacle(shape, pose);
    REQUIRE_FALSE(added.ok());
    CHECK(added.error().kind == ErrorKind::InvalidInput);
    CHECK_FALSE(added.error().message.empty());
    if (shape.kind == ShapeKind::Box && shape.halfExtentsM.x == kCubeHalf.x && shape.halfExtentsM.y == kCubeHalf.y) {
      CHECK_FALSE(world.moveObstacle(kept.value(), pose).ok());  // the same pose as a move
    }
  }
  CHECK_FALSE(world.pending());
  CHECK(world.obstacleCount() == 1);
  CHECK(world.footprint(kept.value())->outline == keptFootprint.outline);
  CHECK_FALSE(world.flush().published);
  CHECK(world.update(1.0).version == version);
  CHECK(mesh->version() == version);
  ObstacleConfig badConfig = plazaConfig();
  badConfig.agentRadiusM = nan;
  ObstacleWorld badWorld(*mesh, badConfig);
  CHECK_FALSE(badWorld.addObstacle(ObstacleShape::box(kCubeHalf), onGround(5, 5)).ok());
  CHECK(mesh->version() == version);
}

/// Publishes when moving one cube every 1/60 s for 1 s (frames 1 .. 60) with `intervalS`.
int publishesIn60Frames(double intervalS) {
  std::unique_ptr<runtime::NavMesh> mesh = test::loadMesh(plaza());
  ObstacleWorld world(*mesh, plazaConfig(intervalS));
  Result<ObstacleId> id = world.addObstacle(ObstacleShape::box(kCubeHalf), onGround(0, 0));
  REQUIRE(id.ok());
  REQUIRE(world.update(0.0).published);  // the first update applies at once
  int publishes = 0;
  for (int frame = 1; frame <= 60; ++frame) {
    REQUIRE(world.moveObstacle(id.value(), onGround(0.05f * static_cast<float>(frame), 0)).ok());
    const UpdateStats stats = world.update(frame / 60.0);
    publishes += stats.published ? 1 : 0;
  }
  return publishes;
}

TEST_CASE("the update interval: pending changes are applied at most once per interval", "[dynamic][obstacles]") {
  // The rule: apply when now - last apply >= updateIntervalS; from t = 0, with frames at k/60,
  // every 6th frame (0.1 s) applies: frames 6, 12, ..., 60.
  CHECK(publishesIn60Frames(0.1) == 10);
  CHECK(publishesIn60Frames(0.0) == 60);
  CHECK(publishesIn60Frames(0.25) == 4);  // frames 15, 30, 45, 60
}

TEST_CASE("query threads never see a path through an obstacle of their snapshot while 8 obstacles move",
          "[dynamic][obstacles][concurrency]") {
  std::unique_ptr<runtime::NavMesh> mesh = test::loadMesh(plaza());
  ObstacleWorld world(*mesh, plazaConfig());
  std::vector<ObstacleId> ids;
  const cli::ObstacleRunResult run = test::runSwings(*mesh, world, {8, 60, 2, 2, 200}, ids);
  REQUIRE(run.status.ok());
  CHECK(run.updates == 120);
  CHECK(run.publishes == 120);
  CHECK(run.queries >= 400);
  CHECK(run.failedQueries == 0);
  CHECK(run.pathsThroughObstacles == 0);
  for (const ObstacleId& id : ids) REQUIRE(world.removeObstacle(id).ok());
  REQUIRE(world.flush().published);
  CHECK(test::matchesOriginal(*mesh, plaza()));
}

TEST_CASE("a path round a footprint's corner on a tile corner turns there", "[dynamic][obstacles][straight_path]") {
  // The box straddles the corner of 4 tiles; the corridor from the south-east to the north-west
  // enters the cut north tile through a cross-tile portal whose end lies a hair (1e-6 m) from
  // the previous portal's: the funnel's apex. The funnel once kept that hair-long side as its
  // left boundary (its direction was rounding noise) and cut straight across the footprint.
  std::unique_ptr<runtime::NavMesh> mesh = test::loadMesh(plaza());
  ObstacleWorld world(*mesh, plazaConfig());
  NavQuery query(*mesh);
  REQUIRE(world.addObstacle(ObstacleShape::box(kCubeHalf), onGround(-0.1373165f, -0.2419884f)).ok());
  REQUIRE(world.flush().published);
  bool complete = false;
  const std::vector<PathCorner> path =
      test::straightPath(query, {13.2379627f, 0, -5.6588640f}, {-47.5718536f, 0, 23.9753170f}, &complete);
  CHECK(complete);
  CHECK_FALSE(crossesAny(path, world.footprints()));
}

TEST_CASE("segmentCrossesFootprint: inside the shrunk outline in XZ, at a height the footprint blocks",
          "[dynamic][obstacles][footprint]") {
  // A 1 m cube on the ground at the origin for an agent of 0.5 x 2 m: x, z in [-1, 1], y in [-2, 1].
  const Footprint cube = obstacleFootprint(ObstacleShape::box(kCubeHalf), onGround(0, 0), {0.5f, 2.0f});
  REQUIRE(cube.outline.size() == 4);
  CHECK(cube.minYM == Approx(-2.0f));
  CHECK(cube.maxYM == Approx(1.0f));
  CHECK(segmentCrossesFootprint({-3, 0, 0}, {3, 0, 0}, cube, 0.02f));              // straight through
  CHECK_FALSE(segmentCrossesFootprint({-3, 0, 1}, {3, 0, 1}, cube, 0.02f));        // along its edge
  CHECK_FALSE(segmentCrossesFootprint({-3, 0, 1.5f}, {3, 0, 1.5f}, cube, 0.02f));  // beside it
  CHECK_FALSE(segmentCrossesFootprint({-3, 0, 0}, {-1.01f, 0, 0}, cube, 0.02f));   // stops short
  CHECK(segmentCrossesFootprint({0, 0, 0}, {0.1f, 0, 0}, cube, 0.02f));            // wholly inside
  CHECK_FALSE(segmentCrossesFootprint({-3, 3, 0}, {3, 3, 0}, cube, 0.02f));        // a storey above
  CHECK_FALSE(segmentCrossesFootprint({-3, -3, 0}, {3, -3, 0}, cube, 0.02f));      // far below
  // A ramp from the ground at x = -9 to y = 3 at x = 3: over the footprint it is at y 2 .. 2.5.
  CHECK_FALSE(segmentCrossesFootprint({-9, 0, 0}, {3, 3, 0}, cube, 0.02f));
  // The same ramp the other way round, low over the footprint (y 0.5 .. 1): it crosses.
  CHECK(segmentCrossesFootprint({-3, 0, 0}, {9, 3, 0}, cube, 0.02f));
}
