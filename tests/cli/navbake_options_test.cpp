/// @file navbake_options_test.cpp
/// navbake's interface (docs/baking.md, Options): --help, config precedence (preset < --config < flags)
/// stored in the .nav, --stats-json, the summary line, --quiet, the progress bar only on a
/// terminal, --threads, and --incremental with its fall-backs.

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <thread>

#include "config_json.h"
#include "nav/format/config_fields.h"
#include "nav/format/container.h"
#include "navbake_run.h"
#include "test_paths.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string courtyard() { return nav::test::samplePath("courtyard.glb").string(); }

nav::NavFile readNav(const fs::path& path) {
  nav::Result<nav::NavFile> file = nav::readNavFile(path);
  if (!file.ok()) FAIL("cannot read " << path << ": " << file.error().message);
  return std::move(file).value();
}

json readJson(const fs::path& path) {
  const json parsed = json::parse(nav::test::readText(path), nullptr, false);
  REQUIRE_FALSE(parsed.is_discarded());
  return parsed;
}

/// Bakes the courtyard (recast-demo preset: quick) with `extra` arguments; REQUIREs exit 0.
json bakeWithStats(const fs::path& dir, const std::vector<std::string>& extra, std::string* err = nullptr) {
  std::vector<std::string> args = {courtyard(), "-o", (dir / "out.nav").string(), "--preset", "recast-demo",
                                   "--stats-json", (dir / "stats.json").string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const nav::test::ToolRun run = nav::test::runNavbake(args, dir);
  INFO("stderr: " << run.err);
  REQUIRE(run.exitCode == 0);
  if (err != nullptr) *err = run.err;
  return readJson(dir / "stats.json");
}

}  // namespace

TEST_CASE("navbake: --help lists every option", "[cli][navbake][options]") {
  const fs::path dir = nav::test::scratchDir("navbake_help");
  const nav::test::ToolRun run = nav::test::runNavbake({"--help"}, dir);
  CHECK(run.exitCode == 0);
  for (const nav::ConfigField& field : nav::configFields()) {
    INFO(field.flag);
    CHECK(run.out.find(field.flag) != std::string::npos);
  }
  for (const char* option : {"INPUT", "--output", "--preset", "--config", "--threads", "--quiet", "--stats-json",
                             "--incremental", "--json", "--help"}) {
    INFO(option);
    CHECK(run.out.find(option) != std::string::npos);
  }
}

TEST_CASE("navbake: preset < config file < flags, stored in the .nav", "[cli][navbake][options]") {
  const fs::path dir = nav::test::scratchDir("navbake_precedence");
  nav::test::writeText(dir / "config.json", R"({"cell_size_m": 0.25, "agent_radius_m": 0.8, "tile_size_cells": 96})");
  const nav::test::ToolRun run =
      nav::test::runNavbake({courtyard(), "-o", (dir / "out.nav").string(), "--preset", "recast-demo", "--config",
                             (dir / "config.json").string(), "--agent-radius", "0.7", "--no-filter-ledge-spans", "-q"},
                            dir);
  INFO("stderr: " << run.err);
  REQUIRE(run.exitCode == 0);
  const nav::BakeConfig stored = readNav(dir / "out.nav").header.config;
  CHECK(stored.cellSizeM == 0.25f);       // config file over preset
  CHECK(stored.tileSizeCells == 96);      // config file over preset
  CHECK(stored.agentRadiusM == 0.7f);     // flag over config file
  CHECK(stored.cellHeightM == 0.2f);      // preset (recast-demo)
  CHECK(stored.agentClimbM == 0.9f);      // preset (recast-demo)
  CHECK_FALSE(stored.filterLedgeSpans);   // flag
  CHECK(stored.filterLowHeightSpans);     // default
}

TEST_CASE("navbake: the default config is the paper preset", "[cli][navbake][options]") {
  const fs::path dir = nav::test::scratchDir("navbake_default_preset");
  // --cell-size 0.3 keeps the test quick; every other field must be the paper preset's.
  const nav::test::ToolRun run =
      nav::test::runNavbake({courtyard(), "-o", (dir / "out.nav").string(), "--cell-size", "0.3", "-q"}, dir);
  REQUIRE(run.exitCode == 0);
  nav::BakeConfig expected = nav::paperPreset();
  expected.cellSizeM = 0.3f;
  CHECK(readNav(dir / "out.nav").header.config == expected);
}

