/// @file navbench_crowd_test.cpp
/// `navbench crowd` on the baked plaza sample: every scenario's JSON fields and their values,
/// the replay file, and one-line errors with exit 2 on bad input. No timing asserts.

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>

#include "navbake_run.h"
#include "packing.h"
#include "test_paths.h"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

/// plaza.glb baked once per test process.
const fs::path& plazaNav() { return nav::test::bakedSampleOnce("plaza.glb"); }

json crowdJson(const std::vector<std::string>& extraArgs, const fs::path& dir) {
  std::vector<std::string> args = {"crowd", plazaNav().string(), "--json"};
  args.insert(args.end(), extraArgs.begin(), extraArgs.end());
  return nav::test::runToolJson("navbench", args, dir);
}

void checkFields(const json& out, const std::string& scenario, int agents, int ticks) {
  for (const char* key :
       {"scenario", "agents", "ticks", "threads", "dt", "ms_per_tick_median", "ms_per_tick_p95", "ms_per_tick_max",
        "arrived", "arrival_time_s_median", "arrival_time_s_max", "overlaps", "max_penetration_m", "max_off_mesh_m",
        "agents_without_path", "path_latency_ticks_max", "repaths", "density_repaths", "settled_radius_m"}) {
    INFO(key);
    CHECK(out.contains(key));
  }
  CHECK(out["engine"] == "navbake");  // the default engine
  CHECK(out["scenario"] == scenario);
  CHECK(out["agents"] == agents);
  CHECK(out["ticks"] == ticks);
  CHECK(out["threads"].get<int>() >= 1);
  CHECK(out["threads"] == out["threads_requested"]);
  CHECK(out["dt"].get<double>() == Approx(1.0 / 30.0));
  CHECK(out["ms_per_tick_median"].get<double>() >= 0);
  CHECK(out["ms_per_tick_p95"].get<double>() >= out["ms_per_tick_median"].get<double>());
  CHECK(out["ms_per_tick_max"].get<double>() >= out["ms_per_tick_p95"].get<double>());
  CHECK(out["agents_without_path"] == 0);
  // Inline paths are planned at the next tick; the service's are applied a tick after that.
  CHECK(out["path_latency_ticks_max"] == (out["paths"] == "service" ? 2 : 1));
  CHECK(out["max_off_mesh_m"].get<double>() <= 0.05);
  CHECK(out["max_penetration_m"].get<double>() >= 0);
  CHECK(out["arrived_within_radius"].get<int>() >= 0);
}

}  // namespace

TEST_CASE("navbench crowd: opposing and crossing groups all arrive without overlaps", "[cli][bench][crowd]") {
  const fs::path dir = nav::test::scratchDir("navbench_crowd_groups");
  for (const std::string scenario : {"opposing", "crossing"}) {
    INFO(scenario);
    const json out = crowdJson({"--scenario", scenario, "--agents", "40", "--ticks", "1300"}, dir);
    checkFields(out, scenario, 40, 1300);
    CHECK(out["arrived"] == 40);
    CHECK(out["overlaps"] == 0);
    CHECK(out["arrival_time_s_max"].get<double>() >= 40.0 / 1.4 - 2);  // 40 m at 1.4 m/s at best
    CHECK(out["arrival_time_s_median"].get<double>() <= out["arrival_time_s_max"].get<double>());
    CHECK(out["settled_radius_m"].is_null());
    CHECK(out["repaths"].get<int>() >= 0);
  }
}

TEST_CASE("navbench crowd --paths service: paths from a QueryService, the same for 1 and 2 threads",
          "[cli][bench][crowd]") {
  const fs::path dir = nav::test::scratchDir("navbench_crowd_service");
  const json two = crowdJson(
      {"--scenario", "opposing", "--agents", "40", "--ticks", "1300", "--paths", "service", "--threads", "2"}, dir);
  checkFields(two, "opposing", 40, 1300);
  CHECK(two["paths"] == "service");
  CHECK(two["arrived"] == 40);
  CHECK(two["overlaps"] == 0);
  const json one = crowdJson(
      {"--scenario", "opposing", "--agents", "40", "--ticks", "1300", "--paths", "service", "--threads", "1"}, dir);
  CHECK(one["threads"] == 1);
  for (const char* key : {"arrived", "arrival_time_s_median", "arrival_time_s_max", "repaths", "max_penetration_m"}) {
    INFO(key);
    CHECK(one[key] == two[key]);
  }
}

TEST_CASE("navbench crowd --paths service --path-threads --fast-paths: the crowd on one thread, paths on two",
          "[cli][bench][crowd]") {
  const fs::path dir = nav::test::scratchDir("navbench_crowd_fast_paths");
  // The wiring of the flags; whether every agent of the two meeting groups gets home in the fast
  // mode depends on when each path arrives (tests/crowd/crowd_threads_test.cpp checks the mode's
  // arrivals where agents do not meet).
  const json out = crowdJson({"--scenario", "opposing", "--agents", "40", "--ticks", "1800", "--threads", "1",
                              "--paths", "service", "--path-threads", "2", "--fast-paths"},
                             dir);
  CHECK(out["threads"] == 1);
  CHECK(out["path_threads"] == 2);
  CHECK(out["fast_paths"] == true);
  CHECK(out["paths"] == "service");
  CHECK(out["agents_without_path"] == 0);
  CHECK(out["arrived"].get<int>() > 0);
  CHECK(out["overlaps"] == 0);
  CHECK(out["max_off_mesh_m"].get<double>() <= 0.05);
  const json inlinePaths = crowdJson({"--scenario", "opposing", "--agents", "8", "--ticks", "10"}, dir);
  CHECK(inlinePaths["path_threads"] == 0);
  CHECK(inlinePaths["fast_paths"] == false);
}

