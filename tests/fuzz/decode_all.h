#pragma once
/// @file decode_all.h
/// Decodes untrusted bytes the way a game would: parse the .nav container, then load (checksum,
/// decompress, decode, validate) every tile it lists. Shared by the fuzz targets and the
/// corruption tests so that both exercise exactly the same path.
///
/// Threading: pure functions, safe from any thread.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace nav::seed {

/// What happened to one input.
struct DecodeOutcome {
  bool accepted = false;    ///< the container parsed and every tile loaded
  std::string message;      ///< the first error's message when !accepted
  size_t tilesLoaded = 0;   ///< tiles that loaded before the first error
  std::string bug;          ///< non-empty when the decoder contradicted itself (a bug, not bad input)
};

/// parseNavFile(bytes, name) and then loadTile() of every listed tile, stopping at the first error.
DecodeOutcome decodeNavEverything(std::vector<uint8_t> bytes, const std::string& name);
/// decodeTile(bytes); when it succeeds, also checks that validateTile() agrees and that
/// re-encoding and decoding again gives the same tile (a decoded tile is always self-consistent).
DecodeOutcome decodeTileChecked(std::span<const uint8_t> bytes);
/// For the fuzzers: prints the problem and aborts when `outcome` shows a decoder bug or a
/// rejection without a message; returns otherwise.
void abortOnDecoderBug(const DecodeOutcome& outcome);

}  // namespace nav::seed
