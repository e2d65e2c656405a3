/// @file navbake_errors_test.cpp
/// navbake on bad input (the failure contract of docs/robustness.md and docs/baking.md, Exit codes
/// and errors): exit code 2 (1 for I/O failures), exactly one line on stderr naming the file or
/// flag and the problem, the existing OUTPUT byte-for-byte untouched and no temporary file left
/// beside it.

#include <catch2/catch.hpp>

#include <cstring>

#include "navbake_run.h"
#include "test_paths.h"

namespace {

namespace fs = std::filesystem;
const std::string kPreviousOutput = "the previous good output, which must survive a failed bake\n";

/// A scratch folder holding out.nav with known bytes.
fs::path folderWithOutput(const std::string& name) {
  const fs::path dir = nav::test::scratchDir("navbake_errors_" + name);
  nav::test::writeText(dir / "out.nav", kPreviousOutput);
  return dir;
}

/// A GLB (glTF 2.0 binary) with one node and no mesh: valid, but without a single triangle.
std::string glbWithoutTriangles() {
  std::string json = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"name":"empty"}]})";
  while (json.size() % 4 != 0) json += ' ';
  std::string glb;
  auto appendU32 = [&glb](uint32_t v) {
    for (int byte = 0; byte < 4; ++byte) glb.push_back(static_cast<char>((v >> (8 * byte)) & 0xffu));
  };
  glb += "glTF";
  appendU32(2);                                               // container version
  appendU32(static_cast<uint32_t>(12 + 8 + json.size()));     // total length
  appendU32(static_cast<uint32_t>(json.size()));              // JSON chunk length
  glb += "JSON";
  glb += json;
  return glb;
}

/// Runs navbake in `dir` and checks the failure contract; `mention` must appear in the message.
void checkRejected(const fs::path& dir, const std::vector<std::string>& args, int expectedExit,
                   const std::string& mention) {
  const std::vector<std::string> before = nav::test::fileNames(dir);
  const nav::test::ToolRun run = nav::test::runNavbake(args, dir);
  INFO("stderr: " << run.err);
  CHECK(run.exitCode == expectedExit);
  CHECK(nav::test::lineCount(run.err) == 1);
  CHECK(run.err.rfind("navbake: ", 0) == 0);
  CHECK(run.err.find(mention) != std::string::npos);
  CHECK(run.out.empty());
  CHECK(nav::test::readText(dir / "out.nav") == kPreviousOutput);
  CHECK(nav::test::fileNames(dir) == before);  // no output, no temporary left behind
}

}  // namespace

TEST_CASE("navbake: a missing input exits 2 naming the file", "[cli][navbake][errors]") {
  const fs::path dir = folderWithOutput("missing");
  const std::string input = (dir / "no_such_level.glb").string();
  checkRejected(dir, {input, "-o", (dir / "out.nav").string()}, 2, input);
}

TEST_CASE("navbake: a directory as input exits 2", "[cli][navbake][errors]") {
  const fs::path dir = folderWithOutput("directory");
  fs::create_directory(dir / "level_dir.glb");
  const std::string input = (dir / "level_dir.glb").string();
  checkRejected(dir, {input, "-o", (dir / "out.nav").string()}, 2, input);
}

TEST_CASE("navbake: an empty file exits 2", "[cli][navbake][errors]") {
  const fs::path dir = folderWithOutput("empty");
  nav::test::writeText(dir / "empty.glb", "");
  checkRejected(dir, {(dir / "empty.glb").string(), "-o", (dir / "out.nav").string()}, 2, (dir / "empty.glb").string());
}

TEST_CASE("navbake: a garbage file exits 2", "[cli][navbake][errors]") {
  const fs::path dir = folderWithOutput("garbage");
  std::string garbage;
  for (int i = 0; i < 4096; ++i) garbage += static_cast<char>((i * 7919 + 13) % 251);
  nav::test::writeText(dir / "garbage.glb", garbage);
  checkRejected(dir, {(dir / "garbage.glb").string(), "-o", (dir / "out.nav").string()}, 2,
                (dir / "garbage.glb").string());
}

