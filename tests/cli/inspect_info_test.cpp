/// @file inspect_info_test.cpp
/// `navinspect info`: the JSON contract, text mode, exit codes and one-line errors.

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <fstream>

#include "inspect_support.h"
#include "nav/format/container.h"
#include "nav/format/hash.h"
#include "test_paths.h"
#include "test_tiles.h"

using namespace nav;
using nlohmann::json;

TEST_CASE("navinspect info --json reports the documented keys and values", "[cli][inspect][info]") {
  auto dir = test::scratchDir("inspect_info_json");
  const auto path = dir / "level.nav";
  const std::vector<TileData> tiles = test::goldenTiles();
  test::writeNav(path, tiles);
  test::ToolRun run = test::runNavinspect({"info", path.string(), "--json"}, dir);
  REQUIRE(run.exitCode == 0);
  CHECK(run.err.empty());
  json j = json::parse(run.out);  // stdout holds the JSON and nothing else

  CHECK(j["format_version"] == 1);
  CHECK(j["tiles"] == 4);
  CHECK(j["polygons"] == 30);    // 9 + 9 + 4 + 8
  CHECK(j["vertices"] == 57);    // 16 + 16 + 9 + 16
  CHECK(j["walkable_area_m2"].get<double>() == Approx(140.0));
  CHECK(j["bounds"]["min"] == json::array({0.0, 0.0, 0.0}));
  CHECK(j["bounds"]["max"] == json::array({12.0, 2.5, 12.0}));
  CHECK(j["file_bytes"] == std::filesystem::file_size(path));
  CHECK(j["areas"] == json::parse(R"([{"id": 2, "name": "water"}])"));

  const json& config = j["config"];
  const std::vector<std::string> configKeys = {
      "cell_size_m", "cell_height_m", "agent_height_m", "agent_radius_m", "agent_climb_m", "max_slope_deg",
      "max_edge_length_m", "max_edge_error_cells", "region_min_size_cells", "region_merge_size_cells",
      "max_verts_per_poly", "detail_sample_dist_cells", "detail_max_error_cell_heights", "tile_size_cells",
      "filter_low_hanging_obstacles", "filter_ledge_spans", "filter_low_height_spans", "partition"};
  CHECK(config.size() == configKeys.size());
  for (const std::string& key : configKeys) CHECK(config.contains(key));
  CHECK(config["cell_size_m"] == 0.1);
  CHECK(config["max_slope_deg"] == 30.0);
  CHECK(config["tile_size_cells"] == 128);
  CHECK(config["filter_ledge_spans"] == true);

  Result<NavFile> file = readNavFile(path);
  REQUIRE(file.ok());
  REQUIRE(j["tile_list"].size() == 4);
  for (size_t i = 0; i < tiles.size(); ++i) {
    INFO("tile " << i);
    const json& t = j["tile_list"][i];
    CHECK(t["x"] == tiles[i].x);
    CHECK(t["z"] == tiles[i].z);
    CHECK(t["layer"] == tiles[i].layer);
    CHECK(t["polygons"] == tiles[i].polys.size());
    CHECK(t["walkable_area_m2"].get<double>() == Approx(walkableAreaXZ(tiles[i])));
    CHECK(t["bounds"]["min"][1].get<double>() == Approx(tiles[i].bounds.min.y));
    const std::string hash = t["content_hash"];
    CHECK(hash.size() == 16);
    CHECK(std::stoull(hash, nullptr, 16) == file.value().tiles[i].contentHash);
    CHECK(std::stoull(t["input_hash"].get<std::string>(), nullptr, 16) == 1000 + i);
  }
}

TEST_CASE("navinspect info prints a short human summary", "[cli][inspect][info]") {
  auto dir = test::scratchDir("inspect_info_text");
  const auto path = dir / "level.nav";
  test::writeNav(path, test::goldenTiles());
  test::ToolRun run = test::runNavinspect({"info", path.string()}, dir);
  REQUIRE(run.exitCode == 0);
  CHECK(run.err.empty());
  CHECK_THAT(run.out, Catch::Contains("tiles     4"));
  CHECK_THAT(run.out, Catch::Contains("polygons  30, vertices 57"));
  CHECK_THAT(run.out, Catch::Contains("140.00 m2"));
  CHECK(test::lineCount(run.out) < 12);
  test::ToolRun listed = test::runNavinspect({"info", path.string(), "--tiles"}, dir);
  REQUIRE(listed.exitCode == 0);
  CHECK(test::lineCount(listed.out) == test::lineCount(run.out) + 5);  // a heading and four tiles
}

TEST_CASE("navinspect info fails with exit 2 and one line naming a missing or corrupt file", "[cli][inspect][info]") {
  auto dir = test::scratchDir("inspect_info_errors");
  const auto good = dir / "good.nav";
  test::writeNav(good, test::goldenTiles());
  std::string bytes = test::readText(good);

  std::string corrupt = bytes;
  corrupt[corrupt.size() - 10] ^= 0x40;  // inside the last tile blob: only loading the tile finds it
  std::ofstream(dir / "corrupt.nav", std::ios::binary) << corrupt;
  std::ofstream(dir / "short.nav", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  std::ofstream(dir / "text.nav") << "hello";

  for (const std::string name : {"missing.nav", "corrupt.nav", "short.nav", "text.nav"}) {
    INFO(name);
    const auto path = dir / name;
    test::ToolRun run = test::runNavinspect({"info", path.string(), "--json"}, dir);
    CHECK(run.exitCode == 2);
    CHECK(run.out.empty());
    CHECK(test::lineCount(run.err) == 1);
    CHECK_THAT(run.err, Catch::StartsWith("navinspect info: " + path.string() + ": "));
  }
  test::ToolRun folder = test::runNavinspect({"info", dir.string()}, dir);
  CHECK(folder.exitCode == 2);
  CHECK_THAT(folder.err, Catch::Contains("is a directory"));
}

TEST_CASE("navinspect bad usage exits 2 with one line; --help exits 0", "[cli][inspect]") {
  auto dir = test::scratchDir("inspect_usage");
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {}, {"info"}, {"info", "a.nav", "--bogus"}, {"frobnicate"}, {"diff", "a.nav"}, {"export", "a.nav"}}) {
    INFO("args: " << args.size());
    test::ToolRun run = test::runNavinspect(args, dir);
    CHECK(run.exitCode == 2);
    CHECK(run.out.empty());
    CHECK(test::lineCount(run.err) == 1);
  }
  test::ToolRun help = test::runNavinspect({"info", "--help"}, dir);
  CHECK(help.exitCode == 0);
  CHECK_THAT(help.out, Catch::Contains("--json"));
  test::ToolRun exportHelp = test::runNavinspect({"export", "--help"}, dir);
  CHECK_THAT(exportHelp.out, Catch::Contains(".glb"));
}
