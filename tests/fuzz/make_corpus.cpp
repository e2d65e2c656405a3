/// @file make_corpus.cpp
/// Writes the fuzzers' seed corpus: `nav_fuzz_corpus OUT_DIR` creates OUT_DIR/nav/*.nav (for
/// fuzz_nav_file) and OUT_DIR/tile/*.tile (for fuzz_tile) from the hand-made tiles of
/// seed_files.h. scripts/sanitize.sh and scripts/fuzz.sh run it before fuzzing.

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "seed_files.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: nav_fuzz_corpus OUT_DIR\n");
    return 2;
  }
  const std::filesystem::path out = argv[1];
  for (const nav::seed::SeedFile& seed : nav::seed::seedCorpus()) {
    const std::filesystem::path dir = out / (seed.kind == nav::seed::SeedKind::NavFile ? "nav" : "tile");
    std::error_code error;
    std::filesystem::create_directories(dir, error);
    std::ofstream file(dir / seed.name, std::ios::binary);
    file.write(reinterpret_cast<const char*>(seed.bytes.data()), static_cast<std::streamsize>(seed.bytes.size()));
    if (seed.bytes.empty() || !file) {
      std::fprintf(stderr, "nav_fuzz_corpus: %s: cannot write %s\n", (dir / seed.name).c_str(),
                   seed.bytes.empty() ? "(the encoder refused the seed)" : "(I/O error)");
      return 1;
    }
  }
  return 0;
}
