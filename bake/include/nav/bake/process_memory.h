#pragma once
/// @file process_memory.h
/// The process-wide allocator and Embree setup that make a program's first bake as fast as its
/// later ones. Both are the application's choice, never made by bakeLevel() itself: navbake and
/// navbench call them at start; a tool that links nav::bake may too (docs/baking.md, "The first
/// bake: page faults and Embree's start").
///
/// Why: a process that imports a level and bakes it once (navbake) would otherwise take most of
/// its bake's large buffers as fresh pages from the system, each first touch a page fault, which
/// is dear on a virtual machine (docs/benchmarks.md, "First bake"). With these settings the bake
/// reuses the memory the import freed.
///
/// A program that imports a level and bakes it takes both through BakeStartup, the sequence
/// written once.
///
/// Threading: call configureProcessAllocator() once, at program start, before any other thread
/// exists. prepareBakeRuntime() may be called from any thread at any time, also beside a bake.

#include <thread>

#include "nav/format/bake_config.h"

namespace nav::bake {

/// What configureProcessAllocator() asks of the C library's malloc.
struct AllocatorPolicy {
  /// Allocations up to this size come from the heap, not from their own mmap (which returns
  /// fresh pages every time), bytes.
  long mmapThresholdBytes = 32L << 20;  // glibc's upper limit on 64-bit
  /// Free memory up to this size stays in the heap for the next allocation instead of going
  /// back to the system, bytes.
  long trimThresholdBytes = 512L << 20;
};

/// Applies `policy` to this process's malloc. True when the C library took it (glibc: mallopt),
/// false where it offers no such control (the bake works the same, its first run slower).
bool configureProcessAllocator(const AllocatorPolicy& policy = {});

/// Gets a process ready for its first bake of `config` on `threads` threads (0 = every core), so
/// that the bake does not pay one-time costs:
/// - Embree's start (its task scheduler, the libraries it loads, its code's first page faults),
///   by baking a built-in 6 m floor with a wall on this thread;
/// - the fresh heaps of the bake's worker threads: glibc gives each thread a heap of its own and
///   hands the heap of a thread that ended to the next one it starts. This touches about one
///   tile's worth of memory (224 bytes a column) in this thread's heap and, for more than two
///   threads, in the heaps of threads - 2 more short-lived threads (counting up to the cores),
///   so that the bake's workers start on warm pages.
/// Run it on a thread of its own that ends before the bake starts: navbake runs it beside the
/// import, which takes one thread. bakeLevel() works without it; it never changes the output.
void prepareBakeRuntime(int threads, const BakeConfig& config);

/// A baking program's start, as navbake and `navbench bake` take it: construct it right before
/// the import, run the import, call finish(), then bake. The constructor applies
/// configureProcessAllocator() and starts prepareBakeRuntime() on a thread of its own, beside the
/// import; finish() waits for that thread, and so does the destructor (an early return).
///
/// Threading: construct it before the program starts any other thread (the allocator policy);
/// one object, used from one thread.
class BakeStartup {
 public:
  /// Applies the allocator policy and starts the warm-up for a bake of `config` on `threads`
  /// threads (0 = every core).
  BakeStartup(int threads, const BakeConfig& config);
  /// Waits for the warm-up to end; the bake starts after. Calling it again does nothing.
  void finish();
  /// True when the C library took the allocator policy (configureProcessAllocator()).
  bool allocatorConfigured() const { return allocatorConfigured_; }

 private:
  bool allocatorConfigured_;
  std::jthread warmUp_;
};

}  // namespace nav::bake
