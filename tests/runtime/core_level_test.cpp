/// @file core_level_test.cpp
/// Runtime core on baked levels: samples/levels/courtyard.glb (features with known answers from
/// samples/levelgen/courtyard_layout.h), the BV tree against a linear scan on real tiles, and the
/// Detour comparison (docs/benchmarks.md, Path quality) on the five ../shared levels (skipped when
/// ../shared is absent).

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "core_fixtures.h"
#include "courtyard_layout.h"
#include "nav/bake/bake.h"
#include "nav/bake/import.h"
#include "sample_bake.h"
#include "test_paths.h"

using namespace nav;
using namespace nav::runtime;
namespace court = nav::samples::courtyard;

namespace {

/// The courtyard baked once for every test case here (default = the paper's config).
const NavFile& courtyardFile() {
  static const NavFile file = nav::test::bakeLevelNavFile(nav::test::samplePath("courtyard.glb"), BakeConfig{});
  return file;
}

Vec3 at(const nav::samples::Point3& p) {
  return {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)};
}

}  // namespace

TEST_CASE("courtyard: paths through the features that pass, partial where they block", "[runtime][core][level]") {
  Result<std::unique_ptr<NavMesh>> mesh = NavMesh::fromNavFile(courtyardFile());
  REQUIRE(mesh.ok());
  NavQuery query(*mesh.value());
  const auto wide = nav::test::queryPath(query, at(court::kDoor16Inside), at(court::kDoor16Outside));
  REQUIRE(wide.nearestStart == QueryStatus::Ok);
  CHECK(wide.path.status == QueryStatus::Ok);
  CHECK(wide.lengthM == Approx(6.0f).margin(0.3f));
  const auto narrow = nav::test::queryPath(query, at(court::kDoor08Inside), at(court::kDoor08Outside));
  REQUIRE(narrow.nearestStart == QueryStatus::Ok);
  CHECK(narrow.path.status == QueryStatus::Partial);
  const auto ramp = nav::test::queryPath(query, at(court::kRamp15Foot), at(court::kRamp15Top));
  CHECK(ramp.path.status == QueryStatus::Ok);
  const auto step = nav::test::queryPath(query, at(court::kStep04Beside), at(court::kStep04Top));
  CHECK(step.path.status == QueryStatus::Ok);
  const auto high = nav::test::queryPath(query, at(court::kStep07Beside), at(court::kStep07Top));
  CHECK(high.path.status != QueryStatus::Ok);
  CHECK(query.findNearestPoly(at(court::kExcludedCentre), {0.3f, 0.3f, 0.3f}, {}).status == QueryStatus::NotFound);
}

/// `tile` moved up by `liftM`: vertices, detail vertices, bounds and BV boxes.
TileData lifted(TileData tile, float liftM) {
  for (Vec3& v : tile.verts) v.y += liftM;
  for (Vec3& v : tile.detailVerts) v.y += liftM;
  tile.bounds.min.y += liftM;
  tile.bounds.max.y += liftM;
  for (BvNode& node : tile.bvTree) {
    node.bounds.min.y += liftM;
    node.bounds.max.y += liftM;
  }
  return tile;
}

TEST_CASE("courtyard: a warm query after tile swaps answers as a fresh one (per-mesh caches follow the swap)",
          "[runtime][core][level][swap]") {
  const NavFile& file = courtyardFile();
  Result<std::unique_ptr<NavMesh>> mesh = NavMesh::fromNavFile(file);
  REQUIRE(mesh.ok());
  NavQuery warm(*mesh.value());
  std::vector<std::pair<Vec3, Vec3>> pairs;
  uint64_t rng = 12345;
  for (int i = 0; i < 300; ++i) {
    const RandomPoint a = warm.findRandomPoint({}, rng), b = warm.findRandomPoint({}, rng);
    REQUIRE(a.status == QueryStatus::Ok);
    REQUIRE(b.status == QueryStatus::Ok);
    pairs.emplace_back(a.point, b.point);
  }
  size_t partial = 0, compared = 0;
  for (int round = 0; round < 2 * static_cast<int>(file.tiles.size()); ++round) {
    // Odd rounds lift one tile by 0.3 m, even rounds put it back: the warm query has measured
    // the old surfaces of the same polygons (same dense indices) just before.
    const size_t index = static_cast<size_t>(round / 2);
    Result<TileData> tile = file.loadTile(index);
    REQUIRE(tile.ok());
    REQUIRE(mesh.value()->replaceTile(lifted(std::move(tile).value(), round % 2 == 0 ? 0.3f : 0.0f)).ok());
    NavQuery fresh(*mesh.value());
    for (const auto& [a, b] : pairs) {
      const auto w = nav::test::queryPath(warm, a, b);
      const auto f = nav::test::queryPath(fresh, a, b);
      REQUIRE(w.path.status == f.path.status);
      CHECK(w.corridor == f.corridor);
      CHECK(w.lengthM == f.lengthM);
      partial += f.path.status == QueryStatus::Partial;
      ++compared;
    }
  }
  CHECK(partial > compared / 20);  // the partial-path goal search ran often enough to matter
}

