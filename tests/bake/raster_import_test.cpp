/// @file raster_import_test.cpp
/// importLevel(): area tags from node / mesh names and glTF extras, node transforms, dropped
/// triangles counted, and one-line errors for unreadable input. The glTF files are written by
/// the test itself (a tiny glTF 2.0 writer with an embedded base64 buffer).

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "nav/bake/import.h"
#include "test_paths.h"

namespace {

struct TestTriangle {
  float corners[9];
};

/// One glTF node: a name, an optional mesh, a translation, a scale, extras, children.
struct TestNode {
  std::string name;
  std::vector<TestTriangle> triangles;  ///< empty = no mesh
  float translation[3] = {0, 0, 0};
  float scale[3] = {1, 1, 1};
  std::string extras = {};              ///< JSON object text, or empty
  std::vector<int> children = {};
};

std::string base64(const std::vector<uint8_t>& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    uint32_t chunk = static_cast<uint32_t>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) chunk |= static_cast<uint32_t>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) chunk |= bytes[i + 2];
    out += table[(chunk >> 18) & 63];
    out += table[(chunk >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(chunk >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? table[chunk & 63] : '=';
  }
  return out;
}

/// Appends `item` to the comma-separated list `list`.
void appendItem(std::string& list, const std::string& item) {
  if (!list.empty()) list += ',';
  list += item;
}

std::string floats(const float* v, int n) {
  std::string items;
  for (int i = 0; i < n; ++i) appendItem(items, std::to_string(v[i]));
  return "[" + items + "]";
}

/// Writes a glTF 2.0 file whose scene roots are the nodes no other node lists as a child.
void writeGltf(const std::filesystem::path& path, const std::vector<TestNode>& nodes) {
  std::vector<uint8_t> buffer;
  std::string meshes, accessors, views, nodeJson;
  int meshCount = 0;
  std::vector<bool> isChild(nodes.size(), false);
  for (const TestNode& node : nodes) {
    for (int c : node.children) isChild[static_cast<size_t>(c)] = true;
  }
  for (size_t n = 0; n < nodes.size(); ++n) {
    const TestNode& node = nodes[n];
    std::string json = "{\"name\":\"" + node.name + "\",\"translation\":" + floats(node.translation, 3) +
                       ",\"scale\":" + floats(node.scale, 3);
    if (!node.extras.empty()) json += ",\"extras\":" + node.extras;
    if (!node.children.empty()) {
      std::string children;
      for (const int c : node.children) appendItem(children, std::to_string(c));
      json += ",\"children\":[" + children + "]";
    }
    if (!node.triangles.empty()) {
      const size_t offset = buffer.size();
      float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
      for (const TestTriangle& t : node.triangles) {
        for (int k = 0; k < 9; ++k) {
          if (std::isfinite(t.corners[k])) {
            lo[k % 3] = std::min(lo[k % 3], t.corners[k]);
            hi[k % 3] = std::max(hi[k % 3], t.corners[k]);
          }
          uint8_t raw[4];
          std::memcpy(raw, &t.corners[k], 4);
          buffer.insert(buffer.end(), raw, raw + 4);
        }
      }
      const size_t vertexCount = node.triangles.size() * 3;
      const int view = meshCount;
      appendItem(views, "{\"buffer\":0,\"byteOffset\":" + std::to_string(offset) +
                            ",\"byteLength\":" + std::to_string(vertexCount * 12) + "}");
      appendItem(accessors, "{\"bufferView\":" + std::to_string(view) + ",\"componentType\":5126,\"count\":" +
                                std::to_string(vertexCount) + ",\"type\":\"VEC3\",\"min\":" + floats(lo, 3) +
                                ",\"max\":" + floats(hi, 3) + "}");
      appendItem(meshes, "{\"name\":\"mesh_" + node.name + "\",\"primitives\":[{\"attributes\":{\"POSITION\":" +
                             std::to_string(view) + "}}]}");
      json += ",\"mesh\":" + std::to_string(meshCount++);
    }
    appendItem(nodeJson, json + "}");
  }
  std::string roots;
  for (size_t n = 0; n < nodes.size(); ++n) {
    if (!isChild[n]) appendItem(roots, std::to_string(n));
  }
  std::ofstream out(path);
  out << "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[" << roots << "]}],\"nodes\":["
      << nodeJson << "],\"meshes\":[" << meshes << "],\"accessors\":[" << accessors << "],\"bufferViews\":["
      << views << "],\"buffers\":[{\"byteLength\":" << buffer.size()
      << ",\"uri\":\"data:application/octet-stream;base64," << base64(buffer) << "\"}]}";
}

/// An up-facing 1 x 1 m square at the origin as two ccw triangles.
std::vector<TestTriangle> unitSquare() {
  return {TestTriangle{{0, 0, 0, 0, 0, 1, 1, 0, 1}}, TestTriangle{{0, 0, 0, 1, 0, 1, 1, 0, 0}}};
}

const nav::AreaName* findArea(const nav::bake::InputMesh& mesh, const std::string& name) {
  for (const nav::AreaName& area : mesh.areaNames) {
    if (area.name == name) return &area;
  }
  return nullptr;
}

/// Area id of the (only) triangles whose corners lie around world (x, z).
int areaNear(const nav::bake::InputMesh& mesh, float x, float z) {
  for (size_t t = 0; t < mesh.triangleCount(); ++t) {
    const nav::Vec3& p = mesh.verts[mesh.indices[3 * t]];
    if (std::fabs(p.x - x) <= 1.01f && std::fabs(p.z - z) <= 1.01f) return mesh.triAreas[t];
  }
  return -1;
}

}  // namespace

