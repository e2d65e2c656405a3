/// @file navbake_config_table_test.cpp
/// What the config field table (nav/format/config_fields.h) makes: docs/baking.md's parameter
/// table and `navbake --print-config-table`, validate()'s limits and messages, navbake's --help,
/// the JSON spelling of the presets, and the preset names ("default" is "paper").

#include <catch2/catch.hpp>

#include <algorithm>
#include <variant>

#include "config_json.h"
#include "config_table.h"
#include "nav/format/config_fields.h"
#include "navbake_run.h"
#include "test_paths.h"

namespace {

namespace fs = std::filesystem;

/// The lines of `text` between the line `begin` and the line `end` (each '\n'-terminated), or
/// "(markers not found)".
std::string textBetweenMarkers(const std::string& text, const std::string& begin, const std::string& end) {
  const size_t beginAt = text.find(begin + "\n");
  if (beginAt == std::string::npos) return "(markers not found)";
  const size_t from = beginAt + begin.size() + 1;
  const size_t endAt = text.find("\n" + end + "\n", from - 1);
  if (endAt == std::string::npos) return "(markers not found)";
  return text.substr(from, endAt + 1 - from);
}

/// `config` with the numeric `field` set to `value` (rounded to the field's type).
nav::BakeConfig withValue(nav::BakeConfig config, const nav::ConfigField& field, double value) {
  std::visit(
      [&](auto member) { config.*member = static_cast<std::remove_reference_t<decltype(config.*member)>>(value); },
      field.member);
  return config;
}

}  // namespace

TEST_CASE("config table: docs/baking.md's parameter table is the one the field table makes", "[cli][navbake][config]") {
  const std::string docs = nav::test::readText(nav::test::sourceDir() / "docs" / "baking.md");
  INFO("to rewrite it, see docs/baking.md, \"Parameters\" (navbake --print-config-table)");
  CHECK(textBetweenMarkers(docs, nav::cli::kConfigTableBegin, nav::cli::kConfigTableEnd) ==
        nav::cli::configTableMarkdown());
}

TEST_CASE("config table: navbake --print-config-table prints it and exits 0", "[cli][navbake][config]") {
  const fs::path dir = nav::test::scratchDir("navbake_print_config_table");
  const nav::test::ToolRun run = nav::test::runNavbake({"--print-config-table"}, dir);
  INFO("stderr: " << run.err);
  CHECK(run.exitCode == 0);
  CHECK(run.err.empty());
  CHECK(run.out == nav::cli::configTableMarkdown());
  // One row a field, plus the header, its separator and "partition".
  CHECK(nav::test::lineCount(run.out) == static_cast<int>(nav::configFields().size()) + 3);
}

TEST_CASE(
    "config fields: validate() names the field and its limits, validateConfig() its key and flag; "
    "configField() finds each",
    "[cli][navbake][config]") {
  for (const nav::ConfigField& field : nav::configFields()) {
    CHECK(&nav::configField(field.member) == &field);
    if (nav::isSwitch(field)) continue;
    INFO(field.fieldName);
    for (const double value : {field.minValue - 1, field.maxValue + 1}) {
      const nav::BakeConfig config = withValue(nav::paperPreset(), field, value);
      const nav::Status status = nav::validate(config);
      REQUIRE_FALSE(status.ok());
      // Appended piece by piece: GCC 12 warns (-Wrestrict, wrongly) on "(" + std::string.
      const std::string start = std::string("config field ").append(field.fieldName).append(" = ");
      const std::string end = std::string("(").append(nav::limitsText(field)).append(")");
      CHECK_THAT(status.error().message, Catch::StartsWith(start) && Catch::EndsWith(end));
      const nav::Status withKey = nav::cli::validateConfig(config);
      REQUIRE_FALSE(withKey.ok());
      CHECK(withKey.error().message ==
            status.error().message + " (key " + field.jsonKey + ", flag " + field.flag + ")");
    }
    CHECK(nav::validate(withValue(nav::paperPreset(), field, field.zeroMeans != nullptr ? 0 : field.minValue + 0.5))
              .ok());
  }
  // The message docs/baking.md quotes.
  CHECK(nav::cli::validateConfig(withValue(nav::paperPreset(), nav::configFields()[0], -1)).error().message ==
        "config field cellSizeM = -1.000000 is out of range (0.01 .. 10 m) (key cell_size_m, flag --cell-size)");
}

