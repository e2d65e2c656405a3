#pragma once
/// @file container.h
/// The .nav container: a header (magic, version, bake config, world bounds, tile grid, area
/// names), a tile table, and zstd-compressed tile blobs. docs/format.md specifies every byte.
///
/// Threading: NavFile is immutable once read; any number of threads may call loadTile() on one
/// NavFile concurrently. The encode/write functions are pure or touch only their own paths.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "nav/format/bake_config.h"
#include "nav/format/geometry.h"
#include "nav/format/result.h"
#include "nav/format/tile.h"

namespace nav {

/// The container version this build writes; it reads every version up to this one.
inline constexpr uint32_t kNavFormatVersion = 1;
/// Most tiles one .nav may list (checked before the table is allocated).
inline constexpr uint32_t kMaxTilesPerFile = 1u << 20;
/// Largest raw tile blob the decoder accepts, bytes.
inline constexpr uint32_t kMaxRawTileBytes = 256u << 20;

/// A named area id (2 .. kAreaCount-1), from a tag such as a node named "water".
struct AreaName {
  uint8_t id = 0;      ///< area id as stored on polygons
  std::string name;    ///< the tag, at most 31 bytes of UTF-8
  friend bool operator==(const AreaName&, const AreaName&) = default;
};

/// The grid every tile sits on: tile (x, z) covers [origin + x*size, origin + (x+1)*size).
struct TileGrid {
  float originX = 0;      ///< world x of tile column 0's min edge, metres
  float originZ = 0;      ///< world z of tile row 0's min edge, metres
  float tileSizeM = 0;    ///< tile width and depth, metres (= tileSizeCells * cellSizeM)
  int32_t tilesX = 0;     ///< columns
  int32_t tilesZ = 0;     ///< rows
  friend bool operator==(const TileGrid&, const TileGrid&) = default;
};

/// Everything in the header besides the tile table.
struct NavHeader {
  uint32_t formatVersion = kNavFormatVersion;  ///< version the file was written with
  BakeConfig config;                           ///< effective bake config
  Aabb worldBounds;                            ///< box of the input geometry, metres
  TileGrid grid;                               ///< tile grid
  std::vector<AreaName> areas;                 ///< names of area ids >= 2
  friend bool operator==(const NavHeader&, const NavHeader&) = default;
};

/// One tile table entry: where a tile's blob is and what it holds (cached so tools need not
/// decompress).
struct TileRecord {
  int32_t x = 0;               ///< tile grid column
  int32_t z = 0;               ///< tile grid row
  uint32_t layer = 0;          ///< layer at (x, z)
  Aabb bounds;                 ///< cached tile bounds, metres
  uint64_t contentHash = 0;    ///< hashBytes of the raw (uncompressed) tile blob
  uint64_t inputHash = 0;      ///< hash of the triangles reaching the tile and the config
  uint32_t polygonCount = 0;   ///< cached polygon count
  float walkableAreaM2 = 0;    ///< cached walkableAreaXZ
  uint64_t offset = 0;         ///< byte offset of the compressed blob in the file
  uint32_t compressedBytes = 0;  ///< size of the compressed blob
  uint32_t rawBytes = 0;         ///< size after decompression
  uint64_t blobChecksum = 0;     ///< hashBytes of the compressed blob bytes
  friend bool operator==(const TileRecord&, const TileRecord&) = default;
};

/// A tile ready to be written: its record (offset filled in on encode) and compressed bytes.
struct EncodedTile {
  TileRecord record;                ///< table entry
  std::vector<uint8_t> compressed;  ///< zstd frame of encodeTile(tile)
};

/// Encodes and compresses one tile. Deterministic for a given zstd level.
EncodedTile compressTile(const TileData& tile, uint64_t inputHash, int zstdLevel = 9);

/// Lays out header, table and blobs into the bytes of a .nav file. Tiles are written in the
/// order given; callers sort them (by z, x, layer) for byte-identical output.
Result<std::vector<uint8_t>> encodeNavFile(const NavHeader& header, std::span<const EncodedTile> tiles);

/// A parsed .nav file: owns the bytes; header and table are validated, blobs are checked and
/// decompressed on demand by loadTile().
struct NavFile {
  NavHeader header;                 ///< parsed header
  std::vector<TileRecord> tiles;    ///< parsed tile table
  std::vector<uint8_t> bytes;       ///< the whole file
  std::string name = "<memory>";    ///< the file's name (usually its path), used in error messages

  /// The compressed blob of tile `index` (bounds already validated by parse).
  std::span<const uint8_t> compressedBlob(size_t index) const;
  /// Checks the blob checksum, decompresses, decodes and validates tile `index`.
  Result<TileData> loadTile(size_t index) const;
  /// Index of the tile at (x, z, layer), or -1.
  int64_t findTile(int32_t x, int32_t z, uint32_t layer) const;
};

/// Parses and validates a .nav held in memory (takes ownership of `bytes`). `name` is used in
/// error messages (usually the path).
Result<NavFile> parseNavFile(std::vector<uint8_t> bytes, const std::string& name = "<memory>");
/// Reads and parses a .nav file from disk.
Result<NavFile> readNavFile(const std::filesystem::path& path);

/// Reads a whole file into memory; the error names the path.
Result<std::vector<uint8_t>> readFileBytes(const std::filesystem::path& path);
/// Writes `bytes` to `path` crash-safely: a temporary file in the same folder, fsync, rename,
/// fsync of the folder. On failure the previous file at `path` is untouched.
Status writeFileAtomic(const std::filesystem::path& path, std::span<const uint8_t> bytes);
/// Removes leftover temporaries of writeFileAtomic for `path` (from a killed writer).
void removeStaleTemporaries(const std::filesystem::path& path);

}  // namespace nav
