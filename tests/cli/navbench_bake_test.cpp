/// @file navbench_bake_test.cpp
/// `navbench bake` (the bake benchmark): its JSON fields, median timings, agreement with
/// navbake's own statistics, and the optional Recast reference fields.

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "navbake_run.h"
#include "test_paths.h"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

json benchJson(const std::vector<std::string>& args, const fs::path& dir) {
  return nav::test::runToolJson("navbench", args, dir);
}

}  // namespace

TEST_CASE("navbench bake: JSON fields, consistent with navbake's stats", "[cli][navbake][bench]") {
  const fs::path dir = nav::test::scratchDir("navbench_bake");
  const std::string level = nav::test::samplePath("courtyard.glb").string();
  const json bench = benchJson({"bake", level, "--preset", "recast-demo", "--threads", "1", "--repeat", "2", "--json"}, dir);
  for (const char* key : {"level", "preset", "threads", "triangles", "tiles", "polygons", "walkable_area_m2", "bake_ms",
                          "timings_ms"}) {
    INFO(key);
    CHECK(bench.contains(key));
  }
  CHECK(bench["level"] == "courtyard");
  CHECK(bench["preset"] == "recast-demo");
  CHECK(bench["threads"] == 1);
  CHECK(bench["triangles"].get<int>() > 0);
  CHECK(bench["bake_ms"].get<double>() > 0);
  CHECK(bench["bake_cpu_ms"].get<double>() > 0);
  CHECK(bench["timings_ms"].contains("voxelize"));
  CHECK_FALSE(bench["timings_ms"].contains("import"));  // import is measured apart from the bake
  CHECK_FALSE(bench.contains("recast_solo_bake_ms"));   // no reference for the sample level

  const nav::test::ToolRun baked = nav::test::runNavbake(
      {level, "-o", (dir / "out.nav").string(), "--preset", "recast-demo", "--quiet", "--json"}, dir);
  REQUIRE(baked.exitCode == 0);
  const json stats = json::parse(baked.out);
  CHECK(bench["polygons"] == stats["polygons"]);
  CHECK(bench["tiles"] == stats["tiles_total"]);
}

TEST_CASE("navbench bake: the first bake and the page faults are reported, and --plain-process says so",
          "[cli][navbake][bench]") {
  const fs::path dir = nav::test::scratchDir("navbench_bake_first");
  const std::string level = nav::test::samplePath("courtyard.glb").string();
  const json bench = benchJson({"bake", level, "--threads", "1", "--repeat", "3", "--json"}, dir);
  CHECK(bench["first_bake_ms"].get<double>() >= bench["bake_ms_min"].get<double>());
  CHECK(bench["first_bake_page_faults"].get<long>() >= 0);
  CHECK(bench["page_faults"].get<double>() >= 0);
  CHECK(bench["process_setup"] == "navbake");
  const json plain = benchJson({"bake", level, "--threads", "1", "--repeat", "1", "--plain-process", "--json"}, dir);
  CHECK(plain["process_setup"] == "plain");
  CHECK(plain["first_bake_ms"].get<double>() == plain["bake_ms"].get<double>());  // one bake: the first
  CHECK(plain["polygons"] == bench["polygons"]);  // the setup never changes the output
}

TEST_CASE("navbench bake: the Recast reference fields come from --reference", "[cli][navbake][bench]") {
  const fs::path dir = nav::test::scratchDir("navbench_bake_reference");
  nav::test::writeText(dir / "ref.json",
                       R"({"detour": {"solo_bake_ms": 12.5, "polygons": 150, "walkable_area_xz_m2": 1400.0}})");
  const json bench = benchJson({"bake", nav::test::samplePath("courtyard.glb").string(), "--preset", "recast-demo",
                                "--repeat", "1", "--reference", (dir / "ref.json").string(), "--json"},
                               dir);
  CHECK(bench["recast_solo_bake_ms"] == 12.5);
  CHECK(bench["recast_polygons"] == 150);
  CHECK(bench["recast_walkable_area_m2"] == 1400.0);
}

