/// @file navbench_crowd_detour_test.cpp
/// `navbench crowd --engine detour --level plaza.glb` on the baked plaza sample: DetourCrowd on
/// Recast's navmesh of the same geometry runs every scenario and reports the navbake engine's
/// JSON fields; its bad input gives one line and exit 2. No timing asserts. Without Recast in
/// the build (NAV_EXPECT_RECAST unset) the runs are skipped with a warning and the error test
/// checks the "built without Recast" line instead.

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>

#include "navbake_run.h"
#include "packing.h"
#include "test_paths.h"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

#if NAV_EXPECT_RECAST
constexpr bool kRecastBuilt = true;
#else
constexpr bool kRecastBuilt = false;
#endif

/// plaza.glb baked once per test process.
const fs::path& plazaNav() { return nav::test::bakedSampleOnce("plaza.glb"); }

/// `navbench crowd plaza.nav --engine detour --level plaza.glb --json` with `extraArgs`.
json detourJson(const std::vector<std::string>& extraArgs, const fs::path& dir) {
  std::vector<std::string> args = {"crowd",  plazaNav().string(), "--engine",
                                   "detour", "--level",           nav::test::samplePath("plaza.glb").string(),
                                   "--json"};
  args.insert(args.end(), extraArgs.begin(), extraArgs.end());
  return nav::test::runToolJson("navbench", args, dir);
}

/// The fields every run reports, and the values they take on the plaza whatever the scenario.
void checkFields(const json& out, const std::string& scenario, int agents, int ticks) {
  for (const char* key : {"scenario",
                          "agents",
                          "ticks",
                          "threads",
                          "dt",
                          "ms_per_tick_median",
                          "ms_per_tick_p95",
                          "ms_per_tick_max",
                          "arrived",
                          "arrival_time_s_median",
                          "arrival_time_s_max",
                          "overlaps",
                          "max_penetration_m",
                          "max_off_mesh_m",
                          "agents_without_path",
                          "path_latency_ticks_max",
                          "repaths",
                          "density_repaths",
                          "settled_radius_m",
                          "threads_requested",
                          "density",
                          "seed",
                          "engine",
                          "arrived_within_radius",
                          "move_requests"}) {
    INFO(key);
    CHECK(out.contains(key));
  }
  CHECK(out["engine"] == "detour");
  CHECK(out["scenario"] == scenario);
  CHECK(out["agents"] == agents);
  CHECK(out["ticks"] == ticks);
  CHECK(out["threads"] == 1);  // DetourCrowd is single-threaded
  CHECK(out["dt"].get<double>() == Approx(1.0 / 30.0));
  CHECK(out["ms_per_tick_p95"].get<double>() >= out["ms_per_tick_median"].get<double>());
  CHECK(out["ms_per_tick_max"].get<double>() >= out["ms_per_tick_p95"].get<double>());
  CHECK(out["overlaps"].is_number_unsigned());
  CHECK(out["max_penetration_m"].get<double>() >= 0);
  CHECK(out["max_off_mesh_m"].get<double>() <= 0.01);  // measured on Detour's own mesh: 0
  CHECK(out["agents_without_path"] == 0);
  // Measured: 1. DetourCrowd's first quick search (20 A* iterations) reaches every goal on the
  // plaza's few large polygons in the first update.
  CHECK(out["path_latency_ticks_max"] == 1);
  CHECK(out["repaths"].is_number_unsigned());
  CHECK(out["density_repaths"] == 0);
  CHECK(out["arrived"].get<int>() <= out["arrived_within_radius"].get<int>());
  CHECK(out["detour_polygons"].get<int>() > 0);
}

}  // namespace

TEST_CASE("navbench crowd --engine detour: opposing groups come within a radius of their goals",
          "[cli][bench][crowd][detour]") {
  if (!kRecastBuilt) {
    WARN("navbench was built without Recast/Detour (librecast-dev): --engine detour not tested");
    return;
  }
  const fs::path dir = nav::test::scratchDir("navbench_crowd_detour_opposing");
  const json out = detourJson({"--scenario", "opposing", "--agents", "20", "--ticks", "1300"}, dir);
  checkFields(out, "opposing", 20, 1300);
  CHECK(out["overlaps"] == 0);
  CHECK(out["move_requests"] == 20);
  CHECK(out["settled_radius_m"].is_null());
  // Measured: 17 of 20 within 0.3 m of their goals, 4 within the navbake engine's 5 cm arrival
  // distance: DetourCrowd's separation from the neighbours standing at their own goals (1.5 m
  // apart) holds the others 0.2-0.4 m short.
  CHECK(out["arrived_within_radius"].get<int>() >= 15);
  CHECK(out["arrived"].get<int>() >= 1);
  CHECK(out["arrival_time_s_max"].get<double>() >= 40.0 / 1.4 - 2);  // 40 m at 1.4 m/s at best
}

