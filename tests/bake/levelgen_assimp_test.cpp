/// @file levelgen_assimp_test.cpp
/// The committed levels as assimp (navbake's importer) reads them: node names, extras, winding,
/// closed outward solids, ramp angles, and the maze being a perfect maze.

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <numbers>
#include <queue>
#include <set>
#include <tuple>

#include "courtyard_layout.h"
#include "levelgen_support.h"
#include "test_paths.h"

namespace {

namespace lg = nav::test::levelgen;

const lg::Level& level(const std::string& name) {
  static std::map<std::string, lg::Level> cache;
  auto found = cache.find(name);
  if (found == cache.end()) {
    std::string error;
    std::optional<lg::Level> loaded = lg::importWithAssimp(nav::test::samplePath(name), &error);
    if (!loaded) FAIL("assimp cannot read " << name << ": " << error);
    found = cache.emplace(name, std::move(*loaded)).first;
  }
  return found->second;
}

/// Signed volume of a node's triangles (divergence theorem): positive when wound outwards.
double signedVolume(const lg::Level& lvl, const std::string& node) {
  double volume = 0;
  for (const lg::Triangle& t : lvl.triangles) {
    if (t.node != node) continue;
    volume += (t.a.x * (t.b.y * t.c.z - t.b.z * t.c.y) - t.a.y * (t.b.x * t.c.z - t.b.z * t.c.x) +
               t.a.z * (t.b.x * t.c.y - t.b.y * t.c.x)) / 6.0;
  }
  return volume;
}

using Key = std::tuple<double, double, double>;
Key key(const lg::V3& v) { return {v.x, v.y, v.z}; }

/// True when every directed edge of the node's triangles is matched by the reverse edge: each
/// solid is closed and consistently wound.
bool closed(const lg::Level& lvl, const std::string& node) {
  std::map<std::pair<Key, Key>, int> balance;
  for (const lg::Triangle& t : lvl.triangles) {
    if (t.node != node) continue;
    const lg::V3 corners[3] = {t.a, t.b, t.c};
    for (int i = 0; i < 3; ++i) {
      const Key from = key(corners[i]);
      const Key to = key(corners[(i + 1) % 3]);
      if (from < to) ++balance[{from, to}];
      else --balance[{to, from}];
    }
  }
  for (const auto& [edge, count] : balance) {
    if (count != 0) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("levelgen: courtyard.glb loads in assimp with its named nodes and extras", "[bake][samples][levelgen]") {
  const lg::Level& lvl = level("courtyard.glb");
  const std::set<std::string> names(lvl.nodeNames.begin(), lvl.nodeNames.end());
  for (const char* expected :
       {"ground", "water", "nav_exclude", "wall_5cm", "wall_one_sided", "ramp_15deg", "ramp_25deg", "ramp_35deg",
        "stairs", "bridge", "upper_slab_a", "upper_slab_b", "tunnel_1.5m", "tunnel_2.4m", "wall_doorway_0.8m",
        "wall_doorway_1.6m", "step_0.4m", "step_0.7m"}) {
    CHECK(names.count(expected) == 1);
  }
  CHECK(names.size() == lvl.nodeNames.size());  // no name twice
  REQUIRE(lvl.extras.count("water") == 1);
  CHECK(lvl.extras.at("water").at("nav_area") == "water");
  REQUIRE(lvl.extras.count("nav_exclude") == 1);
  CHECK(lvl.extras.at("nav_exclude").at("nav_exclude") == "true");
  CHECK(lvl.extras.size() == 2);  // nothing else is tagged
}

TEST_CASE("levelgen: every triangle's winding agrees with its normal", "[bake][samples][levelgen]") {
  for (const char* file : {"courtyard.glb", "maze.glb", "plaza.glb"}) {
    INFO(file);
    const lg::Level& lvl = level(file);
    REQUIRE_FALSE(lvl.triangles.empty());
    size_t disagreeing = 0;
    for (const lg::Triangle& t : lvl.triangles) {
      const lg::V3 n = lg::windingNormal(t);
      if (n.x * t.storedNormal.x + n.y * t.storedNormal.y + n.z * t.storedNormal.z < 0.999) ++disagreeing;
    }
    CHECK(disagreeing == 0);
  }
}

TEST_CASE("levelgen: every solid is closed and wound outwards", "[bake][samples][levelgen]") {
  for (const char* file : {"courtyard.glb", "maze.glb", "plaza.glb"}) {
    const lg::Level& lvl = level(file);
    for (const std::string& node : lvl.nodeNames) {
      if (node == "wall_one_sided") continue;  // a single quad on purpose
      INFO(file << " node " << node);
      CHECK(closed(lvl, node));
      CHECK(signedVolume(lvl, node) > 0);
    }
  }
  namespace cy = nav::samples::courtyard;
  const lg::Level& courtyard = level("courtyard.glb");
  // Minus the holes for the excluded platform, the pool, the stairs and each ramp with its landing.
  const double rampHoles = 3.0 * (cy::kRamp15RunM + cy::kRamp25RunM + cy::kRamp35RunM + 3 * cy::kLandingLengthM);
  const double groundArea = 42.0 * 40.0 - 6.0 * 6.0 - 8.0 * 8.0 - 3.0 * 4.5 - rampHoles;
  CHECK(signedVolume(courtyard, "ground") == Approx(groundArea * cy::kGroundThicknessM).epsilon(1e-5));
  CHECK(signedVolume(courtyard, "bridge") == Approx(8.0 * 3.0 * cy::kSlabThicknessM).epsilon(1e-5));
  CHECK(signedVolume(courtyard, "upper_slab_a") == Approx((14.0 * 12.0 - 16.0) * cy::kSlabThicknessM).epsilon(1e-5));
  // A wedge (half the box it sits in) on a 0.3 m foot block filling the hole in the ground.
  const double wedge = cy::kRamp25RunM * 3.0 * 3.0 / 2;
  CHECK(signedVolume(courtyard, "ramp_25deg") == Approx(wedge + cy::kRamp25RunM * 3.0 * cy::kGroundThicknessM).epsilon(1e-5));
}

TEST_CASE("levelgen: the one-sided wall is one quad facing the courtyard", "[bake][samples][levelgen]") {
  const lg::Level& lvl = level("courtyard.glb");
  size_t count = 0;
  for (const lg::Triangle& t : lvl.triangles) {
    if (t.node != "wall_one_sided") continue;
    ++count;
    CHECK(lg::windingNormal(t).z == Approx(1.0));
    CHECK(t.a.z == Approx(nav::samples::courtyard::kRoomSouthWallZ));
  }
  CHECK(count == 2);
}

TEST_CASE("levelgen: floors face +Y, each ramp rises at its angle, tunnel roofs are steep", "[bake][samples][levelgen]") {
  const lg::Level& lvl = level("courtyard.glb");
  const std::map<std::string, double> rampDegrees = {{"ramp_15deg", 15.0}, {"ramp_25deg", 25.0}, {"ramp_35deg", 35.0}};
  std::map<std::string, int> slopedFaces;
  for (const lg::Triangle& t : lvl.triangles) {
    const lg::V3 n = lg::windingNormal(t);
    if (n.y < 0.01) continue;  // walls and undersides
    const auto ramp = rampDegrees.find(t.node);
    if (t.node.rfind("tunnel_", 0) == 0 && n.y < 0.99) {
      CHECK(std::acos(n.y) * 180.0 / std::numbers::pi > 59.0);  // the tunnel roofs' steep gables
      continue;
    }
    if (ramp == rampDegrees.end()) {
      CHECK(n.y == Approx(1.0));  // every other up-facing face is level
      continue;
    }
    const double degrees = std::acos(n.y) * 180.0 / std::numbers::pi;
    CHECK(degrees == Approx(ramp->second).margin(0.01));
    CHECK(n.x < 0);  // rising towards +x
    ++slopedFaces[t.node];
  }
  CHECK(slopedFaces.size() == 3);
}

TEST_CASE("levelgen: the maze is a perfect maze from kStart to kGoal", "[bake][samples][levelgen]") {
  namespace mz = nav::samples::maze;
  const lg::Level& lvl = level("maze.glb");
  CHECK(lvl.nodeNames == std::vector<std::string>{"floor", "maze_walls"});
  CHECK(lvl.extras.empty());
  constexpr int n = mz::kGridCells;
  // Read the grid back from the geometry: a ray down through each cell centre hits a wall top
  // (2.5 m) or the floor (0 m).
  std::vector<bool> open(n * n);
  int openCells = 0;
  for (int z = 0; z < n; ++z) {
    for (int x = 0; x < n; ++x) {
      const lg::V3 origin{(x + 0.5) * mz::kCellSizeM, 10.0, (z + 0.5) * mz::kCellSizeM};
      const auto hit = lg::castRay(lvl, origin, {0, -1, 0});
      REQUIRE(hit.has_value());
      const double height = 10.0 - hit->distance;
      CHECK((std::abs(height) < 1e-4 || std::abs(height - mz::kWallHeightM) < 1e-4));
      open[z * n + x] = std::abs(height) < 1e-4;
      openCells += open[z * n + x] ? 1 : 0;
    }
  }
  // A perfect maze on 10 x 10 rooms: 100 rooms joined by exactly 99 carved walls.
  CHECK(openCells == 100 + 99);
  const int startX = static_cast<int>(mz::kStart.x / mz::kCellSizeM), startZ = static_cast<int>(mz::kStart.z / mz::kCellSizeM);
  const int goalX = static_cast<int>(mz::kGoal.x / mz::kCellSizeM), goalZ = static_cast<int>(mz::kGoal.z / mz::kCellSizeM);
  REQUIRE(open[startZ * n + startX]);
  REQUIRE(open[goalZ * n + goalX]);
  std::vector<int> steps(n * n, -1);
  std::queue<int> frontier;
  steps[startZ * n + startX] = 0;
  frontier.push(startZ * n + startX);
  while (!frontier.empty()) {
    const int cell = frontier.front();
    frontier.pop();
    const int neighbours[4] = {cell - 1, cell + 1, cell - n, cell + n};
    for (int next : neighbours) {
      if (next < 0 || next >= n * n || !open[next] || steps[next] >= 0) continue;
      steps[next] = steps[cell] + 1;
      frontier.push(next);
    }
  }
  int reached = 0;
  for (int s : steps) reached += s >= 0 ? 1 : 0;
  CHECK(reached == openCells);  // everything connected
  CHECK(steps[goalZ * n + goalX] > 36);  // longer than the 36-cell Manhattan distance: a real maze
}

TEST_CASE("levelgen: no maze floor is enclosed inside a wall block", "[bake][samples][levelgen]") {
  namespace mz = nav::samples::maze;
  std::string report;
  const double extent = mz::kCellSizeM * mz::kGridCells;
  CHECK(lg::enclosedFloorColumns(level("maze.glb"), extent, extent, &report) == 0);
  INFO(report.substr(0, 2000));
}
