/// @file corruption_limits_test.cpp
/// Files that claim huge counts (2^31 tiles, a 4 GB tile, 2^32 vertices) are rejected before
/// anything of that size is allocated. The format tests' AllocationProbe (a replacement global
/// operator new, alloc_probe.cpp) records the largest single allocation made while a decode
/// runs; it must stay near the size of the input.

#include <catch2/catch.hpp>

#include "alloc_probe.h"
#include "corruption_support.h"
#include "nav/format/container.h"
#include "reseal.h"

namespace {

using nav::test::readU32;
using nav::test::writeU32;

// Tile blob layout (docs/format.md, "Tile blob"): six u32 array counts from byte 44.
constexpr size_t kTileCountsOffset = 44;
constexpr int kTileCountFields = 6;
// Generous bound on any single allocation while decoding a few-KB input.
constexpr size_t kSmallAllocationBytes = 1u << 20;

/// The largest single allocation `decode` makes (AllocationProbe, alloc_probe.h).
template <class Decode>
size_t largestAllocationDuring(Decode&& decode) {
  const nav::test::AllocationProbe probe;
  decode();
  return probe.largestBytes();
}

size_t headerBytes(const std::vector<uint8_t>& file) { return readU32(file, nav::seed::kHeaderSizeOffset); }
size_t tileCountOffset(const std::vector<uint8_t>& file) { return headerBytes(file) - nav::seed::kHeaderTileCountFromEnd; }
size_t firstRawBytesOffset(const std::vector<uint8_t>& file) { return headerBytes(file) + nav::seed::kRecordRawBytesField; }

/// Sets the u32 at `offset` and reseals every checksum, so only the decoder's own checks can stop it.
std::vector<uint8_t> forged(std::vector<uint8_t> file, size_t offset, uint32_t value) {
  writeU32(file, offset, value);
  nav::seed::resealNavChecksums(file);
  return file;
}

bool isInputOrLimit(nav::ErrorKind kind) { return kind == nav::ErrorKind::InvalidInput || kind == nav::ErrorKind::Limit; }

}  // namespace

TEST_CASE("resealing keeps a .nav valid and lets a forged field reach validation", "[format][corruption][limits]") {
  const std::vector<uint8_t> good = nav::test::handMadeNavBytes();
  REQUIRE(readU32(good, tileCountOffset(good)) == 4);
  REQUIRE(forged(good, tileCountOffset(good), 4) == good);
  REQUIRE(forged(good, firstRawBytesOffset(good), readU32(good, firstRawBytesOffset(good))) == good);
  // A negative tile-grid column count behind a valid checksum: the grid check, not the checksum, says no.
  const size_t tilesXOffset = 4 + 4 + 4 + 60 + 24 + 12;  // magic, version, size, config, bounds, origin + tile size
  nav::Result<nav::NavFile> file = nav::parseNavFile(forged(good, tilesXOffset, 0xffffffffu), "forged.nav");
  REQUIRE_FALSE(file.ok());
  CHECK(file.error().message.find("tile grid") != std::string::npos);
}

TEST_CASE("a .nav claiming 2^31 or a million tiles is rejected before its table is allocated", "[format][corruption][limits]") {
  const std::vector<uint8_t> good = nav::test::handMadeNavBytes();
  for (uint32_t claimed : {0x80000000u, 0xffffffffu, nav::kMaxTilesPerFile, nav::kMaxTilesPerFile + 1}) {
    std::vector<uint8_t> bytes = forged(good, tileCountOffset(good), claimed);
    bool rejected = false;
    const size_t largest = largestAllocationDuring([&] {
      nav::Result<nav::NavFile> file = nav::parseNavFile(std::move(bytes), "huge.nav");
      rejected = !file.ok() && isInputOrLimit(file.error().kind);
    });
    INFO("claimed " << claimed << " tiles; largest allocation " << largest << " bytes");
    CHECK(rejected);
    CHECK(largest < kSmallAllocationBytes);
  }
}

TEST_CASE("a tile record claiming a 4 GB or 255 MB raw size is rejected before decompression", "[format][corruption][limits]") {
  const std::vector<uint8_t> good = nav::test::handMadeNavBytes();
  for (uint32_t claimed : {0xffffffffu, nav::kMaxRawTileBytes + 1, nav::kMaxRawTileBytes - (1u << 20)}) {
    std::vector<uint8_t> bytes = forged(good, firstRawBytesOffset(good), claimed);
    bool rejected = false;
    const size_t largest = largestAllocationDuring([&] {
      nav::Result<nav::NavFile> file = nav::parseNavFile(std::move(bytes), "huge.nav");
      if (!file.ok()) {
        rejected = isInputOrLimit(file.error().kind);
        return;
      }
      nav::Result<nav::TileData> tile = file.value().loadTile(0);  // within the limit: the zstd frame disagrees
      rejected = !tile.ok() && isInputOrLimit(tile.error().kind);
    });
    INFO("claimed raw size " << claimed << "; largest allocation " << largest << " bytes");
    CHECK(rejected);
    CHECK(largest < kSmallAllocationBytes);
  }
}

TEST_CASE("a tile blob claiming 2^32-1 or 2^31 elements is rejected before allocating them", "[format][corruption][limits]") {
  const std::vector<uint8_t> good = nav::test::handMadeTileBlob();
  for (int field = 0; field < kTileCountFields; ++field) {
    for (uint32_t claimed : {0xffffffffu, 0x80000000u, 0x00ffffffu}) {
      std::vector<uint8_t> bytes = good;
      writeU32(bytes, kTileCountsOffset + 4 * static_cast<size_t>(field), claimed);
      bool rejected = false;
      const size_t largest = largestAllocationDuring([&] {
        nav::Result<nav::TileData> tile = nav::decodeTile(bytes);
        rejected = !tile.ok() && isInputOrLimit(tile.error().kind);
      });
      INFO("count field " << field << " claims " << claimed << "; largest allocation " << largest << " bytes");
      CHECK(rejected);
      CHECK(largest < kSmallAllocationBytes);
    }
  }
}
