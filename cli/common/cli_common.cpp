/// @file cli_common.cpp
/// Exit codes, one-line errors and subcommand dispatch for every tool.

#include "cli_common.h"

#include <exception>
#include <iostream>

namespace nav::cli {

int exitCodeFor(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::InvalidInput:
    case ErrorKind::Limit:
      return kExitBadInput;
    case ErrorKind::Io:
    case ErrorKind::Internal:
      return kExitFailure;
  }
  return kExitFailure;
}

void printError(const std::string& tool, const std::string& message) {
  std::string line = message;
  for (char& c : line) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  std::cerr << tool << ": " << line << '\n';
}

int fail(const std::string& tool, const Error& error) {
  printError(tool, error.message);
  return exitCodeFor(error.kind);
}

int runTool(const std::string& tool, CLI::App& app, int argc, char** argv,
            const std::vector<Subcommand>& subcommands, const std::function<int()>& runMain) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::Success& e) {  // an option that did its work and ends the program
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    printError(tool, std::string(e.what()) + " (see --help)");
    return kExitBadInput;
  }
  try {
    for (const Subcommand& sub : subcommands) {
      if (sub.app->parsed()) return sub.run();
    }
    if (runMain) return runMain();
    printError(tool, "no command given (see --help)");
    return kExitBadInput;
  } catch (const std::exception& e) {
    printError(tool, std::string("internal error: ") + e.what());
    return kExitFailure;
  }
}

}  // namespace nav::cli
