#pragma once
/// @file options.h
/// navbake's command line: every option, and how the effective BakeConfig is resolved from them
/// (preset < --config file < one flag per field).
///
/// Threading: plain data filled by CLI11 on the main thread.

#include <CLI/CLI.hpp>

#include <deque>
#include <string>
#include <vector>

#include "nav/format/bake_config.h"
#include "nav/format/result.h"

namespace nav::cli {

/// What the user asked navbake to do.
struct NavbakeOptions {
  std::string inputPath;      ///< level file to bake (glTF/GLB, OBJ, FBX, ...)
  std::string outputPath;     ///< .nav file to write
  std::string preset = "paper";  ///< a name of presetNames() (config_json.h)
  std::string configPath;     ///< --config FILE.json, or empty
  std::string statsJsonPath;  ///< --stats-json FILE, or empty
  std::string graphOutPath;   ///< --graph-out FILE.json: the waypoint nodes' point graph, or empty
  int threads = 0;            ///< worker threads; 0 = every core
  bool quiet = false;         ///< no progress bar, no summary, no notes
  bool incremental = false;   ///< reuse unchanged tiles of the existing output
  bool json = false;          ///< print the stats JSON on stdout instead of the summary

  // One slot per configFields() entry, filled by CLI11; an option's count() says if it was given.
  std::vector<CLI::Option*> fieldOptions;  ///< per field, the CLI11 option (same order)
  std::deque<double> floatValues;          ///< per field, the value of a float flag
  std::deque<int64_t> intValues;           ///< per field, the value of an integer flag
  std::deque<bool> offFlags;               ///< per field, true when a bool field's --no-... flag was given
};

/// Adds every navbake option to `app`, storing into `options` (which must outlive parsing).
void addNavbakeOptions(CLI::App& app, NavbakeOptions& options);

/// The effective config: the preset, then the --config file, then each flag given; validated.
/// Errors name the file or the flag and the problem.
Result<BakeConfig> resolveConfig(const NavbakeOptions& options);

}  // namespace nav::cli