TEST_CASE("navbake: an unsupported format exits 2", "[cli][navbake][errors]") {
  const fs::path dir = folderWithOutput("unsupported");
  nav::test::writeText(dir / "level.nosuchformat", "this is not a level in any format\n");
  checkRejected(dir, {(dir / "level.nosuchformat").string(), "-o", (dir / "out.nav").string()}, 2,
                (dir / "level.nosuchformat").string());
}

TEST_CASE("navbake: a glb without triangles exits 2", "[cli][navbake][errors]") {
  const fs::path dir = folderWithOutput("no_triangles");
  nav::test::writeText(dir / "empty_scene.glb", glbWithoutTriangles());
  checkRejected(dir, {(dir / "empty_scene.glb").string(), "-o", (dir / "out.nav").string()}, 2,
                (dir / "empty_scene.glb").string());
}

TEST_CASE("navbake: an out-of-range flag value exits 2 naming the flag", "[cli][navbake][errors]") {
  const fs::path dir = folderWithOutput("bad_flag");
  const std::string level = nav::test::samplePath("courtyard.glb").string();
  checkRejected(dir, {level, "-o", (dir / "out.nav").string(), "--cell-size", "-1"}, 2, "--cell-size");
  checkRejected(dir, {level, "-o", (dir / "out.nav").string(), "--verts-per-poly", "9"}, 2, "--verts-per-poly");
  checkRejected(dir, {level, "-o", (dir / "out.nav").string(), "--agent-height", "abc"}, 2, "--agent-height");
  checkRejected(dir, {level, "-o", (dir / "out.nav").string(), "--preset", "fast"}, 2, "--preset");
  checkRejected(dir, {level, "-o", (dir / "out.nav").string(), "--no-such-flag"}, 2, "--no-such-flag");
}

TEST_CASE("navbake: an unknown config key exits 2 naming the key and the file", "[cli][navbake][errors]") {
  const fs::path dir = folderWithOutput("config_key");
  const std::string config = (dir / "config.json").string();
  nav::test::writeText(config, R"({"cell_size_m": 0.2, "cell_size_mm": 200})");
  const std::string level = nav::test::samplePath("courtyard.glb").string();
  checkRejected(dir, {level, "-o", (dir / "out.nav").string(), "--config", config}, 2, "cell_size_mm");
  checkRejected(dir, {level, "-o", (dir / "out.nav").string(), "--config", config}, 2, config);
}

TEST_CASE("navbake: a bad config file exits 2 naming the file", "[cli][navbake][errors]") {
  const fs::path dir = folderWithOutput("config_file");
  const std::string level = nav::test::samplePath("courtyard.glb").string();
  const std::string notJson = (dir / "not_json.json").string();
  nav::test::writeText(notJson, "{cell_size_m: 0.2");
  checkRejected(dir, {level, "-o", (dir / "out.nav").string(), "--config", notJson}, 2, notJson);
  const std::string wrongType = (dir / "wrong_type.json").string();
  nav::test::writeText(wrongType, R"({"tile_size_cells": "big"})");
  checkRejected(dir, {level, "-o", (dir / "out.nav").string(), "--config", wrongType}, 2, "tile_size_cells");
  const std::string outOfRange = (dir / "out_of_range.json").string();
  nav::test::writeText(outOfRange, R"({"max_slope_deg": 95})");
  checkRejected(dir, {level, "-o", (dir / "out.nav").string(), "--config", outOfRange}, 2, "max_slope_deg");
  const std::string missing = (dir / "missing.json").string();
  checkRejected(dir, {level, "-o", (dir / "out.nav").string(), "--config", missing}, 2, missing);
}

TEST_CASE("navbake: an output in a missing folder exits 1 after the bake", "[cli][navbake][errors]") {
  const fs::path dir = folderWithOutput("io_failure");
  const std::string level = nav::test::samplePath("courtyard.glb").string();
  const std::string output = (dir / "no_such_folder" / "out.nav").string();
  checkRejected(dir, {level, "-o", output, "--preset", "recast-demo", "--quiet"}, 1, "no_such_folder");
}

TEST_CASE("navbake: a directory as output exits 2", "[cli][navbake][errors]") {
  const fs::path dir = folderWithOutput("output_dir");
  fs::create_directory(dir / "out_dir.nav");
  const std::string level = nav::test::samplePath("courtyard.glb").string();
  checkRejected(dir, {level, "-o", (dir / "out_dir.nav").string()}, 2, "out_dir.nav");
}
