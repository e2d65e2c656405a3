#pragma once
/// @file navbake_run.h
/// Runs the built tools (<binaryDir>/cli/navbake, navbench) as a child process for the CLI tests
/// and collects its exit code, stdout and stderr; plus small file helpers.
///
/// Threading: one call at a time per scratch folder (output files are named per folder).

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace nav::test {

/// What a finished navbake run left behind.
struct ToolRun {
  int exitCode = -1;   ///< the process's exit code (-1 when it did not exit normally)
  std::string out;     ///< everything written to stdout
  std::string err;     ///< everything written to stderr
};

/// Runs the built tool `tool` ("navbake", "navbench") with `args`; stdout and stderr are
/// captured through files in `scratch`.
ToolRun runTool(const std::string& tool, const std::vector<std::string>& args, const std::filesystem::path& scratch);
/// runTool(tool, args, scratch), REQUIREs exit 0 and stdout that parses as JSON, and returns it.
nlohmann::json runToolJson(const std::string& tool, const std::vector<std::string>& args,
                           const std::filesystem::path& scratch);
/// runTool("navbake", ...).
ToolRun runNavbake(const std::vector<std::string>& args, const std::filesystem::path& scratch);

/// The bundled sample `sampleGlb` (e.g. "plaza.glb") baked with navbake's defaults, once per
/// test process (REQUIREs success); the file lies in a folder of this process's own, removed
/// when the process exits.
const std::filesystem::path& bakedSampleOnce(const std::string& sampleGlb);

/// Runs navbake with `args` under a pseudo-terminal (script(1)) so that stderr is a TTY; the
/// terminal's output is returned in `out`. Exit code -1 when script(1) is unavailable.
ToolRun runNavbakeInTerminal(const std::vector<std::string>& args, const std::filesystem::path& scratch);

/// The whole file as a string ("" when it cannot be read).
std::string readText(const std::filesystem::path& path);
/// Writes `text` to `path` (REQUIREs success).
void writeText(const std::filesystem::path& path, const std::string& text);
/// The names of the files in `dir`, sorted.
std::vector<std::string> fileNames(const std::filesystem::path& dir);
/// The number of '\n'-terminated lines in `text`.
int lineCount(const std::string& text);

}  // namespace nav::test
