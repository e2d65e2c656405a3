/// @file obstacle_fixture.cpp
/// Baked levels and path helpers of the obstacle tests (obstacle_fixture.h).

#include "obstacle_fixture.h"

#include <catch2/catch.hpp>

#include <map>

#include "sample_bake.h"
#include "test_paths.h"

namespace nav::test {

namespace {

using runtime::QueryFilter;
using runtime::QueryStatus;

}  // namespace

const BakedLevel& bakedSample(const std::string& name) {
  static std::map<std::string, BakedLevel> baked;
  auto it = baked.find(name);
  if (it == baked.end()) it = baked.emplace(name, BakedLevel{bakeSampleNavFile(name)}).first;
  return it->second;
}

const BakedLevel* bakedShared(const std::string& name) {
  static std::map<std::string, BakedLevel> baked;
  const std::optional<std::filesystem::path> shared = sharedDir();
  if (!shared) return nullptr;
  auto it = baked.find(name);
  if (it == baked.end())
    it = baked.emplace(name, BakedLevel{bakeLevelNavFile(*shared / "levels" / name, recastDemoPreset())}).first;
  return &it->second;
}

std::unique_ptr<runtime::NavMesh> loadMesh(const BakedLevel& level) {
  Result<std::unique_ptr<runtime::NavMesh>> mesh = runtime::NavMesh::fromNavFile(level.file);
  if (!mesh.ok()) FAIL("load failed: " << mesh.error().message);
  return std::move(mesh).value();
}

std::vector<runtime::PathCorner> straightPath(runtime::NavQuery& query, const Vec3& from, const Vec3& to,
                                              bool* complete) {
  runtime::SnapshotHold hold(query);
  const runtime::NearestPoly start = query.findNearestPoly(from, QueryFilter{});
  const runtime::NearestPoly end = query.findNearestPoly(to, QueryFilter{});
  if (start.status != QueryStatus::Ok || end.status != QueryStatus::Ok) return {};
  std::vector<runtime::PolyRef> corridor;
  const runtime::PathResult path = query.findPath(start.ref, end.ref, start.point, end.point, QueryFilter{}, corridor);
  if (complete != nullptr) *complete = path.complete();
  if (path.status != QueryStatus::Ok && path.status != QueryStatus::Partial) return {};
  std::vector<runtime::PathCorner> corners;
  if (query.findStraightPath(start.point, end.point, corridor, corners).status != QueryStatus::Ok) return {};
  return corners;
}

bool walkableAt(runtime::NavQuery& query, const Vec3& at) {
  const runtime::NearestPoly nearest = query.findNearestPoly(at, {0.3f, 2.0f, 0.3f}, QueryFilter{});
  return nearest.status == QueryStatus::Ok && nearest.overPoly;
}

bool matchesOriginal(const runtime::NavMesh& mesh, const BakedLevel& level) {
  const std::shared_ptr<const runtime::Snapshot> snapshot = mesh.snapshot();
  if (snapshot->tileCount() != level.file.tiles.size()) return false;
  for (size_t i = 0; i < level.file.tiles.size(); ++i) {
    const TileRecord& record = level.file.tiles[i];
    const runtime::TileKey key{record.x, record.z, record.layer};
    const TileData* resident = snapshot->tileAt(key);
    Result<TileData> original = level.file.loadTile(i);
    if (resident == nullptr || !original.ok()) return false;
    if (encodeTile(*resident) != encodeTile(original.value())) return false;
    if (snapshot->contentHashAt(key) != record.contentHash) return false;
  }
  return true;
}

cli::ObstacleRunResult runSwings(runtime::NavMesh& mesh, dynamic::ObstacleWorld& world, const SwingRun& run,
                                 std::vector<dynamic::ObstacleId>& ids) {
  runtime::NavQuery query(mesh);
  cli::PlacementParams placement;
  placement.count = run.obstacles;
  placement.agentRadiusM = world.config().agentRadiusM;
  Result<std::vector<cli::ObstacleSwing>> swings = cli::placeObstacles(mesh, query, placement);
  if (!swings.ok()) FAIL("placement failed: " << swings.error().message);
  cli::ObstacleRunParams params;
  params.hz = run.hz;
  params.seconds = run.seconds;
  params.threads = run.threads;
  params.minQueriesPerThread = run.minQueriesPerThread;
  return cli::runObstacles(mesh, world, swings.value(), params, ids);
}

}  // namespace nav::test
