#pragma once
/// @file cli_common.h
/// What every navbake tool shares: exit codes, one-line errors on stderr, subcommand plumbing.
/// Conventions (README "Conventions"): exit 0 on success, 2 on bad input or usage, 1 on any
/// other failure; an error is one line on stderr naming the file and the problem; --json
/// output goes to stdout and nothing else does.

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

#include "nav/format/result.h"

namespace nav::cli {

/// Success.
inline constexpr int kExitOk = 0;
/// Any failure that is not the user's input (I/O, internal).
inline constexpr int kExitFailure = 1;
/// Bad input or bad usage.
inline constexpr int kExitBadInput = 2;

/// The exit code for an error of this kind.
int exitCodeFor(ErrorKind kind);
/// Prints "TOOL: MESSAGE" as one line on stderr (newlines in message are folded to spaces).
void printError(const std::string& tool, const std::string& message);
/// Prints the error and returns its exit code.
int fail(const std::string& tool, const Error& error);

/// A subcommand: its CLI11 app and what to run when it was chosen.
struct Subcommand {
  CLI::App* app = nullptr;        ///< owned by the parent CLI::App
  std::function<int()> run;       ///< returns the exit code
};

/// Parses argv, runs the chosen subcommand (or `runMain` when there are none) and maps every
/// usage error to exit 2 and every escaped exception to exit 1, with a one-line message.
int runTool(const std::string& tool, CLI::App& app, int argc, char** argv,
            const std::vector<Subcommand>& subcommands, const std::function<int()>& runMain = {});

}  // namespace nav::cli
