/// @file e2e_recast_quality_test.cpp
/// Quality against Recast (docs/benchmarks.md, Against the targets): each of the five levels in
/// ../shared/levels baked with the recast-demo preset has a walkable area within 3 % of Detour's
/// walkable_area_xz_m2 and a polygon count within 0.5x .. 2x of Detour's. Skipped with a warning
/// when ../shared is absent.

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <fstream>

#include "e2e_support.h"
#include "test_paths.h"

namespace {

struct DetourReference {
  double walkableAreaM2 = 0;
  int64_t polygons = 0;
};

DetourReference readReference(const std::filesystem::path& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  const nlohmann::json json = nlohmann::json::parse(in);
  return {json.at("detour").at("walkable_area_xz_m2").get<double>(), json.at("detour").at("polygons").get<int64_t>()};
}

void checkAgainstRecast(const std::string& level, const std::string& file) {
  const std::optional<std::filesystem::path> shared = nav::test::sharedDir();
  if (!shared) {
    WARN("skipped: ../shared absent");
    return;
  }
  const DetourReference reference = readReference(*shared / "reference" / (level + "_recastdemo.json"));
  const nav::Result<nav::bake::ImportedLevel> imported = nav::bake::importLevel(*shared / "levels" / file);
  REQUIRE(imported.ok());
  const nav::Result<nav::bake::BakeResult> baked =
      nav::bake::bakeLevel(imported.value().mesh, nav::recastDemoPreset(), {});
  REQUIRE(baked.ok());
  const nav::bake::BakeStats& stats = baked.value().stats;
  INFO(level << ": ours " << stats.walkableAreaM2 << " m2, " << stats.polygons << " polygons; Detour "
             << reference.walkableAreaM2 << " m2, " << reference.polygons << " polygons");
  CHECK(stats.walkableAreaM2 == Approx(reference.walkableAreaM2).epsilon(0.03));
  CHECK(2 * stats.polygons >= reference.polygons);
  CHECK(stats.polygons <= 2 * reference.polygons);
}

}  // namespace

TEST_CASE("recast quality: dungeon", "[bake][e2e][recast]") { checkAgainstRecast("dungeon", "dungeon.glb"); }
TEST_CASE("recast quality: nav_test", "[bake][e2e][recast]") { checkAgainstRecast("nav_test", "nav_test.glb"); }
TEST_CASE("recast quality: undulating", "[bake][e2e][recast]") { checkAgainstRecast("undulating", "undulating.glb"); }
TEST_CASE("recast quality: ctf_inyard", "[bake][e2e][recast]") { checkAgainstRecast("ctf_inyard", "ctf_inyard.glb"); }
TEST_CASE("recast quality: oa_dm5", "[bake][e2e][recast]") { checkAgainstRecast("oa_dm5", "oa_dm5.glb"); }