TEST_CASE("navbench bake: a missing level exits 2", "[cli][navbake][bench]") {
  const fs::path dir = nav::test::scratchDir("navbench_bake_missing");
  const nav::test::ToolRun run = nav::test::runTool("navbench", {"bake", (dir / "none.glb").string(), "--json"}, dir);
  CHECK(run.exitCode == 2);
  CHECK(nav::test::lineCount(run.err) == 1);
  CHECK(run.out.empty());
}

#if NAV_EXPECT_RECAST
TEST_CASE("navbench bake --recast: Recast's solo bake of the same triangles, beside ours", "[cli][navbake][bench]") {
  const fs::path dir = nav::test::scratchDir("navbench_bake_recast");
  const json bench = benchJson({"bake", nav::test::samplePath("courtyard.glb").string(), "--preset", "recast-demo",
                                "--threads", "1", "--repeat", "3", "--recast", "--json"},
                               dir);
  REQUIRE(bench.contains("recast_local"));
  const json& recast = bench["recast_local"];
  CHECK(recast["library"].get<std::string>().rfind("librecast-dev ", 0) == 0);
  // RecastDemo's cell counts for the recast-demo preset (radius 0.6 m / 0.3 m, climb 0.9 m / 0.2 m, 12 m / 0.3 m).
  CHECK(recast["walkable_radius_cells"] == 2);
  CHECK(recast["walkable_climb_cells"] == 4);
  CHECK(recast["max_edge_len_cells"] == 40);
  // The same level: Recast's navmesh covers about what ours does.
  const double ours = bench["walkable_area_m2"].get<double>();
  const double theirs = recast["walkable_area_m2"].get<double>();
  CHECK(theirs > 0.95 * ours);
  CHECK(theirs < 1.05 * ours);
  CHECK(recast["polygons"].get<int>() > 0);
  CHECK(recast["solo_bake_ms"].get<double>() > 0);
  CHECK(recast["solo_bake_ms_min"].get<double>() <= recast["solo_bake_ms"].get<double>());
  CHECK(recast["timings_ms"]["voxelize"].get<double>() > 0);
  CHECK(recast["ratio"].get<double>() == Approx(bench["bake_ms"].get<double>() / recast["solo_bake_ms"].get<double>()));
  CHECK(bench["bake_ms_min"].get<double>() <= bench["bake_ms"].get<double>());

  CHECK(recast["ran_first"] == false);
  CHECK(recast["first_solo_bake_ms"].get<double>() >= recast["solo_bake_ms_min"].get<double>());
  const json first = benchJson({"bake", nav::test::samplePath("courtyard.glb").string(), "--preset", "recast-demo",
                                "--threads", "1", "--repeat", "2", "--recast", "--recast-first", "--json"},
                               dir);
  CHECK(first["recast_local"]["ran_first"] == true);
  CHECK(first["recast_local"]["polygons"] == recast["polygons"]);

  // Without --json: a second line with Recast's time and the ratio.
  const nav::test::ToolRun text = nav::test::runTool(
      "navbench", {"bake", nav::test::samplePath("courtyard.glb").string(), "--repeat", "1", "--recast"}, dir);
  REQUIRE(text.exitCode == 0);
  CHECK(nav::test::lineCount(text.out) == 2);
  CHECK(text.out.find("Recast solo here (librecast-dev ") != std::string::npos);
  CHECK(text.out.find("x of it") != std::string::npos);
}
#else
TEST_CASE("navbench bake --recast: built without librecast-dev, exits 2 with one line", "[cli][navbake][bench]") {
  const fs::path dir = nav::test::scratchDir("navbench_bake_recast");
  const nav::test::ToolRun run = nav::test::runTool(
      "navbench", {"bake", nav::test::samplePath("courtyard.glb").string(), "--recast", "--json"}, dir);
  CHECK(run.exitCode == 2);
  CHECK(nav::test::lineCount(run.err) == 1);
  CHECK(run.err.find("librecast-dev") != std::string::npos);
  CHECK(run.out.empty());
}
#endif
