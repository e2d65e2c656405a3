#pragma once
/// @file alloc_probe.h
/// Measures the largest single heap allocation made while a probe is alive (the test executable
/// replaces global operator new, alloc_probe.cpp). Used to prove that a decoder rejects huge
/// claimed counts before allocating for them. One probe at a time, one thread.

#include <cstddef>

namespace nav::test {

/// Records the largest allocation between construction and destruction.
class AllocationProbe {
 public:
  /// Starts recording.
  AllocationProbe();
  /// Stops recording.
  ~AllocationProbe();
  AllocationProbe(const AllocationProbe&) = delete;
  AllocationProbe& operator=(const AllocationProbe&) = delete;
  /// Largest single allocation so far, bytes.
  size_t largestBytes() const;
};

}  // namespace nav::test
