/// @file e2e_plaza_test.cpp
/// samples/levels/plaza.glb baked end to end with the paper and recast-demo presets: the walkable
/// area is the analytic one, nothing walkable is left on the wall top or the pillars, and the
/// whole ground is one island.

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <numbers>
#include <string>

#include "e2e_navmesh_probe.h"
#include "e2e_support.h"
#include "plaza_layout.h"
#include "test_paths.h"

namespace {

namespace pz = nav::samples::plaza;
using nav::test::ProbeMesh;

nav::Vec3 toVec(const nav::samples::Point3& p, double dy = 0) {
  return {static_cast<float>(p.x), static_cast<float>(p.y + dy), static_cast<float>(p.z)};
}

const nav::bake::ImportedLevel& plazaLevel() {
  static const nav::Result<nav::bake::ImportedLevel> level = nav::bake::importLevel(nav::test::samplePath("plaza.glb"));
  if (!level.ok()) FAIL("import of plaza.glb failed: " << level.error().message);
  return level.value();
}

nav::BakeConfig presetNamed(const std::string& preset) {
  return preset == "paper" ? nav::paperPreset() : nav::recastDemoPreset();
}

/// The plaza baked once per preset per test process.
const ProbeMesh& plazaMesh(const std::string& preset) {
  static std::map<std::string, ProbeMesh> cache;
  auto found = cache.find(preset);
  if (found == cache.end()) {
    const std::vector<uint8_t> bytes = nav::test::bakeToNavBytes(plazaLevel().mesh, presetNamed(preset));
    nav::Result<ProbeMesh> loaded = nav::test::loadProbeMesh(bytes);
    if (!loaded.ok()) FAIL("baked plaza does not decode: " << loaded.error().message);
    found = cache.emplace(preset, std::move(loaded).value()).first;
  }
  return found->second;
}

/// What an agent of radius r can stand on: the 100 m square shrunk by r along the walls, minus
/// each 2 m pillar grown by r (a square with rounded corners: s^2 + 4 s r + pi r^2).
double analyticWalkableAreaM2(double radiusM) {
  const double inner = 2 * pz::kGroundHalfSizeM - 2 * radiusM;
  const double s = pz::kPillarSizeM;
  const double pillarM2 = s * s + 4 * s * radiusM + std::numbers::pi * radiusM * radiusM;
  return inner * inner - pz::kPillarCount * pillarM2;
}

/// Length of the boundary of that walkable area, metres.
double analyticBoundaryM(double radiusM) {
  const double inner = 2 * pz::kGroundHalfSizeM - 2 * radiusM;
  return 4 * inner + pz::kPillarCount * (4 * pz::kPillarSizeM + 2 * std::numbers::pi * radiusM);
}

double walkableAreaM2(const ProbeMesh& mesh) {
  double area = 0;
  for (const nav::TileData& tile : mesh.tiles) area += nav::walkableAreaXZ(tile);
  return area;
}

size_t polygonCount(const ProbeMesh& mesh) {
  size_t count = 0;
  for (const nav::TileData& tile : mesh.tiles) count += tile.polys.size();
  return count;
}

/// Highest polygon or detail vertex of the whole mesh, metres.
float highestVertexY(const ProbeMesh& mesh) {
  float highest = -1e9f;
  for (const nav::TileData& tile : mesh.tiles) {
    for (const nav::Vec3& v : tile.verts) highest = std::max(highest, v.y);
    for (const nav::Vec3& v : tile.detailVerts) highest = std::max(highest, v.y);
  }
  return highest;
}

}  // namespace

TEST_CASE("plaza: the baked walkable area is the analytic one", "[bake][e2e][plaza]") {
  for (const char* preset : {"paper", "recast-demo"}) {
    const nav::BakeConfig config = presetNamed(preset);
    const double expected = analyticWalkableAreaM2(config.agentRadiusM);
    // Walls and pillars rasterize to whole cells and the contours are simplified to within
    // maxEdgeErrorCells, so the boundary may sit up to one cell either side of the analytic one:
    // boundary length x cell size (0.5 % of the area with 0.1 m cells, 1.5 % with 0.3 m cells).
    const double toleranceM2 = analyticBoundaryM(config.agentRadiusM) * config.cellSizeM;
    const double measured = walkableAreaM2(plazaMesh(preset));
    INFO(preset << ": measured " << measured << " m2, analytic " << expected << " m2, tolerance " << toleranceM2);
    CHECK(std::abs(measured - expected) <= toleranceM2);
  }
}

TEST_CASE("plaza: nothing walkable on the wall top or the pillars", "[bake][e2e][plaza]") {
  for (const char* preset : {"paper", "recast-demo"}) {
    INFO(preset);
    const nav::BakeConfig config = presetNamed(preset);
    REQUIRE(pz::kWallHeightM > config.agentClimbM);
    const ProbeMesh& mesh = plazaMesh(preset);
    CHECK(highestVertexY(mesh) < config.agentClimbM);  // every polygon lies on the ground
    const nav::samples::Point3 wallTops[] = {
        {50.25, 1.5, 0.0}, {-50.25, 1.5, 20.0}, {10.0, 1.5, 50.25}, {-50.25, 1.5, -50.25}};
    for (const nav::samples::Point3& top : wallTops) CHECK_FALSE(nav::test::polygonAt(mesh, toVec(top)).has_value());
    for (const nav::samples::Point3& centre : pz::kPillarCentres) {
      CHECK_FALSE(nav::test::polygonAt(mesh, toVec(centre, pz::kPillarEaveY), 2.0f).has_value());
      CHECK_FALSE(nav::test::polygonAt(mesh, toVec(centre)).has_value());  // nor in the footprint
    }
  }
}

TEST_CASE("plaza: the whole ground is one island", "[bake][e2e][plaza]") {
  for (const char* preset : {"paper", "recast-demo"}) {
    INFO(preset);
    const ProbeMesh& mesh = plazaMesh(preset);
    CHECK(nav::test::connected(mesh, toVec(pz::kNorthWestCorner), toVec(pz::kSouthEastCorner)));
    const auto start = nav::test::polygonAt(mesh, toVec(pz::kCentre));
    REQUIRE(start.has_value());
    CHECK(nav::test::reachableFrom(mesh, *start).size() == polygonCount(mesh));
  }
}
