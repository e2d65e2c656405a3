/// @file navbake_run.cpp
/// Child-process plumbing for the navbake CLI tests (std::system with redirections).

#include "navbake_run.h"

#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "test_paths.h"

namespace nav::test {

namespace {

/// `text` in single quotes for /bin/sh.
std::string shellQuote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string commandLine(const std::string& tool, const std::vector<std::string>& args) {
  std::string command = shellQuote((binaryDir() / "cli" / tool).string());
  for (const std::string& arg : args) {
    command += ' ';
    command += shellQuote(arg);
  }
  return command;
}

int exitCodeOf(int status) { return (status != -1 && WIFEXITED(status)) ? WEXITSTATUS(status) : -1; }

}  // namespace

nlohmann::json runToolJson(const std::string& tool, const std::vector<std::string>& args,
                           const std::filesystem::path& scratch) {
  const ToolRun run = runTool(tool, args, scratch);
  INFO("stderr: " << run.err);
  REQUIRE(run.exitCode == 0);
  const nlohmann::json parsed = nlohmann::json::parse(run.out, nullptr, false);
  REQUIRE_FALSE(parsed.is_discarded());
  return parsed;
}

ToolRun runNavbake(const std::vector<std::string>& args, const std::filesystem::path& scratch) {
  return runTool("navbake", args, scratch);
}

ToolRun runTool(const std::string& tool, const std::vector<std::string>& args, const std::filesystem::path& scratch) {
  const std::filesystem::path outPath = scratch / (tool + ".stdout.txt");
  const std::filesystem::path errPath = scratch / (tool + ".stderr.txt");
  const std::string command = commandLine(tool, args) + " >" + shellQuote(outPath.string()) + " 2>" +
                              shellQuote(errPath.string()) + " </dev/null";
  ToolRun run;
  run.exitCode = exitCodeOf(std::system(command.c_str()));
  run.out = readText(outPath);
  run.err = readText(errPath);
  std::filesystem::remove(outPath);
  std::filesystem::remove(errPath);
  return run;
}

const std::filesystem::path& bakedSampleOnce(const std::string& sampleGlb) {
  /// The baked files by sample, and their folders removed at exit.
  struct Baked {
    std::map<std::string, std::filesystem::path> files;
    ~Baked() {
      std::error_code ignored;
      for (const auto& [sample, file] : files) std::filesystem::remove_all(file.parent_path(), ignored);
    }
  };
  static Baked baked;
  const auto known = baked.files.find(sampleGlb);
  if (known != baked.files.end()) return known->second;
  const std::filesystem::path dir = processScratchDir("baked-" + sampleGlb);
  const std::filesystem::path out = dir / (std::filesystem::path(sampleGlb).stem().string() + ".nav");
  const ToolRun run = runNavbake({samplePath(sampleGlb).string(), "-o", out.string(), "--quiet"}, dir);
  INFO("stderr: " << run.err);
  REQUIRE(run.exitCode == 0);
  return baked.files.emplace(sampleGlb, out).first->second;
}

ToolRun runNavbakeInTerminal(const std::vector<std::string>& args, const std::filesystem::path& scratch) {
  ToolRun run;
  if (std::system("command -v script >/dev/null 2>&1") != 0) return run;
  const std::filesystem::path outPath = scratch / "navbake.terminal.txt";
  const std::string command = "script -qec " + shellQuote(commandLine("navbake", args)) + " /dev/null >" +
                              shellQuote(outPath.string()) + " 2>&1 </dev/null";
  run.exitCode = exitCodeOf(std::system(command.c_str()));
  run.out = readText(outPath);
  std::filesystem::remove(outPath);
  return run;
}

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  REQUIRE(out.good());
}

std::vector<std::string> fileNames(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

int lineCount(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

}  // namespace nav::test
