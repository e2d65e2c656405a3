/// @file separation.cpp
/// The overlap projection after the moves: every pair overlapping by more than
/// CrowdConfig::separationSlackM is pushed apart until it touches, each agent moving half along
/// the line between their centres, clamped on the mesh (a surface move, so a wall can stop one
/// of them). An iteration finds the overlapping pairs on the pool (read-only) among each agent's
/// neighbour candidates of pass 1 (the nearest 18 within 5 m hold every disc that can touch
/// it), sorts them by (i, j) and pushes them in that order on the caller's thread, each push
/// applied at once (Gauss-Seidel, the overlap measured again when the pair's turn comes); a few
/// iterations a tick. Deterministic whatever the thread count.

#include <algorithm>
#include <cmath>

#include "crowd_impl.h"
#include "surface_move.h"
#include "vec2_math.h"

namespace nav::crowd {
namespace {

/// Overlap of two discs at `a` and `b` whose radii sum to `radiusSumM`, metres (< 0: apart).
float overlapM(Vec2 a, Vec2 b, float radiusSumM) {
  const float dx = b.x - a.x, dz = b.z - a.z;
  return radiusSumM - std::sqrt(dx * dx + dz * dz);
}

}  // namespace

void Crowd::Impl::separate(CrowdStats& stats) {
  WorkerScratch& caller = *workers[0];
  for (uint32_t iteration = 0; iteration < config.separationIterations; ++iteration) {
    for (size_t i = 0; i < agents.size(); ++i) positions[i] = xz(agents[i].feetM);
    for (auto& scratch : workers) scratch->overlapPairs.clear(), scratch->deepestOverlapM = 0;
    forEachAgent([&](CrowdAgent&, uint32_t i, WorkerScratch& scratch) { findOverlaps(i, scratch); });
    overlapPairs.clear();
    for (auto& scratch : workers) {
      overlapPairs.insert(overlapPairs.end(), scratch->overlapPairs.begin(), scratch->overlapPairs.end());
      if (iteration == 0)
        stats.maxOverlapBeforeSeparationM = std::max(stats.maxOverlapBeforeSeparationM, scratch->deepestOverlapM);
    }
    if (overlapPairs.empty()) break;
    std::sort(overlapPairs.begin(), overlapPairs.end());
    overlapPairs.erase(std::unique(overlapPairs.begin(), overlapPairs.end()), overlapPairs.end());
    runtime::SnapshotHold hold(caller.query);
    for (const auto& [i, j] : overlapPairs) {
      if (pushApart(i, j, caller)) ++stats.separatedPairs;
    }
  }
}

void Crowd::Impl::findOverlaps(uint32_t i, WorkerScratch& scratch) {
  const float radiusM = agents[i].params.radiusM;
  for (uint32_t j : agents[i].neighbourSlots) {
    if (!present[j]) continue;
    const float depthM = overlapM(positions[i], positions[j], radiusM + agents[j].params.radiusM);
    scratch.deepestOverlapM = std::max(scratch.deepestOverlapM, depthM);
    if (depthM > config.separationSlackM) scratch.overlapPairs.emplace_back(std::min(i, j), std::max(i, j));
  }
}

bool Crowd::Impl::pushApart(uint32_t i, uint32_t j, WorkerScratch& scratch) {
  CrowdAgent& a = agents[i];
  CrowdAgent& b = agents[j];
  const float dx = b.feetM.x - a.feetM.x, dz = b.feetM.z - a.feetM.z;
  const float distanceM = std::sqrt(dx * dx + dz * dz);
  const float depthM = overlapM(xz(a.feetM), xz(b.feetM), a.params.radiusM + b.params.radiusM);
  if (depthM <= config.separationSlackM) return false;
  const float nx = distanceM > 1e-6f ? dx / distanceM : 1.0f, nz = distanceM > 1e-6f ? dz / distanceM : 0.0f;
  const float halfM = depthM * 0.5f;
  for (auto [agent, sign] : {std::pair{&a, -1.0f}, std::pair{&b, 1.0f}}) {
    const Vec3 goalM{agent->feetM.x + sign * nx * halfM, agent->feetM.y, agent->feetM.z + sign * nz * halfM};
    const detail::SurfacePosition moved =
        detail::moveOnSurface(scratch.query, agent->moveFilter, agent->poly, agent->feetM, goalM, scratch.crossed);
    if (!moved.ok) continue;
    agent->feetM = moved.pointM;
    agent->poly = moved.poly;
  }
  return true;
}

}  // namespace nav::crowd
