/// @file separation.cpp
/// The overlap projection after the moves: every pair overlapping by more than
/// CrowdConfig::separationSlackM is pushed apart until it touches, each agent moving half along
/// the line between their centres, clamped on the mesh (a surface move, so a wall can stop one
/// of them). Pairs are taken in index order (i < j) and each push applies at once
/// (Gauss-Seidel), a few iterations a tick: deterministic.

#include <algorithm>
#include <cmath>

#include "crowd_impl.h"
#include "surface_move.h"

namespace nav::crowd {
namespace {

Vec2 xz(const Vec3& v) { return {v.x, v.z}; }

}  // namespace

void Crowd::Impl::separate(CrowdStats& stats) {
  float maxRadiusM = 0;
  for (const CrowdAgent& agent : agents) {
    if (agent.alive) maxRadiusM = std::max(maxRadiusM, agent.params.radiusM);
  }
  for (uint32_t iteration = 0; iteration < config.separationIterations; ++iteration) {
    rebuildGrid();
    bool pushed = false;
    for (uint32_t i = 0; i < agents.size(); ++i) {
      if (!agents[i].alive) continue;
      const float rangeM = agents[i].params.radiusM + maxRadiusM + config.separationSlackM;
      grid.query(xz(agents[i].feetM), rangeM + 0.5f, i, agents.size(), neighbourIndices);
      std::sort(neighbourIndices.begin(), neighbourIndices.end());
      for (uint32_t j : neighbourIndices) {
        if (j <= i) continue;
        CrowdAgent& a = agents[i];
        CrowdAgent& b = agents[j];
        const float dx = b.feetM.x - a.feetM.x, dz = b.feetM.z - a.feetM.z;
        const float distanceM = std::sqrt(dx * dx + dz * dz);
        const float overlapM = a.params.radiusM + b.params.radiusM - distanceM;
        if (iteration == 0) stats.maxOverlapBeforeSeparationM = std::max(stats.maxOverlapBeforeSeparationM, overlapM);
        if (overlapM <= config.separationSlackM) continue;
        const float nx = distanceM > 1e-6f ? dx / distanceM : 1.0f, nz = distanceM > 1e-6f ? dz / distanceM : 0.0f;
        const float halfM = overlapM * 0.5f;
        for (auto [agent, sign] : {std::pair{&a, -1.0f}, std::pair{&b, 1.0f}}) {
          const Vec3 goalM{agent->feetM.x + sign * nx * halfM, agent->feetM.y, agent->feetM.z + sign * nz * halfM};
          const detail::SurfacePosition moved =
              detail::moveOnSurface(query, agent->params.filter, agent->poly, agent->feetM, goalM, crossed);
          if (!moved.ok) continue;
          agent->feetM = moved.pointM;
          agent->poly = moved.poly;
        }
        ++stats.separatedPairs;
        pushed = true;
      }
    }
    if (!pushed) break;
  }
}

}  // namespace nav::crowd
