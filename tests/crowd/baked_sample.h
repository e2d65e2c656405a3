#pragma once
/// @file baked_sample.h
/// A sample level (samples/levels/NAME.glb) baked in memory with the default config and loaded
/// into a NavMesh, for the crowd tests that walk real bakes (they link nav::bake).

#include <memory>
#include <string>

#include "nav/runtime/nav_mesh.h"

namespace nav::crowd::test {

/// samples/levels/`sampleGlb` baked with BakeConfig{} and loaded (FAILs the test on an error).
std::unique_ptr<runtime::NavMesh> bakeSampleMesh(const std::string& sampleGlb);

}  // namespace nav::crowd::test
