/// @file e2e_memory_test.cpp
/// Memory bound (docs/baking.md, Memory): the generated 1 km x 1 km terrain bakes at the default 0.1 m cell
/// size within 2 GB peak RSS. Long (minutes), so hidden by default: run it with
///   nav_tests_bake "[.memory]"
/// The figure is recorded in docs/baking.md.

#include <catch2/catch.hpp>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "test_paths.h"

namespace {

struct ChildRun {
  int exitCode = -1;
  long peakRssKiB = 0;
};

/// Runs `argv` as a child process and reports its exit code and peak resident set size.
ChildRun runMeasured(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
  args.push_back(nullptr);
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    execv(args[0], args.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  REQUIRE(wait4(pid, &status, 0, &usage) == pid);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, usage.ru_maxrss};
}

}  // namespace

TEST_CASE("memory: 1 km terrain at 0.1 m cells bakes within 2 GB peak", "[bake][e2e][.memory]") {
  const std::filesystem::path dir = nav::test::scratchDir("e2e_memory");
  const std::filesystem::path level = dir / "terrain.glb";
  const std::filesystem::path levelgen = nav::test::binaryDir() / "samples" / "navbake_levelgen";
  const std::filesystem::path navbake = nav::test::binaryDir() / "cli" / "navbake";
  REQUIRE(std::filesystem::exists(levelgen));
  REQUIRE(std::filesystem::exists(navbake));
  const ChildRun generate = runMeasured({levelgen.string(), "terrain", "--size-m", "1000", "-o", level.string()});
  REQUIRE(generate.exitCode == 0);
  const ChildRun bake = runMeasured({navbake.string(), level.string(), "-o", (dir / "terrain.nav").string(),
                                     "--quiet", "--stats-json", (dir / "stats.json").string()});
  const double peakMiB = static_cast<double>(bake.peakRssKiB) / 1024.0;
  WARN("navbake on the 1 km terrain: peak RSS " << peakMiB << " MiB");
  CHECK(bake.exitCode == 0);
  CHECK(peakMiB < 2048.0);
}
