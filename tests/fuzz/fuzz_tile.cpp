/// @file fuzz_tile.cpp
/// libFuzzer target for the raw tile blob decoder: decodeTile on arbitrary bytes. A tile the
/// decoder accepts must also pass validateTile and survive encodeTile + decodeTile unchanged;
/// anything else (or a crash, or a sanitizer report) aborts the run.
///
/// Run: build-fuzz/tests/fuzz/fuzz_tile CORPUS_DIR (see docs/robustness.md).

#include <cstdint>
#include <span>

#include "decode_all.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  nav::seed::abortOnDecoderBug(nav::seed::decodeTileChecked(std::span<const uint8_t>(data, size)));
  return 0;
}
