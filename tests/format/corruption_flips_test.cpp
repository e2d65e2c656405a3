/// @file corruption_flips_test.cpp
/// Seeded random byte changes: in a .nav every one is detected (checksums over the header, the
/// table and every blob); in a raw tile blob (no checksum) each is either rejected or decodes to
/// a tile that is valid and round-trips, and never crashes.

#include <catch2/catch.hpp>

#include <random>

#include "corruption_support.h"

namespace {

using nav::test::requireNavRejected;

// Tile blob layout (docs/format.md, "Tile blob"): magic + version, then x, z, layer, bounds,
// then the six u32 array counts.
constexpr size_t kTileVersionEnd = 8;
constexpr size_t kTileCountsBegin = 44;
constexpr size_t kTileCountsEnd = 68;

/// A random value that differs from `original`.
uint8_t differentByte(std::mt19937& random, uint8_t original) {
  return static_cast<uint8_t>(original ^ std::uniform_int_distribution<int>(1, 255)(random));
}

/// Changes `count` random positions of `bytes` (at least one really changes).
std::vector<uint8_t> scatterChanges(std::vector<uint8_t> bytes, std::mt19937& random, int count) {
  std::uniform_int_distribution<size_t> position(0, bytes.size() - 1);
  for (int i = 0; i < count; ++i) {
    const size_t at = position(random);
    bytes[at] = differentByte(random, bytes[at]);
  }
  return bytes;
}

/// Overwrites a random run of 1..64 bytes with zeros, 0xff or noise (a bad sector, a torn page).
std::vector<uint8_t> burstChange(const std::vector<uint8_t>& good, std::mt19937& random) {
  std::vector<uint8_t> bytes = good;
  const size_t length = std::min<size_t>(bytes.size(), std::uniform_int_distribution<size_t>(1, 64)(random));
  const size_t start = std::uniform_int_distribution<size_t>(0, bytes.size() - length)(random);
  const int fill = std::uniform_int_distribution<int>(0, 2)(random);
  for (size_t i = start; i < start + length; ++i) {
    bytes[i] = fill == 0 ? 0 : fill == 1 ? 0xff : static_cast<uint8_t>(random());
  }
  if (bytes == good) bytes[start] = differentByte(random, bytes[start]);
  return bytes;
}

}  // namespace

TEST_CASE("changing any single byte of a .nav is detected", "[format][corruption][flips]") {
  const std::vector<uint8_t> good = nav::test::handMadeNavBytes();
  std::mt19937 random(20261213);
  for (size_t at = 0; at < good.size(); ++at) {
    std::vector<uint8_t> bytes = good;
    bytes[at] = differentByte(random, bytes[at]);
    requireNavRejected(bytes, "flipped.nav", "byte " + std::to_string(at) + " changed");
  }
}

TEST_CASE("random multi-byte and burst corruptions of a .nav are detected", "[format][corruption][flips]") {
  const std::vector<uint8_t> good = nav::test::handMadeNavBytes();
  std::mt19937 random(6);
  for (int trial = 0; trial < 1000; ++trial) {
    const int count = std::uniform_int_distribution<int>(2, 16)(random);
    std::vector<uint8_t> bytes = scatterChanges(good, random, count);
    if (bytes == good) continue;  // two changes of one byte cancelled out
    requireNavRejected(bytes, "scattered.nav", "trial " + std::to_string(trial) + ": " + std::to_string(count) + " bytes");
  }
  for (int trial = 0; trial < 1000; ++trial) {
    requireNavRejected(burstChange(good, random), "burst.nav", "burst trial " + std::to_string(trial));
  }
}

TEST_CASE("random corruptions of a raw tile blob are rejected or decode consistently", "[format][corruption][flips]") {
  const std::vector<uint8_t> good = nav::test::handMadeTileBlob();
  std::mt19937 random(7);
  for (size_t at = 0; at < good.size(); ++at) {
    std::vector<uint8_t> bytes = good;
    bytes[at] = differentByte(random, bytes[at]);
    const bool rejected = nav::test::checkTileRejectedOrConsistent(bytes, "byte " + std::to_string(at));
    // Without a checksum some changes (a vertex moved inside the bounds) are legitimately valid
    // tiles, but the magic, the version and the six array counts (docs/format.md, "Tile blob":
    // bytes 0..7 and 44..67) can never change without the blob being rejected.
    if (at < kTileVersionEnd || (at >= kTileCountsBegin && at < kTileCountsEnd)) {
      INFO("byte " << at);
      CHECK(rejected);
    }
  }
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<uint8_t> bytes = trial % 2 ? scatterChanges(good, random, 2 + trial % 15) : burstChange(good, random);
    (void)nav::test::checkTileRejectedOrConsistent(bytes, "trial " + std::to_string(trial));
  }
}

TEST_CASE("single-byte changes in baked sample levels are detected", "[format][corruption][flips][samples]") {
  std::string why;
  const std::optional<std::vector<uint8_t>> good = nav::test::bakedSampleNav("courtyard.glb", why);
  if (!good) {
    WARN("skipped: " << why);
    return;
  }
  std::mt19937 random(8);
  std::uniform_int_distribution<size_t> position(0, good->size() - 1);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<uint8_t> bytes = *good;
    const size_t at = trial < 200 ? static_cast<size_t>(trial) : position(random);  // header first, then anywhere
    bytes[at] = differentByte(random, bytes[at]);
    requireNavRejected(bytes, "baked.nav", "byte " + std::to_string(at) + " changed");
  }
}
