/// @file robustness_crash_test.cpp
/// Crash safety of a whole bake: navbake writing over an existing good .nav is SIGKILLed at 10
/// seeded random moments spread over a full bake's duration (import, bake, write). Afterwards
/// the output is always either the old file, byte-identical, or the complete new one (a kill
/// after the rename), and the next run removes the temporaries killed runs left behind.

#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <random>
#include <sstream>
#include <thread>

#include "navbake_run.h"
#include "robustness_process.h"
#include "robustness_support.h"

namespace {

namespace fs = std::filesystem;

/// A 60 m x 60 m floor with a 6 x 6 grid of 1 m pillars 3 m high: enough cells and tiles at the
/// default 0.1 m cell size that a bake takes a noticeable time.
std::string pillarLevel() {
  std::ostringstream obj;
  obj << nav::test::objFloor(60.0);
  int vertex = 5;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      const double x = -25.0 + 10.0 * i, z = -25.0 + 10.0 * j;
      for (double y : {0.0, 3.0}) {
        obj << "v " << x << ' ' << y << ' ' << z << "\nv " << x + 1 << ' ' << y << ' ' << z << "\nv " << x + 1 << ' '
            << y << ' ' << z + 1 << "\nv " << x << ' ' << y << ' ' << z + 1 << '\n';
      }
      // Four sides and a top, as quads (assimp triangulates).
      const int b = vertex, t = vertex + 4;
      obj << "f " << b << ' ' << b + 1 << ' ' << t + 1 << ' ' << t << '\n'
          << "f " << b + 1 << ' ' << b + 2 << ' ' << t + 2 << ' ' << t + 1 << '\n'
          << "f " << b + 2 << ' ' << b + 3 << ' ' << t + 3 << ' ' << t + 2 << '\n'
          << "f " << b + 3 << ' ' << b << ' ' << t << ' ' << t + 3 << '\n'
          << "f " << t << ' ' << t + 3 << ' ' << t + 2 << ' ' << t + 1 << '\n';
      vertex += 8;
    }
  }
  return obj.str();
}

std::vector<std::string> bakeArgs(const fs::path& dir, const std::string& output) {
  return {(dir / "level.obj").string(), "-o", (dir / output).string(), "--quiet"};
}

std::vector<std::string> temporariesIn(const fs::path& dir) {
  std::vector<std::string> found;
  for (const std::string& name : nav::test::fileNames(dir)) {
    if (name.rfind(".out.nav.tmp-", 0) == 0) found.push_back(name);
  }
  return found;
}

}  // namespace

TEST_CASE("navbake killed at random moments never damages the previous .nav", "[cli][robustness][crash]") {
  std::string why;
  if (!nav::test::navbakeWorks(why)) {
    WARN("skipped: " << why);
    return;
  }
  const fs::path dir = nav::test::folderWithGoodNav("crash");
  nav::test::writeText(dir / "level.obj", pillarLevel());

  // The complete new output, and how long a full bake takes here (scales the kill moments only).
  const auto started = std::chrono::steady_clock::now();
  const nav::test::WatchedRun reference = nav::test::runNavbakeWatched(bakeArgs(dir, "new.nav"), dir, std::chrono::seconds(300));
  const auto bakeTime = std::chrono::steady_clock::now() - started;
  INFO("reference bake stderr: " << reference.err);
  REQUIRE(reference.exitCode == 0);
  const std::vector<uint8_t> newBytes = nav::test::fileBytes(dir / "new.nav");

  std::mt19937 random(20261213);
  int keptOld = 0;
  for (int trial = 0; trial < 10; ++trial) {
    nav::test::writeText(dir / "out.nav", std::string(nav::test::goodNavBytes().begin(), nav::test::goodNavBytes().end()));
    const auto delay = std::chrono::duration_cast<std::chrono::milliseconds>(
        bakeTime * std::uniform_real_distribution<double>(0.0, 1.1)(random));
    const pid_t pid = nav::test::startProcess(nav::test::navbakePath(), bakeArgs(dir, "out.nav"), dir / "kill.stdout.txt",
                                              dir / "kill.stderr.txt");
    std::this_thread::sleep_for(delay);
    ::kill(pid, SIGKILL);
    const int status = nav::test::waitForExit(pid);
    INFO("trial " << trial << ": killed after " << delay.count() << " ms; exited by itself: " << WIFEXITED(status));
    // Compared as booleans: Catch2 would print whole files on a failure.
    const std::vector<uint8_t> now = nav::test::fileBytes(dir / "out.nav");
    const bool isOld = now == nav::test::goodNavBytes();
    const bool isNew = now == newBytes;
    REQUIRE((isOld || isNew));
    if (WIFEXITED(status)) REQUIRE(isNew);
    keptOld += isOld ? 1 : 0;
  }
  WARN(keptOld << " of 10 kills landed before the rename (the old .nav was kept)");

  // A temporary whose writer is gone (a reaped child's pid), beside whatever the kills left.
  const pid_t gone = ::fork();
  if (gone == 0) ::_exit(0);
  nav::test::waitForExit(gone);
  nav::test::writeText(dir / (".out.nav.tmp-" + std::to_string(gone) + "-0"), "half a file");
  REQUIRE_FALSE(temporariesIn(dir).empty());

  const nav::test::WatchedRun next = nav::test::runNavbakeWatched(bakeArgs(dir, "out.nav"), dir, std::chrono::seconds(300));
  INFO("next run stderr: " << next.err);
  REQUIRE(next.exitCode == 0);
  CHECK((nav::test::fileBytes(dir / "out.nav") == newBytes));
  CHECK(temporariesIn(dir).empty());
}