TEST_CASE("import: area tags, inheritance, exclusion and node transforms", "[bake][raster][import]") {
  const auto dir = nav::test::scratchDir("raster_import_tags");
  std::vector<TestNode> nodes(9);
  nodes[0] = {"Floor", unitSquare()};
  nodes[1] = {"WATER", {}, {0, 0, 20}};  // tags its child; the child inherits
  nodes[1].children = {2};
  nodes[2] = {"pool_part", unitSquare(), {5, 0, 0}};
  nodes[3] = {"nav_area_lava", unitSquare(), {0, 0, 40}};
  nodes[4] = {"nav_exclude.001", {}, {0, 0, 60}};
  nodes[4].children = {5};
  nodes[5] = {"prop", unitSquare()};
  nodes[6] = {"tagged_by_extras", unitSquare(), {0, 0, 80}};
  nodes[6].extras = "{\"nav_area\":\"road\"}";
  nodes[7] = {"excluded_by_extras", unitSquare(), {0, 0, 100}};
  nodes[7].extras = "{\"nav_exclude\":true}";
  nodes[8] = {"mirrored", unitSquare(), {0, 0, 120}, {-1, 1, 1}};
  writeGltf(dir / "tags.gltf", nodes);

  auto level = nav::bake::importLevel(dir / "tags.gltf");
  REQUIRE(level.ok());
  const auto& mesh = level.value().mesh;
  const auto& stats = level.value().stats;
  CHECK(stats.trianglesRead == 14);
  CHECK(stats.excluded == 4);
  CHECK(mesh.triangleCount() == 10);

  // Named areas are numbered 2.. in name order.
  REQUIRE(findArea(mesh, "lava"));
  REQUIRE(findArea(mesh, "water"));
  CHECK(findArea(mesh, "lava")->id == 2);
  CHECK(areaNear(mesh, 0.5f, 0.5f) == nav::kAreaGround);
  CHECK(areaNear(mesh, 5.5f, 20.5f) == findArea(mesh, "water")->id);  // child translated (5, 0, 20)
  CHECK(areaNear(mesh, 0.5f, 40.5f) == 2);
  CHECK(areaNear(mesh, 0.5f, 60.5f) == -1);   // under nav_exclude: gone
  CHECK(areaNear(mesh, 0.5f, 100.5f) == -1);  // nav_exclude extra: gone
  const auto* road = findArea(mesh, "road");
  REQUIRE(road);  // glTF extras arrive as node metadata
  CHECK(areaNear(mesh, 0.5f, 80.5f) == road->id);
  CHECK(mesh.areaNames.size() == 3);

  // The mirrored square keeps facing up: its winding was swapped with the handedness.
  for (size_t t = 0; t < mesh.triangleCount(); ++t) {
    const nav::Vec3 a = mesh.verts[mesh.indices[3 * t]], b = mesh.verts[mesh.indices[3 * t + 1]],
                    c = mesh.verts[mesh.indices[3 * t + 2]];
    const float ny = (b.z - a.z) * (c.x - a.x) - (b.x - a.x) * (c.z - a.z);
    CHECK(ny > 0);
  }
  CHECK(mesh.bounds.min.x == Approx(-1.0f));
  CHECK(mesh.bounds.max.z == Approx(121.0f));
}

