/// @file query_tools_test.cpp
/// `navinspect query`, `navbench query` and `navbench hotswap`: JSON contracts (issues 4 and 5),
/// one-line errors with exit code 2 on bad files and pairs.

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <fstream>

#include "inspect_support.h"
#include "service_fixture.h"
#include "test_paths.h"

using nav::test::GridLevel;
using nav::test::ToolRun;

namespace {

/// A 12 x 12 m room with a block in the middle, and a closed-off 4 x 4 m corner (cells x, z >= 8
/// behind walls at x = 7 and z = 7 are an island).
GridLevel islandLevel() {
  GridLevel level;
  for (int z = 0; z < 12; ++z) {
    std::string row = "............";
    if (z >= 2 && z < 5) row.replace(2, 3, "###");
    if (z == 7) row.replace(7, 5, "#####");
    if (z > 7) row[7] = '#';
    level.rows.push_back(row);
  }
  return level;
}

std::filesystem::path writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

std::filesystem::path navbenchPath() { return nav::test::binaryDir() / "cli" / "navbench"; }

}  // namespace

TEST_CASE("navinspect query --json: one object a pair, in order", "[cli][query]") {
  const auto dir = nav::test::scratchDir("cli_query_json");
  const GridLevel level = islandLevel();
  REQUIRE(nav::test::writeGridNav(level, dir / "level.nav"));
  const auto pairs = writeText(dir / "pairs.txt",
                               "# start end\n"
                               "0.5 0 0.5 6.5 0 6.5\n"       // around the block: complete
                               "0.5 0 0.5 10.5 0 10.5\n"     // into the walled-off corner: partial
                               "50 0 50 0.5 0 0.5\n");       // start far from the mesh: not found
  const ToolRun run = nav::test::runNavinspect(
      {"query", (dir / "level.nav").string(), "--pairs", pairs.string(), "--smooth", "medium", "--json"}, dir);
  REQUIRE(run.exitCode == 0);
  CHECK(run.err.empty());
  const nlohmann::json out = nlohmann::json::parse(run.out);
  REQUIRE(out.is_array());
  REQUIRE(out.size() == 3);
  for (const auto& path : out) {
    for (const char* key : {"found", "complete", "length_m", "corridor_polygons", "nodes", "points"}) {
      CHECK(path.contains(key));
    }
  }
  CHECK(out[0]["found"] == true);
  CHECK(out[0]["complete"] == true);
  CHECK(out[0]["length_m"].get<double>() >= std::hypot(6.0, 6.0) - 1e-3);
  CHECK(out[0]["corridor_polygons"].get<int>() >= 7);
  CHECK(out[0]["nodes"].get<int>() > 0);
  const auto& first = out[0]["points"].front();
  CHECK(first[0].get<double>() == Approx(0.5));
  CHECK(first[2].get<double>() == Approx(0.5));
  CHECK(out[1]["found"] == true);
  CHECK(out[1]["complete"] == false);
  CHECK(out[2]["found"] == false);
  CHECK(out[2]["points"].empty());
}

TEST_CASE("navinspect query: bad pairs, extents or file give one line and exit 2", "[cli][query]") {
  const auto dir = nav::test::scratchDir("cli_query_errors");
  REQUIRE(nav::test::writeGridNav(islandLevel(), dir / "level.nav"));
  const auto good = writeText(dir / "good.txt", "0.5 0 0.5 6.5 0 6.5\n");
  const auto bad = writeText(dir / "bad.txt", "0.5 0 0.5 6.5 0 6.5\n1 2 three 4 5 6\n");
  const auto corrupt = writeText(dir / "corrupt.nav", "this is not a navmesh");
  const std::string nav = (dir / "level.nav").string();

  ToolRun run = nav::test::runNavinspect({"query", nav, "--pairs", bad.string(), "--json"}, dir);
  CHECK(run.exitCode == 2);
  CHECK(run.out.empty());
  CHECK(nav::test::lineCount(run.err) == 1);
  CHECK(run.err.find("bad.txt:2") != std::string::npos);

  run = nav::test::runNavinspect({"query", nav, "--pairs", good.string(), "--extents", "1,x,1"}, dir);
  CHECK(run.exitCode == 2);
  CHECK(nav::test::lineCount(run.err) == 1);

  run = nav::test::runNavinspect({"query", corrupt.string(), "--pairs", good.string(), "--json"}, dir);
  CHECK(run.exitCode == 2);
  CHECK(run.out.empty());
  CHECK(nav::test::lineCount(run.err) == 1);
  CHECK(run.err.find("corrupt.nav") != std::string::npos);

  run = nav::test::runNavinspect({"query", nav, "--pairs", good.string(), "--smooth", "silky"}, dir);
  CHECK(run.exitCode == 2);
}

