/// @file robustness_process.cpp
/// fork + exec with redirections, an optional RLIMIT_AS, and a polling watchdog.

#include "robustness_process.h"

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <thread>

#include "navbake_run.h"
#include "sanitized_build.h"
#include "test_paths.h"

namespace nav::test {
namespace {

/// In the forked child: redirects, limits and execs; never returns.
[[noreturn]] void execChild(const std::filesystem::path& program, const std::vector<std::string>& args,
                            const std::filesystem::path& outPath, const std::filesystem::path& errPath,
                            std::optional<size_t> addressSpaceBytes) {
  const int in = ::open("/dev/null", O_RDONLY);
  const int out = ::open(outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int err = ::open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (in < 0 || out < 0 || err < 0) ::_exit(127);
  ::dup2(in, 0);
  ::dup2(out, 1);
  ::dup2(err, 2);
  if (addressSpaceBytes) {
    const rlimit limit{*addressSpaceBytes, *addressSpaceBytes};
    ::setrlimit(RLIMIT_AS, &limit);
  }
  std::vector<std::string> argStrings;
  argStrings.push_back(program.string());
  argStrings.insert(argStrings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argStrings) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::execv(program.c_str(), argv.data());
  ::_exit(127);
}

}  // namespace

std::filesystem::path navbakePath() { return binaryDir() / "cli" / "navbake"; }

pid_t startProcess(const std::filesystem::path& program, const std::vector<std::string>& args,
                   const std::filesystem::path& outPath, const std::filesystem::path& errPath,
                   std::optional<size_t> addressSpaceBytes) {
  const pid_t pid = ::fork();
  if (pid == 0) execChild(program, args, outPath, errPath, addressSpaceBytes);
  REQUIRE(pid > 0);
  return pid;
}

int waitForExit(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

WatchedRun runNavbakeWatched(const std::vector<std::string>& args, const std::filesystem::path& scratch,
                             std::chrono::seconds limit, size_t addressSpaceBytes) {
  const std::filesystem::path outPath = scratch / "watched.stdout.txt";
  const std::filesystem::path errPath = scratch / "watched.stderr.txt";
  const std::optional<size_t> cap = kSanitizedBuild ? std::nullopt : std::optional<size_t>(addressSpaceBytes);
  const pid_t pid = startProcess(navbakePath(), args, outPath, errPath, cap);
  WatchedRun run;
  const auto deadline = std::chrono::steady_clock::now() + limit;
  int status = 0;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      status = waitForExit(pid);
      run.killedByWatchdog = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (WIFEXITED(status)) run.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) run.signal = WTERMSIG(status);
  run.out = readText(outPath);
  run.err = readText(errPath);
  std::filesystem::remove(outPath);
  std::filesystem::remove(errPath);
  return run;
}

bool navbakeWorks(std::string& why) {
  static std::optional<std::string> problem;
  if (!problem) {
    if (!std::filesystem::exists(navbakePath())) {
      problem = navbakePath().string() + " not built";
    } else {
      const std::filesystem::path dir = processScratchDir("robustness-probe");
      writeText(dir / "floor.obj", "v -10 0 -10\nv 10 0 -10\nv 10 0 10\nv -10 0 10\nf 1 4 3\nf 1 3 2\n");
      const ToolRun run = runNavbake({(dir / "floor.obj").string(), "-o", (dir / "floor.nav").string(), "--quiet"}, dir);
      problem = run.exitCode == 0 ? "" : "navbake cannot bake a plain floor yet: " + run.err;
      std::filesystem::remove_all(dir);
    }
  }
  why = *problem;
  return problem->empty();
}

}  // namespace nav::test
