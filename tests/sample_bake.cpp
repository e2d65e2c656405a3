/// @file sample_bake.cpp
/// A sample level baked in memory (see sample_bake.h).

#include "sample_bake.h"

#include <catch2/catch.hpp>

#include <vector>

#include "nav/bake/bake.h"
#include "nav/bake/import.h"
#include "test_paths.h"

namespace nav::test {

NavFile bakeLevelNavFile(const std::filesystem::path& path, const BakeConfig& config) {
  const std::string name = path.filename().string();
  Result<bake::ImportedLevel> level = bake::importLevel(path);
  if (!level.ok()) FAIL("import of " << name << " failed: " << level.error().message);
  Result<bake::BakeResult> baked = bake::bakeLevel(level.value().mesh, config, {});
  if (!baked.ok()) FAIL("bake of " << name << " failed: " << baked.error().message);
  Result<std::vector<uint8_t>> bytes = encodeNavFile(baked.value().header, baked.value().tiles);
  if (!bytes.ok()) FAIL("encode failed: " << bytes.error().message);
  Result<NavFile> file = parseNavFile(std::move(bytes).value(), name);
  if (!file.ok()) FAIL("decode failed: " << file.error().message);
  return std::move(file).value();
}

NavFile bakeSampleNavFile(const std::string& sampleGlb, const BakeConfig& config) {
  return bakeLevelNavFile(samplePath(sampleGlb), config);
}

}  // namespace nav::test
