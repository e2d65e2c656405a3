/// @file test_paths.cpp
/// Where tests find their data.

#include "test_paths.h"

#include <unistd.h>

#include <string>

namespace nav::test {

std::filesystem::path sourceDir() { return NAV_SOURCE_DIR; }
std::filesystem::path binaryDir() { return NAV_BINARY_DIR; }

std::optional<std::filesystem::path> sharedDir() {
  std::filesystem::path dir = NAV_SHARED_DIR;
  if (std::filesystem::exists(dir / "levels") && std::filesystem::exists(dir / "reference")) return dir;
  return std::nullopt;
}

std::filesystem::path samplePath(const std::string& name) { return sourceDir() / "samples" / "levels" / name; }

std::filesystem::path scratchDir(const std::string& testName) {
  std::filesystem::path dir = binaryDir() / "test-scratch" / testName;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::filesystem::path processScratchDir(const std::string& helperName) {
  return scratchDir(helperName + "-" + std::to_string(::getpid()));
}

}  // namespace nav::test
