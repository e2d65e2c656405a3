/// @file bench_query.cpp
/// `navbench query FILE.nav --pairs PAIRS [--threads N] [--repeat R] [--json]`: the speed of one
/// path query - nearest polygon of both points, A* over polygons and the straight path - over
/// every pair of PAIRS, R times, on N threads sharing one NavMesh (each with its own NavQuery
/// and reused buffers). Loading and a warm-up pass on every thread come before the clock starts;
/// the timed part does no I/O. JSON (a contract: keys may be added, never renamed or dropped;
/// docs/benchmarks.md, "Query"): {"queries", "threads", "median_us", "p99_us", "queries_per_s"},
/// plus "pairs", "repeat" and "complete" (pairs whose path reached the end polygon, from the
/// warm-up pass).

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdio>
#include <iostream>
#include <latch>
#include <memory>
#include <thread>

#include "commands.h"
#include "latency_stats.h"
#include "nav/format/container.h"
#include "nav/runtime/nav_mesh.h"
#include "nav/runtime/nav_query.h"
#include "query_pairs.h"

namespace nav::cli {

namespace {

constexpr const char* kTool = "navbench";

struct BenchQueryOptions {
  std::string path;
  std::string pairsPath;
  int threads = 1;
  int repeat = 5;
  bool json = false;
  bool optimal = false;
};

/// One thread's query context and buffers, reused for every query.
struct QueryKernel {
  explicit QueryKernel(const runtime::NavMesh& mesh) : query(mesh) {}

  /// Nearest polygons, A*, straight path for one pair; true when the path reached the end polygon.
  bool run(const QueryPair& pair) {
    const runtime::NearestPoly from = query.findNearestPoly(pair.start, filter);
    const runtime::NearestPoly to = query.findNearestPoly(pair.end, filter);
    if (from.status != runtime::QueryStatus::Ok || to.status != runtime::QueryStatus::Ok) return false;
    const runtime::PathResult path = query.findPath(from.ref, to.ref, from.point, to.point, filter, corridor, options);
    if (!runtime::hasResult(path.status) || corridor.empty()) return false;
    query.findStraightPath(from.point, to.point, corridor, corners);  // clamps the end onto the last polygon
    return path.complete();
  }

  runtime::NavQuery query;
  runtime::QueryFilter filter;
  runtime::PathOptions options;  // optimal from --optimal
  std::vector<runtime::PolyRef> corridor;
  std::vector<runtime::PathCorner> corners;
};

int runBenchQuery(const BenchQueryOptions& options) {
  Result<std::vector<QueryPair>> pairsRead = readQueryPairs(options.pairsPath);
  if (!pairsRead.ok()) return fail(kTool, pairsRead.error());
  Result<NavFile> file = readNavFile(options.path);
  if (!file.ok()) return fail(kTool, file.error());
  Result<std::unique_ptr<runtime::NavMesh>> mesh = runtime::NavMesh::fromNavFile(file.value());
  if (!mesh.ok()) return fail(kTool, mesh.error());

  const std::vector<QueryPair>& pairs = pairsRead.value();
  const size_t threads = static_cast<size_t>(options.threads);
  const size_t total = pairs.size() * static_cast<size_t>(options.repeat);
  std::vector<std::vector<double>> latenciesUs(threads);
  std::atomic<size_t> next{0}, complete{0};
  std::latch warmedUp(static_cast<std::ptrdiff_t>(threads) + 1), go(1);

  auto worker = [&](size_t index) {
    QueryKernel kernel(*mesh.value());
    kernel.options.optimal = options.optimal;
    size_t completed = 0;
    for (const QueryPair& pair : pairs) completed += kernel.run(pair) ? 1 : 0;  // warm-up, untimed
    if (index == 0) complete = completed;
    latenciesUs[index].reserve(total);
    warmedUp.count_down();
    go.wait();
    for (size_t i = next++; i < total; i = next++) {
      const auto start = std::chrono::steady_clock::now();
      kernel.run(pairs[i % pairs.size()]);
      latenciesUs[index].push_back(microsecondsBetween(start, std::chrono::steady_clock::now()));
    }
  };
  std::vector<std::thread> pool;
  for (size_t i = 0; i < threads; ++i) pool.emplace_back(worker, i);
  warmedUp.arrive_and_wait();
  const auto wallStart = std::chrono::steady_clock::now();
  go.count_down();
  for (std::thread& t : pool) t.join();
  const double wallUs = microsecondsBetween(wallStart, std::chrono::steady_clock::now());

  std::vector<double> all;
  for (const auto& perThread : latenciesUs) all.insert(all.end(), perThread.begin(), perThread.end());
  const double p99 = percentile(all, 0.99), median = percentile(all, 0.5);
  const nlohmann::json out = {{"queries", total},
                              {"threads", threads},
                              {"median_us", median},
                              {"p99_us", p99},
                              {"queries_per_s", wallUs > 0 ? static_cast<double>(total) * 1e6 / wallUs : 0.0},
                              {"pairs", pairs.size()},
                              {"repeat", options.repeat},
                              {"complete", complete.load()}};
  if (options.json) {
    std::cout << out.dump(2) << '\n';
  } else {
    std::printf("%zu queries on %zu threads: median %.2f us, p99 %.2f us, %.0f queries/s\n", total, threads,
                median, p99, out["queries_per_s"].get<double>());
  }
  return kExitOk;
}

}  // namespace

Subcommand addBenchQuery(CLI::App& app) {
  auto options = std::make_shared<BenchQueryOptions>();
  CLI::App* sub = app.add_subcommand("query", "time nearest + path + straight path for every pair of a PAIRS file");
  sub->add_option("FILE", options->path, ".nav file to query")->required()->check(CLI::ExistingFile);
  sub->add_option("--pairs", options->pairsPath, "file with one query a line: sx sy sz ex ey ez (metres)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--threads", options->threads, "query threads sharing the mesh (default 1)")->check(CLI::Range(1, 256));
  sub->add_option("--repeat", options->repeat, "passes over the pairs (default 5)")->check(CLI::Range(1, 100000));
  sub->add_flag("--optimal", options->optimal,
                "time the optimal any-angle search (PathOptions::optimal) instead of A*");
  sub->add_flag("--json", options->json, "print {queries, threads, median_us, p99_us, queries_per_s} on stdout");
  return Subcommand{sub, [options] { return runBenchQuery(*options); }};
}

}  // namespace nav::cli
