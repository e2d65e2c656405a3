/// @file gltf_writer.cpp
/// glTF 2.0 binary container (Khronos glTF 2.0 specification, section "GLB File Format"):
/// a 12-byte header, a JSON chunk padded with spaces and a BIN chunk padded with zeros.

#include "gltf_writer.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <system_error>

#include <nlohmann/json.hpp>

namespace nav::samples {
namespace {

constexpr uint32_t kGlbMagic = 0x46546C67;      // "glTF"
constexpr uint32_t kGlbVersion = 2;
constexpr uint32_t kChunkJson = 0x4E4F534A;     // "JSON"
constexpr uint32_t kChunkBin = 0x004E4942;      // "BIN\0"
constexpr int kComponentFloat = 5126;
constexpr int kComponentUnsignedInt = 5125;
constexpr int kTargetArrayBuffer = 34962;
constexpr int kTargetElementArrayBuffer = 34963;
constexpr int kModeTriangles = 4;

void appendU32(std::vector<uint8_t>& out, uint32_t value) {
  for (int shift = 0; shift < 32; shift += 8) out.push_back(static_cast<uint8_t>(value >> shift));
}

void appendFloat(std::vector<uint8_t>& out, float value) {
  uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  appendU32(out, bits);
}

/// Appends a buffer view over the bytes appended since `start` and returns its index.
size_t addBufferView(nlohmann::json& gltf, size_t start, size_t end, int target) {
  gltf["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", start}, {"byteLength", end - start},
                                 {"target", target}});
  return gltf["bufferViews"].size() - 1;
}

/// Appends the positions or normals of `points` as a VEC3 float accessor; returns its index.
size_t addVec3Accessor(nlohmann::json& gltf, std::vector<uint8_t>& bin, const std::vector<Vec3>& points,
                       bool withBounds) {
  const size_t start = bin.size();
  Vec3 lo = points.front();
  Vec3 hi = points.front();
  for (const Vec3& p : points) {
    appendFloat(bin, p.x);
    appendFloat(bin, p.y);
    appendFloat(bin, p.z);
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const size_t view = addBufferView(gltf, start, bin.size(), kTargetArrayBuffer);
  nlohmann::json accessor = {{"bufferView", view}, {"componentType", kComponentFloat},
                             {"count", points.size()}, {"type", "VEC3"}};
  if (withBounds) {  // required for POSITION by the specification
    accessor["min"] = {lo.x, lo.y, lo.z};
    accessor["max"] = {hi.x, hi.y, hi.z};
  }
  gltf["accessors"].push_back(accessor);
  return gltf["accessors"].size() - 1;
}

size_t addIndexAccessor(nlohmann::json& gltf, std::vector<uint8_t>& bin, const std::vector<uint32_t>& indices) {
  const size_t start = bin.size();
  for (uint32_t index : indices) appendU32(bin, index);
  const size_t view = addBufferView(gltf, start, bin.size(), kTargetElementArrayBuffer);
  gltf["accessors"].push_back({{"bufferView", view}, {"componentType", kComponentUnsignedInt},
                               {"count", indices.size()}, {"type", "SCALAR"}});
  return gltf["accessors"].size() - 1;
}

nlohmann::json nodeJson(const SceneNode& node, size_t meshIndex) {
  nlohmann::json json = {{"name", node.name}, {"mesh", meshIndex}};
  if (!node.navArea.empty()) json["extras"]["nav_area"] = node.navArea;
  if (node.navExclude) json["extras"]["nav_exclude"] = true;
  if (!node.navDoor.empty()) json["extras"]["nav_door"] = node.navDoor;
  return json;
}

void appendChunk(std::vector<uint8_t>& out, uint32_t type, std::vector<uint8_t> data, uint8_t pad) {
  while (data.size() % 4 != 0) data.push_back(pad);
  appendU32(out, static_cast<uint32_t>(data.size()));
  appendU32(out, type);
  out.insert(out.end(), data.begin(), data.end());
}

}  // namespace

std::vector<uint8_t> encodeGlb(const Scene& scene) {
  nlohmann::json gltf;
  gltf["asset"] = {{"version", "2.0"}, {"generator", "navbake_levelgen"}};
  gltf["scene"] = 0;
  gltf["scenes"] = nlohmann::json::array();
  gltf["scenes"].push_back(nlohmann::json::object());
  gltf["scenes"][0]["nodes"] = nlohmann::json::array();
  std::vector<uint8_t> bin;
  for (const SceneNode& node : scene.nodes) {
    if (node.mesh.indices.empty()) continue;  // glTF forbids empty accessors
    const size_t position = addVec3Accessor(gltf, bin, node.mesh.positions, true);
    const size_t normal = addVec3Accessor(gltf, bin, node.mesh.normals, false);
    const size_t indices = addIndexAccessor(gltf, bin, node.mesh.indices);
    nlohmann::json primitive = {{"attributes", {{"POSITION", position}, {"NORMAL", normal}}},
                                {"indices", indices}, {"mode", kModeTriangles}};
    gltf["meshes"].push_back({{"name", node.name}, {"primitives", nlohmann::json::array({primitive})}});
    gltf["nodes"].push_back(nodeJson(node, gltf["meshes"].size() - 1));
    gltf["scenes"][0]["nodes"].push_back(gltf["nodes"].size() - 1);
  }
  gltf["buffers"] = nlohmann::json::array();
  gltf["buffers"].push_back({{"byteLength", bin.size()}});

  const std::string text = gltf.dump();
  std::vector<uint8_t> body;
  appendChunk(body, kChunkJson, std::vector<uint8_t>(text.begin(), text.end()), ' ');
  appendChunk(body, kChunkBin, std::move(bin), 0);
  std::vector<uint8_t> out;
  appendU32(out, kGlbMagic);
  appendU32(out, kGlbVersion);
  appendU32(out, static_cast<uint32_t>(12 + body.size()));
  out.insert(out.end(), body.begin(), body.end());
  return out;
}

Status writeFileAtomically(const std::filesystem::path& path, const std::vector<uint8_t>& bytes) {
  std::filesystem::path temporary = path;
  temporary += ".tmp";
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    if (!file) return makeError(ErrorKind::Io, path.string() + ": cannot create the output file (does its folder exist and is it writable?)");
    file.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    file.flush();
    if (!file) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      return makeError(ErrorKind::Io, path.string() + ": write failed");
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    return makeError(ErrorKind::Io, path.string() + ": cannot rename the output into place: " + error.message());
  }
  return {};
}

}  // namespace nav::samples
