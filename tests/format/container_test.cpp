/// @file container_test.cpp
/// The .nav container: round trip, determinism, and rejection of every kind of damage.

#include <catch2/catch.hpp>

#include <cstring>
#include <random>
#include <thread>

#include <zstd.h>

#include "alloc_probe.h"
#include "nav/format/container.h"
#include "nav/format/hash.h"
#include "test_tiles.h"

using namespace nav;

namespace {

// Layout constants from docs/format.md, used to forge damaged files.
constexpr size_t kFixedHeaderBytes = 132;
constexpr size_t kAreaEntryBytes = 32;
constexpr size_t kRecordBytes = 84;

uint32_t getU32(const std::vector<uint8_t>& b, size_t at) {
  uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}
template <class T>
void put(std::vector<uint8_t>& b, size_t at, T v) {
  std::memcpy(b.data() + at, &v, sizeof v);
}

size_t headerBytes(const std::vector<uint8_t>& b) { return getU32(b, 8); }
size_t tileCount(const std::vector<uint8_t>& b) { return getU32(b, headerBytes(b) - 12); }
size_t recordOffset(const std::vector<uint8_t>& b, size_t index) { return headerBytes(b) + index * kRecordBytes; }

// Recomputes the header and table checksums, so that a forged field reaches the validation.
void resealChecksums(std::vector<uint8_t>& b) {
  size_t h = headerBytes(b);
  put<uint64_t>(b, h - 8, hashBytes(std::span(b).first(h - 8)));
  size_t tableBytes = tileCount(b) * kRecordBytes;
  put<uint64_t>(b, h + tableBytes, hashBytes(std::span(b).subspan(h, tableBytes)));
}

// Parses and loads every tile; the first error, or an empty string when everything is fine.
std::string loadEverything(std::vector<uint8_t> bytes, const std::string& name = "t.nav") {
  Result<NavFile> file = parseNavFile(std::move(bytes), name);
  if (!file.ok()) return file.error().message;
  for (size_t i = 0; i < file.value().tiles.size(); ++i) {
    Result<TileData> tile = file.value().loadTile(i);
    if (!tile.ok()) return tile.error().message;
  }
  return {};
}

std::vector<uint8_t> goldenBytes() { return test::makeNavBytes(test::makeTestHeader(), test::goldenTiles()); }

}  // namespace

TEST_CASE("container round trip keeps header, table and tiles", "[format][container]") {
  NavHeader header = test::makeTestHeader();
  header.config = recastDemoPreset();
  header.config.filterLedgeSpans = false;
  header.areas.push_back({7, "mud"});
  std::vector<TileData> tiles = test::goldenTiles();
  std::vector<uint8_t> bytes = test::makeNavBytes(header, tiles);
  const size_t fileBytes = bytes.size();

  Result<NavFile> parsed = parseNavFile(bytes, "round.nav");
  REQUIRE(parsed.ok());
  const NavFile& file = parsed.value();
  CHECK(file.header == header);
  CHECK(file.bytes.size() == fileBytes);
  CHECK(file.name == "round.nav");
  REQUIRE(file.tiles.size() == tiles.size());
  for (size_t i = 0; i < tiles.size(); ++i) {
    INFO("tile " << i);
    const TileRecord& r = file.tiles[i];
    CHECK(r.x == tiles[i].x);
    CHECK(r.z == tiles[i].z);
    CHECK(r.layer == tiles[i].layer);
    CHECK(r.bounds == tiles[i].bounds);
    CHECK(r.inputHash == 1000 + i);
    CHECK(r.polygonCount == tiles[i].polys.size());
    CHECK(r.walkableAreaM2 == Approx(walkableAreaXZ(tiles[i])));
    CHECK(r.contentHash == hashBytes(encodeTile(tiles[i])));
    CHECK(r.rawBytes == encodeTile(tiles[i]).size());
    CHECK(r.blobChecksum == hashBytes(file.compressedBlob(i)));
    Result<TileData> loaded = file.loadTile(i);
    REQUIRE(loaded.ok());
    CHECK(loaded.value() == tiles[i]);
    CHECK(file.findTile(tiles[i].x, tiles[i].z, tiles[i].layer) == static_cast<int64_t>(i));
  }
  CHECK(file.findTile(5, 5, 0) == -1);
  CHECK(file.findTile(1, 1, 0) == -1);  // (1,1) exists only on layer 1
  CHECK_FALSE(file.loadTile(99).ok());
}

