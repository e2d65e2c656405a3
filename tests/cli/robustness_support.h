#pragma once
/// @file robustness_support.h
/// What the navbake robustness tests share: a folder holding a good .nav that a failed bake must
/// leave byte-identical, the check of the failure contract, and small OBJ levels written in the
/// test (floors, NaN and degenerate triangles, huge extents).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "robustness_process.h"

namespace nav::test {

/// A scratch folder `robustness-<name>` holding out.nav: a valid .nav (hand-made through the
/// format API) that every failed bake must leave untouched.
std::filesystem::path folderWithGoodNav(const std::string& name);
/// The bytes folderWithGoodNav() put in out.nav.
const std::vector<uint8_t>& goodNavBytes();

/// Runs `navbake INPUT -o DIR/out.nav --stats-json DIR/stats.json` and requires the failure
/// contract: exit 2, exactly one stderr line "navbake: ..." naming `input`, nothing on stdout,
/// out.nav byte-identical, no file added to the folder (no stats, no temporary). `extraArgs`
/// are appended; the run is returned for further checks.
WatchedRun requireRejectedCleanly(const std::filesystem::path& dir, const std::filesystem::path& input,
                                  const std::vector<std::string>& extraArgs = {});

/// An OBJ square floor of `sizeM` metres centred on the origin at height `y`, two triangles.
std::string objFloor(double sizeM, double y = 0, int firstVertex = 1);
/// An OBJ triangle "f a b c" over three new vertices given as text (e.g. "nan 0 0").
std::string objTriangle(const std::string& a, const std::string& b, const std::string& c, int firstVertex);

/// True when `bytes` parse as a .nav whose every tile loads; `message` says why not.
bool navLoads(const std::vector<uint8_t>& bytes, std::string& message);
/// The file's bytes (empty when it cannot be read).
std::vector<uint8_t> fileBytes(const std::filesystem::path& path);

}  // namespace nav::test
