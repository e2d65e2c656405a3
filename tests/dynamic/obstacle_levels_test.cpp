/// @file obstacle_levels_test.cpp
/// navbench obstacles' scenario (cli/navbench/obstacle_run.cpp) on the generated levels
/// (plaza, courtyard, maze) and the five ../shared levels (skipped with a message when absent):
/// boxes swinging on open ground for 30 frames at 30 Hz while a query thread runs, no path
/// through an obstacle of its snapshot, no failed query, and the original tiles back byte for
/// byte once every obstacle is removed. The shared levels take a few seconds each to bake, so
/// they are one test case each ([levels][shared]).

#include <catch2/catch.hpp>

#include "nav/dynamic/obstacle_world.h"
#include "obstacle_fixture.h"
#include "obstacle_run.h"

using namespace nav;

namespace {

void runLevel(const test::BakedLevel& level, int obstacles) {
  std::unique_ptr<runtime::NavMesh> mesh = test::loadMesh(level);
  dynamic::ObstacleWorld world(*mesh, dynamic::ObstacleConfig::fromHeader(level.file.header));
  std::vector<dynamic::ObstacleId> ids;
  const cli::ObstacleRunResult run = test::runSwings(*mesh, world, {obstacles, 30, 1, 1, 100}, ids);
  INFO(level.file.name << ": " << run.queries << " queries, " << run.tilesRebuilt << " tiles rebuilt");
  REQUIRE(run.status.ok());
  CHECK(run.publishes == 30);
  CHECK(run.failedQueries == 0);
  CHECK(run.pathsThroughObstacles == 0);
  for (const dynamic::ObstacleId& id : ids) REQUIRE(world.removeObstacle(id).ok());
  REQUIRE(world.flush().published);
  CHECK(test::matchesOriginal(*mesh, level));
}

void runShared(const std::string& name) {
  const test::BakedLevel* level = test::bakedShared(name);
  if (level == nullptr) {
    WARN("skipped: ../shared absent (" << name << ")");
    return;
  }
  runLevel(*level, 4);
}

}  // namespace

TEST_CASE("obstacles on the generated levels", "[dynamic][obstacles][levels]") {
  for (const char* name : {"plaza.glb", "courtyard.glb", "maze.glb"}) {
    SECTION(name) { runLevel(test::bakedSample(name), name == std::string("plaza.glb") ? 8 : 4); }
  }
}

TEST_CASE("obstacles on shared level dungeon", "[dynamic][obstacles][levels][shared]") { runShared("dungeon.glb"); }
TEST_CASE("obstacles on shared level nav_test", "[dynamic][obstacles][levels][shared]") { runShared("nav_test.glb"); }
TEST_CASE("obstacles on shared level undulating", "[dynamic][obstacles][levels][shared]") {
  runShared("undulating.glb");
}
TEST_CASE("obstacles on shared level ctf_inyard", "[dynamic][obstacles][levels][shared]") {
  runShared("ctf_inyard.glb");
}
TEST_CASE("obstacles on shared level oa_dm5", "[dynamic][obstacles][levels][shared]") { runShared("oa_dm5.glb"); }
