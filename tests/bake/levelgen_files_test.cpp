/// @file levelgen_files_test.cpp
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

TEST_CASE("levelgen: regenerating door_rooms.glb gives the committed bytes", "[bake][samples][levelgen]") {
  const std::vector<uint8_t> committed = readBytes(nav::test::samplePath("door_rooms.glb"));
  REQUIRE_FALSE(committed.empty());
  CHECK(nav::samples::encodeGlb(nav::samples::buildDoorRooms()) == committed);
}

TEST_CASE("levelgen: regenerating maze.glb gives the committed bytes", "[bake][samples][levelgen]") {
  const std::vector<uint8_t> committed = readBytes(nav::test::samplePath("maze.glb"));
  REQUIRE_FALSE(committed.empty());
  CHECK(nav::samples::encodeGlb(nav::samples::buildMaze(nav::samples::maze::kSeed)) == committed);
}

TEST_CASE("levelgen: regenerating plaza.glb gives the committed bytes", "[bake][samples][levelgen]") {
  const std::vector<uint8_t> committed = readBytes(nav::test::samplePath("plaza.glb"));
  REQUIRE_FALSE(committed.empty());
  CHECK(nav::samples::encodeGlb(nav::samples::buildPlaza()) == committed);
}

TEST_CASE("levelgen: plaza -o writes the same bytes on every run", "[bake][samples][levelgen][cli]") {
  const std::filesystem::path scratch = nav::test::scratchDir("levelgen_plaza");
  std::string errorText;
  REQUIRE(runLevelgen("plaza -o " + quoted(scratch / "first.glb"), scratch, errorText) == 0);
  REQUIRE(runLevelgen("plaza -o " + quoted(scratch / "second.glb"), scratch, errorText) == 0);
  CHECK(errorText.empty());
  const std::vector<uint8_t> first = readBytes(scratch / "first.glb");
  REQUIRE_FALSE(first.empty());
  CHECK(first == readBytes(scratch / "second.glb"));
  CHECK(first == readBytes(nav::test::samplePath("plaza.glb")));
}

TEST_CASE("levelgen: the GLB container follows the glTF 2.0 layout", "[bake][samples][levelgen]") {
  const std::vector<uint8_t> bytes = readBytes(nav::test::samplePath("courtyard.glb"));
  REQUIRE(bytes.size() > 28);
  auto u32 = [&](size_t at) {
    return static_cast<uint32_t>(bytes[at]) | static_cast<uint32_t>(bytes[at + 1]) << 8 |
           static_cast<uint32_t>(bytes[at + 2]) << 16 | static_cast<uint32_t>(bytes[at + 3]) << 24;
  };
  CHECK(u32(0) == 0x46546C67u);  // "glTF"
  CHECK(u32(4) == 2u);           // version
  CHECK(u32(8) == bytes.size()); // total length
  const uint32_t jsonLength = u32(12);
  CHECK(u32(16) == 0x4E4F534Au);  // "JSON"
  CHECK(jsonLength % 4 == 0);
  REQUIRE(20 + jsonLength + 8 <= bytes.size());
  const size_t bin = 20 + jsonLength;
  CHECK(u32(bin + 4) == 0x004E4942u);  // "BIN\0"
  CHECK(u32(bin) % 4 == 0);
  CHECK(bin + 8 + u32(bin) == bytes.size());
  const std::string json(bytes.begin() + 20, bytes.begin() + 20 + jsonLength);
  CHECK(json.find("\"version\":\"2.0\"") != std::string::npos);
}

TEST_CASE("levelgen: the committed levels stay under 2 MB together", "[bake][samples][levelgen]") {
  const auto total = std::filesystem::file_size(nav::test::samplePath("courtyard.glb")) +
                     std::filesystem::file_size(nav::test::samplePath("maze.glb")) +
                     std::filesystem::file_size(nav::test::samplePath("plaza.glb"));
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
  CHECK(triangles >= 250000u);  // 400 x 400 cells of two triangles, less the cells under buildings
  CHECK(minX == 0.0f);
  CHECK(maxX == 1000.0f);
  CHECK(maxY - minY < 20.0f);  // gentle hills: at most 8 m either way
  REQUIRE(scene.nodes.size() == 2);
  CHECK(scene.nodes[1].name == "buildings");
  CHECK(nav::samples::triangleCount(scene.nodes[1].mesh) / 12 >= 100u);  // about 160 boxes
}

TEST_CASE("levelgen: no terrain surface is enclosed inside a building", "[bake][samples][levelgen]") {
  using nav::samples::Vec3;
  const nav::samples::Scene scene = nav::samples::buildTerrain(300.0, nav::samples::terrain::kSeed);
  REQUIRE(scene.nodes.size() == 2);
  const nav::samples::Mesh& ground = scene.nodes[0].mesh;
  const nav::samples::Mesh& buildings = scene.nodes[1].mesh;
  REQUIRE(buildings.positions.size() % 24 == 0);  // closed boxes of 24 flat-shaded vertices
  REQUIRE(buildings.positions.size() >= 24u * 3u);
  size_t enclosed = 0;
  size_t uncoveredEdges = 0;
  for (size_t box = 0; box < buildings.positions.size(); box += 24) {
    Vec3 lo = buildings.positions[box], hi = lo;
    for (size_t k = box; k < box + 24; ++k) {
      const Vec3& p = buildings.positions[k];
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    for (size_t t = 0; t < ground.indices.size(); t += 3) {
      const Vec3& a = ground.positions[ground.indices[t]];
      const Vec3& b = ground.positions[ground.indices[t + 1]];
      const Vec3& c = ground.positions[ground.indices[t + 2]];
      const float x = (a.x + b.x + c.x) / 3, z = (a.z + b.z + c.z) / 3;
      if (x > lo.x && x < hi.x && z > lo.z && z < hi.z) ++enclosed;
    }
    for (const Vec3& p : ground.positions) {  // the walls reach below the cut terrain's rim
      const bool onRim = p.x >= lo.x && p.x <= hi.x && p.z >= lo.z && p.z <= hi.z;
      if (onRim && !(p.y > lo.y && p.y < hi.y - 4.0f)) ++uncoveredEdges;
    }
  }
  CHECK(enclosed == 0);
  CHECK(uncoveredEdges == 0);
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
  size_t expected = 0;
  for (const auto& node : nav::samples::buildTerrain(200.0, nav::samples::terrain::kSeed).nodes) {
    expected += nav::samples::triangleCount(node.mesh);
  }
  CHECK(level->triangles.size() == expected);
  CHECK(expected > 80u * 80u);  // 2.5 m cells over 200 m, two triangles each, less the buildings' cells
}

TEST_CASE("levelgen: all --out-dir writes every committed level", "[bake][samples][levelgen][cli]") {
  const std::filesystem::path scratch = nav::test::scratchDir("levelgen_all");
  std::string errorText;
  const std::filesystem::path outDir = scratch / "new-folder";  // created by the tool
  REQUIRE(runLevelgen("all --out-dir " + quoted(outDir), scratch, errorText) == 0);
  CHECK(readBytes(outDir / "courtyard.glb") == readBytes(nav::test::samplePath("courtyard.glb")));
  CHECK(readBytes(outDir / "door_rooms.glb") == readBytes(nav::test::samplePath("door_rooms.glb")));
  CHECK(readBytes(outDir / "maze.glb") == readBytes(nav::test::samplePath("maze.glb")));
  CHECK(readBytes(outDir / "plaza.glb") == readBytes(nav::test::samplePath("plaza.glb")));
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
                               "plaza --seed 3 -o " + out,
                               "plaza --size-m 50 -o " + out,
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
