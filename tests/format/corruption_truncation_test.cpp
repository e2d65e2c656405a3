/// @file corruption_truncation_test.cpp
/// Every truncated prefix of a real .nav (hand-made through the format API, and sample levels
/// baked by navbake when it is built) and of a raw tile blob is rejected with a one-line error.

#include <catch2/catch.hpp>

#include <algorithm>

#include "corruption_support.h"
#include "decode_all.h"

namespace {

using nav::test::requireNavRejected;

std::vector<uint8_t> prefix(const std::vector<uint8_t>& bytes, size_t length) {
  return std::vector<uint8_t>(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(length));
}

}  // namespace

TEST_CASE("every truncated prefix of a hand-made .nav is rejected", "[format][corruption][truncation]") {
  const std::vector<uint8_t> good = nav::test::handMadeNavBytes();
  REQUIRE(nav::seed::decodeNavEverything(good, "good.nav").accepted);
  for (size_t length = 0; length < good.size(); ++length) {
    requireNavRejected(prefix(good, length), "prefix.nav", "prefix of " + std::to_string(length) + " bytes");
  }
}

TEST_CASE("a .nav with bytes appended is rejected", "[format][corruption][truncation]") {
  std::vector<uint8_t> longer = nav::test::handMadeNavBytes();
  longer.push_back(0);
  requireNavRejected(longer, "longer.nav", "one zero byte appended");
}

TEST_CASE("every truncated prefix of a raw tile blob is rejected", "[format][corruption][truncation]") {
  const std::vector<uint8_t> good = nav::test::handMadeTileBlob();
  REQUIRE(nav::seed::decodeTileChecked(good).accepted);
  for (size_t length = 0; length < good.size(); ++length) {
    REQUIRE(nav::test::checkTileRejectedOrConsistent(prefix(good, length), "tile prefix of " + std::to_string(length)));
  }
}

TEST_CASE("truncated prefixes of baked sample levels are rejected", "[format][corruption][truncation][samples]") {
  for (const char* level : {"courtyard.glb", "maze.glb"}) {
    std::string why;
    const std::optional<std::vector<uint8_t>> good = nav::test::bakedSampleNav(level, why);
    if (!good) {
      WARN("skipped " << level << ": " << why);
      continue;
    }
    REQUIRE(nav::seed::decodeNavEverything(*good, "baked.nav").accepted);
    // Every prefix inside the header and table, then about 400 spread over the blobs (each
    // decode hashes the whole prefix, so all of a large file would be quadratic).
    const size_t denseBytes = std::min<size_t>(good->size(), 4096);
    const size_t stride = std::max<size_t>(1, (good->size() - denseBytes) / 400);
    for (size_t length = 0; length < good->size(); length += (length < denseBytes ? 1 : stride)) {
      requireNavRejected(prefix(*good, length), "baked.nav", std::string(level) + " prefix of " + std::to_string(length));
    }
    requireNavRejected(prefix(*good, good->size() - 1), "baked.nav", std::string(level) + " without its last byte");
  }
}
