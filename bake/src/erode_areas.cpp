/// @file erode_areas.cpp
/// Erosion of the walkable area by the agent radius (Recast's rcErodeWalkableArea idea): spans
/// on the boundary of the walkable area (a missing link or a non-walkable neighbour) are at
/// distance 0, a chamfer transform spreads the distance inwards, and every span nearer than the
/// radius is made non-walkable. Area ids themselves come from the triangles (voxelize.cpp).

#include <limits>

#include "raster_stages.h"

namespace nav::bake {
namespace {

constexpr uint16_t kFar = std::numeric_limits<uint16_t>::max() - 8;

bool onWalkableBoundary(const CompactHeightfield& field, uint32_t s) {
  if (field.areas[s] == kAreaNull) return true;
  for (const int32_t a : field.linkedSpans[s]) {
    if (a < 0 || field.areas[a] == kAreaNull) return true;
  }
  return false;
}

}  // namespace

void erodeWalkableArea(CompactHeightfield& field, int32_t radiusCells) {
  if (radiusCells <= 0) return;
  std::vector<uint16_t> distances(field.spans.size(), kFar);
  for (uint32_t s = 0; s < distances.size(); ++s) {
    if (onWalkableBoundary(field, s)) distances[s] = 0;
  }
  chamferDistances(field, distances);
  const int64_t threshold = int64_t{radiusCells} * 2;  // 2 distance units per cell
  for (size_t s = 0; s < field.spans.size(); ++s) {
    if (distances[s] < threshold) field.areas[s] = kAreaNull;
  }
}

}  // namespace nav::bake
