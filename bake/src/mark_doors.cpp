/// @file mark_doors.cpp
/// Door marking (Recast's rcMarkConvexPolyArea idea): after erosion, every walkable span whose
/// cell centre lies inside a door volume's XZ hull and whose floor lies in [volume bottom - agent
/// climb, volume top] gets the door's area id. Regions never join two areas (watershed.cpp), so
/// the door becomes polygons of its own whose outline follows the volume's.

#include <algorithm>
#include <cmath>

#include "door_volumes.h"
#include "raster_stages.h"

namespace nav::bake {
namespace {

/// The cells [first, last] along one axis whose centres may lie in [minM, maxM] (metres from
/// the field's origin), clamped to [0, cellCount).
void cellRange(float minM, float maxM, float cellSizeM, int32_t cellCount, int32_t& first, int32_t& last) {
  first = std::max(0, static_cast<int32_t>(std::floor(minM / cellSizeM - 0.5f)));
  last = std::min(cellCount - 1, static_cast<int32_t>(std::ceil(maxM / cellSizeM - 0.5f)));
}

void markOneDoor(CompactHeightfield& field, const DoorVolume& door, float climbM) {
  float minX = door.hullXZ[0].x, maxX = minX, minZ = door.hullXZ[0].z, maxZ = minZ;
  for (const PointXZ& p : door.hullXZ) {
    minX = std::min(minX, p.x), maxX = std::max(maxX, p.x);
    minZ = std::min(minZ, p.z), maxZ = std::max(maxZ, p.z);
  }
  int32_t x0 = 0, x1 = 0, z0 = 0, z1 = 0;
  cellRange(minX - field.origin.x, maxX - field.origin.x, field.cellSizeM, field.width, x0, x1);
  cellRange(minZ - field.origin.z, maxZ - field.origin.z, field.cellSizeM, field.depth, z0, z1);
  const float lowestFloorM = door.minY - climbM;
  for (int32_t cz = z0; cz <= z1; ++cz) {
    const float centreZ = field.origin.z + (static_cast<float>(cz) + 0.5f) * field.cellSizeM;
    for (int32_t cx = x0; cx <= x1; ++cx) {
      const float centreX = field.origin.x + (static_cast<float>(cx) + 0.5f) * field.cellSizeM;
      if (!insideConvexXZ(door.hullXZ, centreX, centreZ)) continue;
      const CompactCell& cell = field.cells[static_cast<size_t>(field.cellIndex(cx, cz))];
      for (uint32_t s = cell.firstSpan; s < cell.firstSpan + cell.spanCount; ++s) {
        const float floorM = field.origin.y + static_cast<float>(field.spans[s].floorY) * field.cellHeightM;
        if (field.areas[s] != kAreaNull && floorM >= lowestFloorM && floorM <= door.maxY) field.areas[s] = door.areaId;
      }
    }
  }
}

}  // namespace

void markDoorVolumes(CompactHeightfield& field, std::span<const DoorVolume> doors, std::span<const uint32_t> doorIds,
                     float climbM) {
  for (const uint32_t d : doorIds) {
    if (doors[d].hullXZ.size() >= 3) markOneDoor(field, doors[d], climbM);
  }
}

}  // namespace nav::bake
