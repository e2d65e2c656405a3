/// @file bench_bake.cpp
/// `navbench bake LEVEL [--preset paper|default|recast-demo] [--threads N] [--tile-size CELLS] [--repeat R] [--json]`:
/// imports the level once, then bakes it R times and reports the median wall time of the bake
/// (import excluded), of its process CPU time ("bake_cpu_ms", all threads: on a busy machine the
/// uncontended cost), of the slowest single tile ("slowest_tile_ms": with "scene" in the timings,
/// the part of the bake more threads cannot shorten) and of every per-stage timing. When a Recast reference for the
/// level exists (../reference/<level>_<preset>.json beside the level's folder, or --reference),
/// its solo bake time, polygon count and walkable area are reported beside ours. With `--recast`,
/// Recast/Detour's solo bake (Debian's librecast-dev, recast_solo.h) runs on the same imported
/// triangles R times too, each run right after one of ours, and "recast_local" reports it: the
/// side-by-side figure on this machine ("bake_ms" / its "solo_bake_ms" is "ratio").

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>

#include <sys/resource.h>

#include "commands.h"
#include "config_json.h"
#include "nav/bake/bake.h"
#include "nav/bake/import.h"
#include "nav/bake/process_memory.h"
#include "nav/format/config_fields.h"
#include "recast_solo.h"

namespace nav::cli {

namespace {

namespace fs = std::filesystem;
constexpr const char* kTool = "navbench";

struct BenchBakeOptions {
  std::string levelPath;
  std::string preset = "recast-demo";
  std::string referencePath;  // empty: look beside the level
  int threads = 0;
  int tileSizeCells = 0;  // 0: the preset's
  int repeat = 3;
  bool json = false;
  bool recast = false;  // also run Recast/Detour's solo bake, interleaved with ours
  bool recastFirst = false;   // in each repeat, Recast's bake before ours (its first run is then the cold one)
  bool plainProcess = false;  // skip navbake's allocator policy and Embree warm-up (process_memory.h)
};

/// One bake's measurements.
struct BakeSample {
  double bakeMs = 0;
  double cpuMs = 0;  // process CPU time (all threads): the uncontended cost on a busy machine
  std::map<std::string, double> timingsMs;
  double slowestTileMs = 0;  // the longest single tile: the floor of a many-threaded bake
  long pageFaults = 0;       // the process's minor page faults during the bake
};

/// The process's minor page faults so far (first touches of memory pages).
long minorPageFaults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

double median(std::vector<double> values) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const size_t mid = values.size() / 2;
  return values.size() % 2 == 1 ? values[mid] : 0.5 * (values[mid - 1] + values[mid]);
}

/// The Recast reference JSON for this level and preset, or nullopt when there is none.
std::optional<nlohmann::json> loadReference(const BenchBakeOptions& options) {
  fs::path path = options.referencePath;
  if (path.empty()) {
    const std::string config = options.preset == "recast-demo" ? "recastdemo" : "paper";
    const fs::path level = options.levelPath;
    path = level.parent_path().parent_path() / "reference" / (level.stem().string() + "_" + config + ".json");
  }
  std::ifstream in(path);
  if (!in) return std::nullopt;
  nlohmann::json parsed = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (parsed.is_discarded() || !parsed.contains("detour")) return std::nullopt;
  return parsed;
}

/// The median over samples of bake_ms and of every stage timing.
nlohmann::json medianTimings(const std::vector<BakeSample>& samples) {
  std::map<std::string, std::vector<double>> byStage;
  for (const BakeSample& sample : samples) {
    for (const auto& [stage, ms] : sample.timingsMs) byStage[stage].push_back(ms);
  }
  nlohmann::json timings = nlohmann::json::object();
  for (const auto& [stage, values] : byStage) timings[stage] = median(values);
  return timings;
}

void addReferenceFields(nlohmann::json& out, const std::optional<nlohmann::json>& reference) {
  if (!reference) return;
  const nlohmann::json& detour = (*reference)["detour"];
  if (detour.contains("solo_bake_ms")) out["recast_solo_bake_ms"] = detour["solo_bake_ms"];
  if (detour.contains("polygons")) out["recast_polygons"] = detour["polygons"];
  if (detour.contains("walkable_area_xz_m2")) out["recast_walkable_area_m2"] = detour["walkable_area_xz_m2"];
}

/// The "recast_local" object: Recast's solo bake on this machine, median and best of the runs,
/// and our bake time as a ratio of it (median to median, best to best).
nlohmann::json recastLocalJson(const std::vector<RecastSoloResult>& runs, const std::vector<double>& oursMs) {
  std::vector<double> ms;
  std::map<std::string, std::vector<double>> byStage;
  for (const RecastSoloResult& run : runs) {
    ms.push_back(run.bakeMs);
    for (const auto& [stage, stageMs] : run.timingsMs) byStage[stage].push_back(stageMs);
  }
  nlohmann::json stages = nlohmann::json::object();
  for (const auto& [stage, values] : byStage) stages[stage] = median(values);
  const double soloMs = median(ms);
  const double soloMinMs = *std::min_element(ms.begin(), ms.end());
  const RecastSoloResult& last = runs.back();
  return {{"library", recastLibrary()},
          {"solo_bake_ms", soloMs},
          {"solo_bake_ms_min", soloMinMs},
          {"polygons", last.polygons},
          {"walkable_area_m2", last.walkableAreaM2},
          {"walkable_radius_cells", last.walkableRadiusCells},
          {"walkable_climb_cells", last.walkableClimbCells},
          {"max_edge_len_cells", last.maxEdgeLenCells},
          {"timings_ms", stages},
          {"ratio", median(oursMs) / soloMs},
          {"ratio_min", *std::min_element(oursMs.begin(), oursMs.end()) / soloMinMs}};
}

int runBenchBake(const BenchBakeOptions& options) {
  Result<BakeConfig> config = presetByName(options.preset);
  if (!config.ok()) return fail(kTool, config.error());
  if (options.tileSizeCells > 0) config.value().tileSizeCells = options.tileSizeCells;
  // As navbake does, unless --plain-process: the allocator policy, the warm-up beside the import.
  std::optional<bake::BakeStartup> startup;
  if (!options.plainProcess) startup.emplace(options.threads, config.value());
  const auto importStart = std::chrono::steady_clock::now();
  Result<bake::ImportedLevel> level = bake::importLevel(options.levelPath);
  if (!level.ok()) return fail(kTool, level.error());
  const double importMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - importStart).count();
  if (startup) startup->finish();

