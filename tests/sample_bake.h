#pragma once
/// @file sample_bake.h
/// A bundled sample level baked in memory and read back as a .nav file is read, for the tests
/// of the modules above the baker (the test executable links nav::bake; the module never does).

#include <filesystem>
#include <string>

#include "nav/format/bake_config.h"
#include "nav/format/container.h"

namespace nav::test {

/// samplePath(sampleGlb) imported, baked with `config`, encoded and parsed; FAILs the running
/// test with the step's message when a step fails.
NavFile bakeSampleNavFile(const std::string& sampleGlb, const BakeConfig& config = {});
/// The level at `path` (e.g. one of ../shared/levels) baked the same way.
NavFile bakeLevelNavFile(const std::filesystem::path& path, const BakeConfig& config);

}  // namespace nav::test
