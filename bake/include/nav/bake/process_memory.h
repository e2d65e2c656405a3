#pragma once
/// @file process_memory.h
/// The process-wide allocator and Embree setup that make a program's first bake as fast as its
/// later ones. Both are the application's choice, never made by bakeLevel() itself: navbake and
/// navbench call them at start; a tool that links nav::bake may too (docs/baking.md, "Memory
/// and the first bake").
///
/// Why: a process that imports a level and bakes it once (navbake) would otherwise take most of
/// its bake's large buffers as fresh pages from the system, each first touch a page fault. On
/// the VMs we measure on a fault costs ~8 us, and a first bake of oa_dm5 faulted ~870 pages
/// (7 ms of 24). With these settings the bake reuses the memory the import freed.
///
/// Threading: call configureProcessAllocator() once, at program start, before any other thread
/// exists. prepareBakeRuntime() may be called from any thread at any time, also beside a bake.

namespace nav::bake {

/// What configureProcessAllocator() asks of the C library's malloc.
struct AllocatorPolicy {
  /// Allocations up to this size come from the heap, not from their own mmap (which returns
  /// fresh pages every time), bytes.
  long mmapThresholdBytes = 32L << 20;  // glibc's upper limit on 64-bit
  /// Free memory up to this size stays in the heap for the next allocation instead of going
  /// back to the system, bytes.
  long trimThresholdBytes = 512L << 20;
  /// Every thread allocates from the one main heap (the one the import's freed memory is in)
  /// instead of a heap of its own. The bake's worker threads then start on warm pages (oa_dm5's
  /// first bake on two threads: 13.7 -> 8.2 ms), but they take turns at the heap's lock, and a
  /// waiting thread sleeps: repeated bakes on two threads ran up to 40 % slower (dungeon). Off
  /// by default; for a program that bakes once, on many threads, after a large import.
  bool oneHeap = false;
};

/// Applies `policy` to this process's malloc. True when the C library took it (glibc: mallopt),
/// false where it offers no such control (the bake works the same, its first run slower).
bool configureProcessAllocator(const AllocatorPolicy& policy = {});

/// Creates the process's Embree device for `threads` build threads and runs one tiny build on
/// it, so that the first bake does not pay the library's one-time start (its task scheduler,
/// the libraries it loads, its code's first page faults: ~2-3 ms on our VMs). Idempotent and
/// cheap after the first call; bakeLevel() works without it. navbake calls it on a second thread
/// while the level imports.
void prepareBakeRuntime(int threads);

}  // namespace nav::bake