TEST_CASE("courtyard: a filter excluding water routes around the pool", "[runtime][core][level][filter]") {
  const NavFile& file = courtyardFile();
  uint8_t water = 0;
  for (const AreaName& area : file.header.areas) {
    if (area.name == "water") water = area.id;
  }
  REQUIRE(water >= 2);
  Result<std::unique_ptr<NavMesh>> mesh = NavMesh::fromNavFile(file);
  REQUIRE(mesh.ok());
  NavQuery query(*mesh.value());
  const Vec3 west{1.0f, 0, 34.0f}, east = at(court::kBesideWater);
  QueryFilter dry;
  dry.excludeArea(water);
  const auto through = nav::test::queryPath(query, {3.0f, 0, 34.0f}, east);
  REQUIRE(through.path.status == QueryStatus::Ok);
  const auto around = nav::test::queryPath(query, {3.0f, 0, 34.0f}, east, dry);
  // (3, 34) lies in the pool: with water excluded its nearest polygon is dry ground beside it.
  REQUIRE(hasResult(around.path.status));
  for (const PolyRef ref : around.corridor) CHECK(query.snapshot()->polyOf(ref).second->area != water);
  CHECK(query.findNearestPoly(at(court::kWaterCentre), {0.5f, 0.5f, 0.5f}, dry).status == QueryStatus::NotFound);
  (void)west;
}

TEST_CASE("BV tree search equals a linear scan on baked tiles", "[runtime][core][level][nearest]") {
  const NavFile& file = courtyardFile();
  NavMesh withTree(NavMesh::paramsFor(file.header)), withoutTree(NavMesh::paramsFor(file.header));
  size_t nodes = 0;
  for (size_t i = 0; i < file.tiles.size(); ++i) {
    Result<TileData> tile = file.loadTile(i);
    REQUIRE(tile.ok());
    nodes += tile.value().bvTree.size();
    REQUIRE(withTree.addTile(tile.value()).ok());
    tile.value().bvTree.clear();
    REQUIRE(withoutTree.addTile(tile.value()).ok());
  }
  REQUIRE(nodes > 0);
  NavQuery a(withTree), b(withoutTree);
  uint64_t rng = 11;
  int found = 0;
  for (int k = 0; k < 2000; ++k) {
    rng = rng * 6364136223846793005ull + 1442695040888963407ull;
    const Vec3 p{static_cast<float>(rng >> 40) / 16777216.0f * 44 - 1, static_cast<float>((rng >> 8) & 0xff) / 64.0f,
                 static_cast<float>((rng >> 16) & 0xffffff) / 16777216.0f * 42 - 1};
    const NearestPoly x = a.findNearestPoly(p, {1.0f, 2.0f, 1.0f}, {});
    const NearestPoly y = b.findNearestPoly(p, {1.0f, 2.0f, 1.0f}, {});
    REQUIRE(x.status == y.status);
    if (x.status != QueryStatus::Ok) continue;
    ++found;
    REQUIRE(x.point == y.point);
  }
  CHECK(found > 500);
}

