/// @file levelgen_files.cpp
/// navbake_levelgen's outputs: the committed levels are exactly what the generator writes today,
/// the bytes are reproducible, and the command line fails cleanly on bad usage.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <sys/wait.h>
#include <fstream>
#include <string>

#include "courtyard_layout.h"
#include "levels.h"
#include "levelgen_support.h"
#include "test_paths.h"

namespace {

using nav::test::levelgen::readBytes;

/// `path` in double quotes, for a shell command line.
std::string quoted(const std::filesystem::path& path) {
  std::string text = "\"";
  text += path.string();
  text += '"';
  return text;
}

/// Runs the generator with `arguments`; returns its exit code and puts its stderr in `errorText`.
int runLevelgen(const std::string& arguments, const std::filesystem::path& scratch, std::string& errorText) {
  const std::filesystem::path errorFile = scratch / "stderr.txt";
  const std::string command = quoted(NAV_LEVELGEN_EXE) + " " + arguments + " 2> " + quoted(errorFile) + " > /dev/null";
  const int status = std::system(command.c_str());
  const std::vector<uint8_t> bytes = readBytes(errorFile);
  errorText.assign(bytes.begin(), bytes.end());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST_CASE("levelgen: regenerating courtyard.glb gives the committed bytes", "[bake][samples][levelgen]") {
  const std::vector<uint8_t> committed = readBytes(nav::test::samplePath("courtyard.glb"));
  REQUIRE_FALSE(committed.empty());
  CHECK(nav::samples::encodeGlb(nav::samples::buildCourtyard()) == committed);
}

TEST_CASE("levelgen: regenerating maze.glb gives the committed bytes", "[bake][samples][levelgen]") {
  const std::vector<uint8_t> committed = readBytes(nav::test::samplePath("maze.glb"));
  REQUIRE_FALSE(committed.empty());
  CHECK(nav::samples::encodeGlb(nav::samples::buildMaze(nav::samples::maze::kSeed)) == committed);
}

TEST_CASE("levelgen: the committed levels stay under 2 MB together", "[bake][samples][levelgen]") {
  const auto total = std::filesystem::file_size(nav::test::samplePath("courtyard.glb")) +
                     std::filesystem::file_size(nav::test::samplePath("maze.glb"));
  CHECK(total < 2u * 1024u * 1024u);
}

TEST_CASE("levelgen: splitmix64 gives the reference sequence", "[bake][samples][levelgen]") {
  nav::samples::SplitMix64 random(1234567);  // the published test vector for this seed
  CHECK(random.next() == 6457827717110365317ull);
  CHECK(random.next() == 3203168211198807973ull);
  CHECK(random.next() == 9817491932198370423ull);
}

TEST_CASE("levelgen: the maze seed decides the maze", "[bake][samples][levelgen]") {
  const auto first = nav::samples::encodeGlb(nav::samples::buildMaze(12345));
  CHECK(first == nav::samples::encodeGlb(nav::samples::buildMaze(12345)));
  CHECK(first != nav::samples::encodeGlb(nav::samples::buildMaze(12346)));
}

TEST_CASE("levelgen: the 1 km terrain stays within 500k triangles and its square", "[bake][samples][levelgen]") {
  const nav::samples::Scene scene = nav::samples::buildTerrain(1000.0, nav::samples::terrain::kSeed);
  size_t triangles = 0;
  float minX = 1e9f, maxX = -1e9f, minY = 1e9f, maxY = -1e9f;
  for (const nav::samples::SceneNode& node : scene.nodes) {
    triangles += nav::samples::triangleCount(node.mesh);
    if (node.name != "terrain") continue;
    for (const nav::samples::Vec3& p : node.mesh.positions) {
      minX = std::min(minX, p.x), maxX = std::max(maxX, p.x);
      minY = std::min(minY, p.y), maxY = std::max(maxY, p.y);
    }
  }
  CHECK(triangles <= 500000u);
  CHECK(triangles >= 300000u);  // 400 x 400 cells of two triangles, plus buildings
  CHECK(minX == 0.0f);
  CHECK(maxX == 1000.0f);
  CHECK(maxY - minY < 20.0f);  // gentle hills: at most 8 m either way
  REQUIRE(scene.nodes.size() == 2);
  CHECK(scene.nodes[1].name == "buildings");
  CHECK(nav::samples::triangleCount(scene.nodes[1].mesh) / 12 >= 100u);  // about 160 boxes
}

TEST_CASE("levelgen: a small terrain written by the tool loads in assimp", "[bake][samples][levelgen][cli]") {
  const std::filesystem::path scratch = nav::test::scratchDir("levelgen_terrain");
  std::string errorText;
  REQUIRE(runLevelgen("terrain --size-m 200 -o " + quoted(scratch / "t.glb"), scratch, errorText) == 0);
  CHECK(errorText.empty());
  CHECK_FALSE(std::filesystem::exists(scratch / "t.glb.tmp"));
  std::string error;
  const auto level = nav::test::levelgen::importWithAssimp(scratch / "t.glb", &error);
  REQUIRE(level.has_value());
  CHECK(level->triangles.size() >= 80u * 80u * 2u);  // 2.5 m cells over 200 m
}

TEST_CASE("levelgen: all --out-dir writes both committed levels", "[bake][samples][levelgen][cli]") {
  const std::filesystem::path scratch = nav::test::scratchDir("levelgen_all");
  std::string errorText;
  const std::filesystem::path outDir = scratch / "new-folder";  // created by the tool
  REQUIRE(runLevelgen("all --out-dir " + quoted(outDir), scratch, errorText) == 0);
  CHECK(readBytes(outDir / "courtyard.glb") == readBytes(nav::test::samplePath("courtyard.glb")));
  CHECK(readBytes(outDir / "maze.glb") == readBytes(nav::test::samplePath("maze.glb")));
}

TEST_CASE("levelgen: bad usage exits 2 with one line and writes nothing", "[bake][samples][levelgen][cli]") {
  const std::filesystem::path scratch = nav::test::scratchDir("levelgen_usage");
  const std::string out = quoted(scratch / "x.glb");
  const std::string cases[] = {"",
                               "castle -o " + out,
                               "courtyard",
                               "terrain --size-m -5 -o " + out,
                               "maze --seed abc -o " + out,
                               "courtyard --bogus -o " + out,
                               "courtyard -o " + out + " extra",
                               "courtyard --seed 3 -o " + out,
                               "maze --size-m 50 -o " + out,
                               "all"};
  for (const std::string& arguments : cases) {
    INFO("arguments: " << arguments);
    std::string errorText;
    CHECK(runLevelgen(arguments, scratch, errorText) == 2);
    CHECK(errorText.rfind("navbake_levelgen: ", 0) == 0);
    CHECK(std::count(errorText.begin(), errorText.end(), '\n') == 1);
  }
  std::string errorText;
  CHECK(runLevelgen("terrain --size-m 5 -o " + out, scratch, errorText) == 2);
  CHECK_FALSE(std::filesystem::exists(scratch / "x.glb"));
}

TEST_CASE("levelgen: an unwritable output exits 1 naming the file", "[bake][samples][levelgen][cli]") {
  const std::filesystem::path scratch = nav::test::scratchDir("levelgen_unwritable");
  const std::filesystem::path target = scratch / "no-such-folder" / "c.glb";
  std::string errorText;
  CHECK(runLevelgen("courtyard -o " + quoted(target), scratch, errorText) == 1);
  CHECK(errorText.find(target.string()) != std::string::npos);
  CHECK(std::count(errorText.begin(), errorText.end(), '\n') == 1);
}