TEST_CASE("navinspect query --extents sets the nearest-polygon search box", "[cli][query]") {
  const auto dir = nav::test::scratchDir("cli_query_extents");
  REQUIRE(nav::test::writeGridNav(islandLevel(), dir / "level.nav"));
  const auto above = writeText(dir / "above.txt", "0.5 1.5 0.5 6.5 0 6.5\n");  // start 1.5 m above the floor
  const std::string nav = (dir / "level.nav").string();
  ToolRun run = nav::test::runNavinspect({"query", nav, "--pairs", above.string(), "--json"}, dir);
  REQUIRE(run.exitCode == 0);
  CHECK(nlohmann::json::parse(run.out)[0]["found"] == true);  // default half extents 2, 4, 2
  run = nav::test::runNavinspect({"query", nav, "--pairs", above.string(), "--extents", "0.5,0.5,0.5", "--json"}, dir);
  REQUIRE(run.exitCode == 0);
  CHECK(nlohmann::json::parse(run.out)[0]["found"] == false);
}

TEST_CASE("navbench query --json reports latency and throughput", "[cli][query][bench]") {
  const auto dir = nav::test::scratchDir("cli_bench_query");
  REQUIRE(nav::test::writeGridNav(islandLevel(), dir / "level.nav"));
  const auto pairs = writeText(dir / "pairs.txt", "0.5 0 0.5 6.5 0 6.5\n0.5 0 0.5 10.5 0 10.5\n11 0 1 1 0 11\n");
  const ToolRun run = nav::test::runTool(
      navbenchPath(), {"query", (dir / "level.nav").string(), "--pairs", pairs.string(), "--threads", "2",
                       "--repeat", "4", "--json"}, dir);
  REQUIRE(run.exitCode == 0);
  const nlohmann::json out = nlohmann::json::parse(run.out);
  CHECK(out["queries"] == 12);
  CHECK(out["threads"] == 2);
  CHECK(out["complete"] == 2);
  CHECK(out["median_us"].get<double>() > 0);
  CHECK(out["p99_us"].get<double>() >= out["median_us"].get<double>());
  CHECK(out["queries_per_s"].get<double>() > 0);
}

