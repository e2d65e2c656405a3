/// @file fuzz_nav_file.cpp
/// libFuzzer target for the .nav container decoder: parseNavFile, then loadTile of every tile
/// (checksum, zstd, tile decode, validation). Any crash, sanitizer report, silent rejection
/// (an error without a message) or self-contradiction of the decoder aborts the run.
///
/// Run: build-fuzz/tests/fuzz/fuzz_nav_file CORPUS_DIR (see docs/robustness.md).

#include <cstdint>
#include <vector>

#include "decode_all.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<uint8_t> bytes(data, data + size);
  nav::seed::abortOnDecoderBug(nav::seed::decodeNavEverything(std::move(bytes), "fuzz.nav"));
  return 0;
}