TEST_CASE("container bytes are deterministic and an empty file round trips", "[format][container]") {
  CHECK(goldenBytes() == goldenBytes());
  std::vector<uint8_t> empty = test::makeNavBytes(test::makeTestHeader(), {});
  CHECK(empty.size() == kFixedHeaderBytes + kAreaEntryBytes + 8);
  CHECK(std::memcmp(empty.data(), "NAVB", 4) == 0);
  Result<NavFile> parsed = parseNavFile(empty);
  REQUIRE(parsed.ok());
  CHECK(parsed.value().tiles.empty());
}

TEST_CASE("encodeNavFile refuses duplicate tiles and bad area names", "[format][container]") {
  std::vector<EncodedTile> tiles = {compressTile(test::makeGridTile({}), 1), compressTile(test::makeGridTile({}), 2)};
  Result<std::vector<uint8_t>> dup = encodeNavFile(test::makeTestHeader(), tiles);
  REQUIRE_FALSE(dup.ok());
  CHECK_THAT(dup.error().message, Catch::Contains("listed twice"));
  NavHeader header = test::makeTestHeader();
  header.areas.push_back({2, "again"});
  CHECK_FALSE(encodeNavFile(header, {}).ok());
  header.areas = {{1, "ground"}};
  CHECK_FALSE(encodeNavFile(header, {}).ok());
  header.areas = {{3, std::string(32, 'x')}};
  CHECK_FALSE(encodeNavFile(header, {}).ok());
  header.areas = {{3, std::string(31, 'x')}};
  CHECK(encodeNavFile(header, {}).ok());
}

TEST_CASE("every truncated prefix of a .nav is rejected with a message naming the file", "[format][container][corruption]") {
  std::vector<uint8_t> bytes = goldenBytes();
  REQUIRE(loadEverything(bytes).empty());
  for (size_t length = 0; length < bytes.size(); ++length) {
    INFO("prefix of " << length << " bytes");
    std::string error = loadEverything(std::vector<uint8_t>(bytes.begin(), bytes.begin() + static_cast<long>(length)), "cut.nav");
    REQUIRE_FALSE(error.empty());
    CHECK(error.rfind("cut.nav: ", 0) == 0);
  }
}

TEST_CASE("every single-byte flip of a .nav is rejected", "[format][container][corruption]") {
  const std::vector<uint8_t> bytes = goldenBytes();
  for (size_t at = 0; at < bytes.size(); ++at) {
    for (uint8_t mask : {uint8_t{0x01}, uint8_t{0x80}, uint8_t{0xFF}}) {
      std::vector<uint8_t> damaged = bytes;
      damaged[at] ^= mask;
      INFO("byte " << at << " xor " << int{mask});
      REQUIRE_FALSE(loadEverything(damaged).empty());
    }
  }
}

TEST_CASE("random multi-byte damage of a .nav is rejected", "[format][container][corruption]") {
  const std::vector<uint8_t> bytes = goldenBytes();
  std::mt19937 random(12345);
  std::uniform_int_distribution<size_t> position(0, bytes.size() - 1);
  std::uniform_int_distribution<int> value(1, 255);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<uint8_t> damaged = bytes;
    int flips = 2 + trial % 7;
    for (int k = 0; k < flips; ++k) damaged[position(random)] ^= static_cast<uint8_t>(value(random));
    if (damaged == bytes) continue;
    INFO("trial " << trial);
    REQUIRE_FALSE(loadEverything(damaged).empty());
  }
}

TEST_CASE("wrong magic and newer versions are rejected with a clear message", "[format][container]") {
  std::vector<uint8_t> bytes = goldenBytes();
  std::vector<uint8_t> magic = bytes;
  magic[3] = 'X';
  CHECK_THAT(loadEverything(magic, "m.nav"), Catch::Equals("m.nav: not a .nav file (wrong magic)"));
  std::vector<uint8_t> newer = bytes;
  put<uint32_t>(newer, 4, 2);
  resealChecksums(newer);
  CHECK_THAT(loadEverything(newer, "v.nav"), Catch::StartsWith("v.nav: unsupported format version 2"));
  CHECK_THAT(loadEverything({}, "e.nav"), Catch::StartsWith("e.nav: too small to be a .nav file"));
}

