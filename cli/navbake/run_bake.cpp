/// @file run_bake.cpp
/// navbake's orchestration: input checks, import, incremental setup, bake, atomic write, stats.

#include "run_bake.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "cli_common.h"
#include "nav/bake/bake.h"
#include "nav/bake/import.h"
#include "nav/bake/process_memory.h"
#include "nav/bake/waypoint_graph.h"
#include "nav/format/container.h"
#include "progress.h"
#include "stats_json.h"

namespace nav::cli {

namespace {

namespace fs = std::filesystem;
constexpr const char* kTool = "navbake";

/// Milliseconds since construction.
class Stopwatch {
 public:
  double elapsedMs() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

/// Rejects a missing input, a folder and an empty file before assimp sees them.
Status checkInputFile(const fs::path& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) return makeError(ErrorKind::InvalidInput, path.string() + ": no such file");
  if (fs::is_directory(status)) return makeError(ErrorKind::InvalidInput, path.string() + ": is a directory, not a level file");
  if (fs::is_regular_file(status) && fs::file_size(path, ec) == 0 && !ec)
    return makeError(ErrorKind::InvalidInput, path.string() + ": the file is empty");
  return {};
}

/// Rejects an output path that is a folder (the rename would fail late, after the whole bake).
Status checkOutputPath(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return makeError(ErrorKind::InvalidInput, path.string() + ": output is a directory");
  return {};
}

/// Makes sure an error message names `path` (importers usually do; this guards the rest).
Error namingFile(Error error, const fs::path& path) {
  if (error.message.find(path.string()) == std::string::npos) error.message = path.string() + ": " + error.message;
  return error;
}

/// Prints a note on stderr unless --quiet.
void note(const NavbakeOptions& options, const std::string& text) {
  if (!options.quiet) std::cerr << kTool << ": " << text << '\n';
}

/// For --incremental: the previous output if it exists, reads and was baked with `config`;
/// otherwise nullopt, and a note saying why the bake is a full one.
std::optional<NavFile> loadPrevious(const NavbakeOptions& options, const BakeConfig& config) {
  const fs::path output = options.outputPath;
  std::error_code ec;
  if (!fs::exists(output, ec)) {
    note(options, output.string() + " does not exist yet: full bake");
    return std::nullopt;
  }
  Result<NavFile> previous = readNavFile(output);
  if (!previous.ok()) {
    note(options, "cannot reuse tiles (" + previous.error().message + "): full bake");
    return std::nullopt;
  }
  if (!(previous.value().header.config == config)) {
    note(options, output.string() + " was baked with a different config: full bake");
    return std::nullopt;
  }
  return std::move(previous).value();
}

/// The --stats-json / --json object: the bake's stats plus import and write times and counts.
nlohmann::json statsJson(const bake::BakeResult& result, const bake::ImportStats& imported, double importMs,
                         double bakeWallMs, double writeMs, size_t outputBytes) {
  nlohmann::json json = statsToJson(result.stats);
  json["dropped_triangles"] =
      result.stats.droppedTriangles + imported.droppedNonFinite + imported.droppedDegenerate;
  json["input_triangles"] = imported.trianglesRead;
  json["excluded_triangles"] = imported.excluded;
  json["output_bytes"] = outputBytes;
  // What the importer (assimp) gave up on comes first: faces it dropped, data it ignored.
  nlohmann::json warnings = nlohmann::json::array();
  for (const std::string& warning : imported.warnings) warnings.push_back(warning);
  for (const nlohmann::json& warning : json["warnings"]) warnings.push_back(warning);
  json["warnings"] = warnings;
  nlohmann::json& timings = json["timings_ms"];
  timings["import"] = importMs;
  if (!timings.contains("bake")) timings["bake"] = bakeWallMs;
  timings["write"] = writeMs;
  return json;
}

/// Writes `text` to `path` atomically.
Status writeTextFile(const fs::path& path, const std::string& text) {
  return writeFileAtomic(path, std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

void printSummary(const NavbakeOptions& options, const bake::BakeStats& stats, double totalMs) {
  std::printf("navbake: %s: %d tiles (%d baked, %d reused), %lld polygons, %.1f m2 walkable, %.2f s\n",
              options.outputPath.c_str(), stats.tilesTotal, stats.tilesBaked, stats.tilesReused,
              static_cast<long long>(stats.polygons), stats.walkableAreaM2, totalMs / 1000.0);
}

/// Bakes `mesh` with the progress bar (when stderr is a terminal) and the incremental reuse of
/// `previous`; returns the result and its wall time.
Result<bake::BakeResult> bakeWithProgress(const NavbakeOptions& options, const bake::InputMesh& mesh,
                                          const BakeConfig& config, const NavFile* previous, double& wallMs) {
  ProgressBar progress(!options.quiet && stderrIsTerminal());
  bake::BakeOptions bakeOptions;
  bakeOptions.threads = options.threads;
  bakeOptions.previous = previous;
  bakeOptions.progress = [&progress](int32_t done, int32_t tilesTotal) { progress.update(done, tilesTotal); };
  const Stopwatch clock;
  Result<bake::BakeResult> baked = bake::bakeLevel(mesh, config, bakeOptions);
  progress.finish();
  wallMs = clock.elapsedMs();
  return baked;
}

/// The point graph file of the level's waypoint nodes, sight lines at half the agent height;
/// an error naming the level when it has no waypoint node.
Result<std::string> waypointGraph(const NavbakeOptions& options, const bake::InputMesh& mesh,
                                  const BakeConfig& config) {
  if (mesh.waypoints.empty()) {
    return makeError(ErrorKind::InvalidInput,
                     options.inputPath + ": --graph-out: the level has no waypoint nodes (nodes named waypoint...)");
  }
  bake::WaypointGraphParams params;
  params.liftM = config.agentHeightM * 0.5f;
  Result<std::string> json = bake::waypointGraphJson(mesh, params);
  if (!json.ok()) return namingFile(json.error(), options.inputPath);
  return json;
}

/// Encodes and writes the .nav atomically; returns its size in bytes.
Result<size_t> writeNavFile(const fs::path& path, const bake::BakeResult& baked) {
  Result<std::vector<uint8_t>> bytes = encodeNavFile(baked.header, baked.tiles);
  if (!bytes.ok()) return namingFile(bytes.error(), path);
  if (Status s = writeFileAtomic(path, bytes.value()); !s.ok()) return namingFile(s.error(), path);
  return bytes.value().size();
}

}  // namespace

int runNavbake(const NavbakeOptions& options) {
  const Stopwatch total;
  Result<BakeConfig> config = resolveConfig(options);
  if (!config.ok()) return fail(kTool, config.error());
  if (Status s = checkInputFile(options.inputPath); !s.ok()) return fail(kTool, s.error());
  if (Status s = checkOutputPath(options.outputPath); !s.ok()) return fail(kTool, s.error());
  if (!options.graphOutPath.empty()) {
    if (Status s = checkOutputPath(options.graphOutPath); !s.ok()) return fail(kTool, s.error());
  }
  removeStaleTemporaries(options.outputPath);

  // The allocator policy, and Embree's one-time start beside the import instead of in the bake.
  bake::BakeStartup startup(options.threads, config.value());
  const Stopwatch importClock;
  Result<bake::ImportedLevel> level = bake::importLevel(options.inputPath);
  if (!level.ok()) return fail(kTool, namingFile(level.error(), options.inputPath));
  const double importMs = importClock.elapsedMs();
  startup.finish();

  // The waypoint graph before the bake, so that a level without waypoints fails with nothing written.
  std::optional<std::string> graph;
  if (!options.graphOutPath.empty()) {
    Result<std::string> made = waypointGraph(options, level.value().mesh, config.value());
    if (!made.ok()) return fail(kTool, made.error());
    graph = std::move(made).value();
  }

  std::optional<NavFile> previous;
  if (options.incremental) previous = loadPrevious(options, config.value());
  double bakeWallMs = 0;
  Result<bake::BakeResult> baked =
      bakeWithProgress(options, level.value().mesh, config.value(), previous ? &*previous : nullptr, bakeWallMs);
  if (!baked.ok()) return fail(kTool, namingFile(baked.error(), options.inputPath));

  const Stopwatch writeClock;
  Result<size_t> outputBytes = writeNavFile(options.outputPath, baked.value());
  if (!outputBytes.ok()) return fail(kTool, outputBytes.error());
  if (graph) {
    const std::vector<uint8_t> bytes(graph->begin(), graph->end());
    if (Status s = writeFileAtomic(options.graphOutPath, bytes); !s.ok())
      return fail(kTool, namingFile(s.error(), options.graphOutPath));
  }
  const double writeMs = writeClock.elapsedMs();

  for (const std::string& warning : level.value().stats.warnings) note(options, "warning: " + warning);
  for (const std::string& warning : baked.value().stats.warnings) note(options, "warning: " + warning);
  const nlohmann::json stats =
      statsJson(baked.value(), level.value().stats, importMs, bakeWallMs, writeMs, outputBytes.value());
  if (!options.statsJsonPath.empty()) {
    if (Status s = writeTextFile(options.statsJsonPath, stats.dump(2) + "\n"); !s.ok())
      return fail(kTool, namingFile(s.error(), options.statsJsonPath));
  }
  if (options.json) {
    std::cout << stats.dump(2) << '\n';
  } else if (!options.quiet) {
    printSummary(options, baked.value().stats, total.elapsedMs());
  }
  return kExitOk;
}

}  // namespace nav::cli
