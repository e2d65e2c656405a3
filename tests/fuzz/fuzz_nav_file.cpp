/// @file fuzz_nav_file.cpp
/// libFuzzer target for the .nav container decoder: parseNavFile, then loadTile of every tile
/// (checksum, zstd, tile decode, validation). Any crash, sanitizer report, silent rejection
/// (an error without a message) or self-contradiction of the decoder aborts the run.
///
/// A custom mutator reseals the checksums of three mutants out of four (reseal.h), so that
/// mutations of counts, offsets and sizes reach the validation behind the checksums instead of
/// all dying at the header checksum; the fourth keeps the checksum checks themselves fuzzed.
///
/// Run: build-fuzz/tests/fuzz/fuzz_nav_file CORPUS_DIR (see docs/robustness.md).

#include <cstdint>
#include <vector>

#include "decode_all.h"
#include "reseal.h"

extern "C" size_t LLVMFuzzerMutate(uint8_t* data, size_t size, size_t maxSize);

extern "C" size_t LLVMFuzzerCustomMutator(uint8_t* data, size_t size, size_t maxSize, unsigned int seed) {
  const size_t mutatedSize = LLVMFuzzerMutate(data, size, maxSize);
  if (seed % 4 != 0) nav::seed::resealNavChecksums(std::span<uint8_t>(data, mutatedSize));
  return mutatedSize;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<uint8_t> bytes(data, data + size);
  nav::seed::abortOnDecoderBug(nav::seed::decodeNavEverything(std::move(bytes), "fuzz.nav"));
  return 0;
}