TEST_CASE("forged counts, sizes and offsets are rejected before allocation", "[format][container][limits]") {
  const std::vector<uint8_t> bytes = goldenBytes();
  const size_t h = headerBytes(bytes);
  SECTION("tile count above kMaxTilesPerFile") {
    std::vector<uint8_t> forged = bytes;
    put<uint32_t>(forged, h - 12, 0xFFFFFFFFu);
    put<uint64_t>(forged, h - 8, hashBytes(std::span(forged).first(h - 8)));
    test::AllocationProbe probe;
    CHECK_THAT(loadEverything(forged), Catch::Contains("claims 4294967295 tiles"));
    CHECK(probe.largestBytes() < 64 * 1024);
  }
  SECTION("tile count within the limit but larger than the file") {
    std::vector<uint8_t> forged = bytes;
    put<uint32_t>(forged, h - 12, kMaxTilesPerFile);
    put<uint64_t>(forged, h - 8, hashBytes(std::span(forged).first(h - 8)));
    test::AllocationProbe probe;
    CHECK_THAT(loadEverything(forged), Catch::Contains("truncated tile table"));
    CHECK(probe.largestBytes() < 64 * 1024);
  }
  SECTION("raw size above kMaxRawTileBytes") {
    std::vector<uint8_t> forged = bytes;
    put<uint32_t>(forged, recordOffset(forged, 1) + 72, kMaxRawTileBytes + 1);
    resealChecksums(forged);
    test::AllocationProbe probe;
    CHECK_THAT(loadEverything(forged), Catch::Contains("raw size"));
    CHECK(probe.largestBytes() < 64 * 1024);
  }
  SECTION("raw size that disagrees with the zstd frame") {
    std::vector<uint8_t> forged = bytes;
    put<uint32_t>(forged, recordOffset(forged, 1) + 72, 200u << 20);
    resealChecksums(forged);
    test::AllocationProbe probe;
    CHECK_THAT(loadEverything(forged), Catch::Contains("table says"));
    CHECK(probe.largestBytes() < 64 * 1024);
  }
  SECTION("overlapping blob offsets") {
    std::vector<uint8_t> forged = bytes;
    uint64_t firstOffset;
    std::memcpy(&firstOffset, forged.data() + recordOffset(forged, 0) + 60, 8);
    put<uint64_t>(forged, recordOffset(forged, 1) + 60, firstOffset);
    resealChecksums(forged);
    CHECK_THAT(loadEverything(forged), Catch::Contains("overlaps or leaves a gap"));
  }
  SECTION("blob past the end of the file") {
    std::vector<uint8_t> forged = bytes;
    put<uint32_t>(forged, recordOffset(forged, 3) + 68, 1u << 30);
    resealChecksums(forged);
    CHECK_THAT(loadEverything(forged), Catch::Contains("truncated blob"));
  }
  SECTION("duplicated (x, z, layer)") {
    std::vector<uint8_t> forged = bytes;
    put<int32_t>(forged, recordOffset(forged, 1), 0);  // tile (1,0,0) claims to be (0,0,0)
    resealChecksums(forged);
    CHECK_THAT(loadEverything(forged), Catch::Contains("tile (0,0,0) listed twice"));
  }
  SECTION("a table entry that disagrees with its blob") {
    std::vector<uint8_t> moved = bytes;
    put<int32_t>(moved, recordOffset(moved, 1), 5);  // (1,0,0) claims to be (5,0,0)
    resealChecksums(moved);
    CHECK_THAT(loadEverything(moved), Catch::Contains("tile (5,0,0): blob is for another tile"));
    std::vector<uint8_t> polygons = bytes;
    put<uint32_t>(polygons, recordOffset(polygons, 2) + 52, 5);
    resealChecksums(polygons);
    CHECK_THAT(loadEverything(polygons), Catch::Contains("blob disagrees with its table entry"));
    std::vector<uint8_t> content = bytes;
    content[recordOffset(content, 0) + 36] ^= 1;
    resealChecksums(content);
    CHECK_THAT(loadEverything(content), Catch::Contains("content hash mismatch"));
  }
  SECTION("trailing bytes") {
    std::vector<uint8_t> forged = bytes;
    forged.push_back(0);
    CHECK_THAT(loadEverything(forged), Catch::Contains("unexpected bytes after the last tile blob"));
  }
  SECTION("bad config in a sealed header") {
    std::vector<uint8_t> forged = bytes;
    put<float>(forged, 12, -1.0f);  // cellSizeM
    resealChecksums(forged);
    CHECK_THAT(loadEverything(forged), Catch::Contains("cellSizeM"));
  }
  SECTION("checksum mismatches name what is corrupt") {
    std::vector<uint8_t> header = bytes;
    header[20] ^= 1;
    CHECK_THAT(loadEverything(header), Catch::Contains("header checksum mismatch"));
    std::vector<uint8_t> table = bytes;
    table[h + 5] ^= 1;
    CHECK_THAT(loadEverything(table), Catch::Contains("tile table checksum mismatch"));
    std::vector<uint8_t> blob = bytes;
    blob.back() ^= 1;
    CHECK_THAT(loadEverything(blob), Catch::Contains("blob checksum mismatch"));
  }
}

