/// @file main.cpp
/// navbench: benchmarks of the bake and the runtime, with --json output.

#include "commands.h"

int main(int argc, char** argv) {
  CLI::App app{"navbench: navbake's benchmarks"};
  app.require_subcommand(1);
  std::vector<nav::cli::Subcommand> subcommands;
  subcommands.push_back(nav::cli::addBenchQuery(app));
  subcommands.push_back(nav::cli::addBenchHotswap(app));
  subcommands.push_back(nav::cli::addBenchBake(app));
  subcommands.push_back(nav::cli::addBenchCrowd(app));
  subcommands.push_back(nav::cli::addBenchObstacles(app));
  return nav::cli::runTool("navbench", app, argc, argv, subcommands);
}
