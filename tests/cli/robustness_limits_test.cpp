/// @file robustness_limits_test.cpp
/// A level far too large for its cell size (a floor 100 km across at the default 0.1 m cells:
/// a million cells on a side, 61 million tiles) fails fast with exit 2 and a message saying what
/// to change, instead of exhausting memory or running for days. The run is capped by a watchdog
/// (120 s) and an 8 GB address-space limit so a tool without the check fails the test, not the machine.

#include <catch2/catch.hpp>

#include <regex>

#include "navbake_run.h"
#include "robustness_process.h"
#include "robustness_support.h"

TEST_CASE("navbake refuses a 100 km level at 0.1 m cells and says what to change", "[cli][robustness][limits]") {
  std::string why;
  if (!nav::test::navbakeWorks(why)) {
    WARN("skipped: " << why);
    return;
  }
  const std::filesystem::path dir = nav::test::folderWithGoodNav("limits-100km");
  nav::test::writeText(dir / "huge.obj", nav::test::objFloor(100000.0));
  const nav::test::WatchedRun run = nav::test::requireRejectedCleanly(dir, dir / "huge.obj");
  INFO("stderr: " << run.err);
  // It names what to change: the cell size or the tile size (as a flag or in words).
  const std::regex whatToChange("cell[ -]size|tile[ -]size");
  CHECK(std::regex_search(run.err, whatToChange));
}