TEST_CASE("import: NaN/Inf and zero-area triangles are dropped and counted", "[bake][raster][import]") {
  const auto dir = nav::test::scratchDir("raster_import_dropped");
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  std::vector<TestNode> nodes(1);
  nodes[0].name = "mixed";
  nodes[0].triangles = unitSquare();
  nodes[0].triangles.push_back(TestTriangle{{0, 0, 0, nan, 0, 1, 1, 0, 1}});
  nodes[0].triangles.push_back(TestTriangle{{0, 0, 0, 0, inf, 1, 1, 0, 1}});
  nodes[0].triangles.push_back(TestTriangle{{0, 0, 0, 1, 0, 1, 2, 0, 2}});  // collinear
  writeGltf(dir / "dropped.gltf", nodes);
  auto level = nav::bake::importLevel(dir / "dropped.gltf");
  REQUIRE(level.ok());
  CHECK(level.value().stats.trianglesRead == 5);
  CHECK(level.value().stats.droppedNonFinite == 2);
  CHECK(level.value().stats.droppedDegenerate == 1);
  CHECK(level.value().mesh.triangleCount() == 2);
  CHECK(level.value().mesh.verts.size() == 4);  // welded, and no vertex of a dropped triangle
  CHECK(std::isfinite(level.value().mesh.bounds.max.x));
}

TEST_CASE("import: an area whose triangles were all dropped gets no id", "[bake][raster][import]") {
  const auto dir = nav::test::scratchDir("raster_import_dropped_area");
  std::vector<TestNode> nodes(3);
  nodes[0] = {"Floor", unitSquare()};
  nodes[1] = {"water", {TestTriangle{{0, 0, 0, 1, 0, 1, 2, 0, 2}}}, {0, 0, 20}};  // collinear: dropped
  nodes[2] = {"nav_area_lava", unitSquare(), {0, 0, 40}};
  writeGltf(dir / "dropped_area.gltf", nodes);
  auto level = nav::bake::importLevel(dir / "dropped_area.gltf");
  REQUIRE(level.ok());
  const auto& mesh = level.value().mesh;
  CHECK(level.value().stats.droppedDegenerate == 1);
  REQUIRE(mesh.areaNames.size() == 1);  // no id for "water", which lost its only triangle
  CHECK(mesh.areaNames[0].name == std::string("lava"));
  CHECK(mesh.areaNames[0].id == 2);
  CHECK(areaNear(mesh, 0.5f, 40.5f) == 2);
}

TEST_CASE("import: exact duplicates are welded, vertex ids follow first appearance", "[bake][raster][import]") {
  // 3,000 separate triangles (9,000 corners: the welder, sized for 3,000 vertices, grows twice),
  // then each again in a second node: the copies share the first ones' vertices.
  const auto dir = nav::test::scratchDir("raster_import_weld");
  std::vector<TestTriangle> separate;
  for (int k = 0; k < 3000; ++k) {
    const float x = static_cast<float>(k % 60) * 2.0f, z = static_cast<float>(k / 60) * 2.0f;
    separate.push_back(TestTriangle{{x, 0, z, x, 0, z + 1, x + 1, 0, z + 1}});
  }
  std::vector<TestNode> nodes(2);
  nodes[0] = {"first", separate};
  nodes[1] = {"again", separate};
  writeGltf(dir / "weld.gltf", nodes);
  auto level = nav::bake::importLevel(dir / "weld.gltf");
  REQUIRE(level.ok());
  const auto& mesh = level.value().mesh;
  REQUIRE(mesh.triangleCount() == 6000);
  CHECK(mesh.verts.size() == 9000);
  bool inOrder = true, shared = true;
  for (uint32_t i = 0; i < 9000; ++i) inOrder = inOrder && mesh.indices[i] == i;
  for (size_t i = 0; i < 9000; ++i) shared = shared && mesh.indices[9000 + i] == mesh.indices[i];
  CHECK(inOrder);
  CHECK(shared);
  CHECK(mesh.verts[3].x == 2.0f);  // the second triangle's first corner, (2, 0, 0)
}