TEST_CASE("navbake: --stats-json has every key, consistent with the file", "[cli][navbake][stats]") {
  const fs::path dir = nav::test::scratchDir("navbake_stats");
  const json stats = bakeWithStats(dir, {"--threads", "2"});
  for (const char* key : {"tiles_total", "tiles_baked", "tiles_reused", "threads", "polygons", "walkable_area_m2",
                          "dropped_triangles", "warnings", "timings_ms"}) {
    INFO(key);
    CHECK(stats.contains(key));
  }
  CHECK(stats["tiles_baked"].get<int>() + stats["tiles_reused"].get<int>() == stats["tiles_total"].get<int>());
  CHECK(stats["threads"] == 2);
  CHECK(stats["warnings"].is_array());
  const json& timings = stats["timings_ms"];
  for (const char* key : {"import", "bake", "write"}) {
    INFO(key);
    REQUIRE(timings.contains(key));
    CHECK(timings[key].get<double>() >= 0);
  }
  CHECK(timings.size() > 3);  // and the per-stage entries

  const nav::NavFile file = readNav(dir / "out.nav");
  int64_t polygons = 0;
  double areaM2 = 0;
  for (const nav::TileRecord& tile : file.tiles) {
    polygons += tile.polygonCount;
    areaM2 += tile.walkableAreaM2;
  }
  CHECK(file.tiles.size() <= stats["tiles_total"].get<size_t>());  // tiles without polygons are not written
  CHECK(file.tiles.size() > 1);
  CHECK(stats["polygons"] == polygons);
  CHECK(stats["walkable_area_m2"].get<double>() == Approx(areaM2).epsilon(1e-4));
  CHECK(stats["walkable_area_m2"].get<double>() > 100.0);  // the courtyard is 42 m x 40 m
}

TEST_CASE("navbake: a summary line on stdout, nothing with --quiet, no progress bar off a terminal",
          "[cli][navbake][output]") {
  const fs::path dir = nav::test::scratchDir("navbake_output");
  const std::vector<std::string> base = {courtyard(), "-o", (dir / "out.nav").string(), "--preset", "recast-demo"};
  const nav::test::ToolRun loud = nav::test::runNavbake(base, dir);
  REQUIRE(loud.exitCode == 0);
  CHECK(nav::test::lineCount(loud.out) == 1);
  CHECK(loud.out.find("tiles") != std::string::npos);
  CHECK(loud.out.find("polygons") != std::string::npos);
  CHECK(loud.out.find("m2 walkable") != std::string::npos);
  CHECK(loud.err.find('\r') == std::string::npos);

  std::vector<std::string> quietArgs = base;
  quietArgs.push_back("--quiet");
  const nav::test::ToolRun quiet = nav::test::runNavbake(quietArgs, dir);
  CHECK(quiet.exitCode == 0);
  CHECK(quiet.out.empty());
  CHECK(quiet.err.empty());

  std::vector<std::string> jsonArgs = base;
  jsonArgs.push_back("--json");
  const nav::test::ToolRun asJson = nav::test::runNavbake(jsonArgs, dir);
  CHECK(asJson.exitCode == 0);
  const json parsed = json::parse(asJson.out, nullptr, false);
  REQUIRE_FALSE(parsed.is_discarded());
  CHECK(parsed.contains("tiles_total"));
}

TEST_CASE("navbake: a progress bar on a terminal", "[cli][navbake][output]") {
  const fs::path dir = nav::test::scratchDir("navbake_progress");
  const std::vector<std::string> args = {courtyard(), "-o", (dir / "out.nav").string(), "--preset", "recast-demo",
                                         "--tile-size", "32"};
  const nav::test::ToolRun run = nav::test::runNavbakeInTerminal(args, dir);
  if (run.exitCode == -1) {
    WARN("skipped: script(1) is not available");
    return;
  }
  CHECK(run.exitCode == 0);
  CHECK(run.out.find('\r') != std::string::npos);
  CHECK(run.out.find("tiles ") != std::string::npos);
  CHECK(run.out.find("ETA") != std::string::npos);

  std::vector<std::string> quietArgs = args;
  quietArgs.push_back("--quiet");
  const nav::test::ToolRun quiet = nav::test::runNavbakeInTerminal(quietArgs, dir);
  CHECK(quiet.exitCode == 0);
  CHECK(quiet.out.find("ETA") == std::string::npos);
}

