/// @file file_io_test.cpp
/// readFileBytes / writeFileAtomic / removeStaleTemporaries: crash-safe writes and clean-up.

#include <catch2/catch.hpp>

#include <csignal>
#include <fstream>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "nav/format/container.h"
#include "test_paths.h"

using namespace nav;
namespace fs = std::filesystem;

namespace {

std::vector<uint8_t> bytesOf(const std::string& text) { return {text.begin(), text.end()}; }

std::string contentsOf(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Names in `folder` other than `keep`.
std::vector<std::string> otherEntries(const fs::path& folder, const std::string& keep) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.path().filename() != keep) names.push_back(entry.path().filename().string());
  }
  return names;
}

// A pid that certainly belongs to no process: a child that has exited and been reaped.
pid_t deadPid() {
  pid_t child = fork();
  if (child == 0) _exit(0);
  int status = 0;
  waitpid(child, &status, 0);
  return child;
}

}  // namespace

TEST_CASE("writeFileAtomic creates and replaces a file and leaves no temporary", "[format][io]") {
  fs::path dir = test::scratchDir("atomic_write");
  fs::path target = dir / "level.nav";
  REQUIRE(writeFileAtomic(target, bytesOf("first")).ok());
  CHECK(contentsOf(target) == "first");
  REQUIRE(writeFileAtomic(target, bytesOf("second, longer")).ok());
  CHECK(contentsOf(target) == "second, longer");
  CHECK(otherEntries(dir, "level.nav").empty());
  Result<std::vector<uint8_t>> read = readFileBytes(target);
  REQUIRE(read.ok());
  CHECK(read.value() == bytesOf("second, longer"));
}

TEST_CASE("writeFileAtomic leaves the old file intact when the write fails", "[format][io]") {
  fs::path dir = test::scratchDir("atomic_fail");
  fs::path target = dir / "level.nav";
  REQUIRE(writeFileAtomic(target, bytesOf("good old file")).ok());

  SECTION("the file size limit stops the write half-way (works as root too)") {
    std::vector<uint8_t> big(256 * 1024, 0xAB);
    struct rlimit saved {};
    REQUIRE(getrlimit(RLIMIT_FSIZE, &saved) == 0);
    void (*previousHandler)(int) = std::signal(SIGXFSZ, SIG_IGN);
    struct rlimit small = saved;
    small.rlim_cur = 4096;
    REQUIRE(setrlimit(RLIMIT_FSIZE, &small) == 0);
    Status s = writeFileAtomic(target, big);
    REQUIRE(setrlimit(RLIMIT_FSIZE, &saved) == 0);
    std::signal(SIGXFSZ, previousHandler);
    REQUIRE_FALSE(s.ok());
    CHECK(s.error().kind == ErrorKind::Io);
    CHECK_THAT(s.error().message, Catch::Contains(target.string()));
  }
  SECTION("the target folder does not exist") {
    Status s = writeFileAtomic(dir / "missing" / "level.nav", bytesOf("new"));
    REQUIRE_FALSE(s.ok());
    CHECK_THAT(s.error().message, Catch::Contains("missing"));
  }
  SECTION("the target folder is not writable (skipped as root)") {
    if (geteuid() == 0) {
      WARN("skipped: running as root, folder permissions do not apply");
      return;
    }
    fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
    Status s = writeFileAtomic(target, bytesOf("new"));
    fs::permissions(dir, fs::perms::owner_all);
    CHECK_FALSE(s.ok());
  }
  CHECK(contentsOf(target) == "good old file");
  CHECK(otherEntries(dir, "level.nav").empty());
}

TEST_CASE("writeFileAtomic refuses a path that is a directory and keeps it", "[format][io]") {
  fs::path dir = test::scratchDir("atomic_dir");
  fs::create_directories(dir / "out.nav" / "inner");
  Status s = writeFileAtomic(dir / "out.nav", bytesOf("x"));
  REQUIRE_FALSE(s.ok());
  CHECK_THAT(s.error().message, Catch::Contains("is a directory"));
  CHECK(fs::is_directory(dir / "out.nav" / "inner"));
  CHECK(otherEntries(dir, "out.nav").empty());
}

TEST_CASE("removeStaleTemporaries removes a dead writer's temporaries only", "[format][io]") {
  fs::path dir = test::scratchDir("stale_temps");
  fs::path target = dir / "level.nav";
  REQUIRE(writeFileAtomic(target, bytesOf("good")).ok());
  const std::string dead = ".level.nav.tmp-" + std::to_string(deadPid()) + "-0";
  const std::string live = ".level.nav.tmp-" + std::to_string(getpid()) + "-7";
  const std::string otherFile = ".other.nav.tmp-" + std::to_string(deadPid()) + "-0";
  for (const std::string& name : {dead, live, otherFile, std::string("notes.txt")}) std::ofstream(dir / name) << "half";
  removeStaleTemporaries(target);
  CHECK_FALSE(fs::exists(dir / dead));
  CHECK(fs::exists(dir / live));
  CHECK(fs::exists(dir / otherFile));
  CHECK(fs::exists(dir / "notes.txt"));
  CHECK(contentsOf(target) == "good");
}

TEST_CASE("readFileBytes and readNavFile name the path for missing files and folders", "[format][io]") {
  fs::path dir = test::scratchDir("read_errors");
  Result<std::vector<uint8_t>> missing = readFileBytes(dir / "nope.nav");
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error().kind == ErrorKind::InvalidInput);
  CHECK(missing.error().message == (dir / "nope.nav").string() + ": no such file");
  Result<NavFile> folder = readNavFile(dir);
  REQUIRE_FALSE(folder.ok());
  CHECK_THAT(folder.error().message, Catch::Contains("is a directory"));
  Result<std::vector<uint8_t>> device = readFileBytes("/dev/zero");  // would never end if read
  REQUIRE_FALSE(device.ok());
  CHECK(device.error().message == "/dev/zero: not a regular file");
  std::ofstream(dir / "garbage.nav") << "this is not a navmesh";
  Result<NavFile> garbage = readNavFile(dir / "garbage.nav");
  REQUIRE_FALSE(garbage.ok());
  CHECK(garbage.error().message == (dir / "garbage.nav").string() + ": not a .nav file (wrong magic)");
  std::ofstream(dir / "empty.nav");
  Result<std::vector<uint8_t>> empty = readFileBytes(dir / "empty.nav");
  REQUIRE(empty.ok());
  CHECK(empty.value().empty());
}
