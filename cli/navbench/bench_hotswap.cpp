/// @file bench_hotswap.cpp
/// `navbench hotswap A.nav --with B.nav [--threads N] [--seconds S] [--phase-ms P]
/// [--swaps-per-s R] [--writer-nice K] [--json]` (R > 0 rate-limits the writer; K is the writer
/// thread's nice value, 19 by default: background priority, as a game's streaming thread runs;
/// K = 0 runs it at the readers' priority):
/// N threads run random path queries (random start and end points, then nearest + A* +
/// straight path through runPathRequest, all on one snapshot) on A for S seconds. Rest and
/// swapping phases of P ms alternate (after a 100 ms warm-up), so both are measured on the same
/// machine state: at rest the writer sleeps; while swapping it swaps the tiles that differ in B
/// in and out (replace, add, remove one tile at a time, B's versions then A's again) as fast as
/// it can. Tiles are decoded and prepared (NavMesh::prepareTile: validated, derived data built)
/// before the clock starts, as a streaming thread would; a swap is the snapshot build and
/// publish. A query is timed in the phase it started and ended in. Every response is checked: a
/// status other than ok/partial, or a polygon ref that is not valid in the snapshot the query
/// ran on, counts as failed.
/// JSON (a contract: keys may be added, never renamed or dropped; docs/benchmarks.md, "Hot
/// swap"): {"queries", "failed", "swaps", "median_us", "p99_us", "p99_us_while_swapping",
/// "swap_p99_us"}; median_us and p99_us are at rest, swap_p99_us is the time of one tile swap;
/// plus "changed_tiles", "threads", "seconds", "swaps_per_s", and
/// "failed_by" (reason -> count: a status name, "invalid_ref", or "random_point_<status>").

#include <nlohmann/json.hpp>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <memory>
#include <thread>

#include "commands.h"
#include "latency_stats.h"
#include "nav/format/container.h"
#include "nav/runtime/nav_mesh.h"
#include "nav/runtime/nav_query.h"
#include "nav/runtime/path_request.h"

