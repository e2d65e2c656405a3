#pragma once
/// @file robustness_process.h
/// Child processes for the robustness tests: start navbake in the background (to SIGKILL it at
/// chosen moments), or run it under a watchdog and an address-space limit, so that a tool that
/// hangs or tries to allocate the whole level fails the test instead of the machine.
///
/// Threading: call from the test's thread only (fork + exec; the test process is single-threaded).

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace nav::test {

/// How a watched run ended.
struct WatchedRun {
  int exitCode = -1;              ///< exit code, or -1 when a signal ended the process
  int signal = 0;                 ///< the signal that ended it (0 when it exited)
  bool killedByWatchdog = false;  ///< it ran past the time limit and was SIGKILLed
  std::string out;                ///< everything written to stdout
  std::string err;                ///< everything written to stderr
};

/// The built navbake (<binaryDir>/cli/navbake).
std::filesystem::path navbakePath();

/// Starts `program args...` with stdin from /dev/null and stdout/stderr into `outPath`/`errPath`.
/// With `addressSpaceBytes`, the child's virtual memory is capped (RLIMIT_AS). REQUIREs success.
pid_t startProcess(const std::filesystem::path& program, const std::vector<std::string>& args,
                   const std::filesystem::path& outPath, const std::filesystem::path& errPath,
                   std::optional<size_t> addressSpaceBytes = std::nullopt);

/// Waits for `pid` to end; the raw waitpid status.
int waitForExit(pid_t pid);

/// Runs navbake with `args`, capturing output through files in `scratch`; after `limit` it is
/// SIGKILLed. The address space is capped at `addressSpaceBytes` unless the tests run under a
/// sanitizer (whose shadow memory needs terabytes of address space).
WatchedRun runNavbakeWatched(const std::vector<std::string>& args, const std::filesystem::path& scratch,
                             std::chrono::seconds limit, size_t addressSpaceBytes = size_t{8} << 30);

/// True when navbake bakes a small floor; otherwise false with `why` (not built yet, failing).
/// Probed once per test process.
bool navbakeWorks(std::string& why);

}  // namespace nav::test
