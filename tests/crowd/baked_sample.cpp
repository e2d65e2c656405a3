/// @file baked_sample.cpp
/// bakeSampleMesh: the sample baked in memory (tests/sample_bake.h) and loaded into a NavMesh.

#include "baked_sample.h"

#include <catch2/catch.hpp>

#include "sample_bake.h"

namespace nav::crowd::test {

std::unique_ptr<runtime::NavMesh> bakeSampleMesh(const std::string& sampleGlb) {
  const NavFile file = nav::test::bakeSampleNavFile(sampleGlb);
  Result<std::unique_ptr<runtime::NavMesh>> loaded = runtime::NavMesh::fromNavFile(file);
  if (!loaded.ok()) FAIL("load of " << sampleGlb << " failed: " << loaded.error().message);
  return std::move(loaded).value();
}

}  // namespace nav::crowd::test