TEST_CASE("config fields: navbake --help gives each field's limits", "[cli][navbake][options]") {
  const fs::path dir = nav::test::scratchDir("navbake_help_limits");
  const nav::test::ToolRun run = nav::test::runNavbake({"--help"}, dir);
  REQUIRE(run.exitCode == 0);
  for (const nav::ConfigField& field : nav::configFields()) {
    if (nav::isSwitch(field)) continue;
    INFO(field.flag);
    CHECK(run.out.find(std::string(field.help) + " (" + nav::limitsText(field)) != std::string::npos);
  }
}

TEST_CASE("config json: both presets are spelled as before, byte for byte", "[cli][navbake][config]") {
  CHECK(nav::cli::configToJson(nav::paperPreset()).dump() ==
        R"({"agent_climb_m":0.5,"agent_height_m":2.0,"agent_radius_m":0.5,"cell_height_m":0.1,"cell_size_m":0.1,)"
        R"("detail_max_error_cell_heights":1.0,"detail_sample_dist_cells":6.0,"filter_ledge_spans":true,)"
        R"("filter_low_hanging_obstacles":true,"filter_low_height_spans":true,"max_edge_error_cells":1.3,)"
        R"("max_edge_length_m":20.0,"max_slope_deg":30.0,"max_verts_per_poly":6,"partition":"watershed",)"
        R"("region_merge_size_cells":20,"region_min_size_cells":8,"tile_size_cells":128})");
  CHECK(nav::cli::configToJson(nav::recastDemoPreset()).dump() ==
        R"({"agent_climb_m":0.9,"agent_height_m":2.0,"agent_radius_m":0.6,"cell_height_m":0.2,"cell_size_m":0.3,)"
        R"("detail_max_error_cell_heights":1.0,"detail_sample_dist_cells":6.0,"filter_ledge_spans":true,)"
        R"("filter_low_hanging_obstacles":true,"filter_low_height_spans":true,"max_edge_error_cells":1.3,)"
        R"("max_edge_length_m":12.0,"max_slope_deg":45.0,"max_verts_per_poly":6,"partition":"watershed",)"
        R"("region_merge_size_cells":20,"region_min_size_cells":8,"tile_size_cells":128})");
}

TEST_CASE("presets: default is another name for paper", "[cli][navbake][config]") {
  const std::vector<std::string> names = nav::cli::presetNames();
  CHECK(names == std::vector<std::string>{"paper", "default", "recast-demo"});
  REQUIRE(nav::cli::presetByName("default").ok());
  CHECK(nav::cli::presetByName("default").value() == nav::paperPreset());
  CHECK_THAT(nav::cli::presetByName("fast").error().message, Catch::Contains("paper, default, recast-demo"));
}

TEST_CASE("presets: navbake --preset default writes the bytes of --preset paper", "[cli][navbake][config]") {
  const fs::path dir = nav::test::scratchDir("navbake_preset_default");
  const std::string level = nav::test::samplePath("courtyard.glb").string();
  // --cell-size 0.3 keeps the test quick; every other field is the preset's.
  for (const char* preset : {"paper", "default"}) {
    const nav::test::ToolRun run = nav::test::runNavbake(
        {level, "-o", (dir / (std::string(preset) + ".nav")).string(), "--preset", preset, "--cell-size", "0.3", "-q"},
        dir);
    INFO(preset << ": " << run.err);
    REQUIRE(run.exitCode == 0);
  }
  const std::string paper = nav::test::readText(dir / "paper.nav");
  CHECK_FALSE(paper.empty());
  CHECK(nav::test::readText(dir / "default.nav") == paper);
}
