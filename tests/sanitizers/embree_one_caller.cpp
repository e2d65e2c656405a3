/// @file embree_one_caller.cpp
/// Evidence for tests/sanitizers/tsan_suppressions.txt (docs/robustness.md, "Embree and
/// ThreadSanitizer"): one caller thread builds and releases Embree scenes on a 2-thread device,
/// nothing of its own runs concurrently, and ThreadSanitizer still reports races inside Embree.
/// Not part of the build; to rerun it (no report would mean the suppressions may go):
///   g++ -std=c++20 -O1 -g -fsanitize=thread tests/sanitizers/embree_one_caller.cpp -lembree3 -o /tmp/one_caller
///   TSAN_OPTIONS=halt_on_error=0 /tmp/one_caller

#include <embree3/rtcore.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <initializer_list>

namespace {

/// Quads along each side of the grid: 2 * 120^2 = 28,800 triangles, enough for a parallel build.
constexpr uint32_t kQuadsPerSide = 120;

/// Commits a rolling grid of triangles as one scene on `device`, then releases it.
void buildAndRelease(RTCDevice device, int round) {
  constexpr uint32_t kSide = kQuadsPerSide + 1;
  RTCScene scene = rtcNewScene(device);
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                               3 * sizeof(float), kSide * kSide));
  auto* indices = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t), 2 * kQuadsPerSide * kQuadsPerSide));
  for (uint32_t row = 0; row < kSide; ++row) {
    for (uint32_t column = 0; column < kSide; ++column) {
      float* p = vertices + 3 * (row * kSide + column);
      p[0] = float(column);
      p[1] = std::sin(0.3f * float(column) + float(round));
      p[2] = float(row);
    }
  }
  uint32_t* next = indices;
  for (uint32_t row = 0; row < kQuadsPerSide; ++row) {
    for (uint32_t column = 0; column < kQuadsPerSide; ++column) {
      const uint32_t a = row * kSide + column, b = a + kSide;
      for (const uint32_t corner : {a, b, b + 1, a, b + 1, a + 1}) *next++ = corner;
    }
  }
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(scene);
  rtcReleaseScene(scene);
}

}  // namespace

int main() {
  RTCDevice device = rtcNewDevice("threads=2");
  for (int round = 0; round < 5; ++round) buildAndRelease(device, round);
  rtcReleaseDevice(device);
  std::puts("embree_one_caller: done");
  return 0;
}
