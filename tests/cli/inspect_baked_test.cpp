/// @file inspect_baked_test.cpp
/// navinspect on real navbake output (samples/levels/courtyard.glb): info's totals agree with
/// its own tile list and with navbake's summary, and the export loads in assimp; on
/// samples/levels/door_rooms.glb info lists the door. Skips with a warning when navbake is not
/// built.

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include <cstdlib>
#include <fstream>
#include <regex>

#include "inspect_support.h"
#include "test_paths.h"

using namespace nav;
using nlohmann::json;

namespace {

/// Bakes the sample `sampleGlb` with navbake's defaults into `nav`; navbake's output goes to
/// dir/bake.txt. False when navbake is not built.
bool bakeSample(const std::string& sampleGlb, const std::filesystem::path& nav, const std::filesystem::path& dir) {
  const auto navbake = test::binaryDir() / "cli" / "navbake";
  if (!std::filesystem::exists(navbake)) return false;
  std::string bake;
  for (const std::string& part :
       {navbake.string(), test::samplePath(sampleGlb).string(), std::string("-o"), nav.string()}) {
    bake.append("'").append(part).append("' ");
  }
  bake.append(">'").append((dir / "bake.txt").string()).append("' 2>&1");
  REQUIRE(std::system(bake.c_str()) == 0);
  return true;
}

}  // namespace

TEST_CASE("navinspect reads navbake's output of the courtyard sample", "[cli][inspect][baked]") {
  auto dir = test::scratchDir("inspect_baked");
  const auto nav = dir / "courtyard.nav";
  if (!bakeSample("courtyard.glb", nav, dir)) {
    WARN("skipped: navbake not built");
    return;
  }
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
  CHECK(j["doors"] == json::array());  // and has no door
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

TEST_CASE("navinspect info lists the door of the baked door_rooms sample", "[cli][inspect][baked][doors]") {
  auto dir = test::scratchDir("inspect_baked_doors");
  const auto nav = dir / "door_rooms.nav";
  if (!bakeSample("door_rooms.glb", nav, dir)) {
    WARN("skipped: navbake not built");
    return;
  }
  test::ToolRun run = test::runNavinspect({"info", nav.string(), "--json"}, dir);
  REQUIRE(run.exitCode == 0);
  const json j = json::parse(run.out);
  REQUIRE(j["doors"].size() == 1);
  const json& door = j["doors"][0];
  CHECK(door["name"] == "door_main");
  CHECK(door["id"] == 2);
  CHECK(door["polygons"].get<int>() > 0);
  // The doorway spans x -1 .. 1 at floor height y = 0 (its z eroded by the agent radius).
  CHECK(door["bounds"]["min"][0].get<double>() == Approx(-1.0).margin(0.11));
  CHECK(door["bounds"]["max"][0].get<double>() == Approx(1.0).margin(0.11));
  CHECK(door["bounds"]["min"][1].get<double>() == Approx(0.0).margin(0.11));
  CHECK(j["areas"] == json::parse(R"([{"id": 2, "name": "door:door_main"}])"));

  test::ToolRun text = test::runNavinspect({"info", nav.string()}, dir);
  REQUIRE(text.exitCode == 0);
  CHECK(text.out.find("door      door_main (area 2): " + std::to_string(door["polygons"].get<int>()) + " polygons") !=
        std::string::npos);
}

TEST_CASE(
    "navinspect query --close-door: door_rooms' room-to-room path is complete through the open door and "
    "ends at the closed one",
    "[cli][inspect][baked][doors]") {
  auto dir = test::scratchDir("inspect_query_doors");
  const auto nav = dir / "door_rooms.nav";
  if (!bakeSample("door_rooms.glb", nav, dir)) {
    WARN("skipped: navbake not built");
    return;
  }
  const auto pairs = dir / "pairs.txt";
  std::ofstream(pairs) << "-5 0 0 5 0 0\n";
  test::ToolRun open = test::runNavinspect({"query", nav.string(), "--pairs", pairs.string(), "--json"}, dir);
  REQUIRE(open.exitCode == 0);
  const json through = json::parse(open.out)[0];
  CHECK(through["complete"] == true);
  CHECK(through["length_m"].get<double>() == Approx(10.0).margin(0.01));

  test::ToolRun closed = test::runNavinspect(
      {"query", nav.string(), "--pairs", pairs.string(), "--close-door", "door_main", "--json"}, dir);
  REQUIRE(closed.exitCode == 0);
  const json blocked = json::parse(closed.out)[0];
  CHECK(blocked["found"] == true);
  CHECK(blocked["complete"] == false);
  const json& last = blocked["points"].back();
  CHECK(last[0].get<double>() == Approx(-1.0).margin(0.05));  // at the door's west face
  CHECK(std::abs(last[2].get<double>()) <= 0.3 + 1e-3);

  test::ToolRun twice = test::runNavinspect({"query", nav.string(), "--pairs", pairs.string(), "--close-door",
                                             "door_main", "--close-door", "door_main", "--json"},
                                            dir);
  CHECK(twice.exitCode == 0);
  test::ToolRun unknown = test::runNavinspect(
      {"query", nav.string(), "--pairs", pairs.string(), "--close-door", "door_side", "--json"}, dir);
  CHECK(unknown.exitCode == 2);
  CHECK(unknown.out.empty());
  CHECK(unknown.err.find("no door named 'door_side'") != std::string::npos);
  CHECK(unknown.err.find(nav.string()) != std::string::npos);
}
