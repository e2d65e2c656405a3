/// @file inspect_export_test.cpp
/// `navinspect export`: OBJ, glTF and GLB that assimp loads with one named object per tile.

#include <catch2/catch.hpp>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include <fstream>
#include <set>

#include "inspect_support.h"
#include "test_paths.h"
#include "test_tiles.h"

using namespace nav;

namespace {

void collectNames(const aiNode* node, std::set<std::string>& names) {
  names.insert(node->mName.C_Str());
  for (unsigned i = 0; i < node->mNumChildren; ++i) collectNames(node->mChildren[i], names);
}

// Detail triangles of the golden tiles: polygons 0, 3, 6 have four, the others two.
constexpr unsigned kGoldenTriangles = 24 + 24 + 12 + 22;

void checkExport(const std::filesystem::path& meshPath) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(meshPath.string(), 0);
  INFO(importer.GetErrorString());
  REQUIRE(scene != nullptr);
  REQUIRE(scene->mRootNode != nullptr);
  std::set<std::string> names;
  collectNames(scene->mRootNode, names);
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) names.insert(scene->mMeshes[m]->mName.C_Str());
  for (const char* tile : {"tile_0_0_0", "tile_1_0_0", "tile_0_1_0", "tile_1_1_1"}) CHECK(names.count(tile) == 1);

  REQUIRE(scene->mNumMeshes == 4);
  unsigned triangles = 0;
  float maxY = -1e30f;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      REQUIRE(face.mNumIndices == 3);
      ++triangles;
      // Counter-clockwise seen from above: the face normal points up (+Y).
      aiVector3D a = mesh->mVertices[face.mIndices[0]];
      aiVector3D b = mesh->mVertices[face.mIndices[1]];
      aiVector3D c = mesh->mVertices[face.mIndices[2]];
      aiVector3D normal = (b - a) ^ (c - a);
      CHECK(normal.y > 0);
    }
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) maxY = std::max(maxY, mesh->mVertices[v].y);
  }
  CHECK(triangles == kGoldenTriangles);
  CHECK(maxY == Approx(2.5f));
}

}  // namespace

TEST_CASE("navinspect export writes OBJ, glTF and GLB that assimp loads, one object per tile", "[cli][inspect][export]") {
  auto dir = test::scratchDir("inspect_export");
  const auto nav = dir / "level.nav";
  test::writeNav(nav, test::goldenTiles());
  for (const char* name : {"mesh.obj", "mesh.gltf", "mesh.glb"}) {
    INFO(name);
    const auto meshPath = dir / name;
    test::ToolRun run = test::runNavinspect({"export", nav.string(), "-o", meshPath.string()}, dir);
    REQUIRE(run.exitCode == 0);
    CHECK(run.err.empty());
    checkExport(meshPath);
  }
  const std::string glb = test::readText(dir / "mesh.glb");
  REQUIRE(glb.size() > 20);
  CHECK(glb.substr(0, 4) == "glTF");
  CHECK(glb.size() % 4 == 0);
}

TEST_CASE("navinspect export falls back to polygon fans when a tile has no detail mesh", "[cli][inspect][export]") {
  auto dir = test::scratchDir("inspect_export_fans");
  TileData tile = test::makeGridTile({});
  tile.detailMeshes.clear();
  tile.detailVerts.clear();
  tile.detailTris.clear();
  test::writeNav(dir / "fans.nav", {tile});
  const auto meshPath = dir / "fans.obj";
  REQUIRE(test::runNavinspect({"export", (dir / "fans.nav").string(), "-o", meshPath.string()}, dir).exitCode == 0);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(meshPath.string(), 0);
  REQUIRE(scene != nullptr);
  REQUIRE(scene->mNumMeshes == 1);
  CHECK(scene->mMeshes[0]->mNumFaces == 9 * 2);  // nine quads, two fan triangles each
}

TEST_CASE("navinspect export rejects bad output names and corrupt input without writing", "[cli][inspect][export]") {
  auto dir = test::scratchDir("inspect_export_errors");
  const auto nav = dir / "level.nav";
  test::writeNav(nav, test::goldenTiles());
  test::ToolRun badExtension = test::runNavinspect({"export", nav.string(), "-o", (dir / "mesh.fbx").string()}, dir);
  CHECK(badExtension.exitCode == 2);
  CHECK(test::lineCount(badExtension.err) == 1);
  CHECK_THAT(badExtension.err, Catch::Contains("mesh.fbx"));
  CHECK_FALSE(std::filesystem::exists(dir / "mesh.fbx"));

  std::string bytes = test::readText(nav);
  bytes[bytes.size() - 3] ^= 1;
  std::ofstream(dir / "corrupt.nav", std::ios::binary) << bytes;
  test::ToolRun corrupt = test::runNavinspect({"export", (dir / "corrupt.nav").string(), "-o", (dir / "out.obj").string()}, dir);
  CHECK(corrupt.exitCode == 2);
  CHECK_THAT(corrupt.err, Catch::Contains("corrupt.nav"));
  CHECK_FALSE(std::filesystem::exists(dir / "out.obj"));

  std::filesystem::create_directories(dir / "folder.obj");
  test::ToolRun folder = test::runNavinspect({"export", nav.string(), "-o", (dir / "folder.obj").string()}, dir);
  CHECK(folder.exitCode != 0);
  CHECK(test::lineCount(folder.err) == 1);
  CHECK(std::filesystem::is_directory(dir / "folder.obj"));
}

TEST_CASE("navinspect export and info handle empty tiles and files without tiles", "[cli][inspect][export]") {
  auto dir = test::scratchDir("inspect_export_empty");
  TileData empty;  // a tile that baked to nothing
  empty.x = 3;
  test::writeNav(dir / "one_empty.nav", {empty, test::makeGridTile({})});
  test::writeNav(dir / "no_tiles.nav", {});
  for (const char* mesh : {"a.gltf", "a.glb", "a.obj"}) {
    INFO(mesh);
    REQUIRE(test::runNavinspect({"export", (dir / "one_empty.nav").string(), "-o", (dir / mesh).string()}, dir).exitCode == 0);
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile((dir / mesh).string(), 0);
    REQUIRE(scene != nullptr);
    CHECK(scene->mNumMeshes == 1);
  }
  REQUIRE(test::runNavinspect({"export", (dir / "no_tiles.nav").string(), "-o", (dir / "b.gltf").string()}, dir).exitCode == 0);
  const std::string gltf = test::readText(dir / "b.gltf");
  CHECK_THAT(gltf, Catch::Contains("\"version\": \"2.0\""));
  CHECK(gltf.find("[]") == std::string::npos);  // glTF forbids empty arrays
  test::ToolRun info = test::runNavinspect({"info", (dir / "no_tiles.nav").string()}, dir);
  CHECK(info.exitCode == 0);
  CHECK_THAT(info.out, Catch::Contains("tiles     0"));
}
