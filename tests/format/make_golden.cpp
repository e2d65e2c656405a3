/// @file make_golden.cpp
/// Regenerates tests/format/golden/v1.nav from the hand-made tiles in test_tiles.cpp:
///   cmake --build build --target nav_make_golden_v1 && build/tests/format/nav_make_golden_v1 tests/format/golden/v1.nav
/// Only regenerate when the v1 writer changed on purpose: the committed file is what proves
/// that files written by older builds still load (docs/format.md, "Versioning").

#include <cstdio>

#include "test_tiles.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: nav_make_golden_v1 OUTPUT.nav\n");
    return 2;
  }
  std::vector<uint8_t> bytes = nav::test::makeNavBytes(nav::test::makeTestHeader(), nav::test::goldenTiles());
  if (nav::Status s = nav::writeFileAtomic(argv[1], bytes); !s.ok()) {
    std::fprintf(stderr, "nav_make_golden_v1: %s\n", s.error().message.c_str());
    return 1;
  }
  std::printf("wrote %s (%zu bytes)\n", argv[1], bytes.size());
  return 0;
}
