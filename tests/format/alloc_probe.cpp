/// @file alloc_probe.cpp
/// Global operator new/delete replacements that feed AllocationProbe.

#include "alloc_probe.h"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<bool> g_recording{false};
std::atomic<size_t> g_largestBytes{0};

void* allocate(size_t size) {
  if (g_recording.load(std::memory_order_relaxed)) {
    size_t previous = g_largestBytes.load(std::memory_order_relaxed);
    while (size > previous && !g_largestBytes.compare_exchange_weak(previous, size)) {
    }
  }
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(size_t size) { return allocate(size); }
void* operator new[](size_t size) { return allocate(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, size_t) noexcept { std::free(p); }
void operator delete[](void* p, size_t) noexcept { std::free(p); }
// The nothrow forms too (Catch2 uses them): otherwise the sanitizer runtime's operator new pairs
// with the free() above and AddressSanitizer reports an alloc-dealloc mismatch at exit.
void* operator new(size_t size, const std::nothrow_t&) noexcept {
  try {
    return allocate(size);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new[](size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace nav::test {

AllocationProbe::AllocationProbe() {
  g_largestBytes = 0;
  g_recording = true;
}
AllocationProbe::~AllocationProbe() { g_recording = false; }
size_t AllocationProbe::largestBytes() const { return g_largestBytes.load(); }

}  // namespace nav::test
