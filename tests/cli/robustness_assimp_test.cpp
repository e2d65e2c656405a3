/// @file robustness_assimp_test.cpp
/// navbake on the broken glTF files Debian's assimp-testmodels package ships (the files assimp's
/// own tests use for bad input). None may crash or hang the tool. The unusable ones exit 2 with
/// one line naming the file, write nothing and leave the previous .nav byte-identical. Two are
/// partly usable: assimp drops their bad parts (a face with out-of-range indices; vertices that
/// do not make a whole triangle) with a warning and returns the rest; navbake must bake the rest
/// and report the loss (dropped_triangles or a warning in --stats-json).

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "navbake_run.h"
#include "robustness_process.h"
#include "robustness_support.h"
#include "test_paths.h"

namespace {

namespace fs = std::filesystem;

/// Where Debian 12's assimp-testmodels installs the glTF 2 models.
const fs::path kGltf2Dir = "/usr/share/assimp/models/glTF2";

/// The unusable files, relative to kGltf2Dir.
const char* const kBrokenFiles[] = {
    "BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb",
    "IndexOutOfRange/AllIndicesOutOfRange.gltf",
    "MissingBin/BoxTextured.gltf",
    "RecursiveNodes/RecursiveNodes.gltf",
    "SchemaFailures/sceneWrongType.gltf",
    "TestNoRootNode/SceneWithoutNodes.gltf",
    "TestNoRootNode/NoScene.gltf",
    "wrongTypes/badArray.gltf",
    "wrongTypes/badExtension.gltf",
    "wrongTypes/badNumber.gltf",
    "wrongTypes/badObject.gltf",
    "wrongTypes/badString.gltf",
    "wrongTypes/badUint.gltf",
};

/// The partly usable files: assimp keeps 11 of 12 faces of the first, and drops the vertices of
/// the second's meshes that do not complete a triangle (assimp's tests check those counts).
const char* const kPartlyUsableFiles[] = {
    "IndexOutOfRange/IndexOutOfRange.gltf",
    "IncorrectVertexArrays/Cube.gltf",
};

/// False (with a WARN) when navbake or the test models are missing.
bool canRun() {
  std::string why;
  if (!nav::test::navbakeWorks(why)) {
    WARN("skipped: " << why);
    return false;
  }
  if (!fs::exists(kGltf2Dir)) {
    WARN("skipped: " << kGltf2Dir.string() << " absent (apt-get install assimp-testmodels)");
    return false;
  }
  return true;
}

}  // namespace

TEST_CASE("navbake rejects every unusable glTF of assimp-testmodels cleanly", "[cli][robustness][assimp]") {
  if (!canRun()) return;
  for (const char* name : kBrokenFiles) {
    const fs::path input = kGltf2Dir / name;
    INFO(input.string());
    REQUIRE(fs::exists(input));
    const fs::path dir = nav::test::folderWithGoodNav("assimp-" + input.stem().string());
    nav::test::requireRejectedCleanly(dir, input);
  }
}

TEST_CASE("navbake bakes what is usable of assimp's partly broken glTF files and reports the loss",
          "[cli][robustness][assimp]") {
  if (!canRun()) return;
  for (const char* name : kPartlyUsableFiles) {
    const fs::path input = kGltf2Dir / name;
    const fs::path dir = nav::test::scratchDir("robustness-partly-" + input.stem().string());
    const nav::test::WatchedRun run = nav::test::runNavbakeWatched(
        {input.string(), "-o", (dir / "out.nav").string(), "--stats-json", (dir / "stats.json").string(), "--quiet"},
        dir, std::chrono::seconds(120));
    INFO(input.string() << "\nstderr: " << run.err);
    REQUIRE(run.exitCode == 0);
    std::string message;
    CHECK(nav::test::navLoads(nav::test::fileBytes(dir / "out.nav"), message));
    const nlohmann::json stats = nlohmann::json::parse(nav::test::readText(dir / "stats.json"), nullptr, false);
    REQUIRE(stats.is_object());
    INFO("stats: " << stats.dump());
    const bool lossReported = stats.value("dropped_triangles", 0) > 0 || !stats.value("warnings", nlohmann::json::array()).empty();
    CHECK(lossReported);
  }
}
