#pragma once
/// @file obstacle_fixture.h
/// Levels for the obstacle tests: a sample level (samples/levels) or a ../shared level baked in
/// memory once per process, loaded into a fresh NavMesh per call; the original tiles to compare
/// a restored mesh with; path helpers.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "nav/dynamic/obstacle_world.h"
#include "nav/format/container.h"
#include "nav/runtime/nav_mesh.h"
#include "nav/runtime/nav_query.h"
#include "obstacle_run.h"

namespace nav::test {

/// A baked level: the decoded .nav (header and tiles).
struct BakedLevel {
  NavFile file;  ///< what navbake would write, decoded
};

/// samples/levels/<name> baked with the default config, once per process.
const BakedLevel& bakedSample(const std::string& name);
/// ../shared/levels/<name> baked with the recast-demo preset, once per process; nullopt when
/// ../shared is absent.
const BakedLevel* bakedShared(const std::string& name);
/// A fresh mesh holding every tile of `level`.
std::unique_ptr<runtime::NavMesh> loadMesh(const BakedLevel& level);

/// The straight path between the surface points nearest to `from` and `to`; empty when a step fails.
std::vector<runtime::PathCorner> straightPath(runtime::NavQuery& query, const Vec3& from, const Vec3& to,
                                              bool* complete = nullptr);
/// True when the surface point nearest to `at` (within 0.3 m in XZ) lies over a polygon.
bool walkableAt(runtime::NavQuery& query, const Vec3& at);
/// True when every resident tile of `mesh` has the bytes and content hash of `level`'s tile
/// (and the tile counts match).
bool matchesOriginal(const runtime::NavMesh& mesh, const BakedLevel& level);

/// How a test runs navbench obstacles' scenario.
struct SwingRun {
  int obstacles = 8;                   ///< boxes placed by cli::placeObstacles
  double hz = 60;                      ///< frames a simulated second
  double seconds = 1;                  ///< simulated time
  int threads = 1;                     ///< query threads
  uint64_t minQueriesPerThread = 100;  ///< see cli::ObstacleRunParams
};
/// Places the boxes on `mesh` (REQUIREs room for them) and runs the scenario; the boxes stay
/// in `world` under `ids`.
cli::ObstacleRunResult runSwings(runtime::NavMesh& mesh, dynamic::ObstacleWorld& world, const SwingRun& run,
                                 std::vector<dynamic::ObstacleId>& ids);

}  // namespace nav::test
