/// @file e2e_concurrent_bakes_test.cpp
/// Bakes that overlap in one process: several caller threads bake at once, each bake on one or
/// two worker threads of its own, and every output must be the bytes of the same bake run
/// alone. The bakes share the process's Embree devices (one per thread count), so the scenes of
/// different bakes are built, traced and released at the same time on one device; see
/// docs/robustness.md ("Embree and ThreadSanitizer") for why this is the check of that sharing
/// and not ThreadSanitizer.

#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "e2e_support.h"
#include "nav/bake/bake.h"
#include "nav/format/bake_config.h"

namespace {

/// A rolling grid floor of cellsPerSide^2 quads over sizeM x sizeM with a few boxes on it:
/// 2 * cellsPerSide^2 ground triangles. With 110 quads over 60 m (0.55 m each, larger than a
/// recast-demo cell) nearly every triangle holds a ray sample point, so the 24,200 triangles pass
/// the 20,000 ray triangles from which a scene is built on the bake's own thread count (the
/// shared multi-thread device).
nav::bake::InputMesh rollingFloor(int cellsPerSide, float sizeM) {
  nav::bake::InputMesh mesh;
  const float stepM = sizeM / float(cellsPerSide);
  auto heightM = [](float x, float z) { return 0.4f * std::sin(0.21f * x) * std::cos(0.17f * z); };
  for (int row = 0; row <= cellsPerSide; ++row) {
    for (int column = 0; column <= cellsPerSide; ++column) {
      const float x = float(column) * stepM, z = float(row) * stepM;
      const nav::Vec3 p{x, heightM(x, z), z};
      mesh.verts.push_back(p);
      mesh.bounds.expand(p);
    }
  }
  const auto vertex = [cellsPerSide](int row, int column) { return uint32_t(row * (cellsPerSide + 1) + column); };
  for (int row = 0; row < cellsPerSide; ++row) {
    for (int column = 0; column < cellsPerSide; ++column) {
      // Counter-clockwise seen from +Y (see addFloor in e2e_support.cpp).
      const uint32_t a = vertex(row, column), b = vertex(row + 1, column), c = vertex(row + 1, column + 1),
                     d = vertex(row, column + 1);
      mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
      mesh.triAreas.insert(mesh.triAreas.end(), {nav::kAreaGround, nav::kAreaGround});
    }
  }
  for (int i = 0; i < 4; ++i) {
    const float x = 8.0f + 10.0f * float(i);
    nav::test::addBox(mesh, {x, -1.0f, x}, {x + 3.0f, 2.5f, x + 2.0f});
  }
  return mesh;
}

/// One bake of the stress: which level, on how many worker threads.
struct BakeJob {
  const nav::bake::InputMesh* mesh;
  int threads;
  std::vector<uint8_t> expected;  ///< the bytes of this bake run alone
};

}  // namespace

TEST_CASE("overlapping bakes in one process give the bytes of a lone bake", "[bake][e2e][concurrency]") {
  const nav::bake::InputMesh& courtyard = nav::test::courtyardLevel().mesh;
  const nav::bake::InputMesh floor = rollingFloor(110, 60.0f);
  REQUIRE(floor.triangleCount() > 20000);
  const nav::BakeConfig config = nav::recastDemoPreset();

  std::vector<BakeJob> jobs;
  for (const nav::bake::InputMesh* mesh : {&courtyard, &floor}) {
    for (const int threads : {1, 2}) jobs.push_back({mesh, threads, {}});
  }
  for (BakeJob& job : jobs) {
    nav::bake::BakeOptions options;
    options.threads = job.threads;
    job.expected = nav::test::bakeToNavBytes(*job.mesh, config, options);
  }

  // Each caller takes the jobs in its own rotation, so that every pair of jobs (the small and
  // the large level, one and two worker threads) runs side by side at some point.
  constexpr int kCallers = 4;
  constexpr int kRounds = 3;
  std::atomic<int> mismatches{0};
  std::atomic<int> failures{0};
  {
    std::vector<std::jthread> callers;
    for (int caller = 0; caller < kCallers; ++caller) {
      callers.emplace_back([&, caller] {
        for (int round = 0; round < kRounds; ++round) {
          for (size_t k = 0; k < jobs.size(); ++k) {
            const BakeJob& job = jobs[(k + size_t(caller)) % jobs.size()];
            nav::bake::BakeOptions options;
            options.threads = job.threads;
            // No Catch2 assertion off the main thread: Catch2 2 is not thread-safe.
            nav::Result<nav::bake::BakeResult> baked = nav::bake::bakeLevel(*job.mesh, config, options);
            if (!baked.ok()) {
              ++failures;
              continue;
            }
            nav::Result<std::vector<uint8_t>> bytes = nav::encodeNavFile(baked.value().header, baked.value().tiles);
            if (!bytes.ok() || bytes.value() != job.expected) ++mismatches;
          }
        }
      });
    }
  }
  CHECK(failures.load() == 0);
  CHECK(mismatches.load() == 0);
}