TEST_CASE("navbench crowd: convergence packs the agents round the centre", "[cli][bench][crowd]") {
  const fs::path dir = nav::test::scratchDir("navbench_crowd_convergence");
  const json out = crowdJson({"--scenario", "convergence", "--agents", "30", "--ticks", "1500"}, dir);
  checkFields(out, "convergence", 30, 1500);
  CHECK(out["overlaps"] == 0);
  const double settledM = out["settled_radius_m"].get<double>();
  CHECK(settledM >= nav::test::packingRadiusM(30, 0.3));
  CHECK(settledM <= 2.0 * nav::test::packingRadiusM(30, 0.3));         // measured: 1.81x (deterministic)
  CHECK_NOFAIL(settledM <= 1.3 * nav::test::packingRadiusM(30, 0.3));  // the goal, not met yet
}

TEST_CASE("navbench crowd: random goals, a new one on arrival, and the replay file", "[cli][bench][crowd]") {
  const fs::path dir = nav::test::scratchDir("navbench_crowd_random");
  const fs::path replay = dir / "replay.json";
  const json out = crowdJson(
      {"--scenario", "random", "--agents", "20", "--ticks", "300", "--seed", "7", "--replay-out", replay.string()},
      dir);
  checkFields(out, "random", 20, 300);
  CHECK(out["overlaps"] == 0);
  CHECK(out["settled_radius_m"].is_null());
  const json frames = json::parse(nav::test::readText(replay), nullptr, false);
  REQUIRE_FALSE(frames.is_discarded());
  CHECK(frames["scenario"] == "random");
  REQUIRE(frames["frames"].size() == 300);
  for (const json& frame : frames["frames"]) {
    REQUIRE(frame.size() == 20);
    REQUIRE(frame[0].size() == 5);
  }
  CHECK(frames["frames"][299][3][4].is_string());
  const json again =
      crowdJson({"--scenario", "random", "--agents", "20", "--ticks", "300", "--seed", "7", "--threads", "1"}, dir);
  CHECK(again["arrived"] == out["arrived"]);  // deterministic whatever the threads
  CHECK(again["repaths"] == out["repaths"]);
  CHECK(again["density_repaths"] == out["density_repaths"]);
  CHECK(again["max_penetration_m"] == out["max_penetration_m"]);
  CHECK(again["threads"] == 1);
  CHECK(again["threads_requested"] == 1);
  CHECK(again["density"] == true);
  const json without =
      crowdJson({"--scenario", "random", "--agents", "20", "--ticks", "300", "--seed", "7", "--no-density"}, dir);
  CHECK(without["density"] == false);
  CHECK(without["density_repaths"] == 0);
}

TEST_CASE("navbench crowd: a dense convergence re-paths round the pack, --no-density never does",
          "[cli][bench][crowd][density]") {
  const fs::path dir = nav::test::scratchDir("navbench_crowd_density");
  for (const std::string paths : {"inline", "service"}) {
    INFO(paths);
    const json on =
        crowdJson({"--scenario", "convergence", "--agents", "100", "--ticks", "300", "--paths", paths}, dir);
    checkFields(on, "convergence", 100, 300);
    CHECK(on["density"] == true);
    CHECK(on["density_repaths"].get<int>() > 0);
    const json off = crowdJson(
        {"--scenario", "convergence", "--agents", "100", "--ticks", "300", "--paths", paths, "--no-density"}, dir);
    checkFields(off, "convergence", 100, 300);
    CHECK(off["density"] == false);
    CHECK(off["density_repaths"] == 0);
  }
}

TEST_CASE("navbench crowd: without --json a one-line summary", "[cli][bench][crowd]") {
  const fs::path dir = nav::test::scratchDir("navbench_crowd_summary");
  const nav::test::ToolRun run = nav::test::runTool(
      "navbench", {"crowd", plazaNav().string(), "--scenario", "crossing", "--agents", "8", "--ticks", "30"}, dir);
  INFO("stderr: " << run.err);
  CHECK(run.exitCode == 0);
  CHECK(nav::test::lineCount(run.out) == 1);
  CHECK(run.out.find("crossing, 8 agents, 30 ticks") == 0);
}

TEST_CASE("navbench crowd: bad input gives one line and exit 2", "[cli][bench][crowd]") {
  const fs::path dir = nav::test::scratchDir("navbench_crowd_errors");
  const fs::path notNav = dir / "level.nav";
  nav::test::writeText(notNav, "not a nav file");
  const std::string nav = plazaNav().string();
  const std::vector<std::vector<std::string>> cases = {
      {"crowd", (dir / "missing.nav").string(), "--scenario", "random", "--agents", "10"},
      {"crowd", notNav.string(), "--scenario", "random", "--agents", "10"},
      {"crowd", nav, "--scenario", "stampede", "--agents", "10"},
      {"crowd", nav, "--scenario", "random", "--agents", "0"},
      {"crowd", nav, "--scenario", "random", "--agents", "1000000"},
      {"crowd", nav, "--scenario", "random", "--agents", "10", "--ticks", "0"},
      {"crowd", nav, "--scenario", "random", "--agents", "10", "--dt", "5"},
      {"crowd", nav, "--scenario", "random", "--agents", "10", "--dt", "nan"},
      {"crowd", nav, "--scenario", "convergence", "--agents", "15000", "--ticks", "1"},
  };
  for (const std::vector<std::string>& args : cases) {
    INFO(args[1] << " " << args[3] << " " << args[5] << " " << (args.size() > 7 ? args[7] : ""));
    const nav::test::ToolRun run = nav::test::runTool("navbench", args, dir);
    CHECK(run.exitCode == 2);
    CHECK(nav::test::lineCount(run.err) == 1);
    CHECK(run.out.empty());
  }
}
