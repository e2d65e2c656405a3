#pragma once
/// @file hash.h
/// The 64-bit hash the format uses for checksums, content hashes and input hashes: FNV-1a 64
/// (offset basis 0xcbf29ce484222325, prime 0x100000001b3), byte by byte.

#include <cstdint>
#include <span>

namespace nav {

/// FNV-1a 64 offset basis: the hash of no bytes.
inline constexpr uint64_t kHashSeed = 0xcbf29ce484222325ull;

/// Continues an FNV-1a 64 hash `seed` over `bytes`.
uint64_t hashBytes(std::span<const uint8_t> bytes, uint64_t seed = kHashSeed);

/// Incremental hasher for building an input hash from many fields.
class Hasher {
 public:
  /// Feeds raw bytes.
  void bytes(const void* data, size_t size);
  /// Feeds a trivially copyable value's bytes, little-endian hosts only (checked at build).
  template <class T>
  void value(const T& v) { bytes(&v, sizeof(T)); }
  /// The hash so far.
  uint64_t digest() const { return state_; }

 private:
  uint64_t state_ = kHashSeed;
};

}  // namespace nav
