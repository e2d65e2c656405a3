/// @file navbench_obstacles_test.cpp
/// `navbench obstacles` on the baked plaza sample: the JSON keys, no path through an obstacle,
/// no failed query, one update a frame; the human summary; one-line errors with exit 2 on bad
/// input. No timing asserts.

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "navbake_run.h"
#include "test_paths.h"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

const fs::path& plazaNav() { return nav::test::bakedSampleOnce("plaza.glb"); }

}  // namespace

TEST_CASE("navbench obstacles: the JSON report, no path through an obstacle, no failed query",
          "[cli][bench][obstacles]") {
  const fs::path dir = nav::test::scratchDir("navbench_obstacles_json");
  const json out = nav::test::runToolJson("navbench",
                                          {"obstacles", plazaNav().string(), "--obstacles", "8", "--hz", "60",
                                           "--seconds", "1", "--threads", "2", "--json"},
                                          dir);
  for (const char* key : {"obstacles", "updates", "update_ms_median", "update_ms_p99", "tiles_rebuilt", "queries",
                          "failed_queries", "paths_through_obstacles", "publishes", "memory_bytes_per_obstacle"}) {
    INFO(key);
    CHECK(out.contains(key));
  }
  CHECK(out["obstacles"] == 8);
  CHECK(out["updates"] == 60);
  CHECK(out["publishes"] == 60);                     // updateIntervalS = 1/H: one apply a frame
  CHECK(out["tiles_rebuilt"].get<int>() >= 60 * 8);  // every box touches at least one tile a frame
  CHECK(out["update_ms_p99"].get<double>() >= out["update_ms_median"].get<double>());
  CHECK(out["failed_queries"] == 0);
  CHECK(out["paths_through_obstacles"] == 0);
  CHECK(out["memory_bytes_per_obstacle"].get<double>() > 0);
}

TEST_CASE("navbench obstacles: a human summary without --json", "[cli][bench][obstacles]") {
  const fs::path dir = nav::test::scratchDir("navbench_obstacles_text");
  const nav::test::ToolRun run = nav::test::runTool(
      "navbench", {"obstacles", plazaNav().string(), "--obstacles", "2", "--seconds", "0.5", "--threads", "0"}, dir);
  REQUIRE(run.exitCode == 0);
  CHECK(run.out.find("2 obstacles, 30 updates") != std::string::npos);
  CHECK(run.out.find("0 through an obstacle") != std::string::npos);
}

TEST_CASE("navbench obstacles: bad input gives one line and exit 2", "[cli][bench][obstacles]") {
  const fs::path dir = nav::test::scratchDir("navbench_obstacles_errors");
  const fs::path notNav = dir / "level.nav";
  nav::test::writeText(notNav, "not a nav file");
  const std::string nav = plazaNav().string();
  const std::vector<std::vector<std::string>> cases = {
      {"obstacles", (dir / "missing.nav").string()},
      {"obstacles", notNav.string()},
      {"obstacles", nav, "--obstacles", "0"},
      {"obstacles", nav, "--obstacles", "5000"},  // more than the plaza has open ground for
      {"obstacles", nav, "--hz", "0"},
      {"obstacles", nav, "--hz", "nan"},
      {"obstacles", nav, "--seconds", "-1"},
      {"obstacles", nav, "--threads", "-1"},
      {"obstacles", nav, "--size", "0"},
      {"obstacles", nav, "--size", "500"},  // a cube larger than the level
      {"obstacles", nav, "--frobnicate"},
  };
  for (const std::vector<std::string>& args : cases) {
    INFO(args[1] << " " << (args.size() > 2 ? args[2] : "") << " " << (args.size() > 3 ? args[3] : ""));
    const nav::test::ToolRun run = nav::test::runTool("navbench", args, dir);
    CHECK(run.exitCode == 2);
    CHECK(nav::test::lineCount(run.err) == 1);
    CHECK(run.out.empty());
  }
}
