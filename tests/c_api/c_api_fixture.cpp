/// @file c_api_fixture.cpp
/// Baked sample bytes and C handle helpers for the C API tests.

#include "c_api_fixture.h"

#include <catch2/catch.hpp>

#include <map>
#include <utility>

#include "nav/bake/bake.h"
#include "nav/bake/import.h"
#include "nav/format/container.h"
#include "test_paths.h"

namespace nav::capi::test {

std::vector<uint8_t> bakeBytes(const std::string& glbPath, const BakeConfig& config) {
  Result<bake::ImportedLevel> level = bake::importLevel(glbPath);
  if (!level.ok()) FAIL("import of " << glbPath << " failed: " << level.error().message);
  Result<bake::BakeResult> baked = bake::bakeLevel(level.value().mesh, config, {});
  if (!baked.ok()) FAIL("bake of " << glbPath << " failed: " << baked.error().message);
  Result<std::vector<uint8_t>> bytes = encodeNavFile(baked.value().header, baked.value().tiles);
  if (!bytes.ok()) FAIL("encode failed: " << bytes.error().message);
  return std::move(bytes).value();
}

const std::vector<uint8_t>& bakedSampleBytes(const std::string& sampleGlb, float agentRadiusM) {
  static std::map<std::pair<std::string, float>, std::vector<uint8_t>> cache;
  const std::pair<std::string, float> key{sampleGlb, agentRadiusM};
  auto found = cache.find(key);
  if (found == cache.end()) {
    BakeConfig config;
    config.agentRadiusM = agentRadiusM;
    found = cache.emplace(key, bakeBytes(nav::test::samplePath(sampleGlb).string(), config)).first;
  }
  return found->second;
}

MeshPtr loadMesh(const std::vector<uint8_t>& bytes) {
  nav_mesh* mesh = nullptr;
  const nav_status status = nav_mesh_load_memory(bytes.data(), bytes.size(), &mesh);
  INFO(nav_last_error());
  REQUIRE(status == NAV_OK);
  REQUIRE(mesh != nullptr);
  return MeshPtr(mesh);
}

QueryPtr makeQuery(const nav_mesh* mesh) {
  nav_query* query = nullptr;
  REQUIRE(nav_query_create(mesh, &query) == NAV_OK);
  REQUIRE(query != nullptr);
  return QueryPtr(query);
}

CPath findPath(nav_query* query, const float a[3], const float b[3], const nav_path_options* options) {
  CPath path;
  size_t count = 0;
  path.status = nav_find_path(query, a, b, options, nullptr, 0, &count, &path.lengthM);
  if (path.status != NAV_BUFFER_TOO_SMALL) return path;  // an error, or a path of 0 points
  path.points.resize(count * 3);
  path.status = nav_find_path(query, a, b, options, path.points.data(), count, &count, &path.lengthM);
  REQUIRE(path.points.size() == count * 3);
  return path;
}

}  // namespace nav::capi::test