TEST_CASE("a full area table and negative tile coordinates round trip", "[format][container]") {
  NavHeader header = test::makeTestHeader();
  header.areas.clear();
  for (int id = 2; id < kAreaCount; ++id) header.areas.push_back({static_cast<uint8_t>(id), "area_" + std::to_string(id)});
  test::GridTileSpec spec;
  spec.x = -4;
  spec.z = -2147483647;
  spec.layer = 4000000000u;
  std::vector<uint8_t> bytes = test::makeNavBytes(header, {test::makeGridTile(spec)});
  CHECK(headerBytes(bytes) == kFixedHeaderBytes + 62 * kAreaEntryBytes);
  Result<NavFile> parsed = parseNavFile(bytes);
  REQUIRE(parsed.ok());
  CHECK(parsed.value().header == header);
  CHECK(parsed.value().findTile(-4, -2147483647, 4000000000u) == 0);
  REQUIRE(parsed.value().loadTile(0).ok());
  CHECK(parsed.value().loadTile(0).value().z == -2147483647);

  header.areas.push_back({2, "one too many"});
  CHECK_FALSE(encodeNavFile(header, {}).ok());
}

TEST_CASE("encodeBakeConfig: every field reaches the bytes that input hashes cover", "[format][config]") {
  const nav::BakeConfig base;
  const std::vector<uint8_t> baseBytes = nav::encodeBakeConfig(base);
  CHECK(baseBytes == nav::encodeBakeConfig(nav::paperPreset()));
  std::vector<nav::BakeConfig> variants(18, base);
  variants[0].cellSizeM = 0.2f;
  variants[1].cellHeightM = 0.2f;
  variants[2].agentHeightM = 1.8f;
  variants[3].agentRadiusM = 0.6f;
  variants[4].agentClimbM = 0.4f;
  variants[5].maxSlopeDeg = 40.0f;
  variants[6].maxEdgeLengthM = 12.0f;
  variants[7].maxEdgeErrorCells = 1.1f;
  variants[8].regionMinSizeCells = 9;
  variants[9].regionMergeSizeCells = 21;
  variants[10].maxVertsPerPoly = 5;
  variants[11].detailSampleDistCells = 5.0f;
  variants[12].detailMaxErrorCellHeights = 2.0f;
  variants[13].tileSizeCells = 64;
  variants[14].filterLowHangingObstacles = false;
  variants[15].filterLedgeSpans = false;
  variants[16].filterLowHeightSpans = false;
  variants[17] = nav::recastDemoPreset();
  for (size_t i = 0; i < variants.size(); ++i) {
    INFO("variant " << i);
    CHECK(nav::encodeBakeConfig(variants[i]) != baseBytes);
  }
}

TEST_CASE("compressTile writes the frame ZSTD_compress writes, call after call and on any thread",
          "[format][container]") {
  // compressTile reuses one compression context per thread; every call must still give exactly
  // the one-shot frame of its own level, whatever the context compressed before.
  const std::vector<TileData> tiles = test::goldenTiles();
  const auto oneShot = [](const TileData& tile, int level) {
    const std::vector<uint8_t> raw = encodeTile(tile);
    std::vector<uint8_t> frame(ZSTD_compressBound(raw.size()));
    frame.resize(ZSTD_compress(frame.data(), frame.size(), raw.data(), raw.size(), level));
    return frame;
  };
  // How many (level, tile) calls gave another frame (counted, so the second thread makes no
  // Catch2 assertion of its own).
  const auto mismatches = [&] {
    int count = 0;
    for (const int level : {3, 9, 1, 19, 3}) {
      for (const TileData& tile : tiles) count += compressTile(tile, 7, level).compressed == oneShot(tile, level) ? 0 : 1;
    }
    return count;
  };
  CHECK(mismatches() == 0);
  int onOtherThread = -1;
  std::thread other([&] { onOtherThread = mismatches(); });
  other.join();
  CHECK(onOtherThread == 0);
}
