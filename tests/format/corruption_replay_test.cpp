/// @file corruption_replay_test.cpp
/// The fuzzers' seed corpus is valid (every seed decodes, or the fuzzers would start from
/// garbage), and every input a fuzzer once crashed on (tests/fuzz/regressions/, named nav-* for
/// the container decoder, tile-* for the tile decoder) now decodes without a crash or a bug.

#include <catch2/catch.hpp>

#include <filesystem>

#include "decode_all.h"
#include "nav/format/container.h"
#include "seed_files.h"
#include "test_paths.h"

TEST_CASE("every file of the fuzzers' seed corpus decodes", "[format][corruption][fuzz]") {
  const std::vector<nav::seed::SeedFile> corpus = nav::seed::seedCorpus();
  REQUIRE(corpus.size() >= 8);
  for (const nav::seed::SeedFile& seed : corpus) {
    INFO(seed.name);
    REQUIRE_FALSE(seed.bytes.empty());
    const nav::seed::DecodeOutcome outcome = seed.kind == nav::seed::SeedKind::NavFile
                                                 ? nav::seed::decodeNavEverything(seed.bytes, seed.name)
                                                 : nav::seed::decodeTileChecked(seed.bytes);
    INFO(outcome.message << outcome.bug);
    CHECK(outcome.accepted);
  }
}

TEST_CASE("fuzzer regression inputs decode without a crash", "[format][corruption][fuzz]") {
  const std::filesystem::path dir = nav::test::sourceDir() / "tests" / "fuzz" / "regressions";
  int replayed = 0;
  for (const std::filesystem::directory_entry& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    const bool isNav = name.rfind("nav-", 0) == 0;
    if (!isNav && name.rfind("tile-", 0) != 0) continue;  // README and friends
    nav::Result<std::vector<uint8_t>> bytes = nav::readFileBytes(entry.path());
    REQUIRE(bytes.ok());
    const nav::seed::DecodeOutcome outcome =
        isNav ? nav::seed::decodeNavEverything(bytes.value(), name) : nav::seed::decodeTileChecked(bytes.value());
    INFO(name << ": " << outcome.message << outcome.bug);
    CHECK(outcome.bug.empty());
    CHECK((outcome.accepted || !outcome.message.empty()));
    ++replayed;
  }
  if (replayed == 0) WARN("no fuzzer regressions recorded yet in " << dir.string());
}
