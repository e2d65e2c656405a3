/// @file main.cpp
/// navinspect: look inside .nav files (info, query, diff, export).

#include "commands.h"

int main(int argc, char** argv) {
  CLI::App app{"navinspect: look inside navbake .nav files"};
  app.require_subcommand(1);
  std::vector<nav::cli::Subcommand> subcommands;
  subcommands.push_back(nav::cli::addInfo(app));
  subcommands.push_back(nav::cli::addQueryCommand(app));
  subcommands.push_back(nav::cli::addDiff(app));
  subcommands.push_back(nav::cli::addExport(app));
  return nav::cli::runTool("navinspect", app, argc, argv, subcommands);
}
