/// @file inspect_support.cpp
/// Running navinspect from tests; see inspect_support.h.

#include "inspect_support.h"

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "test_paths.h"
#include "test_tiles.h"

namespace nav::test {

namespace {

std::string shellQuote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace

std::filesystem::path navinspectPath() { return binaryDir() / "cli" / "navinspect"; }

ToolRun runNavinspect(const std::vector<std::string>& args, const std::filesystem::path& scratch) {
  return runTool(navinspectPath(), args, scratch);
}

ToolRun runTool(const std::filesystem::path& exe, const std::vector<std::string>& args,
                const std::filesystem::path& scratch) {
  const std::filesystem::path outPath = scratch / "stdout.txt";
  const std::filesystem::path errPath = scratch / "stderr.txt";
  std::string command = shellQuote(exe.string());
  for (const std::string& arg : args) command.append(" ").append(shellQuote(arg));
  command.append(" >").append(shellQuote(outPath.string()));
  command.append(" 2>").append(shellQuote(errPath.string()));
  int status = std::system(command.c_str());
  ToolRun run;
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = readText(outPath);
  run.err = readText(errPath);
  return run;
}

void writeNav(const std::filesystem::path& path, const std::vector<TileData>& tiles) {
  std::vector<uint8_t> bytes = makeNavBytes(makeTestHeader(), tiles);
  if (!writeFileAtomic(path, bytes).ok()) throw std::runtime_error("cannot write " + path.string());
}

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

size_t lineCount(const std::string& text) {
  size_t lines = 0;
  for (char c : text) lines += c == '\n';
  if (!text.empty() && text.back() != '\n') ++lines;
  return lines;
}

}  // namespace nav::test
