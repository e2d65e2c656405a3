/// @file robustness_inputs_test.cpp
/// navbake on damaged level files: truncated sample levels, seeded random bytes under every
/// extension assimp dispatches on, levels made only of NaN/Inf or degenerate triangles. Each
/// exits 2 cleanly (robustness_support.h). A partly usable level (good floor + bad triangles)
/// bakes and its stats count exactly the triangles that were dropped.
/// (Missing paths, folders, empty and garbage files are covered by navbake_errors_test.cpp.)

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <random>

#include "navbake_run.h"
#include "robustness_process.h"
#include "robustness_support.h"
#include "test_paths.h"

namespace {

namespace fs = std::filesystem;
using nav::test::objFloor;
using nav::test::objTriangle;

bool skipUnlessNavbakeWorks() {
  std::string why;
  if (nav::test::navbakeWorks(why)) return false;
  WARN("skipped: " << why);
  return true;
}

void writeBytes(const fs::path& path, const std::vector<uint8_t>& bytes) {
  nav::test::writeText(path, std::string(bytes.begin(), bytes.end()));
}

/// Three bad triangles: a NaN corner, an Inf corner, a -Inf corner.
std::string nonFiniteTriangles(int firstVertex) {
  return objTriangle("nan 0 0", "1 0 0", "0 0 1", firstVertex) + objTriangle("0 0 0", "inf 0 1", "1 0 0", firstVertex + 3) +
         objTriangle("0 -inf 0", "0 0 1", "1 0 0", firstVertex + 6);
}

/// Two zero-area triangles: two coincident corners, three collinear corners.
std::string degenerateTriangles(int firstVertex) {
  return objTriangle("0 0 0", "0 0 0", "1 0 1", firstVertex) + objTriangle("0 0 0", "1 0 0", "2 0 0", firstVertex + 3);
}

}  // namespace

TEST_CASE("navbake rejects truncated sample levels cleanly", "[cli][robustness][inputs]") {
  if (skipUnlessNavbakeWorks()) return;
  for (const char* level : {"courtyard.glb", "maze.glb"}) {
    const std::vector<uint8_t> whole = nav::test::fileBytes(nav::test::samplePath(level));
    REQUIRE(whole.size() > 100);
    for (double fraction : {0.0005, 0.01, 0.3, 0.5, 0.9, 0.999}) {
      const size_t length = static_cast<size_t>(static_cast<double>(whole.size()) * fraction);
      const fs::path dir = nav::test::folderWithGoodNav("truncated-" + std::string(level) + "-" + std::to_string(length));
      writeBytes(dir / "truncated.glb", std::vector<uint8_t>(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(length)));
      INFO(level << " cut to " << length << " of " << whole.size() << " bytes");
      nav::test::requireRejectedCleanly(dir, dir / "truncated.glb");
    }
  }
}

TEST_CASE("navbake rejects random bytes under every level extension cleanly", "[cli][robustness][inputs]") {
  if (skipUnlessNavbakeWorks()) return;
  std::mt19937 random(1213);
  for (const char* extension : {".glb", ".gltf", ".obj", ".fbx", ".dae", ".ply", ".stl", ".3ds"}) {
    const fs::path dir = nav::test::folderWithGoodNav(std::string("random") + extension);
    std::vector<uint8_t> bytes(std::uniform_int_distribution<size_t>(1, 8192)(random));
    for (uint8_t& b : bytes) b = static_cast<uint8_t>(random());
    writeBytes(dir / (std::string("random") + extension), bytes);
    nav::test::requireRejectedCleanly(dir, dir / (std::string("random") + extension));
  }
}

TEST_CASE("navbake rejects a level of only NaN, Inf or degenerate triangles cleanly", "[cli][robustness][inputs]") {
  if (skipUnlessNavbakeWorks()) return;
  const fs::path dir = nav::test::folderWithGoodNav("nonfinite");
  nav::test::writeText(dir / "nonfinite.obj", nonFiniteTriangles(1));
  nav::test::requireRejectedCleanly(dir, dir / "nonfinite.obj");
  nav::test::writeText(dir / "degenerate.obj", degenerateTriangles(1));
  nav::test::requireRejectedCleanly(dir, dir / "degenerate.obj");
  nav::test::writeText(dir / "both.obj", nonFiniteTriangles(1) + degenerateTriangles(10));
  nav::test::requireRejectedCleanly(dir, dir / "both.obj");
}

TEST_CASE("navbake bakes the usable part of a level and counts the dropped triangles", "[cli][robustness][inputs]") {
  if (skipUnlessNavbakeWorks()) return;
  const fs::path dir = nav::test::scratchDir("robustness-partly-usable");
  // A 20 m floor (2 good triangles) plus 3 non-finite and 2 degenerate ones.
  nav::test::writeText(dir / "partly.obj", objFloor(20) + nonFiniteTriangles(5) + degenerateTriangles(14));
  const nav::test::WatchedRun run = nav::test::runNavbakeWatched(
      {(dir / "partly.obj").string(), "-o", (dir / "partly.nav").string(), "--stats-json", (dir / "stats.json").string(),
       "--quiet"},
      dir, std::chrono::seconds(120));
  INFO("stderr: " << run.err);
  REQUIRE(run.exitCode == 0);
  std::string message;
  CHECK(nav::test::navLoads(nav::test::fileBytes(dir / "partly.nav"), message));
  INFO(message);
  const nlohmann::json stats = nlohmann::json::parse(nav::test::readText(dir / "stats.json"), nullptr, false);
  REQUIRE(stats.is_object());
  CHECK(stats.value("dropped_triangles", -1) == 5);
  CHECK(stats.value("polygons", 0) > 0);
  CHECK(stats.value("walkable_area_m2", 0.0) > 100.0);  // most of the 400 m2 floor, less the agent-radius border
}
