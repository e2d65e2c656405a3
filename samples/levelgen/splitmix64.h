#pragma once
/// @file splitmix64.h
/// The generators' only source of randomness: splitmix64, so that a seed gives the same level
/// with every compiler and standard library (std:: distributions differ between them).
///
/// Threading: one generator per thread.

#include <cstdint>

namespace nav::samples {

/// splitmix64 (Steele, Lea, Flood 2014): a tiny deterministic generator, identical everywhere.
class SplitMix64 {
 public:
  /// A generator whose sequence is fixed by `seed`.
  explicit SplitMix64(uint64_t seed) : state_(seed) {}
  /// The next 64 random bits.
  uint64_t next() {
    state_ += 0x9E3779B97F4A7C15ull;
    uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// A uniform integer in [0, bound) (bound > 0; the tiny modulo bias is irrelevant here).
  uint32_t below(uint32_t bound) { return static_cast<uint32_t>(next() % bound); }
  /// A uniform double in [0, 1).
  double unit() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }

 private:
  uint64_t state_;
};

}  // namespace nav::samples
