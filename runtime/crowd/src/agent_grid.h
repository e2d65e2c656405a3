#pragma once
/// @file agent_grid.h
/// A uniform grid of agent positions in XZ for neighbour queries, rebuilt from scratch when
/// needed: a counting sort of the agents into the cells of their bounding box (each cell's
/// agents in index order), so every result's order is deterministic.
/// Threading: build() from one thread; const queries are safe from any number of threads at
/// once (each with its own scratch).

#include <cmath>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "nav/crowd/avoidance.h"

namespace nav::crowd::detail {

/// Agent indices bucketed by grid cell.
class AgentGrid {
 public:
  /// Scratch of one query(): (distance, index) candidates.
  using Scratch = std::vector<std::pair<float, uint32_t>>;

  /// Buckets `positionsM[i]` (index i, where present[i] != 0) into square cells sized for
  /// queries of the `neighbours` nearest within `rangeM`: half the expected distance of the
  /// neighbours-th nearest at the agents' mean density over their bounding box, within
  /// [0.75 m, rangeM / 2], so that a query searches about two rings of cells; the cells grow
  /// when the bounding box would need more than a few cells an agent. The cell size changes only
  /// how much a query searches, never what it returns.
  void build(std::span<const Vec2> positionsM, std::span<const uint8_t> present, size_t neighbours, float rangeM);
  /// Indices of the agents within `rangeM` of `centerM` (centre to centre), except `self`,
  /// nearest first, ties by index, at most `maxCount`. Searches rings of cells outwards and
  /// stops as soon as no unseen agent can be nearer than the maxCount-th found.
  void query(Vec2 centerM, float rangeM, uint32_t self, size_t maxCount, std::vector<uint32_t>& out,
             Scratch& scratch) const;

 private:
  static float cellSizeFor(size_t count, double areaM2, size_t neighbours, float rangeM);
  int32_t cellX(float xM) const;
  int32_t cellZ(float zM) const;
  /// Calls fn(cell) for the cells of the grid whose Chebyshev distance from (cx, cz) is `ring`.
  template <class Fn>
  void forEachRingCell(int32_t cx, int32_t cz, int32_t ring, Fn&& fn) const;

  std::vector<Vec2> positionsM_;
  std::vector<uint32_t> cellStart_;  // cellsX_ * cellsZ_ + 1 offsets into indices_
  std::vector<uint32_t> indices_;    // agent indices, by cell then index
  std::vector<uint32_t> cellOf_;     // build() scratch: each agent's cell
  std::vector<uint32_t> fill_;       // build() scratch: next free entry of each cell
  float originXM_ = 0, originZM_ = 0;
  float cellSizeM_ = 1.0f;
  int32_t cellsX_ = 0, cellsZ_ = 0;
};

template <class Fn>
void AgentGrid::forEachRingCell(int32_t cx, int32_t cz, int32_t ring, Fn&& fn) const {
  const auto visit = [&](int32_t x, int32_t z) {
    if (x >= 0 && x < cellsX_ && z >= 0 && z < cellsZ_)
      fn(static_cast<size_t>(z) * static_cast<size_t>(cellsX_) + static_cast<size_t>(x));
  };
  if (ring == 0) return visit(cx, cz);
  for (int32_t x = cx - ring; x <= cx + ring; ++x) visit(x, cz - ring), visit(x, cz + ring);
  for (int32_t z = cz - ring + 1; z <= cz + ring - 1; ++z) visit(cx - ring, z), visit(cx + ring, z);
}

}  // namespace nav::crowd::detail