TEST_CASE("courtyard: random pairs give valid corridors and straight paths", "[runtime][core][level]") {
  Result<std::unique_ptr<NavMesh>> mesh = NavMesh::fromNavFile(courtyardFile());
  REQUIRE(mesh.ok());
  NavQuery query(*mesh.value());
  uint64_t rng = 2024;
  int complete = 0;
  for (int k = 0; k < 300; ++k) {
    const RandomPoint a = query.findRandomPoint({}, rng), b = query.findRandomPoint({}, rng);
    REQUIRE(a.status == QueryStatus::Ok);
    const auto result = nav::test::queryPath(query, a.point, b.point);
    REQUIRE(hasResult(result.path.status));
    REQUIRE(result.straight.status == QueryStatus::Ok);
    for (const PolyRef ref : result.corridor) REQUIRE(query.snapshot()->isValid(ref));
    for (const PathCorner& c : result.corners) REQUIRE(query.snapshot()->isValid(c.poly));
    const float direct = std::hypot(result.corners.back().pos.x - result.corners.front().pos.x,
                                    result.corners.back().pos.z - result.corners.front().pos.z);
    REQUIRE(result.lengthM >= direct - 1e-3f);
    if (result.path.status == QueryStatus::Ok) {
      ++complete;
      CHECK(std::hypot(result.corners.back().pos.x - b.point.x, result.corners.back().pos.z - b.point.z) < 0.05f);
    }
  }
  CHECK(complete > 100);
}

TEST_CASE("Detour comparison on the shared levels (recast-demo preset)", "[runtime][core][detour]") {
  const auto shared = nav::test::sharedDir();
  if (!shared) {
    WARN("skipped: ../shared absent");
    return;
  }
  const BakeConfig config = recastDemoPreset();
  for (const std::string level : {"dungeon", "nav_test", "undulating", "ctf_inyard", "oa_dm5"}) {
    const auto referencePath = *shared / "reference" / (level + "_recastdemo.json");
    std::ifstream in(referencePath);
    REQUIRE(in.good());
    const nlohmann::json reference = nlohmann::json::parse(in);
    const NavFile file = nav::test::bakeLevelNavFile(*shared / "levels" / (level + ".glb"), config);
    Result<std::unique_ptr<NavMesh>> mesh = NavMesh::fromNavFile(file);
    REQUIRE(mesh.ok());
    NavQuery query(*mesh.value());
    int detourComplete = 0, bothComplete = 0, detourIncomplete = 0, bothIncomplete = 0;
    std::vector<double> ratios;
    for (const auto& q : reference["queries"]) {
      const Vec3 a{q[0].get<float>(), q[1].get<float>(), q[2].get<float>()};
      const Vec3 b{q[3].get<float>(), q[4].get<float>(), q[5].get<float>()};
      const bool theirComplete = q[6].get<bool>();
      const double theirLength = q[7].get<double>();
      const auto ours = nav::test::queryPath(query, a, b);
      const bool ourComplete = ours.path.status == QueryStatus::Ok && ours.path.complete();
      if (theirComplete) {
        ++detourComplete;
        if (ourComplete) {
          ++bothComplete;
          if (theirLength > 0.5) ratios.push_back(ours.lengthM / theirLength);
        }
      } else {
        ++detourIncomplete;
        if (!ourComplete) ++bothIncomplete;
      }
    }
    std::sort(ratios.begin(), ratios.end());
    const double median = ratios.empty() ? 0 : ratios[ratios.size() / 2];
    const double p95 = ratios.empty() ? 0 : ratios[std::min(ratios.size() - 1, ratios.size() * 95 / 100)];
    const double completeRate = detourComplete ? double(bothComplete) / detourComplete : 1.0;
    const double incompleteRate = detourIncomplete ? double(bothIncomplete) / detourIncomplete : 1.0;
    UNSCOPED_INFO(level << ": complete " << bothComplete << "/" << detourComplete << " (" << completeRate * 100
                        << "%), incomplete " << bothIncomplete << "/" << detourIncomplete << " (" << incompleteRate * 100
                        << "%), length ratio median " << median << " p95 " << p95);
    WARN(level << ": complete " << completeRate * 100 << "% incomplete " << incompleteRate * 100 << "% median "
               << median << " p95 " << p95);
    CHECK(completeRate >= 0.97);
    CHECK(incompleteRate >= 0.97);
    CHECK(median <= 1.01);
    CHECK(p95 <= 1.05);
  }
}

