#pragma once
/// @file latency_stats.h
/// Percentiles of per-query latencies for the runtime benchmarks (bench_query, bench_hotswap).
///
/// Threading: pure functions over the caller's vectors.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace nav::cli {

/// The nearest-rank `fraction` percentile (0.5 = median, 0.99 = p99) of `values`; 0 when empty.
/// Sorts `values`.
inline double percentile(std::vector<double>& values, double fraction) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const double rank = std::ceil(fraction * static_cast<double>(values.size()));
  const size_t index = static_cast<size_t>(std::clamp(rank, 1.0, static_cast<double>(values.size()))) - 1;
  return values[index];
}

/// Microseconds between two steady_clock points.
inline double microsecondsBetween(std::chrono::steady_clock::time_point from,
                                  std::chrono::steady_clock::time_point to) {
  return std::chrono::duration<double, std::micro>(to - from).count();
}

}  // namespace nav::cli
