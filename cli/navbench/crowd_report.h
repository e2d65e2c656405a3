#pragma once
/// @file crowd_report.h
/// What `navbench crowd` measures and prints, shared by its two engines (the navbake Crowd in
/// bench_crowd.cpp, DetourCrowd in detour_crowd.h): the run's options, the per-tick
/// measurements, the JSON report (a contract: keys may be added, never renamed or dropped;
/// docs/crowd.md, "navbench crowd") and the replay file.
///
/// Threading: plain data and functions; a ReplayWriter is used from one thread.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "nav/crowd/crowd.h"

namespace nav::cli {

/// The engine names of `--engine`, the default first.
inline const std::vector<std::string> kCrowdEngines = {"navbake", "detour"};

/// A (pair, tick) whose overlap is deeper than this counts in `overlaps`, metres.
inline constexpr float kCrowdOverlapThresholdM = 0.02f;

/// What `navbench crowd` was asked to run.
struct BenchCrowdOptions {
  std::string path;                ///< the .nav
  std::string scenario;            ///< one of kCrowdScenarios
  std::string engine = "navbake";  ///< one of kCrowdEngines
  std::string levelPath;           ///< the level's geometry (.glb), for --engine detour
  int agents = 0;                  ///< number of agents
  int ticks = 600;                 ///< ticks to run
  double dtS = 1.0 / 30.0;         ///< tick, seconds
  int threads = 0;                 ///< --threads; 0 = the machine's cores
  std::string paths = "inline";    ///< --paths: "inline" (in the crowd's passes) or "service" (a QueryService)
  int pathThreads = 0;             ///< --path-threads: the service's workers; 0 = as --threads
  bool fastPaths = false;          ///< --fast-paths: responses applied when ready (not deterministic)
  uint64_t seed = 1;               ///< seed of the random scenario
  bool noDensity = false;          ///< --no-density
  std::string replayPath;          ///< --replay-out, empty: none
  bool json = false;               ///< --json
};

/// What a run measured, whichever engine ran it.
struct CrowdRunStats {
  std::vector<double> tickMs;         ///< wall time of each tick's update, ms
  std::vector<double> arrivalTimesS;  ///< time from goal to arrival of each finished trip, s
  uint64_t tripsWithinRadius = 0;     ///< trips whose agent came within its radius of the goal (XZ)
  uint64_t overlaps = 0;              ///< (pair, tick) deeper than kCrowdOverlapThresholdM
  float maxPenetrationM = 0;          ///< deepest pair overlap at the end of any tick, metres
  float maxOffMeshM = 0;              ///< farthest feet point from the mesh at the end of any tick, metres
  int pathLatencyTicksMax = 0;        ///< most ticks an agent waited for the path of a new goal
  uint64_t repaths = 0;               ///< path plans that were not the first of a goal (nor density re-paths)
  uint64_t densityRepaths = 0;        ///< density-triggered re-paths (CrowdStats::densityRepaths)
  uint64_t agentsWithoutPath = 0;     ///< agents never given a path, at the end
  nlohmann::ordered_json engineFields = nlohmann::ordered_json::object();  ///< keys of one engine only
};

/// A run's measurements and the agents at the end of its last tick.
struct CrowdRunResult {
  CrowdRunStats stats;                 ///< what was measured
  std::vector<crowd::AgentView> last;  ///< the agents after the last tick, in scenario order
};

/// True when `feetM` lies within `radiusM` of `goalM` in XZ (a trip counted in arrived_within_radius).
bool withinRadius(const Vec3& feetM, const Vec3& goalM, float radiusM);

/// Adds the overlaps of `views` (one tick's end) to `stats`.
void measureOverlapsInto(const std::vector<crowd::AgentView>& views, CrowdRunStats& stats);

/// The radius round the origin that holds every disc of `views`, metres.
float settledRadiusM(const std::vector<crowd::AgentView>& views);

/// The JSON report of a run (docs/crowd.md, "JSON fields").
nlohmann::ordered_json crowdResultJson(const BenchCrowdOptions& options, const CrowdRunResult& run);

/// The one-line summary printed without --json.
std::string crowdSummaryLine(const BenchCrowdOptions& options, const nlohmann::ordered_json& report);

/// Streams the replay file: one frame a tick, each agent as [x, y, z, heading_rad, state].
class ReplayWriter {
 public:
  ReplayWriter() = default;
  ReplayWriter(const ReplayWriter&) = delete;
  ReplayWriter& operator=(const ReplayWriter&) = delete;
  ~ReplayWriter();
  /// Creates `path` and writes the header; false when it cannot be created.
  bool open(const std::string& path, const BenchCrowdOptions& options);
  /// Appends one tick's agents (nothing when not open).
  void frame(const std::vector<crowd::AgentView>& views);
  /// Finishes the file; false when a write failed (true when it was never opened).
  bool close();

 private:
  std::FILE* file_ = nullptr;
  int frames_ = 0;
};

}  // namespace nav::cli
