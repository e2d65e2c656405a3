#pragma once
/// @file c_api_fixture.h
/// What the C API tests share: sample levels baked in memory to .nav bytes (with nav::bake, as a
/// game's pipeline would), meshes loaded from them through the C API, and RAII holders that free
/// C handles. The tests call only the C API, except the equality tests, which ask the C++ API
/// (runPathRequest) for the same answers.
///
/// Threading: bakedSampleBytes caches per process (call it from the test's main thread first).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "nav/c/navbake.h"
#include "nav/format/bake_config.h"

namespace nav::capi::test {

/// samples/levels/`sampleGlb` baked with BakeConfig{} (its agent radius set to `agentRadiusM`)
/// as .nav bytes, once per process and radius. Two radii give two bakes of one level on one tile
/// grid, with different tiles (what nav_mesh_replace_tiles swaps).
const std::vector<uint8_t>& bakedSampleBytes(const std::string& sampleGlb,
                                             float agentRadiusM = BakeConfig{}.agentRadiusM);
/// The level at `glbPath` baked with `config` as .nav bytes (FAILs the test on an error).
std::vector<uint8_t> bakeBytes(const std::string& glbPath, const BakeConfig& config);

/// Frees a nav_mesh.
struct MeshFree {
  void operator()(nav_mesh* mesh) const noexcept { nav_mesh_free(mesh); }
};
/// Frees a nav_query.
struct QueryFree {
  void operator()(nav_query* query) const noexcept { nav_query_free(query); }
};
/// Frees a nav_crowd.
struct CrowdFree {
  void operator()(nav_crowd* crowd) const noexcept { nav_crowd_free(crowd); }
};
using MeshPtr = std::unique_ptr<nav_mesh, MeshFree>;     ///< an owned nav_mesh
using QueryPtr = std::unique_ptr<nav_query, QueryFree>;  ///< an owned nav_query
using CrowdPtr = std::unique_ptr<nav_crowd, CrowdFree>;  ///< an owned nav_crowd

/// A mesh loaded from `bytes` with nav_mesh_load_memory (REQUIREs NAV_OK).
MeshPtr loadMesh(const std::vector<uint8_t>& bytes);
/// A query over `mesh` (REQUIREs NAV_OK).
QueryPtr makeQuery(const nav_mesh* mesh);

/// A path found through the C API.
struct CPath {
  nav_status status = NAV_INVALID_INPUT;  ///< what nav_find_path returned
  std::vector<float> points;              ///< x, y, z of each point
  float lengthM = 0;                      ///< *length_m
};
/// nav_find_path from `a` to `b` with `options`, asking the size first and then the points.
CPath findPath(nav_query* query, const float a[3], const float b[3], const nav_path_options* options);

}  // namespace nav::capi::test
