/// @file mesh_export.cpp
/// OBJ and glTF 2.0 writers for the navmesh; see mesh_export.h. glTF layout: one buffer, and for
/// each tile two buffer views (positions as float VEC3, indices as uint32 SCALAR), two accessors,
/// one mesh with one triangle primitive and one node named after the tile.

#include "mesh_export.h"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cstring>

namespace nav::cli {

namespace {

constexpr uint32_t kGlbMagic = 0x46546C67;      // "glTF"
constexpr uint32_t kGlbChunkJson = 0x4E4F534A;  // "JSON"
constexpr uint32_t kGlbChunkBin = 0x004E4942;   // "BIN\0"
constexpr int kGlFloat = 5126;
constexpr int kGlUnsignedInt = 5125;
constexpr int kGlArrayBuffer = 34962;
constexpr int kGlElementArrayBuffer = 34963;

std::string tileMeshName(const TileData& tile) {
  return "tile_" + std::to_string(tile.x) + "_" + std::to_string(tile.z) + "_" + std::to_string(tile.layer);
}

// Triangles of one polygon: its detail triangles, or a fan when it has none.
void appendPolygonTriangles(const TileData& tile, size_t polyIndex, std::vector<uint32_t>& indices) {
  const Poly& poly = tile.polys[polyIndex];
  const uint32_t detailBase = static_cast<uint32_t>(tile.verts.size());
  if (polyIndex < tile.detailMeshes.size() && tile.detailMeshes[polyIndex].triCount > 0) {
    const DetailSubMesh& mesh = tile.detailMeshes[polyIndex];
    for (uint32_t t = mesh.triBase; t < mesh.triBase + mesh.triCount; ++t) {
      for (uint8_t k : tile.detailTris[t].v) {
        indices.push_back(k < poly.vertCount ? poly.verts[k] : detailBase + mesh.vertBase + (k - poly.vertCount));
      }
    }
    return;
  }
  for (int i = 1; i + 1 < poly.vertCount; ++i) {
    indices.push_back(poly.verts[0]);
    indices.push_back(poly.verts[i]);
    indices.push_back(poly.verts[i + 1]);
  }
}

std::string shortest(float v) {
  char text[32];
  std::to_chars_result r = std::to_chars(text, text + sizeof text, v);
  return std::string(text, r.ptr);
}

template <class T>
void appendBytes(std::vector<uint8_t>& out, const T* data, size_t count) {
  const auto* p = reinterpret_cast<const uint8_t*>(data);
  out.insert(out.end(), p, p + count * sizeof(T));
}

void appendU32(std::vector<uint8_t>& out, uint32_t v) { appendBytes(out, &v, 1); }

std::string base64(const std::vector<uint8_t>& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    uint32_t chunk = uint32_t{bytes[i]} << 16;
    if (i + 1 < bytes.size()) chunk |= uint32_t{bytes[i + 1]} << 8;
    if (i + 2 < bytes.size()) chunk |= bytes[i + 2];
    out += kAlphabet[(chunk >> 18) & 63];
    out += kAlphabet[(chunk >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(chunk >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[chunk & 63] : '=';
  }
  return out;
}

// Adds one tile's views, accessors, mesh and node to `gltf`, its data to `buffer`.
void addGltfTile(nlohmann::json& gltf, std::vector<uint8_t>& buffer, const TileMesh& mesh) {
  nlohmann::json node = {{"name", mesh.name}};
  if (!mesh.indices.empty()) {
    Aabb box;
    for (const Vec3& v : mesh.positions) box.expand(v);
    const size_t positionView = gltf["bufferViews"].size();
    gltf["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", buffer.size()},
                                   {"byteLength", mesh.positions.size() * 12}, {"target", kGlArrayBuffer}});
    for (const Vec3& v : mesh.positions) {
      const float xyz[3] = {v.x, v.y, v.z};
      appendBytes(buffer, xyz, 3);
    }
    gltf["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", buffer.size()},
                                   {"byteLength", mesh.indices.size() * 4}, {"target", kGlElementArrayBuffer}});
    appendBytes(buffer, mesh.indices.data(), mesh.indices.size());
    const size_t positionAccessor = gltf["accessors"].size();
    gltf["accessors"].push_back({{"bufferView", positionView}, {"componentType", kGlFloat},
                                 {"count", mesh.positions.size()}, {"type", "VEC3"},
                                 {"min", {box.min.x, box.min.y, box.min.z}}, {"max", {box.max.x, box.max.y, box.max.z}}});
    gltf["accessors"].push_back({{"bufferView", positionView + 1}, {"componentType", kGlUnsignedInt},
                                 {"count", mesh.indices.size()}, {"type", "SCALAR"}});
    node["mesh"] = gltf["meshes"].size();
    gltf["meshes"].push_back({{"name", mesh.name},
                              {"primitives", {{{"attributes", {{"POSITION", positionAccessor}}},
                                               {"indices", positionAccessor + 1}, {"mode", 4}}}}});
  }
  gltf["scenes"][0]["nodes"].push_back(gltf["nodes"].size());
  gltf["nodes"].push_back(std::move(node));
}

