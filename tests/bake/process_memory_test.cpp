/// @file process_memory_test.cpp
/// configureProcessAllocator() keeps freed memory for the next allocation, and
/// prepareBakeRuntime() leaves a warm heap for the next thread (both counted in page faults, not
/// timed), and BakeStartup does both; prepareBakeRuntime() never changes a bake's output, also
/// while a bake runs beside it.

#include <catch2/catch.hpp>

#include <sys/resource.h>

#include <cstddef>
#include <cstdlib>
#include <thread>
#include <vector>

#include "e2e_support.h"
#include "nav/bake/process_memory.h"
#include "nav/format/bake_config.h"
#include "sanitized_build.h"

namespace {

/// This thread's minor page faults so far (Linux: RUSAGE_THREAD).
long minorPageFaults() {
  rusage usage{};
  getrusage(RUSAGE_THREAD, &usage);
  return usage.ru_minflt;
}

/// Allocates `bytes`, writes one byte a page, frees it; returns the page faults that took.
long faultsToTouchFreshBlock(size_t bytes) {
  const long before = minorPageFaults();
  auto* block = static_cast<volatile char*>(std::malloc(bytes));
  REQUIRE(block != nullptr);
  for (size_t offset = 0; offset < bytes; offset += 4096) block[offset] = 1;
  std::free(const_cast<char*>(block));
  return minorPageFaults() - before;
}

/// Applies the allocator policy: true when it took. A sanitizer's malloc takes no mallopt (the
/// function then says false); anywhere else on glibc it must take.
bool allocatorPolicyApplies() {
  const bool applied = nav::bake::configureProcessAllocator();
  if (!nav::test::kSanitizedBuild) REQUIRE(applied);
  if (!applied) WARN("skipped: this build's malloc (a sanitizer's) takes no mallopt");
  return applied;
}

}  // namespace

#if defined(__GLIBC__)
TEST_CASE("configureProcessAllocator: a freed 24 MB block is reused without faulting its pages in again",
          "[bake][process]") {
  if (!allocatorPolicyApplies()) return;
  constexpr size_t kBytes = size_t{24} << 20;  // 6,144 pages
  const long first = faultsToTouchFreshBlock(kBytes);
  const long second = faultsToTouchFreshBlock(kBytes);
  INFO("first " << first << ", second " << second);
  CHECK(first > 3000);  // the heap grew: fresh pages
  // glibc's default gives such a block its own mmap, returned to the system on free: the second
  // round would fault all 6,144 pages in again.
  CHECK(second < 64);
}

/// Page faults a new thread takes to touch `bytes` of fresh allocation.
long faultsInNewThread(size_t bytes) {
  long faults = 0;
  std::jthread([&faults, bytes] { faults = faultsToTouchFreshBlock(bytes); }).join();
  return faults;
}

/// 3 MiB: less than prepareBakeRuntime() touches for one recast-demo tile (138 x 138 columns).
constexpr size_t kWorkerBytes = size_t{3} << 20;

TEST_CASE("a new thread's heap is fresh: its first 3 MB fault in", "[bake][process]") {
  if (!allocatorPolicyApplies()) return;
  const long faults = faultsInNewThread(kWorkerBytes);
  INFO("faults " << faults);
  CHECK(faults > 500);  // 768 pages
}

TEST_CASE("prepareBakeRuntime on a thread that ends leaves the next thread a warm heap", "[bake][process]") {
  if (!allocatorPolicyApplies()) return;
  std::jthread([] { nav::bake::prepareBakeRuntime(2, nav::recastDemoPreset()); }).join();
  const long faults = faultsInNewThread(kWorkerBytes);
  INFO("faults " << faults);
  CHECK(faults < 64);
}

TEST_CASE("BakeStartup: the allocator policy, and a warm heap for the thread after it", "[bake][process]") {
  nav::bake::BakeStartup startup(2, nav::recastDemoPreset());
  startup.finish();
  if (!nav::test::kSanitizedBuild) REQUIRE(startup.allocatorConfigured());
  if (!startup.allocatorConfigured()) {
    WARN("skipped: this build's malloc (a sanitizer's) takes no mallopt");
    return;
  }
  constexpr size_t kBytes = size_t{24} << 20;
  faultsToTouchFreshBlock(kBytes);
  CHECK(faultsToTouchFreshBlock(kBytes) < 64);  // the policy: the freed block stays in the heap
  const long faults = faultsInNewThread(kWorkerBytes);
  INFO("faults " << faults);
  CHECK(faults < 64);  // the warm-up ran on a thread of its own, which ended
}
#endif

TEST_CASE("prepareBakeRuntime: the bakes after it and beside it give the same bytes", "[bake][process][concurrency]") {
  const nav::bake::InputMesh& mesh = nav::test::courtyardLevel().mesh;
  const nav::BakeConfig config = nav::recastDemoPreset();
  nav::bake::BakeOptions options;
  options.threads = 2;
  const std::vector<uint8_t> before = nav::test::bakeToNavBytes(mesh, config, options);
  std::vector<uint8_t> beside;
  {
    std::jthread warmUp([&config] { nav::bake::prepareBakeRuntime(2, config); });
    beside = nav::test::bakeToNavBytes(mesh, config, options);
  }
  nav::bake::prepareBakeRuntime(3, config);  // again, with two more helper threads
  CHECK(beside == before);
  CHECK(nav::test::bakeToNavBytes(mesh, config, options) == before);
}
