#pragma once
/// @file reseal.h
/// Recomputes the checksums of a damaged .nav so that a deliberately changed field reaches the
/// validation behind the checksums (docs/format.md, "Container"). The fuzz_nav_file mutator uses
/// it to get past the header and table checksums; the limit tests use it to forge huge counts.
///
/// Threading: pure functions on the caller's bytes, safe from any thread.

#include <cstddef>
#include <cstdint>
#include <span>

namespace nav::seed {

/// Container layout the resealer relies on (docs/format.md, "Container").
inline constexpr size_t kHeaderSizeOffset = 8;        ///< u32: header size in bytes, table follows
inline constexpr size_t kHeaderTileCountFromEnd = 12;  ///< u32 tile count sits 12 bytes before the header's end
inline constexpr size_t kHeaderChecksumFromEnd = 8;    ///< u64 header checksum ends the header
inline constexpr size_t kTileRecordBytes = 84;         ///< one tile table record
inline constexpr size_t kRecordOffsetField = 60;       ///< u64 blob offset within a record
inline constexpr size_t kRecordCompressedField = 68;   ///< u32 compressed size within a record
inline constexpr size_t kRecordRawBytesField = 72;     ///< u32 raw size within a record
inline constexpr size_t kRecordBlobChecksumField = 76; ///< u64 blob checksum within a record

/// Rewrites, in place and wherever the fields locating them are in range, every record's blob
/// checksum, then the table checksum, then the header checksum. Out-of-range layouts are left
/// as they are (the decoder must reject them on its own).
void resealNavChecksums(std::span<uint8_t> file);

}  // namespace nav::seed
