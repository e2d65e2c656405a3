/// @file corruption_limits.cpp
/// Files that claim huge counts (2^31 tiles, a 4 GB tile, 2^32 vertices) are rejected before
/// anything of that size is allocated. A replacement global operator new records the largest
/// single allocation made while a decode runs; it must stay near the size of the input.

#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>

#include "corruption_support.h"
#include "nav/format/container.h"
#include "nav/format/hash.h"

namespace {

std::atomic<bool> g_trackAllocations{false};
std::atomic<size_t> g_largestAllocationBytes{0};

}  // namespace

// Replacements of the global allocation functions (the array and sized forms forward to these).
void* operator new(std::size_t bytes) {
  if (g_trackAllocations.load(std::memory_order_relaxed)) {
    size_t seen = g_largestAllocationBytes.load(std::memory_order_relaxed);
    while (bytes > seen && !g_largestAllocationBytes.compare_exchange_weak(seen, bytes)) {
    }
  }
  if (void* memory = std::malloc(bytes == 0 ? 1 : bytes)) return memory;
  throw std::bad_alloc();
}
void* operator new[](std::size_t bytes) { return ::operator new(bytes); }
void operator delete(void* memory) noexcept { std::free(memory); }
void operator delete[](void* memory) noexcept { std::free(memory); }
void operator delete(void* memory, std::size_t) noexcept { std::free(memory); }
void operator delete[](void* memory, std::size_t) noexcept { std::free(memory); }

namespace {

using nav::test::readU32;
using nav::test::writeU32;
using nav::test::writeU64;

// Container layout (docs/format.md, "Container"): the header's size is the u32 at byte 8, its
// last 12 bytes are the u32 tile count and the u64 header checksum; the table of 84-byte
// records and its u64 checksum follow. In a record, rawBytes is the u32 at byte 72.
constexpr size_t kHeaderSizeOffset = 8;
constexpr size_t kTileRecordBytes = 84;
constexpr size_t kRecordRawBytesOffset = 72;
// Tile blob layout (docs/format.md, "Tile blob"): six u32 array counts from byte 44.
constexpr size_t kTileCountsOffset = 44;
constexpr int kTileCountFields = 6;
// Generous bound on any single allocation while decoding a few-KB input.
constexpr size_t kSmallAllocationBytes = 1u << 20;

/// The largest single allocation `decode` makes.
template <class Decode>
size_t largestAllocationDuring(Decode&& decode) {
  g_largestAllocationBytes = 0;
  g_trackAllocations = true;
  decode();
  g_trackAllocations = false;
  return g_largestAllocationBytes.load();
}

size_t headerBytes(const std::vector<uint8_t>& file) { return readU32(file, kHeaderSizeOffset); }

/// Sets the header's tile count and re-seals the header checksum, so only the count check can stop it.
std::vector<uint8_t> withTileCount(std::vector<uint8_t> file, uint32_t tileCount) {
  const size_t header = headerBytes(file);
  writeU32(file, header - 12, tileCount);
  writeU64(file, header - 8, nav::hashBytes(std::span<const uint8_t>(file).first(header - 8)));
  return file;
}

/// Sets the first record's rawBytes and re-seals the table checksum.
std::vector<uint8_t> withFirstRawBytes(std::vector<uint8_t> file, uint32_t rawBytes) {
  const size_t header = headerBytes(file);
  const size_t tableBytes = readU32(file, header - 12) * kTileRecordBytes;
  writeU32(file, header + kRecordRawBytesOffset, rawBytes);
  writeU64(file, header + tableBytes, nav::hashBytes(std::span<const uint8_t>(file).subspan(header, tableBytes)));
  return file;
}

bool isInputOrLimit(nav::ErrorKind kind) { return kind == nav::ErrorKind::InvalidInput || kind == nav::ErrorKind::Limit; }

}  // namespace

TEST_CASE("re-sealing a header keeps a .nav valid (the limit tests below rely on it)", "[format][corruption][limits]") {
  const std::vector<uint8_t> good = nav::test::handMadeNavBytes();
  const uint32_t tiles = readU32(good, headerBytes(good) - 12);
  REQUIRE(tiles == 4);
  REQUIRE(withTileCount(good, tiles) == good);
  REQUIRE(nav::parseNavFile(withTileCount(good, tiles)).ok());
  REQUIRE(nav::parseNavFile(withFirstRawBytes(good, readU32(good, headerBytes(good) + kRecordRawBytesOffset))).ok());
}

TEST_CASE("a .nav claiming 2^31 or a million tiles is rejected before its table is allocated", "[format][corruption][limits]") {
  const std::vector<uint8_t> good = nav::test::handMadeNavBytes();
  for (uint32_t claimed : {0x80000000u, 0xffffffffu, nav::kMaxTilesPerFile, nav::kMaxTilesPerFile + 1}) {
    std::vector<uint8_t> bytes = withTileCount(good, claimed);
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
    std::vector<uint8_t> bytes = withFirstRawBytes(good, claimed);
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
