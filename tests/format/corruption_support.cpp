/// @file corruption_support.cpp
/// Helpers of the corruption tests.

#include "corruption_support.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

#include "decode_all.h"
#include "nav/format/container.h"
#include "seed_files.h"
#include "test_paths.h"

namespace nav::test {
namespace {

/// `path` in single quotes for /bin/sh (test paths hold no quote characters).
std::string quoted(const std::filesystem::path& path) { return std::string("'").append(path.string()).append("'"); }

}  // namespace

std::vector<uint8_t> handMadeNavBytes() {
  Result<std::vector<uint8_t>> bytes = seed::makeSeedNavFile(seed::SeedShape{});
  if (!bytes.ok()) FAIL("the hand-made .nav does not encode: " << bytes.error().message);
  return std::move(bytes.value());
}

std::vector<uint8_t> handMadeTileBlob() { return encodeTile(seed::makeSeedTile(seed::SeedShape{}, 0, 0)); }

std::optional<std::vector<uint8_t>> bakedSampleNav(const std::string& level, std::string& why) {
  auto skip = [&why](const std::string& reason) {
    why = reason;
    return std::nullopt;
  };
  const std::filesystem::path navbake = binaryDir() / "cli" / "navbake";
  const std::filesystem::path input = samplePath(level);
  if (!std::filesystem::exists(navbake)) return skip("navbake not built");
  if (!std::filesystem::exists(input)) return skip(input.string() + " absent");
  const std::filesystem::path dir = processScratchDir("corruption-baked-" + level);
  const std::filesystem::path output = dir / "level.nav";
  const std::string command = quoted(navbake) + " " + quoted(input) + " -o " + quoted(output) +
                              " --preset recast-demo --quiet > " + quoted(dir / "log.txt") + " 2>&1";
  if (std::system(command.c_str()) != 0 || !std::filesystem::exists(output)) {
    return skip("navbake could not bake " + level + " (pipeline not built yet?)");
  }
  Result<std::vector<uint8_t>> bytes = readFileBytes(output);
  std::filesystem::remove_all(dir);
  if (!bytes.ok()) return skip(bytes.error().message);
  return std::move(bytes.value());
}

void requireNavRejected(std::vector<uint8_t> bytes, const std::string& name, const std::string& what) {
  const seed::DecodeOutcome outcome = seed::decodeNavEverything(std::move(bytes), name);
  INFO(what);
  REQUIRE(outcome.bug.empty());
  REQUIRE_FALSE(outcome.accepted);
  REQUIRE(outcome.message.find(name) != std::string::npos);
  REQUIRE(outcome.message.find('\n') == std::string::npos);
}

bool checkTileRejectedOrConsistent(const std::vector<uint8_t>& bytes, const std::string& what) {
  const seed::DecodeOutcome outcome = seed::decodeTileChecked(bytes);
  INFO(what << ": " << outcome.bug);
  REQUIRE(outcome.bug.empty());
  if (outcome.accepted) return false;
  REQUIRE_FALSE(outcome.message.empty());
  REQUIRE(outcome.message.find('\n') == std::string::npos);
  return true;
}

uint32_t readU32(const std::vector<uint8_t>& bytes, size_t offset) {
  uint32_t value = 0;
  for (int i = 3; i >= 0; --i) value = (value << 8) | bytes.at(offset + static_cast<size_t>(i));
  return value;
}

void writeU32(std::vector<uint8_t>& bytes, size_t offset, uint32_t value) {
  for (size_t i = 0; i < 4; ++i) bytes.at(offset + i) = static_cast<uint8_t>(value >> (8 * i));
}


}  // namespace nav::test
