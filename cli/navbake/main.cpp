/// @file main.cpp
/// navbake: bake a level into a tiled .nav file.

#include "cli_common.h"

int main(int argc, char** argv) {
  CLI::App app{"navbake: bake a level into a tiled .nav navmesh"};
  return nav::cli::runTool("navbake", app, argc, argv, {}, [] {
    nav::cli::printError("navbake", "the bake pipeline is not built yet");
    return nav::cli::kExitFailure;
  });
}
