/// @file c_api_equality_test.cpp
/// The C API's paths equal the C++ API's (runPathRequest with the same options): identical point
/// lists and lengths, on random pairs of the baked plaza and courtyard samples (with every
/// modifier combination) and on the shared levels' reference pairs (skipped when ../shared is
/// absent).

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <fstream>
#include <memory>
#include <utility>

#include "c_api_fixture.h"
#include "nav/format/container.h"
#include "nav/runtime/nav_mesh.h"
#include "nav/runtime/nav_query.h"
#include "nav/runtime/path_request.h"
#include "test_paths.h"

using namespace nav::capi::test;
using nav::Vec3;

namespace {

/// The C++ API's mesh from the same bytes.
std::unique_ptr<nav::runtime::NavMesh> cppMesh(const std::vector<uint8_t>& bytes) {
  nav::Result<nav::NavFile> file = nav::parseNavFile(bytes, "<test>");
  REQUIRE(file.ok());
  nav::Result<std::unique_ptr<nav::runtime::NavMesh>> mesh = nav::runtime::NavMesh::fromNavFile(file.value());
  REQUIRE(mesh.ok());
  return std::move(mesh).value();
}

/// The C++ request nav_find_path makes of `options`.
nav::runtime::PathRequest requestOf(const Vec3& a, const Vec3& b, const nav_path_options& options) {
  nav::runtime::PathRequest request;
  request.start = a;
  request.end = b;
  request.halfExtents = {options.half_extents[0], options.half_extents[1], options.half_extents[2]};
  request.modifiers.funnel = options.funnel != 0;
  request.modifiers.simplify = options.simplify != 0;
  request.modifiers.smooth = static_cast<nav::runtime::SmoothQuality>(options.smooth);
  request.filter.includeAreaMask = options.include_area_mask;
  request.filter.excludeAreaMask = options.exclude_area_mask;
  request.maxNodes = options.max_nodes;
  request.optimal = options.optimal != 0;
  return request;
}

/// The C status runPathRequest's status corresponds to.
nav_status expectedStatus(nav::runtime::QueryStatus status) {
  switch (status) {
    case nav::runtime::QueryStatus::Ok:
      return NAV_OK;
    case nav::runtime::QueryStatus::Partial:
      return NAV_PARTIAL;
    case nav::runtime::QueryStatus::NotFound:
    case nav::runtime::QueryStatus::NoPath:
      return NAV_NOT_FOUND;
    default:
      return NAV_INVALID_INPUT;
  }
}

/// Compares one pair through both APIs; returns true when the path had points.
bool sameAnswer(nav_query* cQuery, nav::runtime::NavQuery& query, const Vec3& a, const Vec3& b,
                const nav_path_options& options) {
  const float ca[3] = {a.x, a.y, a.z};
  const float cb[3] = {b.x, b.y, b.z};
  const CPath c = findPath(cQuery, ca, cb, &options);
  const nav::runtime::PathResponse cpp = nav::runtime::runPathRequest(query, requestOf(a, b, options));
  INFO("from " << a.x << " " << a.y << " " << a.z << " to " << b.x << " " << b.y << " " << b.z);
  CHECK(c.status == expectedStatus(cpp.status));
  std::vector<float> expected;
  for (const Vec3& p : cpp.points) expected.insert(expected.end(), {p.x, p.y, p.z});
  CHECK(c.points == expected);
  CHECK(c.lengthM == static_cast<float>(cpp.lengthM));
  return !expected.empty();
}

/// Random pairs of points on `sampleGlb` through both APIs, for each modifier combination.
void compareOnSample(const std::string& sampleGlb) {
  const std::vector<uint8_t>& bytes = bakedSampleBytes(sampleGlb);
  MeshPtr cMesh = loadMesh(bytes);
  QueryPtr cQuery = makeQuery(cMesh.get());
  const auto mesh = cppMesh(bytes);
  nav::runtime::NavQuery query(*mesh);
  uint64_t seed = 21;
  int withPoints = 0;
  for (int combination = 0; combination < 16; ++combination) {
    nav_path_options options;
    REQUIRE(nav_path_options_defaults(&options) == NAV_OK);
    options.funnel = (combination & 1) ? 0 : 1;
    options.simplify = (combination & 2) ? 1 : 0;
    options.smooth = (combination & 4) ? NAV_SMOOTH_MEDIUM : NAV_SMOOTH_NONE;
    options.optimal = (combination & 8) ? 1 : 0;
    for (int pair = 0; pair < 25; ++pair) {
      const Vec3 a = query.findRandomPoint({}, seed).point;
      const Vec3 b = query.findRandomPoint({}, seed).point;
      if (sameAnswer(cQuery.get(), query, a, b, options)) ++withPoints;
    }
  }
  CHECK(withPoints > 150);
}

}  // namespace

TEST_CASE("C API equals C++: random pairs on the plaza and the courtyard", "[c_api][equality]") {
  compareOnSample("plaza.glb");
  compareOnSample("courtyard.glb");
}

TEST_CASE("C API equals C++: the shared levels' reference pairs", "[c_api][equality][shared]") {
  const auto shared = nav::test::sharedDir();
  if (!shared) {
    WARN("skipped: ../shared absent (the shared levels and their reference pairs)");
    return;
  }
  nav_path_options options;
  REQUIRE(nav_path_options_defaults(&options) == NAV_OK);
  for (const std::string level : {"dungeon", "nav_test", "undulating", "ctf_inyard", "oa_dm5"}) {
    std::ifstream in(*shared / "reference" / (level + "_recastdemo.json"));
    REQUIRE(in.good());
    const nlohmann::json reference = nlohmann::json::parse(in);
    const std::vector<uint8_t> bytes =
        bakeBytes((*shared / "levels" / (level + ".glb")).string(), nav::recastDemoPreset());
    MeshPtr cMesh = loadMesh(bytes);
    QueryPtr cQuery = makeQuery(cMesh.get());
    const auto mesh = cppMesh(bytes);
    nav::runtime::NavQuery query(*mesh);
    for (const auto& q : reference["queries"]) {
      const Vec3 a{q[0].get<float>(), q[1].get<float>(), q[2].get<float>()};
      const Vec3 b{q[3].get<float>(), q[4].get<float>(), q[5].get<float>()};
      sameAnswer(cQuery.get(), query, a, b, options);
    }
  }
}
