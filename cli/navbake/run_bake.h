#pragma once
/// @file run_bake.h
/// What navbake does once its options are parsed: check the paths, import, (optionally) read the
/// previous output for an incremental bake, bake, write the .nav atomically, write the stats.
/// The pipeline itself lives in nav::bake (bakeLevel); this file only orchestrates and reports.
///
/// Threading: runNavbake() runs on the main thread; bakeLevel() brings its own workers.

#include "options.h"

namespace nav::cli {

/// Runs one navbake invocation; returns the exit code (0 ok, 2 bad input, 1 other failure).
/// On any failure the existing OUTPUT is untouched and no temporary file is left behind.
int runNavbake(const NavbakeOptions& options);

}  // namespace nav::cli
