/// @file crowd_report.cpp
/// navbench crowd's measurements, JSON report and replay file (see crowd_report.h).

#include "crowd_report.h"

#include <algorithm>
#include <cmath>

#include "latency_stats.h"
#include "nav/crowd/crowd_metrics.h"

namespace nav::cli {

namespace {

double maxOf(const std::vector<double>& values) {
  return values.empty() ? 0 : *std::max_element(values.begin(), values.end());
}

}  // namespace

bool withinRadius(const Vec3& feetM, const Vec3& goalM, float radiusM) {
  return std::hypot(feetM.x - goalM.x, feetM.z - goalM.z) <= radiusM;
}

void measureOverlapsInto(const std::vector<crowd::AgentView>& views, CrowdRunStats& stats) {
  const crowd::OverlapMeasure overlap = crowd::measureOverlaps(views, kCrowdOverlapThresholdM);
  stats.overlaps += overlap.pairsOverThreshold;
  stats.maxPenetrationM = std::max(stats.maxPenetrationM, overlap.maxPenetrationM);
}

float settledRadiusM(const std::vector<crowd::AgentView>& views) {
  float radiusM = 0;
  for (const crowd::AgentView& v : views)
    radiusM = std::max(radiusM, std::hypot(v.feetM.x, v.feetM.z) + v.params.radiusM);
  return radiusM;
}

nlohmann::ordered_json crowdResultJson(const BenchCrowdOptions& options, const CrowdRunResult& run) {
  const CrowdRunStats& stats = run.stats;
  std::vector<double> tickMs = stats.tickMs;  // percentile() sorts its argument
  std::vector<double> arrivalTimesS = stats.arrivalTimesS;
  nlohmann::ordered_json out = {{"scenario", options.scenario},
                                {"agents", options.agents},
                                {"ticks", options.ticks},
                                {"threads", options.engine == "detour" ? 1 : options.threads},
                                {"dt", options.dtS},
                                {"ms_per_tick_median", percentile(tickMs, 0.5)},
                                {"ms_per_tick_p95", percentile(tickMs, 0.95)},
                                {"ms_per_tick_max", maxOf(stats.tickMs)},
                                {"arrived", stats.arrivalTimesS.size()},
                                {"arrival_time_s_median", percentile(arrivalTimesS, 0.5)},
                                {"arrival_time_s_max", maxOf(stats.arrivalTimesS)},
                                {"overlaps", stats.overlaps},
                                {"max_penetration_m", stats.maxPenetrationM},
                                {"max_off_mesh_m", stats.maxOffMeshM},
                                {"agents_without_path", stats.agentsWithoutPath},
                                {"path_latency_ticks_max", stats.pathLatencyTicksMax},
                                {"repaths", stats.repaths},
                                {"density_repaths", stats.densityRepaths},
                                {"settled_radius_m", nullptr},
                                {"threads_requested", options.threads},
                                {"density", !options.noDensity},
                                {"seed", options.seed},
                                {"engine", options.engine},
                                {"paths", options.engine == "detour" ? "detour" : options.paths},
                                {"path_threads", options.paths == "service" && options.engine != "detour"
                                                     ? (options.pathThreads > 0 ? options.pathThreads : options.threads)
                                                     : 0},
                                {"fast_paths", options.fastPaths},
                                {"arrived_within_radius", stats.tripsWithinRadius}};
  if (options.scenario == "convergence") out["settled_radius_m"] = settledRadiusM(run.last);
  for (const auto& [key, value] : stats.engineFields.items()) out[key] = value;
  return out;
}

std::string crowdSummaryLine(const BenchCrowdOptions& options, const nlohmann::ordered_json& report) {
  char line[512];
  std::snprintf(line, sizeof line,
                "%s, %d agents, %d ticks (%s): %.3f ms/tick median, %.3f p95; %zu arrived; %llu overlaps (>2 cm), "
                "deepest %.3f m; farthest off the mesh %.3f m",
                options.scenario.c_str(), options.agents, options.ticks, options.engine.c_str(),
                report["ms_per_tick_median"].get<double>(), report["ms_per_tick_p95"].get<double>(),
                report["arrived"].get<size_t>(), static_cast<unsigned long long>(report["overlaps"].get<uint64_t>()),
                report["max_penetration_m"].get<double>(), report["max_off_mesh_m"].get<double>());
  return line;
}

ReplayWriter::~ReplayWriter() { close(); }

bool ReplayWriter::open(const std::string& path, const BenchCrowdOptions& options) {
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr) return false;
  std::fprintf(file_, "{\"scenario\": \"%s\", \"agents\": %d, \"ticks\": %d, \"dt\": %.9g,\n \"frames\": [",
               options.scenario.c_str(), options.agents, options.ticks, options.dtS);
  return true;
}

void ReplayWriter::frame(const std::vector<crowd::AgentView>& views) {
  if (file_ == nullptr) return;
  std::fprintf(file_, "%s\n  [", frames_++ == 0 ? "" : ",");
  for (size_t i = 0; i < views.size(); ++i) {
    const crowd::AgentView& v = views[i];
    std::fprintf(file_, "%s[%.4f, %.4f, %.4f, %.4f, \"%s\"]", i == 0 ? "" : ", ", v.feetM.x, v.feetM.y, v.feetM.z,
                 v.headingRad, crowd::toString(v.state));
  }
  std::fputs("]", file_);
}

bool ReplayWriter::close() {
  if (file_ == nullptr) return true;
  std::fputs("\n ]\n}\n", file_);
  const bool ok = std::ferror(file_) == 0;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  return ok && closed;
}

}  // namespace nav::cli
