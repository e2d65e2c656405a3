/// @file navbench_schedule_test.cpp
/// `navbench bake`'s scheduling figures: --tile-size and slowest_tile_ms (the longest tile, which
/// bounds a many-threaded bake).

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "navbake_run.h"
#include "test_paths.h"

namespace fs = std::filesystem;

TEST_CASE("navbench bake: --tile-size sets the tile grid, slowest_tile_ms and the scene time are reported",
          "[cli][bench][schedule]") {
  const fs::path dir = nav::test::scratchDir("navbench_schedule");
  const std::string level = nav::test::samplePath("courtyard.glb").string();
  std::vector<nlohmann::json> results;
  // The preset's tile size, then 32-cell tiles.
  for (const std::vector<std::string>& tileSize : {std::vector<std::string>{}, std::vector<std::string>{"--tile-size", "32"}}) {
    std::vector<std::string> args = {"bake", level, "--threads", "2", "--repeat", "1", "--json"};
    args.insert(args.end(), tileSize.begin(), tileSize.end());
    const nav::test::ToolRun run = nav::test::runTool("navbench", args, dir);
    INFO("stderr: " << run.err);
    REQUIRE(run.exitCode == 0);
    results.push_back(nlohmann::json::parse(run.out, nullptr, false));
    REQUIRE_FALSE(results.back().is_discarded());
  }
  const nlohmann::json& preset = results[0];
  const nlohmann::json& small = results[1];
  CHECK(preset["tile_size_cells"] == 128);
  CHECK(small["tile_size_cells"] == 32);
  CHECK(small["tiles"].get<int>() > preset["tiles"].get<int>());
  for (const nlohmann::json* bench : {&preset, &small}) {
    REQUIRE(bench->contains("slowest_tile_ms"));
    CHECK((*bench)["slowest_tile_ms"].get<double>() > 0);
    CHECK((*bench)["slowest_tile_ms"].get<double>() <= (*bench)["bake_ms"].get<double>());
    REQUIRE((*bench)["timings_ms"].contains("scene"));
  }
}

TEST_CASE("navbench bake: a tile size out of range is refused with exit code 2", "[cli][bench][schedule]") {
  const fs::path dir = nav::test::scratchDir("navbench_schedule_bad");
  const std::string level = nav::test::samplePath("courtyard.glb").string();
  const nav::test::ToolRun run = nav::test::runTool("navbench", {"bake", level, "--tile-size", "8", "--json"}, dir);
  CHECK(run.exitCode == 2);
  CHECK(run.out.empty());
}
