/// @file baked_sample.cpp
/// bakeSampleMesh: import, bake, encode, decode and load, as a game's pipeline would.

#include "baked_sample.h"

#include <catch2/catch.hpp>

#include "nav/bake/bake.h"
#include "nav/bake/import.h"
#include "nav/format/container.h"
#include "test_paths.h"

namespace nav::crowd::test {

std::unique_ptr<runtime::NavMesh> bakeSampleMesh(const std::string& sampleGlb) {
  Result<bake::ImportedLevel> level = bake::importLevel(nav::test::samplePath(sampleGlb));
  if (!level.ok()) FAIL("import of " << sampleGlb << " failed: " << level.error().message);
  Result<bake::BakeResult> baked = bake::bakeLevel(level.value().mesh, BakeConfig{}, {});
  if (!baked.ok()) FAIL("bake of " << sampleGlb << " failed: " << baked.error().message);
  Result<std::vector<uint8_t>> bytes = encodeNavFile(baked.value().header, baked.value().tiles);
  if (!bytes.ok()) FAIL("encode failed: " << bytes.error().message);
  Result<NavFile> file = parseNavFile(std::move(bytes).value(), sampleGlb);
  if (!file.ok()) FAIL("decode failed: " << file.error().message);
  Result<std::unique_ptr<runtime::NavMesh>> loaded = runtime::NavMesh::fromNavFile(file.value());
  if (!loaded.ok()) FAIL("load failed: " << loaded.error().message);
  return std::move(loaded).value();
}

}  // namespace nav::crowd::test