namespace nav::cli {

namespace {

constexpr const char* kTool = "navbench";

struct BenchHotswapOptions {
  std::string pathA;
  std::string pathB;
  int threads = 2;
  double seconds = 4.0;
  double phaseMs = 250;  // rest and swapping alternate in phases this long
  double swapsPerS = 0;  // 0: the writer swaps as fast as it can; else at most this often
  int writerNice = 19;   // nice value of the writer thread (19: background priority, 0: the readers')
  bool json = false;
};

/// One tile position that differs between A and B: its prepared tile in each (absent: nullopt).
struct TileVersions {
  runtime::TileKey key;
  std::optional<runtime::PreparedTile> inA, inB;
};

/// Tile `index` of `file`, decoded, validated and prepared for the runtime.
Result<runtime::PreparedTile> loadTile(const NavFile& file, size_t index, const std::string& name) {
  Result<TileData> tile = file.loadTile(index);
  if (!tile.ok()) return makeError(tile.error().kind, name + ": " + tile.error().message);
  Result<runtime::PreparedTile> prepared = runtime::NavMesh::prepareTile(std::move(tile).value(), file.tiles[index].contentHash);
  if (!prepared.ok()) return makeError(prepared.error().kind, name + ": " + prepared.error().message);
  return prepared;
}

/// Every (x, z, layer) whose content hash differs between A and B, or that only one of them has.
Result<std::vector<TileVersions>> differingTiles(const NavFile& a, const NavFile& b, const BenchHotswapOptions& o) {
  std::vector<TileVersions> differ;
  for (size_t i = 0; i < b.tiles.size(); ++i) {
    const TileRecord& record = b.tiles[i];
    const int64_t inA = a.findTile(record.x, record.z, record.layer);
    if (inA >= 0 && a.tiles[static_cast<size_t>(inA)].contentHash == record.contentHash) continue;
    TileVersions versions{{record.x, record.z, record.layer}, std::nullopt, std::nullopt};
    Result<runtime::PreparedTile> tileB = loadTile(b, i, o.pathB);
    if (!tileB.ok()) return tileB.error();
    versions.inB = std::move(tileB.value());
    if (inA >= 0) {
      Result<runtime::PreparedTile> tileA = loadTile(a, static_cast<size_t>(inA), o.pathA);
      if (!tileA.ok()) return tileA.error();
      versions.inA = std::move(tileA.value());
    }
    differ.push_back(std::move(versions));
  }
  for (size_t i = 0; i < a.tiles.size(); ++i) {
    const TileRecord& record = a.tiles[i];
    if (b.findTile(record.x, record.z, record.layer) >= 0) continue;
    Result<runtime::PreparedTile> tileA = loadTile(a, i, o.pathA);
    if (!tileA.ok()) return tileA.error();
    differ.push_back({{record.x, record.z, record.layer}, std::move(tileA.value()), std::nullopt});
  }
  return differ;
}

/// Puts `tile` (or no tile) at `key`.
Status swapIn(runtime::NavMesh& mesh, const runtime::TileKey& key, const std::optional<runtime::PreparedTile>& tile) {
  if (tile) return mesh.replaceTile(*tile);
  return mesh.removeTile(key.x, key.z, key.layer);
}

/// True when every polygon ref of the response is valid in the snapshot `query` ran on.
bool refsValid(const runtime::PathResponse& response, const runtime::NavQuery& query) {
  const runtime::Snapshot& snapshot = *query.snapshot();
  for (runtime::PolyRef ref : response.corridor) {
    if (!snapshot.isValid(ref)) return false;
  }
  for (runtime::PolyRef ref : response.polys) {
    if (!snapshot.isValid(ref)) return false;
  }
  return true;
}

/// What one reader thread measured.
struct ReaderResult {
  std::vector<double> restUs, swappingUs;
  uint64_t queries = 0, failed = 0;
  std::map<std::string, uint64_t> failedBy;  // reason -> count ("random_point", a status, "invalid_ref")
};

/// Why `response` failed, or "" when it is a valid path on the snapshot `query` ran on.
std::string failureOf(const runtime::PathResponse& response, const runtime::NavQuery& query) {
  if (response.status != runtime::QueryStatus::Ok && response.status != runtime::QueryStatus::Partial) {
    return runtime::toString(response.status);
  }
  return refsValid(response, query) ? "" : "invalid_ref";
}

/// The benchmark's phases: a short warm-up, then rest and swapping alternate until stop.
enum Phase : int { kWarmUp = 0, kRest = 1, kSwapping = 2, kStop = 3 };

void readerLoop(const runtime::NavMesh& mesh, uint64_t seed, const std::atomic<int>& phase, ReaderResult& out) {
  runtime::NavQuery query(mesh);
  runtime::PathRequest request;
  uint64_t rng = seed;
  out.restUs.reserve(1u << 20);
  out.swappingUs.reserve(1u << 20);
  for (int current = phase.load(); current != kStop; current = phase.load()) {
    // The end points are drawn from the snapshot the path then runs on (the hold lasts the
    // iteration): a point drawn before a swap can lie on an island the new tile no longer has,
    // and "no polygon near the start" would be the right answer, not a failure.
    const runtime::SnapshotHold hold(query);
    const runtime::RandomPoint from = query.findRandomPoint(request.filter, rng);
    const runtime::RandomPoint to = query.findRandomPoint(request.filter, rng);
    if (from.status != runtime::QueryStatus::Ok || to.status != runtime::QueryStatus::Ok) {
      ++out.failed;  // the mesh always holds A's unchanged tiles: a random point must exist
      ++out.failedBy[std::string("random_point_") +
                     runtime::toString(from.status != runtime::QueryStatus::Ok ? from.status : to.status)];
      continue;
    }
    request.start = from.point;
    request.end = to.point;
    const auto start = std::chrono::steady_clock::now();
    const runtime::PathResponse response = runtime::runPathRequest(query, request);
    const double us = microsecondsBetween(start, std::chrono::steady_clock::now());
    // A query is timed in the phase it started and ended in; one spanning a phase change (or in
    // the warm-up) is checked but not timed.
    if (current != kWarmUp && phase.load() == current) (current == kRest ? out.restUs : out.swappingUs).push_back(us);
    ++out.queries;
    if (const std::string why = failureOf(response, query); !why.empty()) {
      ++out.failed;
      ++out.failedBy[why];
    }
  }
}

/// Swaps B's versions in and A's back, tile by tile, as fast as it can while the phase is
/// kSwapping (it sleeps in the other phases, waking only on a phase change) until kStop;
/// returns each swap's time.
std::vector<double> writerLoop(runtime::NavMesh& mesh, const std::vector<TileVersions>& tiles,
                               const std::atomic<int>& phase, double swapsPerS, uint64_t& failedSwaps) {
  std::vector<double> swapUs;
  swapUs.reserve(1u << 22);
  const auto interval = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(swapsPerS > 0 ? 1.0 / swapsPerS : 0.0));
  auto next = std::chrono::steady_clock::now();
  for (bool toB = true;; toB = !toB) {
    for (const TileVersions& versions : tiles) {
      for (int now = phase.load(); now != kSwapping; now = phase.load()) {
        if (now == kStop) return swapUs;
        phase.wait(now);
      }
      if (swapsPerS > 0) {  // rate-limited: the next swap's slot (slots missed at rest are skipped)
        next = std::max(next + interval, std::chrono::steady_clock::now() - interval);
        std::this_thread::sleep_until(next);
      }
      const auto start = std::chrono::steady_clock::now();
      const Status status = toB ? swapIn(mesh, versions.key, versions.inB) : swapIn(mesh, versions.key, versions.inA);
      swapUs.push_back(microsecondsBetween(start, std::chrono::steady_clock::now()));
      if (!status.ok()) ++failedSwaps;
    }
  }
}

/// Sets the phase and wakes the writer.
void enter(std::atomic<int>& phase, Phase next) {
  phase.store(next);
  phase.notify_all();
}

int runBenchHotswap(const BenchHotswapOptions& options) {
  Result<NavFile> fileA = readNavFile(options.pathA);
  if (!fileA.ok()) return fail(kTool, fileA.error());
  Result<NavFile> fileB = readNavFile(options.pathB);
  if (!fileB.ok()) return fail(kTool, fileB.error());
  Result<std::vector<TileVersions>> tiles = differingTiles(fileA.value(), fileB.value(), options);
  if (!tiles.ok()) return fail(kTool, tiles.error());
  if (tiles.value().empty()) {
    return fail(kTool, makeError(ErrorKind::InvalidInput, options.pathB + ": has the same tiles as " + options.pathA +
                                                              ", nothing to swap"));
  }
  Result<std::unique_ptr<runtime::NavMesh>> mesh = runtime::NavMesh::fromNavFile(fileA.value());
  if (!mesh.ok()) return fail(kTool, mesh.error());

  std::atomic<int> phase{kWarmUp};
  std::vector<ReaderResult> readers(static_cast<size_t>(options.threads));
  std::vector<std::thread> pool;
  for (size_t i = 0; i < readers.size(); ++i) {
    pool.emplace_back(readerLoop, std::cref(*mesh.value()), 0x9e3779b97f4a7c15ull * (i + 1), std::cref(phase),
                      std::ref(readers[i]));
  }
  uint64_t failedSwaps = 0;
  std::vector<double> swapUs;
  std::thread writer([&] {
    // Linux applies a nice value per thread (by thread id); 0 leaves the default priority.
    if (options.writerNice != 0) (void)setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), options.writerNice);
    swapUs = writerLoop(*mesh.value(), tiles.value(), phase, options.swapsPerS, failedSwaps);
  });
  // Rest and swapping alternate, so both see the same machine (clock, caches, neighbours' load).
  const auto phaseLength = std::chrono::duration<double, std::milli>(options.phaseMs);
  const auto cycles = std::max<int64_t>(1, std::llround(options.seconds * 1000 / (2 * options.phaseMs)));
  std::this_thread::sleep_for(std::min(phaseLength, std::chrono::duration<double, std::milli>(100)));
  for (int64_t cycle = 0; cycle < cycles; ++cycle) {
    enter(phase, kRest);
    std::this_thread::sleep_for(phaseLength);
    enter(phase, kSwapping);
    std::this_thread::sleep_for(phaseLength);
  }
  const double swappingSeconds = static_cast<double>(cycles) * options.phaseMs / 1000;
  enter(phase, kStop);
  writer.join();
  for (std::thread& t : pool) t.join();

  ReaderResult total;
  for (ReaderResult& r : readers) {
    total.queries += r.queries;
    total.failed += r.failed;
    for (const auto& [why, count] : r.failedBy) total.failedBy[why] += count;
    total.restUs.insert(total.restUs.end(), r.restUs.begin(), r.restUs.end());
    total.swappingUs.insert(total.swappingUs.end(), r.swappingUs.begin(), r.swappingUs.end());
  }
  const size_t swaps = swapUs.size();
  if (failedSwaps != 0) total.failedBy["swap_status"] = failedSwaps;
  const nlohmann::json out = {{"queries", total.queries},
                              {"failed", total.failed + failedSwaps},
                              {"swaps", swaps},
                              {"median_us", percentile(total.restUs, 0.5)},
                              {"p99_us", percentile(total.restUs, 0.99)},
                              {"p99_us_while_swapping", percentile(total.swappingUs, 0.99)},
                              {"swap_p99_us", percentile(swapUs, 0.99)},
                              {"swaps_per_s", static_cast<double>(swaps) / swappingSeconds},
                              {"changed_tiles", tiles.value().size()},
                              {"failed_by", total.failedBy},
                              {"threads", options.threads},
                              {"swaps_per_s_limit", options.swapsPerS},
                              {"phase_ms", options.phaseMs},
                              {"writer_nice", options.writerNice},
                              {"seconds", options.seconds}};
  if (options.json) {
    std::cout << out.dump(2) << '\n';
  } else {
    std::printf("%llu queries (%llu failed), %zu swaps; p99 %.2f us at rest, %.2f us while swapping\n",
                static_cast<unsigned long long>(total.queries), static_cast<unsigned long long>(out["failed"].get<uint64_t>()),
                swaps, out["p99_us"].get<double>(), out["p99_us_while_swapping"].get<double>());
  }
  return kExitOk;
}

}  // namespace

