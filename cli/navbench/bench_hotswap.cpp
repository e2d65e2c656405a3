/// @file bench_hotswap.cpp
/// `navbench hotswap A.nav --with B.nav [--threads N] [--seconds S] [--json]`: N threads run
/// random path queries (random start and end points, then nearest + A* + straight path through
/// runPathRequest, all on one snapshot) on A for S seconds. During the first half the mesh is at rest; during the
/// second a writer thread swaps the tiles that differ in B in and out (replace, add, remove one
/// tile at a time, B's versions then A's again) as fast as it can. Tiles are decoded and
/// prepared (NavMesh::prepareTile: validated, derived data built) before the clock starts, as a
/// streaming thread would; a swap is the snapshot build and publish. Every response is checked: a status other than ok/partial, or a polygon ref that
/// is not valid in the snapshot the query ran on, counts as failed.
/// JSON (a contract, issue 5): {"queries", "failed", "swaps", "median_us", "p99_us",
/// "p99_us_while_swapping", "swap_p99_us"}; median_us and p99_us are at rest, swap_p99_us is the
/// time of one tile swap; plus "changed_tiles", "threads", "seconds", "swaps_per_s", and
/// "failed_by" (reason -> count: a status name, "invalid_ref", or "random_point_<status>").

#include <nlohmann/json.hpp>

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

/// True when the response is a valid path on the snapshot `query` ran on.
bool responseValid(const runtime::PathResponse& response, const runtime::NavQuery& query) {
  if (response.status != runtime::QueryStatus::Ok && response.status != runtime::QueryStatus::Partial) return false;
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
  return responseValid(response, query) ? "" : "invalid_ref";
}

void readerLoop(const runtime::NavMesh& mesh, uint64_t seed, const std::atomic<int>& phase, ReaderResult& out) {
  runtime::NavQuery query(mesh);
  runtime::PathRequest request;
  uint64_t rng = seed;
  out.restUs.reserve(1u << 20);
  out.swappingUs.reserve(1u << 20);
  for (int current = phase.load(); current < 2; current = phase.load()) {
    // The end points are drawn from the snapshot the path then runs on (runPathRequest keeps
    // the hold and ends it): a point drawn before a swap can lie on an island the new tile no
    // longer has, and "no polygon near the start" would be the right answer, not a failure.
    query.hold();
    const runtime::RandomPoint from = query.findRandomPoint(request.filter, rng);
    const runtime::RandomPoint to = query.findRandomPoint(request.filter, rng);
    if (from.status != runtime::QueryStatus::Ok || to.status != runtime::QueryStatus::Ok) {
      ++out.failed;  // the mesh always holds A's unchanged tiles: a random point must exist
      ++out.failedBy[std::string("random_point_") + runtime::toString(from.status != runtime::QueryStatus::Ok ? from.status : to.status)];
      query.unhold();
      continue;
    }
    request.start = from.point;
    request.end = to.point;
    const auto start = std::chrono::steady_clock::now();
    const runtime::PathResponse response = runtime::runPathRequest(query, request);
    const double us = microsecondsBetween(start, std::chrono::steady_clock::now());
    (current == 0 ? out.restUs : out.swappingUs).push_back(us);
    ++out.queries;
    if (const std::string why = failureOf(response, query); !why.empty()) {
      ++out.failed;
      ++out.failedBy[why];
    }
  }
}

/// Swaps B's versions in and A's back, tile by tile, until phase 2; returns each swap's time.
std::vector<double> writerLoop(runtime::NavMesh& mesh, const std::vector<TileVersions>& tiles,
                               const std::atomic<int>& phase, uint64_t& failedSwaps) {
  std::vector<double> swapUs;
  swapUs.reserve(1u << 20);
  for (bool toB = true; phase.load() < 2; toB = !toB) {
    for (const TileVersions& versions : tiles) {
      const auto start = std::chrono::steady_clock::now();
      const Status status = toB ? swapIn(mesh, versions.key, versions.inB) : swapIn(mesh, versions.key, versions.inA);
      swapUs.push_back(microsecondsBetween(start, std::chrono::steady_clock::now()));
      if (!status.ok()) ++failedSwaps;
    }
  }
  return swapUs;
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

  std::atomic<int> phase{0};  // 0 at rest, 1 swapping, 2 stop
  std::vector<ReaderResult> readers(static_cast<size_t>(options.threads));
  std::vector<std::thread> pool;
  for (size_t i = 0; i < readers.size(); ++i) {
    pool.emplace_back(readerLoop, std::cref(*mesh.value()), 0x9e3779b97f4a7c15ull * (i + 1), std::cref(phase),
                      std::ref(readers[i]));
  }
  const auto half = std::chrono::duration<double>(options.seconds / 2);
  std::this_thread::sleep_for(half);
  phase = 1;
  uint64_t failedSwaps = 0;
  std::vector<double> swapUs;
  std::thread writer([&] { swapUs = writerLoop(*mesh.value(), tiles.value(), phase, failedSwaps); });
  std::this_thread::sleep_for(half);
  phase = 2;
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
                              {"swaps_per_s", static_cast<double>(swaps) / (options.seconds / 2)},
                              {"changed_tiles", tiles.value().size()},
                              {"failed_by", total.failedBy},
                              {"threads", options.threads},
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
  sub->add_option("--seconds", options->seconds, "total time: first half at rest, second half swapping (default 4)")
      ->check(CLI::Range(0.1, 3600.0));
  sub->add_flag("--json", options->json, "print {queries, failed, swaps, median_us, p99_us, p99_us_while_swapping, swap_p99_us}");
  return Subcommand{sub, [options] { return runBenchHotswap(*options); }};
}

}  // namespace nav::cli
