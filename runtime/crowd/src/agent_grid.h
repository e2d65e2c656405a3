#pragma once
/// @file agent_grid.h
/// A uniform grid of agent positions in XZ for neighbour queries. Built from scratch each time
/// it is needed; cells are found by binary search in a sorted array (no hashing, so the order of
/// every result is deterministic). Threading: const queries are safe from any thread.

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "nav/crowd/avoidance.h"

namespace nav::crowd::detail {

/// Agent indices bucketed by grid cell.
class AgentGrid {
 public:
  /// Buckets `positionsM[i]` (index i) into square cells of `cellSizeM` (> 0).
  void build(std::span<const Vec2> positionsM, std::span<const uint8_t> present, float cellSizeM);
  /// Indices of the agents within `rangeM` of `centerM` (centre to centre), except `self`,
  /// nearest first, ties by index, at most `maxCount`.
  void query(Vec2 centerM, float rangeM, uint32_t self, size_t maxCount, std::vector<uint32_t>& out) const;

 private:
  int64_t cellOf(Vec2 pointM) const;
  std::vector<std::pair<int64_t, uint32_t>> entries_;  // (cell key, agent index), sorted
  std::vector<Vec2> positionsM_;
  float cellSizeM_ = 1.0f;
  mutable std::vector<std::pair<float, uint32_t>> scratch_;
};

}  // namespace nav::crowd::detail
