/// @file waypoints_test.cpp
/// Waypoint nodes (docs/point-graphs.md, "From a level"): a 20 x 10 m floor with a wall block
/// across half of it and three waypoint markers, two hidden from each other by the wall and one
/// beyond its end that both see. The import finds them (not as geometry), the graph joins
/// exactly the pairs in sight, the runtime reads it back and routes round the wall through the
/// third, and navbake --graph-out writes the same file (and refuses a level without waypoints).

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "gltf_writer.h"
#include "levelgen_support.h"
#include "mesh.h"
#include "nav/bake/import.h"
#include "nav/bake/waypoint_graph.h"
#include "nav/runtime/point_graph.h"
#include "test_paths.h"

namespace {

/// The scene: floor, wall block x 9..11 z 0..6, markers waypoint_a (2, 2), waypoint_b (18, 2),
/// Waypoint.c (10, 8.5) as 0.2 m boxes on the floor, and a pillar whose name is no waypoint's.
nav::samples::Scene wallScene() {
  nav::samples::Scene scene;
  nav::samples::SceneNode floor;
  floor.name = "floor";
  nav::samples::addBox(floor.mesh, {{0, -0.2f, 0}, {20, 0, 10}});
  scene.nodes.push_back(floor);
  nav::samples::SceneNode wall;
  wall.name = "wall";
  nav::samples::addBox(wall.mesh, {{9, 0, 0}, {11, 3, 6}});
  scene.nodes.push_back(wall);
  const std::vector<std::pair<std::string, nav::samples::Vec3>> markers{
      {"waypoint_b", {18, 0, 2}}, {"waypoint_a", {2, 0, 2}}, {"Waypoint.c", {10, 0, 8.5f}}};
  for (const auto& [name, at] : markers) {
    nav::samples::SceneNode marker;
    marker.name = name;
    nav::samples::addBox(marker.mesh, {{at.x - 0.1f, at.y, at.z - 0.1f}, {at.x + 0.1f, at.y + 0.2f, at.z + 0.1f}});
    scene.nodes.push_back(marker);
  }
  nav::samples::SceneNode pillar;  // "pillar_waypoint" does not start with "waypoint": its box stays geometry
  pillar.name = "pillar_waypoint";
  nav::samples::addBox(pillar.mesh, {{15, 0, 8}, {15.5f, 2, 8.5f}});
  scene.nodes.push_back(pillar);
  return scene;
}

std::filesystem::path writeWallScene(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / "walls.glb";
  REQUIRE(nav::samples::writeFileAtomically(path, nav::samples::encodeGlb(wallScene())).ok());
  return path;
}

}  // namespace

TEST_CASE("waypoint nodes become a point graph joined where they see each other", "[bake][waypoints]") {
  const auto dir = nav::test::scratchDir("bake_waypoints");
  nav::Result<nav::bake::ImportedLevel> level = nav::bake::importLevel(writeWallScene(dir));
  REQUIRE(level.ok());
  const std::vector<nav::bake::Waypoint>& waypoints = level.value().mesh.waypoints;
  REQUIRE(waypoints.size() == 3);
  CHECK(waypoints[0].name == "Waypoint.c");  // sorted by name (bytes: upper case first)
  CHECK(waypoints[1].name == "waypoint_a");
  CHECK(waypoints[2].name == "waypoint_b");
  CHECK(waypoints[1].posM.x == Approx(2.0f));
  CHECK(waypoints[1].posM.y == Approx(0.0f).margin(1e-5));  // the marker's bottom
  CHECK(waypoints[1].posM.z == Approx(2.0f));
  CHECK(level.value().stats.markerTriangles == 3 * 12);
  // The markers are no geometry: floor, wall and the pillar are (3 boxes).
  CHECK(level.value().mesh.triangleCount() == 3 * 12);

  nav::Result<std::vector<std::pair<uint32_t, uint32_t>>> pairs =
      nav::bake::visibleWaypointPairs(level.value().mesh, {});
  REQUIRE(pairs.ok());
  CHECK(pairs.value() == std::vector<std::pair<uint32_t, uint32_t>>{{0, 1}, {0, 2}});  // a-b hidden by the wall

  nav::Result<std::string> json = nav::bake::waypointGraphJson(level.value().mesh, {});
  REQUIRE(json.ok());
  nav::Result<nav::runtime::PointGraph> graph = nav::runtime::PointGraph::fromJson(json.value(), "walls.json");
  REQUIRE(graph.ok());
  const uint32_t a = graph.value().nodeNamed("waypoint_a"), b = graph.value().nodeNamed("waypoint_b");
  REQUIRE(a < graph.value().nodeCount());
  nav::runtime::GraphQuery query(graph.value());
  std::vector<uint32_t> path;
  REQUIRE(query.findPath(a, b, {}, path).status == nav::runtime::QueryStatus::Ok);
  CHECK(path == std::vector<uint32_t>{a, graph.value().nodeNamed("Waypoint.c"), b});

  nav::bake::WaypointGraphParams short_;
  short_.maxEdgeM = 5;
  pairs = nav::bake::visibleWaypointPairs(level.value().mesh, short_);
  REQUIRE(pairs.ok());
  CHECK(pairs.value().empty());
  short_.liftM = 0;
  CHECK_FALSE(nav::bake::visibleWaypointPairs(level.value().mesh, short_).ok());
}

TEST_CASE("navbake --graph-out writes the waypoint graph, and refuses a level without waypoints",
          "[bake][waypoints][cli]") {
  const std::filesystem::path navbake = nav::test::binaryDir() / "cli" / "navbake";
  if (!std::filesystem::exists(navbake)) {
    WARN("skipped: navbake not built");
    return;
  }
  const auto dir = nav::test::scratchDir("bake_waypoints_cli");
  const std::filesystem::path input = writeWallScene(dir);
  const std::string run = "'" + navbake.string() + "' '" + input.string() + "' -o '" + (dir / "walls.nav").string() +
                          "' --graph-out '" + (dir / "walls.json").string() + "' --quiet 2> '" +
                          (dir / "err.txt").string() + "'";
  REQUIRE(std::system(run.c_str()) == 0);
  nav::Result<nav::runtime::PointGraph> graph = nav::runtime::PointGraph::fromFile((dir / "walls.json").string());
  REQUIRE(graph.ok());
  CHECK(graph.value().nodeCount() == 3);
  CHECK(graph.value().arcCount() == 4);  // two edges, both ways

  const std::filesystem::path bare = dir / "bare.glb";
  nav::samples::Scene scene = wallScene();
  scene.nodes.resize(2);  // floor and wall only
  REQUIRE(nav::samples::writeFileAtomically(bare, nav::samples::encodeGlb(scene)).ok());
  const std::string refused = "'" + navbake.string() + "' '" + bare.string() + "' -o '" + (dir / "bare.nav").string() +
                              "' --graph-out '" + (dir / "bare.json").string() + "' --quiet 2> '" +
                              (dir / "err.txt").string() + "'";
  const int status = std::system(refused.c_str());
  CHECK(WEXITSTATUS(status) == 2);
  std::ifstream err(dir / "err.txt");
  std::stringstream text;
  text << err.rdbuf();
  CHECK(text.str().find("bare.glb: --graph-out: the level has no waypoint nodes") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir / "bare.nav"));
  CHECK_FALSE(std::filesystem::exists(dir / "bare.json"));
}
