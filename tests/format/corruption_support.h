#pragma once
/// @file corruption_support.h
/// Helpers of the corruption tests: the files they damage (hand-made through the format API, or
/// a sample level baked by navbake when it is built) and the check that damage is rejected.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace nav::test {

/// The bytes of the default hand-made .nav (2 x 2 tiles of 4 x 4 quads, detail, BV trees).
std::vector<uint8_t> handMadeNavBytes();
/// The raw (uncompressed) blob of tile (0, 0) of the default hand-made .nav.
std::vector<uint8_t> handMadeTileBlob();

/// samples/levels/<level> baked by navbake (recast-demo preset) into a scratch folder, or
/// nullopt when navbake is not built yet, the sample is absent, or the bake failed; `why` then
/// says which (the caller WARNs it).
std::optional<std::vector<uint8_t>> bakedSampleNav(const std::string& level, std::string& why);

/// Requires that the full decode (parse + every tile) rejects `bytes` with a one-line message
/// that names `name`, and that the decoder did not contradict itself. `what` describes the damage.
void requireNavRejected(std::vector<uint8_t> bytes, const std::string& name, const std::string& what);
/// Requires that decodeTile either rejects `bytes` with a one-line message or returns a tile that
/// is valid and round-trips. Returns true when it was rejected.
bool checkTileRejectedOrConsistent(const std::vector<uint8_t>& bytes, const std::string& what);

/// Reads a little-endian u32 at `offset`.
uint32_t readU32(const std::vector<uint8_t>& bytes, size_t offset);
/// Writes a little-endian u32 at `offset`.
void writeU32(std::vector<uint8_t>& bytes, size_t offset, uint32_t value);

}  // namespace nav::test
