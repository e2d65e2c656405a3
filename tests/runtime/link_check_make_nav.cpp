/// @file link_check_make_nav.cpp
/// Writes a small .nav (a 12 x 12 m grid level with a block in the middle, 3 x 3 tiles, built by
/// hand) for the runtime example's link check, so that the check needs no baker:
///   link_check_make_nav OUTPUT.nav

#include <cstdio>

#include "service_fixture.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTPUT.nav\n", argv[0]);
    return 2;
  }
  nav::test::GridLevel level;
  for (int z = 0; z < 12; ++z) level.rows.push_back(z >= 4 && z < 8 ? "....####...." : "............");
  if (!nav::test::writeGridNav(level, argv[1])) {
    std::fprintf(stderr, "%s: cannot write the file\n", argv[1]);
    return 1;
  }
  return 0;
}
