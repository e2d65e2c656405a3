/// @file process_memory.cpp
/// The allocator policy (glibc's mallopt), the warm-up bake and the start sequence of
/// process_memory.h.

#include "nav/bake/process_memory.h"

#include <cstddef>  // defines __GLIBC__ on glibc systems
#include <cstdlib>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <algorithm>
#include <latch>
#include <thread>
#include <vector>

#include "nav/bake/bake.h"
#include "nav/format/tile.h"
#include "raster_pipeline.h"

namespace nav::bake {
namespace {

/// A 6 m x 6 m floor with a 1 m wall across it: small enough to bake in about a millisecond,
/// and it reaches every stage (rays, wall raster, regions, contours, polygons, detail).
InputMesh warmUpLevel() {
  InputMesh mesh;
  mesh.verts = {{0, 0, 0}, {6, 0, 0}, {6, 0, 6}, {0, 0, 6}, {3, 0, 1}, {3, 0, 5}, {3, 1, 5}, {3, 1, 1}};
  mesh.indices = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7};
  mesh.triAreas = {kAreaGround, kAreaGround, kAreaGround, kAreaGround};
  for (const Vec3& v : mesh.verts) mesh.bounds.expand(v);
  return mesh;
}

/// Heap bytes a worker thread's first tile takes, per column of the tile with its border: the
/// five levels of ../shared took 110-170 (first-bake page faults of the worker, recast-demo).
constexpr size_t kTileBytesPerColumn = 224;
/// At most this much a heap: below the allocator policy's mmap threshold, so that the block
/// comes from (and goes back to) the thread's heap.
constexpr size_t kMaxWarmBytes = size_t{16} << 20;

/// What one tile of `config` is likely to take from a worker's heap, bytes.
size_t tileHeapBytes(const BakeConfig& config) {
  const auto side = static_cast<size_t>(config.tileSizeCells + 2 * tileBorderCells(config));
  return std::min(kMaxWarmBytes, side * side * kTileBytesPerColumn);
}

/// Allocates `bytes` from this thread's heap, writes a byte a page, frees it: the pages stay in
/// the heap (the trim threshold), touched.
void touchThreadHeap(size_t bytes) {
  auto* block = static_cast<volatile char*>(std::malloc(bytes));
  if (block == nullptr) return;
  for (size_t offset = 0; offset < bytes; offset += 4096) block[offset] = 0;
  std::free(const_cast<char*>(block));
}

}  // namespace

bool configureProcessAllocator(const AllocatorPolicy& policy) {
#if defined(__GLIBC__)
  // mallopt returns 1 on success. A fixed M_MMAP_THRESHOLD also turns off glibc's dynamic one.
  bool ok = mallopt(M_MMAP_THRESHOLD, int(policy.mmapThresholdBytes)) == 1;
  ok = mallopt(M_TRIM_THRESHOLD, int(policy.trimThresholdBytes)) == 1 && ok;
  return ok;
#else
  (void)policy;
  return false;
#endif
}

void prepareBakeRuntime(int threads, const BakeConfig& config) {
  // The real path, so that nothing of it is missed: the Embree device and its scheduler, the
  // pipeline's code. One tile: it runs on this thread.
  BakeOptions options;
  options.threads = 1;
  (void)bakeLevel(warmUpLevel(), recastDemoPreset(), options);

  // One touched heap per worker thread the bake will start (all threads but the caller's). Each
  // thread alive at once has a heap of its own; when they end, glibc keeps their heaps for the
  // next threads it starts: the bake's workers.
  // No more than the cores: glibc makes at most 8 heaps a core, and a bake asked for more threads
  // than cores (--threads takes up to 1024) would otherwise have gigabytes touched for it.
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const int total = threads > 0 ? std::min(threads, cores) : cores;
  const int workers = total - 1;
  if (workers < 1) return;
  const size_t bytes = tileHeapBytes(config);
  std::latch allTouched(workers);
  std::vector<std::jthread> others;
  for (int k = 1; k < workers; ++k) {
    others.emplace_back([&allTouched, bytes] {
      touchThreadHeap(bytes);
      allTouched.arrive_and_wait();
    });
  }
  touchThreadHeap(bytes);
  allTouched.arrive_and_wait();
}

BakeStartup::BakeStartup(int threads, const BakeConfig& config)
    : allocatorConfigured_(configureProcessAllocator()),
      warmUp_([threads, config] { prepareBakeRuntime(threads, config); }) {}

void BakeStartup::finish() {
  if (warmUp_.joinable()) warmUp_.join();
}

}  // namespace nav::bake