TEST_CASE("navbake: --threads 0 uses every core; 1 and 2 threads write the same bytes", "[cli][navbake][threads]") {
  const fs::path dir = nav::test::scratchDir("navbake_threads");
  const json all = bakeWithStats(dir, {"--threads", "0"});
  // Every core, but never more workers than tiles.
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  CHECK(all["threads"].get<unsigned>() == std::min(cores, all["tiles_total"].get<unsigned>()));
  bakeWithStats(dir, {"--threads", "1"});
  const std::string oneThread = nav::test::readText(dir / "out.nav");
  bakeWithStats(dir, {"--threads", "2"});
  CHECK(nav::test::readText(dir / "out.nav") == oneThread);
}

TEST_CASE("navbake: --incremental reuses unchanged tiles and falls back to a full bake", "[cli][navbake][incremental]") {
  const fs::path dir = nav::test::scratchDir("navbake_incremental");
  std::string err;

  const json first = bakeWithStats(dir, {"--incremental"}, &err);
  CHECK(err.find("full bake") != std::string::npos);  // no previous output
  CHECK(first["tiles_reused"] == 0);
  const std::string fullBytes = nav::test::readText(dir / "out.nav");

  const json second = bakeWithStats(dir, {"--incremental"}, &err);
  CHECK(err.find("full bake") == std::string::npos);
  CHECK(second["tiles_reused"] == second["tiles_total"]);
  CHECK(second["tiles_baked"] == 0);
  CHECK(nav::test::readText(dir / "out.nav") == fullBytes);

  const json changed = bakeWithStats(dir, {"--incremental", "--agent-radius", "0.5"}, &err);
  CHECK(err.find("different config") != std::string::npos);
  CHECK(changed["tiles_reused"] == 0);

  nav::test::writeText(dir / "out.nav", "not a nav file");
  const json unreadable = bakeWithStats(dir, {"--incremental"}, &err);
  CHECK(err.find("full bake") != std::string::npos);
  CHECK(unreadable["tiles_reused"] == 0);
  CHECK(nav::test::readText(dir / "out.nav") == fullBytes);

  const json quiet = bakeWithStats(dir, {"--incremental", "--agent-radius", "0.5", "--quiet"}, &err);
  CHECK(err.empty());
  CHECK(quiet["tiles_reused"] == 0);
}

TEST_CASE("navbake: navinspect info's config is a valid --config file for the same config", "[cli][navbake][config]") {
  const fs::path dir = nav::test::scratchDir("navbake_config_from_info");
  const std::vector<std::string> base = {courtyard(), "-o", (dir / "first.nav").string(), "-q", "--preset",
                                         "recast-demo", "--agent-radius", "0.45", "--no-filter-low-height"};
  REQUIRE(nav::test::runNavbake(base, dir).exitCode == 0);
  const nav::test::ToolRun info = nav::test::runTool("navinspect", {"info", (dir / "first.nav").string(), "--json"}, dir);
  REQUIRE(info.exitCode == 0);
  const json printed = json::parse(info.out).at("config");
  CHECK(printed == nav::cli::configToJson(readNav(dir / "first.nav").header.config));  // same keys, same values

  nav::test::writeText(dir / "printed.json", printed.dump());
  const nav::test::ToolRun again = nav::test::runNavbake(
      {courtyard(), "-o", (dir / "second.nav").string(), "-q", "--config", (dir / "printed.json").string()}, dir);
  REQUIRE(again.exitCode == 0);
  CHECK(readNav(dir / "second.nav").header.config == readNav(dir / "first.nav").header.config);
}

TEST_CASE("navbake: leftover temporaries of a killed earlier bake are removed", "[cli][navbake][output]") {
  const fs::path dir = nav::test::scratchDir("navbake_stale_temporaries");
  // writeFileAtomic's temporaries are ".<name>.tmp-<pid>-<n>"; pid 999999999 is never alive.
  const fs::path stale = dir / ".out.nav.tmp-999999999-0";
  nav::test::writeText(stale, "half-written by a killed bake");
  const fs::path unrelated = dir / ".other.nav.tmp-999999999-0";
  nav::test::writeText(unrelated, "belongs to another output");
  const nav::test::ToolRun run =
      nav::test::runNavbake({courtyard(), "-o", (dir / "out.nav").string(), "--preset", "recast-demo", "-q"}, dir);
  REQUIRE(run.exitCode == 0);
  CHECK_FALSE(fs::exists(stale));
  CHECK(fs::exists(unrelated));
  CHECK(nav::test::fileNames(dir) == std::vector<std::string>{".other.nav.tmp-999999999-0", "out.nav"});
}