Subcommand addBenchHotswap(CLI::App& app) {
  auto options = std::make_shared<BenchHotswapOptions>();
  CLI::App* sub = app.add_subcommand("hotswap", "query A while a writer swaps in and out the tiles that differ in B");
  sub->add_option("A", options->pathA, ".nav file the queries run on")->required()->check(CLI::ExistingFile);
  sub->add_option("--with", options->pathB, ".nav file whose differing tiles are swapped in and out")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--threads", options->threads, "query threads (default 2)")->check(CLI::Range(1, 256));
  sub->add_option("--seconds", options->seconds, "total time: half at rest, half swapping, in alternating phases (default 4)")
      ->check(CLI::Range(0.1, 3600.0));
  sub->add_option("--swaps-per-s", options->swapsPerS, "rate-limit the writer to this many swaps a second (default 0: as fast as it can)")
      ->check(CLI::Range(0.0, 1e9));
  sub->add_option("--writer-nice", options->writerNice,
                  "nice value of the writer thread, 0 .. 19 (default 19: a background streaming thread; 0: the readers' priority)")
      ->check(CLI::Range(0, 19));
  sub->add_option("--phase-ms", options->phaseMs, "length of each rest and each swapping phase, ms (default 250)")
      ->check(CLI::Range(1.0, 600000.0));
  sub->add_flag("--json", options->json, "print {queries, failed, swaps, median_us, p99_us, p99_us_while_swapping, swap_p99_us}");
  return Subcommand{sub, [options] { return runBenchHotswap(*options); }};
}

}  // namespace nav::cli
