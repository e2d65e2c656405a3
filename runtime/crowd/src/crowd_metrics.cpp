/// @file crowd_metrics.cpp
/// Overlap and off-mesh measurements (see crowd_metrics.h).

#include "nav/crowd/crowd_metrics.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace nav::crowd {

namespace {

/// The indices of `views` sorted by x (ties by index).
std::vector<size_t> orderByX(const std::vector<AgentView>& views) {
  std::vector<size_t> order(views.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return views[a].feetM.x < views[b].feetM.x || (views[a].feetM.x == views[b].feetM.x && a < b);
  });
  return order;
}

}  // namespace

OverlapMeasure measureOverlaps(const std::vector<AgentView>& views, float thresholdM) {
  OverlapMeasure measure;
  float maxRadiusM = 0;
  for (const AgentView& view : views) maxRadiusM = std::max(maxRadiusM, view.params.radiusM);
  const std::vector<size_t> order = orderByX(views);
  for (size_t i = 0; i < order.size(); ++i) {
    const AgentView& a = views[order[i]];
    const float reachM = a.params.radiusM + maxRadiusM;
    for (size_t j = i + 1; j < order.size(); ++j) {
      const AgentView& b = views[order[j]];
      const float dx = b.feetM.x - a.feetM.x, dz = b.feetM.z - a.feetM.z;
      if (dx > reachM) break;
      const float overlapM = a.params.radiusM + b.params.radiusM - std::sqrt(dx * dx + dz * dz);
      measure.maxPenetrationM = std::max(measure.maxPenetrationM, overlapM);
      if (overlapM > thresholdM) ++measure.pairsOverThreshold;
    }
  }
  return measure;
}

float offMeshDistanceM(runtime::NavQuery& query, const Vec3& feetM) {
  const runtime::NearestPoly nearest = query.findNearestPoly(feetM, {1, 1, 1}, {});
  if (nearest.status != runtime::QueryStatus::Ok) return 1e9f;
  return std::hypot(nearest.point.x - feetM.x, nearest.point.y - feetM.y, nearest.point.z - feetM.z);
}

}  // namespace nav::crowd
