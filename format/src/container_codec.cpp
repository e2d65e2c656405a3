/// @file container_codec.cpp
/// The .nav container: header, tile table and zstd-compressed tile blobs, encoded field by
/// field in little-endian order; docs/format.md ("Container") specifies every byte. The parser
/// treats the file as untrusted: sizes are checked before anything is allocated, the header and
/// table checksums are verified before their fields are believed, and blob checksums, frame
/// sizes and content hashes are verified in loadTile() before a tile is decoded.

#include <zstd.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <string>
#include <tuple>

#include "byte_io.h"
#include "nav/format/container.h"
#include "nav/format/hash.h"

namespace nav {

namespace {

using detail::ByteReader;
using detail::ByteWriter;

constexpr uint8_t kNavMagic[4] = {'N', 'A', 'V', 'B'};
constexpr size_t kConfigBytes = 60;
constexpr size_t kAreaEntryBytes = 32;
constexpr size_t kAreaNameMaxBytes = kAreaEntryBytes - 1;
constexpr size_t kMaxAreaEntries = kAreaCount - 2;
// magic + version + headerBytes + config + world bounds + grid + area count + tile count + checksum
constexpr size_t kFixedHeaderBytes = 4 + 4 + 4 + kConfigBytes + 24 + 20 + 4 + 4 + 8;
constexpr size_t kTileRecordBytes = 84;
constexpr size_t kChecksumBytes = 8;

Error fileError(const std::string& name, ErrorKind kind, const std::string& message) {
  return makeError(kind, name + ": " + message);
}
Error badFile(const std::string& name, const std::string& message) {
  return fileError(name, ErrorKind::InvalidInput, message);
}

std::string tileName(const TileRecord& r) {
  return "tile (" + std::to_string(r.x) + "," + std::to_string(r.z) + "," + std::to_string(r.layer) + ")";
}

bool finite(const Aabb& b) {
  return std::isfinite(b.min.x) && std::isfinite(b.min.y) && std::isfinite(b.min.z) && std::isfinite(b.max.x) &&
         std::isfinite(b.max.y) && std::isfinite(b.max.z);
}

void writeConfig(ByteWriter& out, const BakeConfig& c) {
  out.f32(c.cellSizeM);
  out.f32(c.cellHeightM);
  out.f32(c.agentHeightM);
  out.f32(c.agentRadiusM);
  out.f32(c.agentClimbM);
  out.f32(c.maxSlopeDeg);
  out.f32(c.maxEdgeLengthM);
  out.f32(c.maxEdgeErrorCells);
  out.i32(c.regionMinSizeCells);
  out.i32(c.regionMergeSizeCells);
  out.i32(c.maxVertsPerPoly);
  out.f32(c.detailSampleDistCells);
  out.f32(c.detailMaxErrorCellHeights);
  out.i32(c.tileSizeCells);
  out.u8(c.filterLowHangingObstacles ? 1 : 0);
  out.u8(c.filterLedgeSpans ? 1 : 0);
  out.u8(c.filterLowHeightSpans ? 1 : 0);
  out.u8(static_cast<uint8_t>(c.partition));
}

}  // namespace

std::vector<uint8_t> encodeBakeConfig(const BakeConfig& config) {
  ByteWriter out;
  writeConfig(out, config);
  return out.bytes();
}

namespace {

// Reads a flag byte; anything but 0 or 1 marks `ok` false.
bool readFlag(ByteReader& in, bool& ok) {
  uint8_t v = in.u8();
  if (v > 1) ok = false;
  return v == 1;
}

Result<BakeConfig> readConfig(ByteReader& in, const std::string& name) {
  BakeConfig c;
  c.cellSizeM = in.f32();
  c.cellHeightM = in.f32();
  c.agentHeightM = in.f32();
  c.agentRadiusM = in.f32();
  c.agentClimbM = in.f32();
  c.maxSlopeDeg = in.f32();
  c.maxEdgeLengthM = in.f32();
  c.maxEdgeErrorCells = in.f32();
  c.regionMinSizeCells = in.i32();
  c.regionMergeSizeCells = in.i32();
  c.maxVertsPerPoly = in.i32();
  c.detailSampleDistCells = in.f32();
  c.detailMaxErrorCellHeights = in.f32();
  c.tileSizeCells = in.i32();
  bool flagsOk = true;
  c.filterLowHangingObstacles = readFlag(in, flagsOk);
  c.filterLedgeSpans = readFlag(in, flagsOk);
  c.filterLowHeightSpans = readFlag(in, flagsOk);
  c.partition = static_cast<PartitionKind>(in.u8());
  if (!flagsOk) return badFile(name, "bad header: config filter flag is not 0 or 1");
  if (Status s = validate(c); !s.ok()) return badFile(name, "bad header: " + s.error().message);
  return c;
}

void writeGrid(ByteWriter& out, const TileGrid& g) {
  out.f32(g.originX);
  out.f32(g.originZ);
  out.f32(g.tileSizeM);
  out.i32(g.tilesX);
  out.i32(g.tilesZ);
}

TileGrid readGrid(ByteReader& in) {
  TileGrid g;
  g.originX = in.f32();
  g.originZ = in.f32();
  g.tileSizeM = in.f32();
  g.tilesX = in.i32();
  g.tilesZ = in.i32();
  return g;
}

void writeRecord(ByteWriter& out, const TileRecord& r) {
  out.i32(r.x);
  out.i32(r.z);
  out.u32(r.layer);
  out.aabb(r.bounds);
  out.u64(r.contentHash);
  out.u64(r.inputHash);
  out.u32(r.polygonCount);
  out.f32(r.walkableAreaM2);
  out.u64(r.offset);
  out.u32(r.compressedBytes);
  out.u32(r.rawBytes);
  out.u64(r.blobChecksum);
}

TileRecord readRecord(ByteReader& in) {
  TileRecord r;
  r.x = in.i32();
  r.z = in.i32();
  r.layer = in.u32();
  r.bounds = in.aabb();
  r.contentHash = in.u64();
  r.inputHash = in.u64();
  r.polygonCount = in.u32();
  r.walkableAreaM2 = in.f32();
  r.offset = in.u64();
  r.compressedBytes = in.u32();
  r.rawBytes = in.u32();
  r.blobChecksum = in.u64();
  return r;
}

// Problems an area table can have, shared by the encoder and the parser; empty when fine.
std::string areaTableProblem(const std::vector<AreaName>& areas) {
  if (areas.size() > kMaxAreaEntries) return "too many area names (" + std::to_string(areas.size()) + ", limit 62)";
  std::set<uint8_t> seen;
  for (const AreaName& a : areas) {
    if (a.id < 2 || a.id >= kAreaCount) return "area id " + std::to_string(a.id) + " not in 2..63";
    if (!seen.insert(a.id).second) return "area id " + std::to_string(a.id) + " named twice";
    if (a.name.empty() || a.name.size() > kAreaNameMaxBytes || a.name.find('\0') != std::string::npos) {
      return "area " + std::to_string(a.id) + " name must be 1..31 bytes without zero bytes";
    }
  }
  return {};
}

// Problems a tile record can have on its own (not its position in the file); empty when fine.
std::string recordProblem(const TileRecord& r) {
  if (!finite(r.bounds)) return "bounds not finite";
  if (!std::isfinite(r.walkableAreaM2) || r.walkableAreaM2 < 0) return "walkable area not a finite value >= 0";
  if (r.polygonCount > kMaxTilePolys) return "polygon count " + std::to_string(r.polygonCount) + " above limit";
  if (r.rawBytes > kMaxRawTileBytes) return "raw size " + std::to_string(r.rawBytes) + " above limit " + std::to_string(kMaxRawTileBytes);
  if (r.compressedBytes == 0) return "empty compressed blob";
  return {};
}

std::vector<uint8_t> encodeHeader(const NavHeader& header, uint32_t tileCount) {
  ByteWriter out;
  for (uint8_t b : kNavMagic) out.u8(b);
  out.u32(kNavFormatVersion);
  out.u32(static_cast<uint32_t>(kFixedHeaderBytes + kAreaEntryBytes * header.areas.size()));
  writeConfig(out, header.config);
  out.aabb(header.worldBounds);
  writeGrid(out, header.grid);
  out.u32(static_cast<uint32_t>(header.areas.size()));
  for (const AreaName& a : header.areas) {
    out.u8(a.id);
    out.fixedString(a.name, kAreaNameMaxBytes);
  }
  out.u32(tileCount);
  out.u64(hashBytes(out.bytes()));
  return out.take();
}

Status checkEncodable(const NavHeader& header, std::span<const EncodedTile> tiles) {
  const std::string name = "encodeNavFile";
  if (tiles.size() > kMaxTilesPerFile) return fileError(name, ErrorKind::Limit, "too many tiles (" + std::to_string(tiles.size()) + ")");
  if (std::string problem = areaTableProblem(header.areas); !problem.empty()) return badFile(name, problem);
  if (Status s = validate(header.config); !s.ok()) return badFile(name, s.error().message);
  std::set<std::tuple<int32_t, int32_t, uint32_t>> seen;
  for (const EncodedTile& tile : tiles) {
    const TileRecord& r = tile.record;
    if (!seen.insert({r.x, r.z, r.layer}).second) return badFile(name, tileName(r) + " listed twice");
    if (std::string problem = recordProblem(r); !problem.empty()) return badFile(name, tileName(r) + ": " + problem);
    if (r.compressedBytes != tile.compressed.size()) return badFile(name, tileName(r) + ": compressed size differs from its blob");
  }
  return {};
}

// Parsed header fields plus where the table starts and how many records it has.
struct HeaderLayout {
  NavHeader header;
  size_t headerBytes = 0;
  uint32_t tileCount = 0;
};

// The first 12 bytes (magic, version, header size) and the header checksum; on success the
// header's bytes can be believed. Returns the header size.
Result<uint32_t> checkPrologue(std::span<const uint8_t> file, const std::string& name, uint32_t& version) {
  ByteReader in(file);
  uint8_t magic[4] = {in.u8(), in.u8(), in.u8(), in.u8()};
  version = in.u32();
  uint32_t headerBytes = in.u32();
  if (in.failed()) return badFile(name, "too small to be a .nav file (" + std::to_string(file.size()) + " bytes)");
  if (!std::equal(magic, magic + 4, kNavMagic)) return badFile(name, "not a .nav file (wrong magic)");
  if (version == 0 || version > kNavFormatVersion) {
    return badFile(name, "unsupported format version " + std::to_string(version) + " (this build reads 1.." +
                             std::to_string(kNavFormatVersion) + "; rebake or update navbake)");
  }
  if (headerBytes < kFixedHeaderBytes || headerBytes > kFixedHeaderBytes + kAreaEntryBytes * kMaxAreaEntries) {
    return badFile(name, "bad header size " + std::to_string(headerBytes));
  }
  if (headerBytes > file.size()) {
    return badFile(name, "truncated header (needs " + std::to_string(headerBytes) + " bytes, file has " +
                             std::to_string(file.size()) + ")");
  }
  const size_t checkedBytes = headerBytes - kChecksumBytes;
  ByteReader checksumReader(file.subspan(checkedBytes, kChecksumBytes));
  if (checksumReader.u64() != hashBytes(file.first(checkedBytes))) return badFile(name, "header checksum mismatch (corrupt file)");
  return headerBytes;
}

// Problems of the parsed world bounds and grid; empty when fine.
std::string placementProblem(const NavHeader& header) {
  const TileGrid& g = header.grid;
  if (!finite(header.worldBounds)) return "world bounds not finite";
  if (!std::isfinite(g.originX) || !std::isfinite(g.originZ) || !std::isfinite(g.tileSizeM) || g.tileSizeM < 0 ||
      g.tilesX < 0 || g.tilesZ < 0) {
    return "tile grid origin, size or counts invalid";
  }
  return {};
}

Result<HeaderLayout> parseHeader(std::span<const uint8_t> file, const std::string& name) {
  HeaderLayout layout;
  Result<uint32_t> headerBytes = checkPrologue(file, name, layout.header.formatVersion);
  if (!headerBytes.ok()) return headerBytes.error();
  layout.headerBytes = headerBytes.value();
  ByteReader in(file.first(layout.headerBytes));
  for (int i = 0; i < 12; ++i) in.u8();  // the prologue, already checked
  Result<BakeConfig> config = readConfig(in, name);
  if (!config.ok()) return config.error();
  layout.header.config = config.value();
  layout.header.worldBounds = in.aabb();
  layout.header.grid = readGrid(in);
  uint32_t areaCount = in.u32();
  if (layout.headerBytes != kFixedHeaderBytes + kAreaEntryBytes * uint64_t{areaCount}) {
    return badFile(name, "header size " + std::to_string(layout.headerBytes) + " does not match " +
                             std::to_string(areaCount) + " area names");
  }
  for (uint32_t i = 0; i < areaCount; ++i) {
    AreaName area;
    area.id = in.u8();
    area.name = in.fixedString(kAreaNameMaxBytes);
    layout.header.areas.push_back(std::move(area));
  }
  layout.tileCount = in.u32();
  if (in.failed()) return badFile(name, "truncated header");
  if (std::string problem = placementProblem(layout.header); !problem.empty()) return badFile(name, "bad header: " + problem);
  if (std::string problem = areaTableProblem(layout.header.areas); !problem.empty()) return badFile(name, "bad header: " + problem);
  if (layout.tileCount > kMaxTilesPerFile) {
    return badFile(name, "claims " + std::to_string(layout.tileCount) + " tiles (limit " + std::to_string(kMaxTilesPerFile) + ")");
  }
  return layout;
}

Result<std::vector<TileRecord>> parseTable(std::span<const uint8_t> file, const HeaderLayout& layout, const std::string& name) {
  const uint64_t tableBytes = uint64_t{layout.tileCount} * kTileRecordBytes;
  const uint64_t neededBytes = tableBytes + kChecksumBytes;
  if (neededBytes > file.size() - layout.headerBytes) {
    return badFile(name, "truncated tile table (needs " + std::to_string(neededBytes) + " bytes at offset " +
                             std::to_string(layout.headerBytes) + ", file has " + std::to_string(file.size()) + ")");
  }
  std::span<const uint8_t> table = file.subspan(layout.headerBytes, tableBytes);
  ByteReader checksumReader(file.subspan(layout.headerBytes + tableBytes, kChecksumBytes));
  if (checksumReader.u64() != hashBytes(table)) return badFile(name, "tile table checksum mismatch (corrupt file)");

  ByteReader in(table);
  std::vector<TileRecord> records;
  records.reserve(layout.tileCount);  // bounded: the table bytes are in the file
  std::set<std::tuple<int32_t, int32_t, uint32_t>> seen;
  uint64_t nextOffset = layout.headerBytes + neededBytes;
  for (uint32_t i = 0; i < layout.tileCount; ++i) {
    TileRecord r = readRecord(in);
    if (std::string problem = recordProblem(r); !problem.empty()) return badFile(name, tileName(r) + ": " + problem);
    if (!seen.insert({r.x, r.z, r.layer}).second) return badFile(name, tileName(r) + " listed twice");
    if (r.offset != nextOffset) {
      return badFile(name, tileName(r) + ": blob offset " + std::to_string(r.offset) + " overlaps or leaves a gap (expected " +
                               std::to_string(nextOffset) + ")");
    }
    if (r.compressedBytes > file.size() - r.offset) {
      return badFile(name, tileName(r) + ": truncated blob (needs " + std::to_string(r.compressedBytes) + " bytes at offset " +
                               std::to_string(r.offset) + ", file has " + std::to_string(file.size()) + ")");
    }
    nextOffset = r.offset + r.compressedBytes;
    records.push_back(r);
  }
  if (nextOffset != file.size()) {
    return badFile(name, std::to_string(file.size() - nextOffset) + " unexpected bytes after the last tile blob");
  }
  return records;
}

}  // namespace

EncodedTile compressTile(const TileData& tile, uint64_t inputHash, int zstdLevel) {
  std::vector<uint8_t> raw = encodeTile(tile);
  EncodedTile encoded;
  encoded.compressed.resize(ZSTD_compressBound(raw.size()));
  // One compression context per thread, reused tile after tile: ZSTD_compress would set up a
  // fresh one (allocation and table clearing) for every small tile. ZSTD_compressCCtx resets it
  // to `zstdLevel` each time, so the frames are the bytes ZSTD_compress writes.
  thread_local const std::unique_ptr<ZSTD_CCtx, size_t (*)(ZSTD_CCtx*)> context(ZSTD_createCCtx(), ZSTD_freeCCtx);
  const auto compress = [&](int level) {
    if (context == nullptr) return ZSTD_compress(encoded.compressed.data(), encoded.compressed.size(), raw.data(), raw.size(), level);
    return ZSTD_compressCCtx(context.get(), encoded.compressed.data(), encoded.compressed.size(), raw.data(), raw.size(), level);
  };
  size_t compressedBytes = compress(zstdLevel);
  // Compression only fails on a too-small destination or a bad level; the bound rules out the first.
  if (ZSTD_isError(compressedBytes)) compressedBytes = compress(ZSTD_CLEVEL_DEFAULT);
  encoded.compressed.resize(compressedBytes);
  TileRecord& r = encoded.record;
  r.x = tile.x;
  r.z = tile.z;
  r.layer = tile.layer;
  r.bounds = tile.bounds;
  r.contentHash = hashBytes(raw);
  r.inputHash = inputHash;
  r.polygonCount = static_cast<uint32_t>(tile.polys.size());
  r.walkableAreaM2 = static_cast<float>(walkableAreaXZ(tile));
  r.compressedBytes = static_cast<uint32_t>(encoded.compressed.size());
  r.rawBytes = static_cast<uint32_t>(raw.size());
  r.blobChecksum = hashBytes(encoded.compressed);
  return encoded;
}

Result<std::vector<uint8_t>> encodeNavFile(const NavHeader& header, std::span<const EncodedTile> tiles) {
  if (Status s = checkEncodable(header, tiles); !s.ok()) return s.error();
  ByteWriter out;
  out.bytes(encodeHeader(header, static_cast<uint32_t>(tiles.size())));
  uint64_t offset = out.size() + tiles.size() * kTileRecordBytes + kChecksumBytes;
  ByteWriter table;
  for (const EncodedTile& tile : tiles) {
    TileRecord r = tile.record;
    r.offset = offset;
    offset += r.compressedBytes;
    writeRecord(table, r);
  }
  out.bytes(table.bytes());
  out.u64(hashBytes(table.bytes()));
  for (const EncodedTile& tile : tiles) out.bytes(tile.compressed);
  return out.take();
}

Result<NavFile> parseNavFile(std::vector<uint8_t> bytes, const std::string& name) {
  Result<HeaderLayout> layout = parseHeader(bytes, name);
  if (!layout.ok()) return layout.error();
  Result<std::vector<TileRecord>> records = parseTable(bytes, layout.value(), name);
  if (!records.ok()) return records.error();
  NavFile file;
  file.header = std::move(layout.value().header);
  file.tiles = std::move(records.value());
  file.bytes = std::move(bytes);
  file.name = name;
  return file;
}

std::span<const uint8_t> NavFile::compressedBlob(size_t index) const {
  if (index >= tiles.size()) return {};
  const TileRecord& r = tiles[index];
  if (r.offset > bytes.size() || r.compressedBytes > bytes.size() - r.offset) return {};  // a hand-built NavFile
  return std::span<const uint8_t>(bytes).subspan(r.offset, r.compressedBytes);
}

Result<TileData> NavFile::loadTile(size_t index) const {
  if (index >= tiles.size()) {
    return fileError(name, ErrorKind::Internal, "tile index " + std::to_string(index) + " out of range");
  }
  const TileRecord& r = tiles[index];
  const std::string where = tileName(r) + ": ";
  std::span<const uint8_t> blob = compressedBlob(index);
  if (hashBytes(blob) != r.blobChecksum) return badFile(name, where + "blob checksum mismatch (corrupt file)");
  unsigned long long frameBytes = ZSTD_getFrameContentSize(blob.data(), blob.size());
  if (frameBytes == ZSTD_CONTENTSIZE_ERROR || frameBytes == ZSTD_CONTENTSIZE_UNKNOWN) return badFile(name, where + "blob is not a sized zstd frame");
  if (frameBytes != r.rawBytes) {
    return badFile(name, where + "blob holds " + std::to_string(frameBytes) + " bytes, table says " + std::to_string(r.rawBytes));
  }
  std::vector<uint8_t> raw(r.rawBytes);
  size_t rawBytes = ZSTD_decompress(raw.data(), raw.size(), blob.data(), blob.size());
  if (ZSTD_isError(rawBytes) || rawBytes != r.rawBytes) return badFile(name, where + "blob does not decompress");
  if (hashBytes(raw) != r.contentHash) return badFile(name, where + "content hash mismatch");
  Result<TileData> tile = decodeTile(raw);
  if (!tile.ok()) return badFile(name, where + tile.error().message);
  const TileData& t = tile.value();
  if (t.x != r.x || t.z != r.z || t.layer != r.layer) return badFile(name, where + "blob is for another tile");
  if (t.polys.size() != r.polygonCount || !(t.bounds == r.bounds)) return badFile(name, where + "blob disagrees with its table entry");
  return tile;
}

int64_t NavFile::findTile(int32_t x, int32_t z, uint32_t layer) const {
  for (size_t i = 0; i < tiles.size(); ++i) {
    if (tiles[i].x == x && tiles[i].z == z && tiles[i].layer == layer) return static_cast<int64_t>(i);
  }
  return -1;
}

}  // namespace nav
