/// @file process_memory.cpp
/// configureProcessAllocator() keeps freed memory for the next allocation (counted in page
/// faults, not timed); prepareBakeRuntime() never changes a bake's output, also while a bake
/// runs beside it.

#include <catch2/catch.hpp>

#include <sys/resource.h>

#include <cstddef>
#include <cstdlib>
#include <thread>
#include <vector>

#include "e2e_support.h"
#include "nav/bake/process_memory.h"
#include "nav/format/bake_config.h"

namespace {

long minorPageFaults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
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

}  // namespace

#if defined(__GLIBC__)
TEST_CASE("configureProcessAllocator: a freed 24 MB block is reused without faulting its pages in again",
          "[bake][process]") {
  REQUIRE(nav::bake::configureProcessAllocator());
  constexpr size_t kBytes = size_t{24} << 20;  // 6,144 pages
  const long first = faultsToTouchFreshBlock(kBytes);
  const long second = faultsToTouchFreshBlock(kBytes);
  INFO("first " << first << ", second " << second);
  CHECK(first > 3000);  // the heap grew: fresh pages
  // glibc's default gives such a block its own mmap, returned to the system on free: the second
  // round would fault all 6,144 pages in again.
  CHECK(second < 64);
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
    std::jthread warmUp([] { nav::bake::prepareBakeRuntime(2); });
    beside = nav::test::bakeToNavBytes(mesh, config, options);
  }
  nav::bake::prepareBakeRuntime(1);  // again: idempotent
  CHECK(beside == before);
  CHECK(nav::test::bakeToNavBytes(mesh, config, options) == before);
}
