#pragma once
/// @file test_paths.h
/// Where tests find their data.

#include <filesystem>
#include <optional>
#include <string>

namespace nav::test {

/// The repository root.
std::filesystem::path sourceDir();
/// The build tree root (tools are in <binaryDir>/cli).
std::filesystem::path binaryDir();
/// ../shared beside the clone, or nullopt when it is absent (tests then SKIP with a message).
std::optional<std::filesystem::path> sharedDir();
/// A bundled sample level, e.g. samplePath("courtyard.glb").
std::filesystem::path samplePath(const std::string& name);
/// A fresh empty folder under the build tree for one test's files. ctest runs every test case
/// in a process of its own, two at a time: a name must belong to one test case only.
std::filesystem::path scratchDir(const std::string& testName);
/// scratchDir() for a helper that several test cases share: the folder's name also holds this
/// process's id, so that test processes running side by side never empty each other's folder.
std::filesystem::path processScratchDir(const std::string& helperName);

}  // namespace nav::test
