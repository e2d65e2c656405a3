/// @file reseal.cpp
/// Checksum resealing for forged and fuzzed .nav files.

#include "reseal.h"

#include "nav/format/hash.h"

namespace nav::seed {
namespace {

uint64_t readLittleEndian(std::span<const uint8_t> file, size_t offset, size_t bytes) {
  uint64_t value = 0;
  for (size_t i = bytes; i-- > 0;) value = (value << 8) | file[offset + i];
  return value;
}

void writeU64(std::span<uint8_t> file, size_t offset, uint64_t value) {
  for (size_t i = 0; i < 8; ++i) file[offset + i] = static_cast<uint8_t>(value >> (8 * i));
}

/// Reseals the blob checksums of the records in [tableOffset, tableOffset + tileCount records).
void resealBlobChecksums(std::span<uint8_t> file, size_t tableOffset, uint64_t tileCount) {
  for (uint64_t i = 0; i < tileCount; ++i) {
    const size_t record = tableOffset + static_cast<size_t>(i) * kTileRecordBytes;
    const uint64_t blobOffset = readLittleEndian(file, record + kRecordOffsetField, 8);
    const uint64_t blobBytes = readLittleEndian(file, record + kRecordCompressedField, 4);
    if (blobOffset > file.size() || blobBytes > file.size() - blobOffset) continue;
    writeU64(file, record + kRecordBlobChecksumField, hashBytes(file.subspan(blobOffset, blobBytes)));
  }
}

}  // namespace

void resealNavChecksums(std::span<uint8_t> file) {
  if (file.size() < kHeaderSizeOffset + 4) return;
  const uint64_t headerBytes = readLittleEndian(file, kHeaderSizeOffset, 4);
  if (headerBytes < kHeaderSizeOffset + 4 + kHeaderTileCountFromEnd || headerBytes > file.size()) return;
  const uint64_t tileCount = readLittleEndian(file, headerBytes - kHeaderTileCountFromEnd, 4);
  const uint64_t tableBytes = tileCount * kTileRecordBytes;
  if (tableBytes + 8 <= file.size() - headerBytes) {
    resealBlobChecksums(file, headerBytes, tileCount);
    writeU64(file, headerBytes + tableBytes, hashBytes(file.subspan(headerBytes, tableBytes)));
  }
  const size_t sealedBytes = headerBytes - kHeaderChecksumFromEnd;
  writeU64(file, sealedBytes, hashBytes(file.first(sealedBytes)));
}

}  // namespace nav::seed