TEST_CASE("navbench hotswap --json: queries while tiles swap, none failed", "[cli][query][bench]") {
  const auto dir = nav::test::scratchDir("cli_bench_hotswap");
  const GridLevel a = islandLevel();
  GridLevel b = a;
  b.rows[5].replace(5, 2, "##");  // one tile differs
  b.rows[9] = "............";      // ... and another: the island opens
  REQUIRE(nav::test::writeGridNav(a, dir / "a.nav"));
  REQUIRE(nav::test::writeGridNav(b, dir / "b.nav"));
  ToolRun run = nav::test::runTool(navbenchPath(), {"hotswap", (dir / "a.nav").string(), "--with",
                                                    (dir / "b.nav").string(), "--threads", "2", "--seconds", "0.6",
                                                    "--writer-nice", "0", "--json"}, dir);
  REQUIRE(run.exitCode == 0);
  const nlohmann::json out = nlohmann::json::parse(run.out);
  for (const char* key : {"queries", "failed", "swaps", "median_us", "p99_us", "p99_us_while_swapping", "swap_p99_us"}) {
    CHECK(out.contains(key));
  }
  CHECK(out["queries"].get<int>() > 0);
  CHECK(out["swaps"].get<int>() > 0);
  CHECK(out["failed"] == 0);
  REQUIRE(out.contains("failed_by"));  // reason -> count, only reasons that occurred
  CHECK(out["failed_by"].is_object());
  CHECK(out["failed_by"].empty());
  CHECK(out["changed_tiles"].get<int>() >= 2);
  CHECK(out["writer_nice"] == 0);

  // A rate-limited writer: it still swaps, nothing fails, the settings are echoed.
  run = nav::test::runTool(navbenchPath(), {"hotswap", (dir / "a.nav").string(), "--with", (dir / "b.nav").string(),
                                            "--threads", "1", "--seconds", "0.6", "--phase-ms", "50", "--swaps-per-s",
                                            "500", "--writer-nice", "0", "--json"}, dir);
  REQUIRE(run.exitCode == 0);
  const nlohmann::json limited = nlohmann::json::parse(run.out);
  CHECK(limited["swaps"].get<int>() > 0);
  CHECK(limited["failed"] == 0);
  CHECK(limited["swaps_per_s_limit"] == 500.0);
  CHECK(limited["phase_ms"] == 50.0);
  // The default writer runs at background priority (nice 19). On a busy machine it may get no CPU
  // at all in a short run (the runs above set the readers' priority to check that swaps happen),
  // so only "nothing failed" and the echoed setting are checked.
  run = nav::test::runTool(navbenchPath(), {"hotswap", (dir / "a.nav").string(), "--with", (dir / "b.nav").string(),
                                            "--threads", "1", "--seconds", "0.3", "--json"}, dir);
  REQUIRE(run.exitCode == 0);
  const nlohmann::json background = nlohmann::json::parse(run.out);
  CHECK(background["failed"] == 0);
  CHECK(background["writer_nice"] == 19);

  run = nav::test::runTool(navbenchPath(), {"hotswap", (dir / "a.nav").string(), "--with", (dir / "a.nav").string(),
                                            "--seconds", "0.2", "--json"}, dir);
  CHECK(run.exitCode == 2);  // nothing differs: nothing to swap
  CHECK(nav::test::lineCount(run.err) == 1);
}

TEST_CASE("navinspect query GRAPH.json: a point graph answers with the .nav query's JSON", "[cli][query][graph]") {
  const auto dir = nav::test::scratchDir("cli_query_graph");
  // A 10 m square 0-1-2-3 and a dearer shortcut through node 4 in its middle.
  const auto graph = writeText(dir / "ring.json", R"({"nodes": [[0,0,0],[10,0,0],[10,0,10],[0,0,10],[5,0,5]],)"
                                                  R"( "edges": [[0,1],[1,2],[2,3],[3,0],[0,4,20],[4,2,20]]})");
  const auto pairs = writeText(dir / "pairs.txt", "0.2 0 0.1 9.9 0 10.2\n100 0 0 0 0 0\n");
  const ToolRun run = nav::test::runNavinspect({"query", graph.string(), "--pairs", pairs.string(), "--json"}, dir);
  REQUIRE(run.exitCode == 0);
  const nlohmann::json out = nlohmann::json::parse(run.out);
  REQUIRE(out.size() == 2);
  for (const auto& path : out) {
    for (const char* key : {"found", "complete", "length_m", "corridor_polygons", "nodes", "points"}) {
      CHECK(path.contains(key));
    }
  }
  CHECK(out[0]["complete"] == true);
  CHECK(out[0]["length_m"].get<double>() == Approx(20.0));
  CHECK(out[0]["corridor_polygons"] == 3);
  CHECK(out[0]["points"][1] == nlohmann::json::parse("[10.0, 0.0, 0.0]"));
  CHECK(out[1]["found"] == false);

  const auto bad = writeText(dir / "bad.json", R"({"nodes": [[0,0,0]], "edges": [[0,3]]})");
  const ToolRun broken = nav::test::runNavinspect({"query", bad.string(), "--pairs", pairs.string(), "--json"}, dir);
  CHECK(broken.exitCode == 2);
  CHECK(broken.out.empty());
  CHECK(nav::test::lineCount(broken.err) == 1);
  CHECK(broken.err.find("bad.json: edges[0]: node index 3 is not a node (1 nodes)") != std::string::npos);
}
