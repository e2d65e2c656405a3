/// @file main.cpp
/// navbake: bake a level into a tiled .nav file.
///   navbake INPUT -o OUTPUT.nav [--preset paper|default|recast-demo] [--config FILE.json] [--<field> VALUE]...
///           [--threads N] [--incremental] [--stats-json FILE] [--graph-out FILE.json] [--quiet] [--json]
/// Exit codes: 0 ok, 2 bad input or usage, 1 any other failure (see cli_common.h).

#include "cli_common.h"
#include "options.h"
#include "run_bake.h"

int main(int argc, char** argv) {
  CLI::App app{"navbake: bake a level into a tiled .nav navmesh.\n"
               "Config precedence: --preset < --config FILE.json < individual flags. "
               "Parameters, units and limits: docs/baking.md."};
  nav::cli::NavbakeOptions options;
  nav::cli::addNavbakeOptions(app, options);
  return nav::cli::runTool("navbake", app, argc, argv, {}, [&options] { return nav::cli::runNavbake(options); });
}
