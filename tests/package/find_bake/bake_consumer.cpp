/// @file bake_consumer.cpp
/// bake_consumer LEVEL OUT.nav: imports LEVEL (assimp), bakes it on one thread (Embree) and
/// writes OUT.nav, using only what an installed navbake gives a user of nav::bake. The package
/// tests build it through find_package and through pkg-config.

#include <cstdio>

#include "nav/bake/bake.h"
#include "nav/bake/import.h"
#include "nav/bake/version.h"
#include "nav/format/container.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s LEVEL OUT.nav\n", argv[0]);
    return 2;
  }
  nav::Result<nav::bake::ImportedLevel> level = nav::bake::importLevel(argv[1]);
  if (!level.ok()) {
    std::fprintf(stderr, "%s\n", level.error().message.c_str());
    return 1;
  }
  nav::bake::BakeOptions options;
  options.threads = 1;
  nav::Result<nav::bake::BakeResult> baked = nav::bake::bakeLevel(level.value().mesh, nav::paperPreset(), options);
  if (!baked.ok()) {
    std::fprintf(stderr, "%s\n", baked.error().message.c_str());
    return 1;
  }
  nav::Result<std::vector<uint8_t>> bytes = nav::encodeNavFile(baked.value().header, baked.value().tiles);
  if (!bytes.ok()) {
    std::fprintf(stderr, "%s\n", bytes.error().message.c_str());
    return 1;
  }
  if (nav::Status written = nav::writeFileAtomic(argv[2], bytes.value()); !written.ok()) {
    std::fprintf(stderr, "%s\n", written.error().message.c_str());
    return 1;
  }
  const nav::bake::BakeStats& stats = baked.value().stats;
  std::printf("navbake %s: %d tiles, %lld polygons\n", nav::bake::versionString(), stats.tilesTotal,
              static_cast<long long>(stats.polygons));
  return stats.polygons > 0 ? 0 : 1;
}