  bake::BakeOptions bakeOptions;
  bakeOptions.threads = options.threads;
  if (options.recast && !recastAvailable()) {
    return fail(kTool, bakeRecastSolo(level.value().mesh, config.value()).error());
  }
  std::vector<BakeSample> samples;
  std::vector<RecastSoloResult> recastRuns;
  std::optional<bake::BakeStats> lastStats;
  const auto runRecast = [&]() -> Status {
    Result<RecastSoloResult> recast = bakeRecastSolo(level.value().mesh, config.value());
    if (!recast.ok()) return recast.error();
    recastRuns.push_back(recast.value());
    return {};
  };
  for (int run = 0; run < options.repeat; ++run) {
    if (options.recast && options.recastFirst) {
      if (Status s = runRecast(); !s.ok()) return fail(kTool, s.error());
    }
    const long faultsBefore = minorPageFaults();
    const std::clock_t cpuStart = std::clock();
    const auto start = std::chrono::steady_clock::now();
    Result<bake::BakeResult> baked = bake::bakeLevel(level.value().mesh, config.value(), bakeOptions);
    const double wallMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const double cpuMs = 1000.0 * static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
    const long faults = minorPageFaults() - faultsBefore;
    if (!baked.ok()) return fail(kTool, baked.error());
    samples.push_back({wallMs, cpuMs, baked.value().stats.timingsMs, baked.value().stats.slowestTileMs, faults});
    lastStats = baked.value().stats;
    if (options.recast && !options.recastFirst) {
      if (Status s = runRecast(); !s.ok()) return fail(kTool, s.error());
    }
  }