/// Thread CPU time (the machine is shared: wall time would count other processes' slices).
struct CpuClock {
  using duration = std::chrono::nanoseconds;
  using time_point = std::chrono::time_point<CpuClock>;
  static time_point now() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return time_point(duration(ts.tv_sec * 1000000000ll + ts.tv_nsec));
  }
};

// A measurement, not a test (hidden; run with "[.bench]"): median thread CPU time of nearest +
// path + straight path per Detour pair, single thread, warm scratch, beside Detour's median.
TEST_CASE("query timing on the shared levels", "[.bench][runtime][core]") {
  const auto shared = nav::test::sharedDir();
  if (!shared) {
    WARN("skipped: ../shared absent");
    return;
  }
  for (const std::string level : {"dungeon", "nav_test", "undulating", "ctf_inyard", "oa_dm5"}) {
    std::ifstream in(*shared / "reference" / (level + "_recastdemo.json"));
    const nlohmann::json reference = nlohmann::json::parse(in);
    const NavFile file = nav::test::bakeLevelNavFile(*shared / "levels" / (level + ".glb"), recastDemoPreset());
    Result<std::unique_ptr<NavMesh>> mesh = NavMesh::fromNavFile(file);
    REQUIRE(mesh.ok());
    NavQuery query(*mesh.value());
    std::vector<std::pair<Vec3, Vec3>> pairs;
    for (const auto& q : reference["queries"]) {
      pairs.push_back({{q[0].get<float>(), q[1].get<float>(), q[2].get<float>()},
                       {q[3].get<float>(), q[4].get<float>(), q[5].get<float>()}});
    }
    std::vector<PolyRef> corridor(4096);
    std::vector<PathCorner> corners(4096);
    std::vector<double> micros;
    std::vector<double> phases[3];
    for (int repeat = 0; repeat < 3; ++repeat) {
      micros.clear();
      for (const auto& [a, b] : pairs) {
        const auto t0 = CpuClock::now();
        const NearestPoly s = query.findNearestPoly(a, {});
        const NearestPoly e = query.findNearestPoly(b, {});
        const auto t1 = CpuClock::now();
        if (s.status == QueryStatus::Ok && e.status == QueryStatus::Ok) {
          const PathResult path = query.findPath(s.ref, e.ref, s.point, e.point, {}, std::span<PolyRef>(corridor));
          const auto t2 = CpuClock::now();
          (void)query.findStraightPath(s.point, e.point, std::span<const PolyRef>(corridor.data(), path.polyCount),
                                       std::span<PathCorner>(corners));
          phases[0].push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
          phases[1].push_back(std::chrono::duration<double, std::micro>(t2 - t1).count());
          phases[2].push_back(std::chrono::duration<double, std::micro>(CpuClock::now() - t2).count());
        }
        micros.push_back(std::chrono::duration<double, std::micro>(CpuClock::now() - t0).count());
      }
    }
    double ourNodes = 0, theirNodes = 0;
    size_t index = 0;
    for (const auto& q : reference["queries"]) {
      const auto& [a, b] = pairs[index++];
      const auto ours = nav::test::queryPath(query, a, b);
      ourNodes += ours.path.nodesTouched;
      theirNodes += q[9].get<double>();
    }
    std::sort(micros.begin(), micros.end());
    const auto count = static_cast<double>(pairs.size());
    for (auto& phase : phases) std::sort(phase.begin(), phase.end());
    WARN(level << ": A* nodes per query " << ourNodes / count << " (Detour " << theirNodes / count
               << "); median us: nearest x2 " << phases[0][phases[0].size() / 2] << ", path "
               << phases[1][phases[1].size() / 2] << ", straight " << phases[2][phases[2].size() / 2]);
    WARN(level << ": median " << micros[micros.size() / 2] << " us, p99 " << micros[micros.size() * 99 / 100]
               << " us; Detour median " << reference["detour"]["query_median_us"] << " us, p99 "
               << reference["detour"]["query_p99_us"] << " us; polygons " << mesh.value()->snapshot()->polygonCount()
               << " (Detour " << reference["detour"]["polygons"] << ")");
  }
}
