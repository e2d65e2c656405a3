#pragma once
/// @file inspect_support.h
/// Running the built navinspect from tests: arguments in, exit code and captured stdout/stderr
/// out (redirected to files in the test's scratch folder).

#include <filesystem>
#include <string>
#include <vector>

#include "nav/format/tile.h"

namespace nav::test {

/// What one run of a tool produced.
struct ToolRun {
  int exitCode = -1;   ///< the process's exit status
  std::string out;     ///< everything written to stdout
  std::string err;     ///< everything written to stderr
};

/// Path of the built navinspect.
std::filesystem::path navinspectPath();
/// Runs the program `exe` with `args` (each shell-quoted), capturing output in files under `scratch`.
ToolRun runTool(const std::filesystem::path& exe, const std::vector<std::string>& args,
                const std::filesystem::path& scratch);
/// Runs navinspect with `args` (each shell-quoted), capturing output in files under `scratch`.
ToolRun runNavinspect(const std::vector<std::string>& args, const std::filesystem::path& scratch);
/// Writes a .nav of `tiles` (test header) to `path`.
void writeNav(const std::filesystem::path& path, const std::vector<TileData>& tiles);
/// The whole file as a string ("" when missing).
std::string readText(const std::filesystem::path& path);
/// Lines in `text` (a final line without newline counts).
size_t lineCount(const std::string& text);

}  // namespace nav::test
