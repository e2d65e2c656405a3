/// @file c_api_concurrency_test.cpp
/// Two threads with their own nav_query find paths on one nav_mesh while the main thread swaps
/// its tiles back and forth with nav_mesh_replace_tiles, 40 times at least and until the workers
/// have answered 100 times (scripts/sanitize.sh runs it under TSan): every answer is one of the two bakes' answers,
/// never a mix, never a crash.

#include <catch2/catch.hpp>

#include <atomic>
#include <thread>
#include <vector>

#include "c_api_fixture.h"

using namespace nav::capi::test;

TEST_CASE("C API: queries on two threads while the main thread replaces tiles", "[c_api][concurrency]") {
  // Two bakes of door_rooms on one grid (agent radius 0.5 and 0.3): different tiles, paths.
  const std::vector<uint8_t>& wide = bakedSampleBytes("door_rooms.glb");
  const std::vector<uint8_t>& thin = bakedSampleBytes("door_rooms.glb", 0.3f);
  MeshPtr mesh = loadMesh(wide);
  const float a[3] = {-5, 0, 3};  // the path turns at the door's corners
  const float b[3] = {5, 0, 3};
  std::vector<float> widePoints, thinPoints;
  {
    QueryPtr query = makeQuery(mesh.get());
    widePoints = findPath(query.get(), a, b, nullptr).points;
    REQUIRE(nav_mesh_replace_tiles(mesh.get(), thin.data(), thin.size()) == NAV_OK);
    thinPoints = findPath(query.get(), a, b, nullptr).points;
    REQUIRE(nav_mesh_replace_tiles(mesh.get(), wide.data(), wide.size()) == NAV_OK);
  }
  REQUIRE(!widePoints.empty());
  REQUIRE(!thinPoints.empty());
  REQUIRE(widePoints != thinPoints);

  std::atomic<bool> stop{false};
  std::atomic<int> wrong{0}, answered{0};
  auto worker = [&] {
    nav_query* raw = nullptr;
    if (nav_query_create(mesh.get(), &raw) != NAV_OK) {
      ++wrong;
      return;
    }
    QueryPtr query(raw);
    std::vector<float> points(3 * 256);
    while (!stop.load()) {
      size_t count = 0;
      float length = 0;
      const nav_status status = nav_find_path(query.get(), a, b, nullptr, points.data(), 256, &count, &length);
      const std::vector<float> got(points.begin(), points.begin() + std::ptrdiff_t(3 * count));
      if (status != NAV_OK || (got != widePoints && got != thinPoints)) ++wrong;
      ++answered;
    }
  };
  std::thread first(worker), second(worker);
  // At least 40 swaps, and on until the workers have answered 100 times meanwhile (a cap keeps a
  // failing worker from holding the loop).
  int swaps = 0;
  int failedSwaps = 0;
  for (; swaps < 40 || (answered.load() < 100 && swaps < 100000); ++swaps) {
    const std::vector<uint8_t>& next = swaps % 2 == 0 ? thin : wide;
    if (nav_mesh_replace_tiles(mesh.get(), next.data(), next.size()) != NAV_OK) ++failedSwaps;
    std::this_thread::yield();
  }
  stop = true;
  first.join();
  second.join();
  CHECK(failedSwaps == 0);
  CHECK(wrong.load() == 0);
  CHECK(answered.load() >= 100);
}