TEST_CASE("import: unreadable input gives one line naming the file", "[bake][raster][import][errors]") {
  const auto dir = nav::test::scratchDir("raster_import_errors");
  auto expectError = [](const std::filesystem::path& path, const std::string& fragment) {
    auto result = nav::bake::importLevel(path);
    REQUIRE_FALSE(result.ok());
    const std::string& message = result.error().message;
    CHECK(result.error().kind == nav::ErrorKind::InvalidInput);
    CHECK(message.rfind(path.string() + ": ", 0) == 0);
    CHECK(message.find(fragment) != std::string::npos);
    CHECK(message.find('\n') == std::string::npos);
  };
  expectError(dir / "missing.glb", "no such file");
  expectError(dir, "is a directory");
  std::ofstream(dir / "empty.glb").close();
  expectError(dir / "empty.glb", "empty file");
  std::ofstream(dir / "garbage.glb") << "this is not a model \x01\x02\x03 at all";
  expectError(dir / "garbage.glb", "cannot read (");

  std::vector<TestNode> nodes(1);
  nodes[0].name = "flat";
  nodes[0].triangles.push_back(TestTriangle{{0, 0, 0, 1, 0, 1, 2, 0, 2}});
  writeGltf(dir / "degenerate.gltf", nodes);
  expectError(dir / "degenerate.gltf", "no usable triangles (1 read, 1 dropped)");
}

TEST_CASE("import: the bundled courtyard level", "[bake][raster][import]") {
  const auto path = nav::test::samplePath("courtyard.glb");
  if (!std::filesystem::exists(path)) {
    WARN("skipped: samples/levels/courtyard.glb not generated yet");
    return;
  }
  auto level = nav::bake::importLevel(path);
  REQUIRE(level.ok());
  CHECK(level.value().mesh.triangleCount() > 100);
  CHECK(level.value().mesh.bounds.min.y < 0.0f);
}

TEST_CASE("import: assimp's broken test models fail with one line or import cleanly", "[bake][raster][import][errors]") {
  const std::filesystem::path models = "/usr/share/assimp/models";
  if (!std::filesystem::exists(models / "invalid")) {
    WARN("skipped: assimp-testmodels not installed");
    return;
  }
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(models / "invalid")) {
    // OutOfMemory.off makes assimp allocate what its header claims: it fails cleanly, but only
    // after ~30 s of paging, too slow for the suite.
    if (entry.is_regular_file() && entry.path().extension() != ".txt" && entry.path().filename() != "OutOfMemory.off") {
      files.push_back(entry.path());
    }
  }
  files.push_back(models / "glTF2" / "RecursiveNodes" / "RecursiveNodes.gltf");
  std::sort(files.begin(), files.end());
  for (const auto& file : files) {
    INFO(file.string());
    auto result = nav::bake::importLevel(file);
    if (result.ok()) {
      CHECK(result.value().mesh.triangleCount() > 0);
      CHECK(result.value().mesh.triAreas.size() == result.value().mesh.triangleCount());
      continue;
    }
    CHECK(result.error().message.rfind(file.string() + ": ", 0) == 0);
    CHECK(result.error().message.find('\n') == std::string::npos);
  }
}

TEST_CASE("import: what assimp drops from a partly broken file is reported as warnings", "[bake][raster][import]") {
  const std::filesystem::path models = "/usr/share/assimp/models/glTF2";
  if (!std::filesystem::exists(models)) {
    WARN("skipped: assimp-testmodels not installed");
    return;
  }
  for (const char* name : {"IndexOutOfRange/IndexOutOfRange.gltf", "IncorrectVertexArrays/Cube.gltf"}) {
    INFO(name);
    auto result = nav::bake::importLevel(models / name);
    REQUIRE(result.ok());
    CHECK(result.value().mesh.triangleCount() > 0);
    REQUIRE_FALSE(result.value().stats.warnings.empty());
    CHECK(result.value().stats.warnings.front().rfind("assimp: ", 0) == 0);
  }

  // A clean file brings no warnings (and the previous import's do not leak into it).
  const auto dir = nav::test::scratchDir("raster_import_clean");
  std::vector<TestNode> nodes(1);
  nodes[0] = {"floor", unitSquare()};
  writeGltf(dir / "clean.gltf", nodes);
  auto clean = nav::bake::importLevel(dir / "clean.gltf");
  REQUIRE(clean.ok());
  for (const std::string& w : clean.value().stats.warnings) INFO(w);
  CHECK(clean.value().stats.warnings.empty());
}
