/// @file agent_grid.cpp
/// The agents' neighbour grid (see agent_grid.h).

#include "agent_grid.h"

#include <algorithm>
#include <cmath>

namespace nav::crowd::detail {
namespace {

int64_t cellKey(int64_t cx, int64_t cz) { return (cx << 32) ^ (cz & 0xffffffffll); }
int64_t cellCoord(float valueM, float cellSizeM) {
  return static_cast<int64_t>(std::floor(std::clamp(valueM / cellSizeM, -1e9f, 1e9f)));
}

}  // namespace

int64_t AgentGrid::cellOf(Vec2 pointM) const {
  return cellKey(cellCoord(pointM.x, cellSizeM_), cellCoord(pointM.z, cellSizeM_));
}

void AgentGrid::build(std::span<const Vec2> positionsM, std::span<const uint8_t> present, float cellSizeM) {
  cellSizeM_ = cellSizeM > 0 ? cellSizeM : 1.0f;
  positionsM_.assign(positionsM.begin(), positionsM.end());
  entries_.clear();
  for (uint32_t i = 0; i < positionsM.size(); ++i) {
    if (present[i]) entries_.emplace_back(cellOf(positionsM[i]), i);
  }
  std::sort(entries_.begin(), entries_.end());
}

void AgentGrid::query(Vec2 centerM, float rangeM, uint32_t self, size_t maxCount, std::vector<uint32_t>& out) const {
  out.clear();
  scratch_.clear();
  const int64_t x0 = cellCoord(centerM.x - rangeM, cellSizeM_), x1 = cellCoord(centerM.x + rangeM, cellSizeM_);
  const int64_t z0 = cellCoord(centerM.z - rangeM, cellSizeM_), z1 = cellCoord(centerM.z + rangeM, cellSizeM_);
  for (int64_t cx = x0; cx <= x1; ++cx) {
    for (int64_t cz = z0; cz <= z1; ++cz) {
      const int64_t key = cellKey(cx, cz);
      auto it = std::lower_bound(entries_.begin(), entries_.end(), std::pair<int64_t, uint32_t>{key, 0});
      for (; it != entries_.end() && it->first == key; ++it) {
        if (it->second == self) continue;
        const Vec2 p = positionsM_[it->second];
        const float dx = p.x - centerM.x, dz = p.z - centerM.z;
        const float distanceM = std::sqrt(dx * dx + dz * dz);
        if (distanceM <= rangeM) scratch_.emplace_back(distanceM, it->second);
      }
    }
  }
  std::sort(scratch_.begin(), scratch_.end());
  if (scratch_.size() > maxCount) scratch_.resize(maxCount);
  for (const auto& [distanceM, index] : scratch_) out.push_back(index);
}

}  // namespace nav::crowd::detail
