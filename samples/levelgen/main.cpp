/// @file main.cpp
/// navbake_levelgen: writes the sample levels.
///   navbake_levelgen courtyard|door_rooms|maze|plaza|terrain -o FILE.glb [--size-m M] [--seed N]
///   navbake_levelgen all --out-dir DIR      (courtyard.glb, door_rooms.glb, maze.glb and
///                                            plaza.glb, the committed levels; DIR is created
///                                            when missing)
/// Exit codes: 0 success, 2 bad usage, 1 the output could not be written.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "courtyard_layout.h"
#include "levels.h"

namespace {

using nav::samples::Scene;

constexpr const char* kUsage =
    "usage: navbake_levelgen courtyard|door_rooms|maze|plaza|terrain -o FILE.glb [--size-m M] [--seed N]\n"
    "       navbake_levelgen all --out-dir DIR\n"
    "  courtyard   the two-storey test level (samples/levels/courtyard.glb)\n"
    "  door_rooms  two rooms joined by a doorway holding a door volume (samples/levels/door_rooms.glb)\n"
    "  maze        the 21 x 21 maze of 2 m cells (samples/levels/maze.glb)\n"
    "  plaza       the walled 100 m square with 8 pillars (samples/levels/plaza.glb)\n"
    "  terrain     a heightmap with buildings, --size-m on a side (default 1000)\n"
    "  all         courtyard.glb, door_rooms.glb, maze.glb and plaza.glb into --out-dir (created when\n"
    "              missing)\n"
    "  -o FILE     output .glb (written to FILE.tmp, then renamed)\n"
    "  --size-m M  terrain edge in metres, 10 .. 20000\n"
    "  --seed N    seed of the maze or terrain (default: the committed one)\n";

struct Options {
  std::string level;
  std::filesystem::path output;
  std::filesystem::path outDir;
  std::optional<double> sizeM;
  std::optional<uint64_t> seed;
};

[[noreturn]] void usageError(const std::string& message) {
  std::fprintf(stderr, "navbake_levelgen: %s (see --help)\n", message.c_str());
  std::exit(2);
}

double parseSize(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(value >= 10.0 && value <= 20000.0)) {
    usageError("--size-m '" + text + "' must be a number of metres in 10 .. 20000");
  }
  return value;
}

uint64_t parseSeed(const std::string& text) {
  char* end = nullptr;
  const unsigned long long value = std::strtoull(text.c_str(), &end, 0);
  if (text.empty() || text[0] == '-' || *end != '\0') usageError("--seed '" + text + "' must be an unsigned integer");
  return value;
}

Options parseArguments(const std::vector<std::string>& args) {
  Options options;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) usageError(arg + " needs a value");
      return args[++i];
    };
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    } else if (arg == "-o" || arg == "--output") {
      options.output = value();
    } else if (arg == "--out-dir") {
      options.outDir = value();
    } else if (arg == "--size-m") {
      options.sizeM = parseSize(value());
    } else if (arg == "--seed") {
      options.seed = parseSeed(value());
    } else if (!arg.empty() && arg[0] == '-') {
      usageError("unknown option '" + arg + "'");
    } else if (options.level.empty()) {
      options.level = arg;
    } else {
      usageError("unexpected argument '" + arg + "'");
    }
  }
  if (options.level.empty()) usageError("no level given: courtyard, door_rooms, maze, plaza, terrain or all");
  if (options.level != "courtyard" && options.level != "door_rooms" && options.level != "maze" &&
      options.level != "plaza" && options.level != "terrain" && options.level != "all") {
    usageError("unknown level '" + options.level + "': expected courtyard, door_rooms, maze, plaza, terrain or all");
  }
  if (options.sizeM && options.level != "terrain") {
    usageError("--size-m applies to terrain only");
  }
  if (options.seed && options.level != "maze" && options.level != "terrain") {
    usageError("--seed applies to maze and terrain only");
  }
  if (options.level == "all" ? options.outDir.empty() : options.output.empty()) {
    usageError(options.level == "all" ? "all needs --out-dir DIR" : options.level + " needs -o FILE.glb");
  }
  return options;
}

/// Writes `scene`; returns false after printing a one-line error.
bool write(const Scene& scene, const std::filesystem::path& path) {
  const nav::Status status = nav::samples::writeFileAtomically(path, nav::samples::encodeGlb(scene));
  if (!status.ok()) {
    std::fprintf(stderr, "navbake_levelgen: %s\n", status.error().message.c_str());
    return false;
  }
  return true;
}

/// The scene for a single-level command (courtyard, door_rooms, maze, plaza or terrain).
Scene buildLevel(const Options& options) {
  using namespace nav::samples;
  if (options.level == "courtyard") return buildCourtyard();
  if (options.level == "door_rooms") return buildDoorRooms();
  if (options.level == "maze") return buildMaze(options.seed.value_or(maze::kSeed));
  if (options.level == "plaza") return buildPlaza();
  return buildTerrain(options.sizeM.value_or(terrain::kDefaultSizeM), options.seed.value_or(terrain::kSeed));
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parseArguments(std::vector<std::string>(argv + 1, argv + argc));
  if (options.level != "all") return write(buildLevel(options), options.output) ? 0 : 1;
  std::error_code error;
  std::filesystem::create_directories(options.outDir, error);
  if (error) {
    std::fprintf(stderr, "navbake_levelgen: %s: cannot create the folder: %s\n", options.outDir.string().c_str(),
                 error.message().c_str());
    return 1;
  }
  const bool ok = write(nav::samples::buildCourtyard(), options.outDir / "courtyard.glb") &&
                  write(nav::samples::buildDoorRooms(), options.outDir / "door_rooms.glb") &&
                  write(nav::samples::buildMaze(nav::samples::maze::kSeed), options.outDir / "maze.glb") &&
                  write(nav::samples::buildPlaza(), options.outDir / "plaza.glb");
  return ok ? 0 : 1;
}
