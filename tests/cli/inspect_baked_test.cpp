/// @file inspect_baked_test.cpp
/// navinspect on real navbake output (samples/levels/courtyard.glb): info's totals agree with
/// its own tile list and with navbake's summary, and the export loads in assimp. Skips with a
/// warning when navbake is not built.

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include <cstdlib>
#include <regex>

#include "inspect_support.h"
#include "test_paths.h"

using namespace nav;
using nlohmann::json;

TEST_CASE("navinspect reads navbake's output of the courtyard sample", "[cli][inspect][baked]") {
  const auto navbake = test::binaryDir() / "cli" / "navbake";
  if (!std::filesystem::exists(navbake)) {
    WARN("skipped: navbake not built");
    return;
  }
  auto dir = test::scratchDir("inspect_baked");
  const auto nav = dir / "courtyard.nav";
  std::string bake;
  for (const std::string& part : {navbake.string(), test::samplePath("courtyard.glb").string(), std::string("-o"), nav.string()}) {
    bake.append("'").append(part).append("' ");
  }
  bake.append(">'").append((dir / "bake.txt").string()).append("' 2>&1");
  REQUIRE(std::system(bake.c_str()) == 0);
  const std::string summary = test::readText(dir / "bake.txt");

  test::ToolRun run = test::runNavinspect({"info", nav.string(), "--json"}, dir);
  REQUIRE(run.exitCode == 0);
  json j = json::parse(run.out);
  REQUIRE(j["tiles"].get<int>() > 0);
  CHECK(j["tile_list"].size() == j["tiles"].get<size_t>());
  uint64_t polygons = 0;
  double areaM2 = 0;
  for (const json& tile : j["tile_list"]) {
    polygons += tile["polygons"].get<uint64_t>();
    areaM2 += tile["walkable_area_m2"].get<double>();
  }
  CHECK(j["polygons"] == polygons);
  CHECK(j["walkable_area_m2"].get<double>() == Approx(areaM2));
  CHECK(j["polygons"].get<uint64_t>() > 10);
  CHECK(j["file_bytes"] == std::filesystem::file_size(nav));
  CHECK(j["areas"].size() >= 1);  // the courtyard tags water
  std::smatch match;
  if (std::regex_search(summary, match, std::regex(R"((\d+) polygons)"))) {
    CHECK(std::stoull(match[1]) == polygons);
  }

  const auto glb = dir / "courtyard.glb";
  REQUIRE(test::runNavinspect({"export", nav.string(), "-o", glb.string()}, dir).exitCode == 0);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(glb.string(), 0);
  REQUIRE(scene != nullptr);
  size_t tilesWithPolygons = 0;
  for (const json& tile : j["tile_list"]) tilesWithPolygons += tile["polygons"].get<int>() > 0;
  CHECK(scene->mNumMeshes == tilesWithPolygons);
}
