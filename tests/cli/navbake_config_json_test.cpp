/// @file navbake_config_json_test.cpp
/// BakeConfig <-> JSON (cli/common/config_json.h): the keys --config reads, round trips, errors
/// that name the key, and the stats object.

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <set>

#include "config_json.h"
#include "nav/format/config_fields.h"
#include "navbake_run.h"
#include "stats_json.h"
#include "test_paths.h"

using nlohmann::json;

TEST_CASE("config json: every field has a distinct key and flag; the JSON has them all", "[cli][navbake][config]") {
  std::set<std::string> keys, flags;
  for (const nav::ConfigField& field : nav::configFields()) {
    keys.insert(field.jsonKey);
    flags.insert(field.flag);
  }
  CHECK(keys.size() == nav::configFields().size());
  CHECK(flags.size() == nav::configFields().size());
  const json out = nav::cli::configToJson(nav::paperPreset());
  CHECK(out.size() == keys.size() + 1);  // + "partition"
  CHECK(out["cell_size_m"] == 0.1);      // printed as the shortest decimal
  CHECK(out["max_verts_per_poly"] == 6);
  CHECK(out["filter_ledge_spans"] == true);
  CHECK(out["partition"] == "watershed");
}

TEST_CASE("config json: a config round-trips through JSON", "[cli][navbake][config]") {
  nav::BakeConfig original = nav::recastDemoPreset();
  original.tileSizeCells = 77;
  original.filterLowHangingObstacles = false;
  original.detailSampleDistCells = 0;
  nav::BakeConfig back = nav::paperPreset();
  REQUIRE(nav::cli::applyConfigJson(json::parse(nav::cli::configToJson(original).dump()), back, "test").ok());
  CHECK(back == original);
}

TEST_CASE("config json: a partial object changes only its keys", "[cli][navbake][config]") {
  nav::BakeConfig config = nav::paperPreset();
  REQUIRE(nav::cli::applyConfigJson(json{{"agent_radius_m", 0.25}, {"tile_size_cells", 64}}, config, "test").ok());
  nav::BakeConfig expected = nav::paperPreset();
  expected.agentRadiusM = 0.25f;
  expected.tileSizeCells = 64;
  CHECK(config == expected);
}

TEST_CASE("config json: bad keys and values are errors naming the source and the key", "[cli][navbake][config]") {
  nav::BakeConfig config;
  auto messageFor = [&config](const json& input) {
    const nav::Status status = nav::cli::applyConfigJson(input, config, "my.json");
    REQUIRE_FALSE(status.ok());
    CHECK(status.error().kind == nav::ErrorKind::InvalidInput);
    CHECK(status.error().message.find("my.json") != std::string::npos);
    return status.error().message;
  };
  CHECK_THAT(messageFor(json{{"cellSizeM", 0.2}}), Catch::Contains("cellSizeM"));
  CHECK_THAT(messageFor(json{{"cell_size_m", "0.2"}}), Catch::Contains("cell_size_m"));
  CHECK_THAT(messageFor(json{{"tile_size_cells", 1.5}}), Catch::Contains("tile_size_cells"));
  CHECK_THAT(messageFor(json{{"tile_size_cells", 1LL << 40}}), Catch::Contains("tile_size_cells"));
  CHECK_THAT(messageFor(json{{"filter_ledge_spans", 1}}), Catch::Contains("filter_ledge_spans"));
  CHECK_THAT(messageFor(json{{"partition", "monotone"}}), Catch::Contains("partition"));
  CHECK_THAT(messageFor(json::array({1, 2})), Catch::Contains("object"));
}

TEST_CASE("config json: validateConfig names the key and the flag", "[cli][navbake][config]") {
  nav::BakeConfig config;
  config.maxSlopeDeg = 120;
  const nav::Status status = nav::cli::validateConfig(config);
  REQUIRE_FALSE(status.ok());
  CHECK_THAT(status.error().message, Catch::Contains("max_slope_deg") && Catch::Contains("--max-slope"));
  CHECK(nav::cli::validateConfig(nav::recastDemoPreset()).ok());
}

TEST_CASE("config json: a config file applies over a base config", "[cli][navbake][config]") {
  const std::filesystem::path dir = nav::test::scratchDir("config_json_file");
  nav::test::writeText(dir / "c.json", R"({"max_edge_length_m": 6.5})");
  nav::BakeConfig config = nav::recastDemoPreset();
  REQUIRE(nav::cli::applyConfigFile(dir / "c.json", config).ok());
  CHECK(config.maxEdgeLengthM == 6.5f);
  CHECK(config.cellSizeM == 0.3f);
  const nav::Status missing = nav::cli::applyConfigFile(dir / "none.json", config);
  REQUIRE_FALSE(missing.ok());
  CHECK_THAT(missing.error().message, Catch::Contains("none.json"));
}

TEST_CASE("config json: presets by name", "[cli][navbake][config]") {
  CHECK(nav::cli::presetByName("paper").value() == nav::paperPreset());
  CHECK(nav::cli::presetByName("recast-demo").value() == nav::recastDemoPreset());
  const auto unknown = nav::cli::presetByName("fast");
  REQUIRE_FALSE(unknown.ok());
  CHECK_THAT(unknown.error().message, Catch::Contains("fast"));
}

TEST_CASE("config json: stats carry every --stats-json key", "[cli][navbake][config]") {
  nav::bake::BakeStats stats;
  stats.tilesTotal = 5;
  stats.tilesBaked = 3;
  stats.tilesReused = 2;
  stats.threads = 2;
  stats.polygons = 42;
  stats.walkableAreaM2 = 12.5;
  stats.droppedTriangles = 1;
  stats.warnings = {"tile 0,0: something"};
  stats.timingsMs = {{"bake", 3.0}, {"contours", 1.0}};
  const json out = nav::cli::statsToJson(stats);
  CHECK(out["tiles_total"] == 5);
  CHECK(out["tiles_baked"] == 3);
  CHECK(out["tiles_reused"] == 2);
  CHECK(out["threads"] == 2);
  CHECK(out["polygons"] == 42);
  CHECK(out["walkable_area_m2"] == 12.5);
  CHECK(out["dropped_triangles"] == 1);
  CHECK(out["warnings"] == json::array({"tile 0,0: something"}));
  CHECK(out["timings_ms"]["contours"] == 1.0);
  CHECK(out["timings_ms"]["bake"] == 3.0);
}
