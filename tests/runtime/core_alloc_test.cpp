/// @file core_alloc_test.cpp
/// Warm NavQuery calls do not allocate, and a reader dropping a replaced snapshot frees nothing:
/// this test binary's global operator new / delete count what happens while a window is open
/// (every other allocation passes straight through).

#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>

#include "core_fixtures.h"

namespace {

std::atomic<bool> countingAllocations{false};
std::atomic<size_t> allocationsCounted{0};
std::atomic<bool> countingFrees{false};
std::atomic<size_t> freesCounted{0};

void release(void* p) noexcept {
  if (p && countingFrees.load(std::memory_order_relaxed)) freesCounted.fetch_add(1, std::memory_order_relaxed);
  std::free(p);
}

void* allocate(size_t bytes) {
  if (countingAllocations.load(std::memory_order_relaxed)) allocationsCounted.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(bytes == 0 ? 1 : bytes);
}

}  // namespace

void* operator new(size_t bytes) {
  if (void* p = allocate(bytes)) return p;
  throw std::bad_alloc();
}
void* operator new[](size_t bytes) { return operator new(bytes); }
void* operator new(size_t bytes, const std::nothrow_t&) noexcept { return allocate(bytes); }
void* operator new[](size_t bytes, const std::nothrow_t&) noexcept { return allocate(bytes); }
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, size_t) noexcept { release(p); }
void operator delete[](void* p, size_t) noexcept { release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { release(p); }

using namespace nav;
using namespace nav::runtime;

TEST_CASE("warm queries do not allocate", "[runtime][core][alloc]") {
  // 2 x 2 tiles of 8 x 8 cells with a wall (x in [7, 8], gap at z in [13, 14]): every path
  // crosses tiles and turns at the gap.
  nav::test::GridSpec spec;
  spec.walkable = [](int, int) { return true; };
  NavMesh mesh(nav::test::gridParams(spec));
  for (int z = 0; z < 2; ++z) {
    for (int x = 0; x < 2; ++x) {
      spec.tileX = x;
      spec.tileZ = z;
      spec.walkable = [x, z](int i, int j) { return !(x == 0 && i == 7 && !(z == 1 && j == 5)); };
      REQUIRE(mesh.addTile(nav::test::makeGridTile(spec)).ok());
    }
  }
  NavQuery query(mesh);
  const Vec3 pairs[][2] = {{{1.5f, 0, 1.5f}, {14.5f, 0, 1.5f}},
                           {{1.5f, 0, 14.5f}, {14.5f, 0, 14.5f}},
                           {{3.5f, 0, 8.5f}, {12.5f, 0, 3.5f}},
                           {{12.5f, 0, 12.5f}, {1.5f, 0, 0.5f}}};
  std::vector<PolyRef> corridor(512), crossed(512);
  std::vector<PathCorner> corners(512);
  size_t pathsFound = 0;
  auto runAll = [&] {
    for (const auto& [a, b] : pairs) {
      const NearestPoly s = query.findNearestPoly(a, {});
      const NearestPoly e = query.findNearestPoly(b, {});
      if (s.status != QueryStatus::Ok || e.status != QueryStatus::Ok) continue;
      const PathResult path = query.findPath(s.ref, e.ref, s.point, e.point, {}, std::span<PolyRef>(corridor));
      if (!hasResult(path.status)) continue;
      const StraightPathResult straight = query.findStraightPath(
          s.point, e.point, std::span<const PolyRef>(corridor.data(), path.polyCount), std::span<PathCorner>(corners));
      (void)query.raycast(s.ref, s.point, e.point, {}, std::span<PolyRef>(crossed));
      if (straight.status == QueryStatus::Ok && straight.cornerCount > 2) ++pathsFound;
    }
  };
  runAll();  // warm-up: the scratch grows to its size here
  REQUIRE(pathsFound == 4);
  countingAllocations = true;
  for (int repeat = 0; repeat < 3; ++repeat) runAll();
  countingAllocations = false;
  CHECK(pathsFound == 16);
  CHECK(allocationsCounted.load() == 0);
}

TEST_CASE("a reader dropping a replaced snapshot frees nothing; the writer frees it", "[runtime][core][alloc][swap]") {
  nav::test::GridSpec spec;
  spec.walkable = [](int, int) { return true; };
  NavMesh mesh(nav::test::gridParams(spec));
  for (int x = 0; x < 2; ++x) {
    spec.tileX = x;
    REQUIRE(mesh.addTile(nav::test::makeGridTile(spec)).ok());
  }
  std::shared_ptr<const Snapshot> held = mesh.snapshot();  // a reader mid-query
  spec.tileX = 1;
  spec.walkable = [](int i, int) { return i != 3; };
  REQUIRE(mesh.replaceTile(nav::test::makeGridTile(spec)).ok());
  CHECK(mesh.reclaim() == 1);  // the reader still holds the old snapshot: nothing freed yet
  CHECK(held->tileAt({1, 0, 0}) != nullptr);

  // The reader lets go of the last reference: the old snapshot, its slot table and the old
  // tile must not be freed on the reader's thread (a free there is a latency spike mid-query).
  countingFrees = true;
  held.reset();
  countingFrees = false;
  CHECK(freesCounted.load() == 0);
  CHECK(mesh.reclaim() == 0);  // the writer side frees it now
}
