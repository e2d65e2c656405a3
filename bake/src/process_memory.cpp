/// @file process_memory.cpp
/// The allocator policy (glibc's mallopt) and the warm-up bake of process_memory.h.

#include "nav/bake/process_memory.h"

#include <cstddef>  // defines __GLIBC__ on glibc systems
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "nav/bake/bake.h"
#include "nav/format/bake_config.h"
#include "nav/format/tile.h"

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

}  // namespace

bool configureProcessAllocator(const AllocatorPolicy& policy) {
#if defined(__GLIBC__)
  // mallopt returns 1 on success. A fixed M_MMAP_THRESHOLD also turns off glibc's dynamic one.
  bool ok = mallopt(M_MMAP_THRESHOLD, int(policy.mmapThresholdBytes)) == 1;
  ok = mallopt(M_TRIM_THRESHOLD, int(policy.trimThresholdBytes)) == 1 && ok;
  if (policy.oneHeap) ok = mallopt(M_ARENA_MAX, 1) == 1 && ok;
  return ok;
#else
  (void)policy;
  return false;
#endif
}

void prepareBakeRuntime(int threads) {
  // The real path, so that nothing of it is missed: the Embree device and its scheduler, the
  // pipeline's code.
  BakeOptions options;
  options.threads = threads;
  (void)bakeLevel(warmUpLevel(), recastDemoPreset(), options);
}

}  // namespace nav::bake