TEST_CASE("navbench crowd --engine detour: crossing and convergence on few ticks", "[cli][bench][crowd][detour]") {
  if (!kRecastBuilt) {
    WARN("navbench was built without Recast/Detour (librecast-dev): --engine detour not tested");
    return;
  }
  const fs::path dir = nav::test::scratchDir("navbench_crowd_detour_short");
  const json crossing = detourJson({"--scenario", "crossing", "--agents", "40", "--ticks", "300"}, dir);
  checkFields(crossing, "crossing", 40, 300);
  CHECK(crossing["arrived"] == 0);  // 10 s is too short for the 40 m walk
  CHECK(crossing["overlaps"] == 0);
  CHECK(crossing["settled_radius_m"].is_null());

  const json convergence = detourJson({"--scenario", "convergence", "--agents", "30", "--ticks", "300"}, dir);
  checkFields(convergence, "convergence", 30, 300);
  const double settledM = convergence["settled_radius_m"].get<double>();
  CHECK(settledM >= nav::test::packingRadiusM(30, 0.3));
  CHECK(settledM <= 20.0 + 1.5 + 0.3);  // the rings start at 20 m; no agent walks outwards
}

TEST_CASE("navbench crowd --engine detour: random goals, a new one on arrival, and the replay file",
          "[cli][bench][crowd][detour]") {
  if (!kRecastBuilt) {
    WARN("navbench was built without Recast/Detour (librecast-dev): --engine detour not tested");
    return;
  }
  const fs::path dir = nav::test::scratchDir("navbench_crowd_detour_random");
  const fs::path replay = dir / "replay.json";
  const json out = detourJson(
      {"--scenario", "random", "--agents", "20", "--ticks", "300", "--seed", "7", "--replay-out", replay.string()},
      dir);
  checkFields(out, "random", 20, 300);
  CHECK(out["overlaps"] == 0);
  CHECK(out["settled_radius_m"].is_null());
  CHECK(out["arrived"].get<int>() >= 1);                          // measured: 2
  CHECK(out["move_requests"] == 20 + out["arrived"].get<int>());  // a new goal on every arrival
  const json frames = json::parse(nav::test::readText(replay), nullptr, false);
  REQUIRE_FALSE(frames.is_discarded());
  CHECK(frames["scenario"] == "random");
  REQUIRE(frames["frames"].size() == 300);
  for (const json& frame : frames["frames"]) {
    REQUIRE(frame.size() == 20);
    REQUIRE(frame[0].size() == 5);
  }
  CHECK(frames["frames"][299][3][4].is_string());
  const json again = detourJson(
      {"--scenario", "random", "--agents", "20", "--ticks", "300", "--seed", "7", "--threads", "2", "--no-density"},
      dir);
  CHECK(again["arrived"] == out["arrived"]);  // deterministic, and the two flags change nothing
  CHECK(again["max_penetration_m"] == out["max_penetration_m"]);
  CHECK(again["threads"] == 1);
  CHECK(again["threads_requested"] == 2);
  CHECK(again["density"] == false);
}

TEST_CASE("navbench crowd --engine: bad input gives one line and exit 2, nothing written",
          "[cli][bench][crowd][detour]") {
  const fs::path dir = nav::test::scratchDir("navbench_crowd_detour_errors");
  const fs::path notGlb = dir / "level.glb";
  nav::test::writeText(notGlb, "not a glb file");
  const fs::path replay = dir / "replay.json";
  const std::string nav = plazaNav().string();
  const std::string plaza = nav::test::samplePath("plaza.glb").string();
  const std::vector<std::string> common = {"crowd",   nav, "--scenario",   "random",        "--agents", "10",
                                           "--ticks", "5", "--replay-out", replay.string(), "--json"};
  std::vector<std::vector<std::string>> cases = {
      {"--engine", "detour"},  // no --level
      {"--engine", "detour", "--level", (dir / "missing.glb").string()},
      {"--engine", "detour", "--level", notGlb.string()},
      {"--engine", "recast", "--level", plaza},
  };
  if (!kRecastBuilt) cases.push_back({"--engine", "detour", "--level", plaza});  // built without Recast
  for (const std::vector<std::string>& extra : cases) {
    std::vector<std::string> args = common;
    args.insert(args.end(), extra.begin(), extra.end());
    INFO(extra[1] << " " << (extra.size() > 3 ? extra[3] : ""));
    const nav::test::ToolRun run = nav::test::runTool("navbench", args, dir);
    INFO("stderr: " << run.err);
    CHECK(run.exitCode == 2);
    CHECK(nav::test::lineCount(run.err) == 1);
    CHECK(run.out.empty());
    CHECK_FALSE(fs::exists(replay));
  }
}
