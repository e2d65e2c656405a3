/// @file hash.cpp
/// FNV-1a 64 (Fowler, Noll, Vo): the format's checksum and content hash. Simple, specified in one
/// line, byte-order independent; fast enough for tile blobs of a few hundred kilobytes.

#include "nav/format/hash.h"

#include <bit>

namespace nav {

static_assert(std::endian::native == std::endian::little, "navbake assumes a little-endian host");

namespace {
constexpr uint64_t kFnvPrime = 0x100000001b3ull;
}

uint64_t hashBytes(std::span<const uint8_t> bytes, uint64_t seed) {
  uint64_t state = seed;
  for (uint8_t b : bytes) {
    state ^= b;
    state *= kFnvPrime;
  }
  return state;
}

void Hasher::bytes(const void* data, size_t size) {
  state_ = hashBytes({static_cast<const uint8_t*>(data), size}, state_);
}

}  // namespace nav
