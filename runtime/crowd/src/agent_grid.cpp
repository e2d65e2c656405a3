/// @file agent_grid.cpp
/// The agents' neighbour grid (see agent_grid.h).

#include "agent_grid.h"

#include <algorithm>
#include <cmath>

namespace nav::crowd::detail {
namespace {

/// Most cells the grid holds per agent (the cells grow beyond that).
constexpr double kMaxCellsPerAgent = 4.0;
/// Cells the grid may always hold, whatever the agent count.
constexpr double kMinCells = 64.0;

int32_t clampedCell(float offsetM, float cellSizeM, int32_t cells) {
  const float cell = std::floor(offsetM / cellSizeM);
  if (!(cell >= 0)) return 0;  // also NaN
  return cell >= static_cast<float>(cells - 1) ? cells - 1 : static_cast<int32_t>(cell);
}

}  // namespace

int32_t AgentGrid::cellX(float xM) const { return clampedCell(xM - originXM_, cellSizeM_, cellsX_); }
int32_t AgentGrid::cellZ(float zM) const { return clampedCell(zM - originZM_, cellSizeM_, cellsZ_); }

float AgentGrid::cellSizeFor(size_t count, double areaM2, size_t neighbours, float rangeM) {
  const float largestM = std::max(rangeM * 0.5f, 0.75f);
  if (count == 0 || !(areaM2 > 0)) return largestM;
  const double densityPerM2 = static_cast<double>(count) / areaM2;
  const double nearestM = std::sqrt(static_cast<double>(std::max<size_t>(neighbours, 1)) / (3.14159265 * densityPerM2));
  return std::clamp(static_cast<float>(nearestM * 0.5), 0.75f, largestM);
}

void AgentGrid::build(std::span<const Vec2> positionsM, std::span<const uint8_t> present, size_t neighbours,
                      float rangeM) {
  positionsM_.assign(positionsM.begin(), positionsM.end());
  float minX = INFINITY, minZ = INFINITY, maxX = -INFINITY, maxZ = -INFINITY;
  size_t count = 0;
  for (size_t i = 0; i < positionsM.size(); ++i) {
    if (!present[i]) continue;
    minX = std::min(minX, positionsM[i].x), maxX = std::max(maxX, positionsM[i].x);
    minZ = std::min(minZ, positionsM[i].z), maxZ = std::max(maxZ, positionsM[i].z);
    ++count;
  }
  cellsX_ = cellsZ_ = 0;
  indices_.clear();
  cellStart_.assign(1, 0);
  if (count == 0) return;
  const double spanX = static_cast<double>(maxX) - minX, spanZ = static_cast<double>(maxZ) - minZ;
  cellSizeM_ = cellSizeFor(count, (spanX + 1.0) * (spanZ + 1.0), neighbours, rangeM);
  const double maxCells = std::max(kMinCells, kMaxCellsPerAgent * static_cast<double>(count));
  const double cellsWanted = (spanX / cellSizeM_ + 1) * (spanZ / cellSizeM_ + 1);
  if (cellsWanted > maxCells) cellSizeM_ = static_cast<float>(cellSizeM_ * std::sqrt(cellsWanted / maxCells));
  originXM_ = minX, originZM_ = minZ;
  cellsX_ = static_cast<int32_t>(spanX / cellSizeM_) + 1;
  cellsZ_ = static_cast<int32_t>(spanZ / cellSizeM_) + 1;
  cellStart_.assign(static_cast<size_t>(cellsX_) * static_cast<size_t>(cellsZ_) + 1, 0);
  cellOf_.assign(positionsM.size(), 0);
  for (size_t i = 0; i < positionsM.size(); ++i) {
    if (!present[i]) continue;
    cellOf_[i] = static_cast<uint32_t>(cellZ(positionsM[i].z) * cellsX_ + cellX(positionsM[i].x));
    ++cellStart_[cellOf_[i] + 1];
  }
  for (size_t c = 1; c < cellStart_.size(); ++c) cellStart_[c] += cellStart_[c - 1];
  indices_.resize(count);
  fill_.assign(cellStart_.begin(), cellStart_.end() - 1);
  for (uint32_t i = 0; i < positionsM.size(); ++i) {
    if (present[i]) indices_[fill_[cellOf_[i]]++] = i;
  }
}

void AgentGrid::query(Vec2 centerM, float rangeM, uint32_t self, size_t maxCount, std::vector<uint32_t>& out,
                      Scratch& scratch) const {
  out.clear();
  scratch.clear();
  if (maxCount == 0 || cellsX_ == 0 || !(rangeM >= 0)) return;
  const float rangeSqM2 = rangeM * rangeM * 1.0001f + 1e-6f;  // the sqrt test below decides
  const auto consider = [&](uint32_t index) {
    if (index == self) return;
    const Vec2 p = positionsM_[index];
    const float dx = p.x - centerM.x, dz = p.z - centerM.z;
    const float distanceSqM2 = dx * dx + dz * dz;
    if (distanceSqM2 > rangeSqM2) return;
    const std::pair<float, uint32_t> candidate{std::sqrt(distanceSqM2), index};
    if (candidate.first > rangeM) return;
    if (scratch.size() == maxCount && !(candidate < scratch.back())) return;
    // Insertion into the sorted list of the nearest maxCount (a handful: a linear shift is fastest).
    if (scratch.size() < maxCount) scratch.push_back(candidate);
    size_t k = scratch.size() - 1;
    for (; k > 0 && candidate < scratch[k - 1]; --k) scratch[k] = scratch[k - 1];
    scratch[k] = candidate;
  };
  // Rings of cells round the centre's cell, nearest first; after ring r every agent nearer than
  // the block's nearest edge has been seen, so the search stops once the maxCount-th nearest is
  // nearer than that, or the block holds the whole range.
  const int32_t cx = cellX(centerM.x), cz = cellZ(centerM.z);
  const int32_t maxRing = static_cast<int32_t>(std::ceil(rangeM / cellSizeM_)) + 1;
  for (int32_t ring = 0; ring <= maxRing; ++ring) {
    forEachRingCell(cx, cz, ring, [&](size_t cell) {
      for (uint32_t k = cellStart_[cell]; k < cellStart_[cell + 1]; ++k) consider(indices_[k]);
    });
    const float seenM = std::min(std::min(centerM.x - (originXM_ + static_cast<float>(cx - ring) * cellSizeM_),
                                          originXM_ + static_cast<float>(cx + ring + 1) * cellSizeM_ - centerM.x),
                                 std::min(centerM.z - (originZM_ + static_cast<float>(cz - ring) * cellSizeM_),
                                          originZM_ + static_cast<float>(cz + ring + 1) * cellSizeM_ - centerM.z));
    if (seenM > rangeM || (scratch.size() == maxCount && scratch.back().first < seenM)) break;
  }
  for (const auto& [distanceM, index] : scratch) out.push_back(index);
}

}  // namespace nav::crowd::detail
