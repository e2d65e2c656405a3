/// @file decode_all.cpp
/// The full decode path over untrusted bytes: container, then every tile.

#include "decode_all.h"

#include <cstdio>
#include <cstdlib>
#include <utility>

#include "nav/format/container.h"
#include "nav/format/tile.h"

namespace nav::seed {

DecodeOutcome decodeNavEverything(std::vector<uint8_t> bytes, const std::string& name) {
  DecodeOutcome outcome;
  Result<NavFile> file = parseNavFile(std::move(bytes), name);
  if (!file.ok()) {
    outcome.message = file.error().message;
    return outcome;
  }
  for (size_t i = 0; i < file.value().tiles.size(); ++i) {
    Result<TileData> tile = file.value().loadTile(i);
    if (!tile.ok()) {
      outcome.message = tile.error().message;
      return outcome;
    }
    ++outcome.tilesLoaded;
  }
  outcome.accepted = true;
  return outcome;
}

DecodeOutcome decodeTileChecked(std::span<const uint8_t> bytes) {
  DecodeOutcome outcome;
  Result<TileData> tile = decodeTile(bytes);
  if (!tile.ok()) {
    outcome.message = tile.error().message;
    return outcome;
  }
  const Status valid = validateTile(tile.value());
  if (!valid.ok()) {
    outcome.bug = "decodeTile accepted a tile validateTile rejects: " + valid.error().message;
    return outcome;
  }
  const std::vector<uint8_t> again = encodeTile(tile.value());
  Result<TileData> reread = decodeTile(again);
  if (!reread.ok() || !(reread.value() == tile.value())) {
    outcome.bug = "a decoded tile does not survive encodeTile + decodeTile unchanged";
    return outcome;
  }
  outcome.accepted = true;
  outcome.tilesLoaded = 1;
  return outcome;
}

void abortOnDecoderBug(const DecodeOutcome& outcome) {
  if (!outcome.bug.empty()) {
    std::fprintf(stderr, "decoder bug: %s\n", outcome.bug.c_str());
    std::abort();
  }
  if (!outcome.accepted && outcome.message.empty()) {
    std::fprintf(stderr, "decoder bug: rejected without a message\n");
    std::abort();
  }
}

}  // namespace nav::seed
