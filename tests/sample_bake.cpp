/// @file sample_bake.cpp
/// A sample level baked in memory (see sample_bake.h).

#include "sample_bake.h"

#include <catch2/catch.hpp>

#include <vector>

#include "nav/bake/bake.h"
#include "nav/bake/import.h"
#include "test_paths.h"

namespace nav::test {

NavFile bakeSampleNavFile(const std::string& sampleGlb, const BakeConfig& config) {
  Result<bake::ImportedLevel> level = bake::importLevel(samplePath(sampleGlb));
  if (!level.ok()) FAIL("import of " << sampleGlb << " failed: " << level.error().message);
  Result<bake::BakeResult> baked = bake::bakeLevel(level.value().mesh, config, {});
  if (!baked.ok()) FAIL("bake of " << sampleGlb << " failed: " << baked.error().message);
  Result<std::vector<uint8_t>> bytes = encodeNavFile(baked.value().header, baked.value().tiles);
  if (!bytes.ok()) FAIL("encode failed: " << bytes.error().message);
  Result<NavFile> file = parseNavFile(std::move(bytes).value(), sampleGlb);
  if (!file.ok()) FAIL("decode failed: " << file.error().message);
  return std::move(file).value();
}

}  // namespace nav::test