std::vector<uint8_t> glbContainer(const std::string& json, std::vector<uint8_t> buffer) {
  std::string paddedJson = json;
  while (paddedJson.size() % 4 != 0) paddedJson += ' ';
  while (buffer.size() % 4 != 0) buffer.push_back(0);
  const bool hasBuffer = !buffer.empty();
  const uint32_t totalBytes = static_cast<uint32_t>(12 + 8 + paddedJson.size() + (hasBuffer ? 8 + buffer.size() : 0));
  std::vector<uint8_t> out;
  appendU32(out, kGlbMagic);
  appendU32(out, 2);
  appendU32(out, totalBytes);
  appendU32(out, static_cast<uint32_t>(paddedJson.size()));
  appendU32(out, kGlbChunkJson);
  appendBytes(out, paddedJson.data(), paddedJson.size());
  if (hasBuffer) {
    appendU32(out, static_cast<uint32_t>(buffer.size()));
    appendU32(out, kGlbChunkBin);
    appendBytes(out, buffer.data(), buffer.size());
  }
  return out;
}

}  // namespace

std::vector<TileMesh> navmeshTriangles(const LoadedNav& nav) {
  std::vector<TileMesh> meshes;
  for (const TileData& tile : nav.tiles) {
    TileMesh mesh;
    mesh.name = tileMeshName(tile);
    mesh.positions = tile.verts;
    mesh.positions.insert(mesh.positions.end(), tile.detailVerts.begin(), tile.detailVerts.end());
    for (size_t p = 0; p < tile.polys.size(); ++p) appendPolygonTriangles(tile, p, mesh.indices);
    meshes.push_back(std::move(mesh));
  }
  return meshes;
}

std::string writeObj(const std::vector<TileMesh>& meshes, const std::string& sourceName) {
  std::string out = "# navmesh of " + sourceName + ", exported by navinspect; one object per tile\n";
  size_t firstVertex = 1;  // OBJ indices are 1-based and global
  for (const TileMesh& mesh : meshes) {
    out += "o " + mesh.name + "\n";
    for (const Vec3& v : mesh.positions) out += "v " + shortest(v.x) + " " + shortest(v.y) + " " + shortest(v.z) + "\n";
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
      out += "f " + std::to_string(firstVertex + mesh.indices[i]) + " " + std::to_string(firstVertex + mesh.indices[i + 1]) +
             " " + std::to_string(firstVertex + mesh.indices[i + 2]) + "\n";
    }
    firstVertex += mesh.positions.size();
  }
  return out;
}

std::vector<uint8_t> writeGltf(const std::vector<TileMesh>& meshes, bool binary) {
  nlohmann::json gltf;
  gltf["asset"] = {{"version", "2.0"}, {"generator", "navinspect export"}};
  gltf["scene"] = 0;
  gltf["scenes"] = {{{"name", "navmesh"}, {"nodes", nlohmann::json::array()}}};
  gltf["nodes"] = nlohmann::json::array();
  gltf["meshes"] = nlohmann::json::array();
  gltf["accessors"] = nlohmann::json::array();
  gltf["bufferViews"] = nlohmann::json::array();
  std::vector<uint8_t> buffer;
  for (const TileMesh& mesh : meshes) addGltfTile(gltf, buffer, mesh);
  if (gltf["nodes"].empty()) {  // glTF arrays, when present, must not be empty
    gltf.erase("nodes");
    gltf["scenes"][0].erase("nodes");
  }
  if (gltf["meshes"].empty()) {
    for (const char* key : {"meshes", "accessors", "bufferViews"}) gltf.erase(key);
  } else {
    nlohmann::json bufferJson = {{"byteLength", buffer.size()}};
    if (!binary) bufferJson["uri"] = "data:application/octet-stream;base64," + base64(buffer);
    gltf["buffers"] = {bufferJson};
  }
  if (binary) return glbContainer(gltf.dump(), std::move(buffer));
  std::string text = gltf.dump(1) + "\n";
  return {text.begin(), text.end()};
}

}  // namespace nav::cli
