#pragma once
/// @file crowd_metrics.h
/// Measurements of a crowd between ticks, for tests and benchmarks: how deep agents overlap and
/// how far a feet point is from the mesh surface.
///
/// Threading: measureOverlaps is a pure function; offMeshDistanceM uses the caller's NavQuery.

#include <cstdint>
#include <vector>

#include "nav/crowd/crowd.h"
#include "nav/runtime/nav_query.h"

namespace nav::crowd {

/// The overlaps of a set of agents at one moment.
struct OverlapMeasure {
  float maxPenetrationM = 0;        ///< deepest pair overlap (sum of radii - centre distance, XZ), >= 0, metres
  uint32_t pairsOverThreshold = 0;  ///< pairs overlapping by more than the threshold
};

/// The pair overlaps of `views` (discs in XZ), counting pairs deeper than `thresholdM`. A sweep
/// along x: O(N log N + pairs within reach).
OverlapMeasure measureOverlaps(const std::vector<AgentView>& views, float thresholdM);

/// The distance from `feetM` to the nearest polygon surface within +-1 m on each axis, metres;
/// 1e9 when no polygon is that close.
float offMeshDistanceM(runtime::NavQuery& query, const Vec3& feetM);

}  // namespace nav::crowd
