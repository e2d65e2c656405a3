/// @file robustness_support.cpp
/// Shared pieces of the navbake robustness tests.

#include "robustness_support.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <iterator>
#include <sstream>

#include "decode_all.h"
#include "navbake_run.h"
#include "seed_files.h"
#include "test_paths.h"

namespace nav::test {

namespace fs = std::filesystem;

const std::vector<uint8_t>& goodNavBytes() {
  static const std::vector<uint8_t> bytes = [] {
    Result<std::vector<uint8_t>> made = seed::makeSeedNavFile(seed::SeedShape{});
    REQUIRE(made.ok());
    return std::move(made.value());
  }();
  return bytes;
}

fs::path folderWithGoodNav(const std::string& name) {
  const fs::path dir = scratchDir("robustness-" + name);
  std::ofstream out(dir / "out.nav", std::ios::binary);
  out.write(reinterpret_cast<const char*>(goodNavBytes().data()), static_cast<std::streamsize>(goodNavBytes().size()));
  REQUIRE(out.good());
  return dir;
}

WatchedRun requireRejectedCleanly(const fs::path& dir, const fs::path& input, const std::vector<std::string>& extraArgs) {
  const std::vector<std::string> before = fileNames(dir);
  std::vector<std::string> args = {input.string(), "-o", (dir / "out.nav").string(), "--stats-json",
                                   (dir / "stats.json").string()};
  args.insert(args.end(), extraArgs.begin(), extraArgs.end());
  const WatchedRun run = runNavbakeWatched(args, dir, std::chrono::seconds(120));
  INFO("input " << input.string() << "\nstderr: " << run.err << "\nstdout: " << run.out);
  REQUIRE_FALSE(run.killedByWatchdog);
  CHECK(run.signal == 0);  // no crash
  CHECK(run.exitCode == 2);
  CHECK(lineCount(run.err) == 1);
  CHECK(run.err.rfind("navbake: ", 0) == 0);
  CHECK(run.err.find(input.string()) != std::string::npos);
  CHECK(run.out.empty());
  CHECK((fileBytes(dir / "out.nav") == goodNavBytes()));  // as a boolean: Catch2 would print the bytes
  CHECK(fileNames(dir) == before);
  return run;
}

std::string objFloor(double sizeM, double y, int firstVertex) {
  const double h = sizeM / 2;
  std::ostringstream obj;
  obj.precision(17);
  obj << "v " << -h << ' ' << y << ' ' << -h << "\nv " << h << ' ' << y << ' ' << -h << "\nv " << h << ' ' << y << ' '
      << h << "\nv " << -h << ' ' << y << ' ' << h << '\n';
  const int v = firstVertex;
  // Counter-clockwise seen from above: the normals point up (+Y).
  obj << "f " << v << ' ' << v + 3 << ' ' << v + 2 << "\nf " << v << ' ' << v + 2 << ' ' << v + 1 << '\n';
  return obj.str();
}

std::string objTriangle(const std::string& a, const std::string& b, const std::string& c, int firstVertex) {
  return "v " + a + "\nv " + b + "\nv " + c + "\nf " + std::to_string(firstVertex) + ' ' +
         std::to_string(firstVertex + 1) + ' ' + std::to_string(firstVertex + 2) + '\n';
}

bool navLoads(const std::vector<uint8_t>& bytes, std::string& message) {
  const seed::DecodeOutcome outcome = seed::decodeNavEverything(bytes, "out.nav");
  message = outcome.message + outcome.bug;
  return outcome.accepted;
}

std::vector<uint8_t> fileBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace nav::test