  std::vector<double> bakeMs, cpuMs, slowestTileMs, pageFaults;
  for (const BakeSample& sample : samples) {
    pageFaults.push_back(static_cast<double>(sample.pageFaults));
    bakeMs.push_back(sample.bakeMs);
    cpuMs.push_back(sample.cpuMs);
    slowestTileMs.push_back(sample.slowestTileMs);
  }
  nlohmann::json out = {{"level", fs::path(options.levelPath).stem().string()},
                        {"preset", options.preset},
                        {"threads", lastStats->threads},
                        {"tile_size_cells", config.value().tileSizeCells},
                        {"repeat", options.repeat},
                        {"triangles", level.value().mesh.triangleCount()},
                        {"tiles", lastStats->tilesTotal},
                        {"polygons", lastStats->polygons},
                        {"walkable_area_m2", lastStats->walkableAreaM2},
                        {"import_ms", importMs},
                        {"bake_ms", median(bakeMs)},
                        {"bake_cpu_ms", median(cpuMs)},
                        {"slowest_tile_ms", median(slowestTileMs)},
                        {"timings_ms", medianTimings(samples)}};
  addReferenceFields(out, loadReference(options));
  out["bake_ms_min"] = *std::min_element(bakeMs.begin(), bakeMs.end());
  // The first bake is the one navbake runs: its memory is the least warm.
  out["first_bake_ms"] = samples.front().bakeMs;
  out["first_bake_page_faults"] = samples.front().pageFaults;
  out["page_faults"] = median(pageFaults);
  out["process_setup"] = options.plainProcess ? "plain" : "navbake";
  if (!recastRuns.empty()) {
    out["recast_local"] = recastLocalJson(recastRuns, bakeMs);
    out["recast_local"]["first_solo_bake_ms"] = recastRuns.front().bakeMs;
    out["recast_local"]["ran_first"] = options.recastFirst;
  }
  if (options.json) {
    std::cout << out.dump(2) << '\n';
  } else {
    std::printf("%s (%s, %d threads): bake %.1f ms median of %d, %lld polygons, %.1f m2\n",
                out["level"].get<std::string>().c_str(), options.preset.c_str(), lastStats->threads,
                median(bakeMs), options.repeat, static_cast<long long>(lastStats->polygons),
                lastStats->walkableAreaM2);
    if (out.contains("recast_local")) {
      const nlohmann::json& recast = out["recast_local"];
      std::printf("  Recast solo here (%s): %.1f ms median, %lld polygons, %.1f m2; ours is %.2fx of it (best runs %.2fx)\n",
                  recast["library"].get<std::string>().c_str(), recast["solo_bake_ms"].get<double>(),
                  static_cast<long long>(recast["polygons"].get<int64_t>()), recast["walkable_area_m2"].get<double>(),
                  recast["ratio"].get<double>(), recast["ratio_min"].get<double>());
    }
  }
  return kExitOk;
}

}  // namespace

Subcommand addBenchBake(CLI::App& app) {
  auto options = std::make_shared<BenchBakeOptions>();
  CLI::App* sub = app.add_subcommand("bake", "bake a level repeatedly; median wall time and per-stage times");
  sub->add_option("LEVEL", options->levelPath, "level file to bake")->required()->check(CLI::ExistingFile);
  sub->add_option("--preset", options->preset, "paper (also called default) or recast-demo (used when not given)")
      ->check(CLI::IsMember(presetNames()));
  sub->add_option("--threads", options->threads, "worker threads; 0 = every core (default)")->check(CLI::Range(0, 1024));
  const ConfigField& tileSize = configField(&BakeConfig::tileSizeCells);
  sub->add_option("--tile-size", options->tileSizeCells, "tile size, cells (default: the preset's)")
      ->check(CLI::Range(static_cast<int>(tileSize.minValue), static_cast<int>(tileSize.maxValue)));
  sub->add_option("--repeat", options->repeat, "bakes to take the median of (default 3)")->check(CLI::Range(1, 1000));
  sub->add_option("--reference", options->referencePath,
                  "Recast reference JSON (default: ../reference/<level>_<preset>.json beside the level's folder)");
  sub->add_flag("--json", options->json, "print the result as JSON on stdout");
  sub->add_flag("--recast", options->recast,
                "also run Recast/Detour's solo bake (librecast-dev) on the same triangles, each run after one of ours");
  sub->add_flag("--recast-first", options->recastFirst,
                "with --recast: each Recast run before ours instead of after (its first run is then the process's first bake)");
  sub->add_flag("--plain-process", options->plainProcess,
                "skip navbake's allocator policy and Embree warm-up (nav/bake/process_memory.h), to measure what they save");
  return Subcommand{sub, [options] { return runBenchBake(*options); }};
}

}  // namespace nav::cli
