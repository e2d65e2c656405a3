/// @file corruption_atomic_write_test.cpp
/// Crash safety of writeFileAtomic at the format level: a writer process killed with SIGKILL at
/// random moments (seeded) never leaves a damaged file where a good one was, and
/// removeStaleTemporaries() deletes what dead writers left while sparing a live writer's file.
/// (tests/cli/robustness_crash_test.cpp does the same to a whole navbake run.)

#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include "nav/format/container.h"
#include "test_paths.h"

namespace {

namespace fs = std::filesystem;

std::vector<uint8_t> randomBytes(size_t count, uint32_t seed) {
  std::mt19937 random(seed);
  std::vector<uint8_t> bytes(count);
  for (uint8_t& b : bytes) b = static_cast<uint8_t>(random());
  return bytes;
}

/// Forks a child that writes `bytes` to `path` with writeFileAtomic and exits 0 on success.
pid_t startWriter(const fs::path& path, const std::vector<uint8_t>& bytes) {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(nav::writeFileAtomic(path, bytes).ok() ? 0 : 1);
  return pid;
}

/// Waits for `pid`; true when it exited by itself with status 0.
bool reapFinishedOk(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

std::vector<fs::path> temporariesOf(const fs::path& path) {
  std::vector<fs::path> found;
  const std::string prefix = std::string(".").append(path.filename().string()).append(".tmp-");
  for (const fs::directory_entry& entry : fs::directory_iterator(path.parent_path())) {
    if (entry.path().filename().string().rfind(prefix, 0) == 0) found.push_back(entry.path());
  }
  return found;
}

std::vector<uint8_t> contents(const fs::path& path) {
  nav::Result<std::vector<uint8_t>> bytes = nav::readFileBytes(path);
  REQUIRE(bytes.ok());
  return std::move(bytes.value());
}

}  // namespace

TEST_CASE("a writeFileAtomic killed at any moment leaves the old file or the new one", "[format][corruption][crash]") {
  const fs::path dir = nav::test::scratchDir("corruption-atomic-write");
  const fs::path path = dir / "level.nav";
  const std::vector<uint8_t> oldBytes = randomBytes(1u << 20, 1);
  const std::vector<uint8_t> newBytes = randomBytes(8u << 20, 2);
  REQUIRE(nav::writeFileAtomic(path, oldBytes).ok());

  // How long one write takes here, to spread the kills over it (scales the delays, asserts nothing).
  const auto started = std::chrono::steady_clock::now();
  REQUIRE(reapFinishedOk(startWriter(dir / "probe.nav", newBytes)));
  const auto writeTime = std::chrono::steady_clock::now() - started;
  fs::remove(dir / "probe.nav");

  std::mt19937 random(11);
  int killedBeforeRename = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const auto delay = std::chrono::duration_cast<std::chrono::microseconds>(
        writeTime * std::uniform_real_distribution<double>(0.0, 1.1)(random));
    const pid_t writer = startWriter(path, newBytes);
    REQUIRE(writer > 0);
    std::this_thread::sleep_for(delay);
    ::kill(writer, SIGKILL);
    const bool finished = reapFinishedOk(writer);
    INFO("trial " << trial << ", killed after " << delay.count() << " us, finished: " << finished);
    // Compared as booleans: Catch2 would print 8 MB vectors on a failure.
    const std::vector<uint8_t> now = contents(path);
    const bool isOld = now == oldBytes;
    const bool isNew = now == newBytes;
    REQUIRE((isOld || isNew));  // a kill after the rename legitimately leaves the new file
    if (finished) REQUIRE(isNew);
    if (isNew) {
      REQUIRE(nav::writeFileAtomic(path, oldBytes).ok());
    } else {
      ++killedBeforeRename;
    }
  }
  WARN(killedBeforeRename << " of 10 writers were killed before their rename");
}

TEST_CASE("removeStaleTemporaries removes dead writers' temporaries and keeps a live writer's", "[format][corruption][crash]") {
  const fs::path dir = nav::test::scratchDir("corruption-stale-temporaries");
  const fs::path path = dir / "level.nav";
  REQUIRE(nav::writeFileAtomic(path, randomBytes(1000, 3)).ok());
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  REQUIRE(reapFinishedOk(dead));  // its pid no longer names a process
  const fs::path stale = dir / (".level.nav.tmp-" + std::to_string(dead) + "-0");
  const fs::path live = dir / (".level.nav.tmp-" + std::to_string(::getpid()) + "-7");
  const fs::path unrelated = dir / ".other.nav.tmp-1-0";
  for (const fs::path& p : {stale, live, unrelated}) std::ofstream(p) << "partial";

  nav::removeStaleTemporaries(path);
  CHECK_FALSE(fs::exists(stale));
  CHECK(fs::exists(live));
  CHECK(fs::exists(unrelated));
  CHECK(fs::exists(path));
  CHECK(temporariesOf(path) == std::vector<fs::path>{live});
}
