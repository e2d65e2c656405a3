/// @file span_filters.cpp
/// The three solid-heightfield filters of Recast's pipeline (rcFilterLowHangingWalkableObstacles,
/// rcFilterLedgeSpans, rcFilterWalkableLowHeightSpans), written over SolidHeightfield columns.
/// Heights are in cell heights; "free space" of a span runs from its top to the next span's bottom.

#include <algorithm>
#include <cstdlib>
#include <limits>

#include "raster_stages.h"

namespace nav::bake {
namespace {

/// Treated as "no solid above": far above any quantized height.
constexpr int32_t kOpenSky = std::numeric_limits<int32_t>::max() / 4;

int32_t ceilingAbove(std::span<const SolidSpan> column, size_t i) {
  return i + 1 < column.size() ? column[i + 1].minY : kOpenSky;
}

/// Lowest floor step from `floorY` into neighbour `column` that an agent fits through, and the
/// range of neighbour floors within climb; neighbours outside the field count as a drop.
struct NeighbourDrop {
  int32_t lowestStep = kOpenSky;  ///< min (neighbour floor - floorY) over passable gaps
  int32_t reachableMin = 0;       ///< lowest reachable neighbour floor
  int32_t reachableMax = 0;       ///< highest reachable neighbour floor
};

void measureNeighbour(std::span<const SolidSpan> neighbour, int32_t floorY, int32_t ceilingY,
                      int32_t heightCells, int32_t climbCells, NeighbourDrop& drop) {
  // The gap below the neighbour's lowest span: treated as a floor just below the drop limit.
  const int32_t firstCeiling = neighbour.empty() ? kOpenSky : neighbour[0].minY;
  const int32_t belowFloor = -climbCells;
  if (std::min(ceilingY, firstCeiling) - std::max(floorY, belowFloor) > heightCells) {
    drop.lowestStep = std::min(drop.lowestStep, belowFloor - floorY);
  }
  for (size_t j = 0; j < neighbour.size(); ++j) {
    const int32_t neighbourFloor = neighbour[j].maxY;
    // Floors rise with j: from here on no gap leaves the agent its height below ceilingY.
    if (neighbourFloor >= ceilingY - heightCells) break;
    const int32_t neighbourCeiling = ceilingAbove(neighbour, j);
    if (std::min(ceilingY, neighbourCeiling) - std::max(floorY, neighbourFloor) <= heightCells) continue;
    drop.lowestStep = std::min(drop.lowestStep, neighbourFloor - floorY);
    if (std::abs(neighbourFloor - floorY) <= climbCells) {
      drop.reachableMin = std::min(drop.reachableMin, neighbourFloor);
      drop.reachableMax = std::max(drop.reachableMax, neighbourFloor);
    }
  }
}

bool isLedge(const SolidHeightfield& field, int32_t cx, int32_t cz, std::span<const SolidSpan> column, size_t i,
             int32_t heightCells, int32_t climbCells) {
  const int32_t floorY = column[i].maxY;
  const int32_t ceilingY = ceilingAbove(column, i);
  NeighbourDrop drop;
  drop.reachableMin = drop.reachableMax = floorY;
  for (int dir = 0; dir < 4; ++dir) {
    const int32_t nx = cx + kDirOffsetX[dir], nz = cz + kDirOffsetZ[dir];
    if (nx < 0 || nz < 0 || nx >= field.width || nz >= field.depth) {
      drop.lowestStep = std::min(drop.lowestStep, -climbCells - floorY);
    } else {
      measureNeighbour(field.column(nx, nz), floorY, ceilingY, heightCells, climbCells, drop);
    }
    if (drop.lowestStep < -climbCells) return true;  // a drop: the other neighbours cannot undo it
  }
  return drop.lowestStep < -climbCells || drop.reachableMax - drop.reachableMin > climbCells;
}

}  // namespace

void filterLowHangingObstacles(SolidHeightfield& field, int32_t climbCells) {
  for (int32_t cz = 0; cz < field.depth; ++cz) {
    for (int32_t cx = 0; cx < field.width; ++cx) {
      std::span<SolidSpan> column = field.column(cx, cz);
      bool previousWalkable = false;
      uint8_t previousArea = kAreaNull;
      int32_t previousTop = 0;
      for (SolidSpan& span : column) {
        const bool walkable = span.area != kAreaNull;  // before this filter changed it
        if (!walkable && previousWalkable && std::abs(span.maxY - previousTop) <= climbCells) {
          span.area = previousArea;
        }
        previousWalkable = walkable;
        previousArea = span.area;
        previousTop = span.maxY;
      }
    }
  }
}

void filterLedgeSpans(SolidHeightfield& field, int32_t heightCells, int32_t climbCells) {
  for (int32_t cz = 0; cz < field.depth; ++cz) {
    for (int32_t cx = 0; cx < field.width; ++cx) {
      std::span<SolidSpan> column = field.column(cx, cz);
      for (size_t i = 0; i < column.size(); ++i) {
        if (column[i].area == kAreaNull) continue;
        if (isLedge(field, cx, cz, column, i, heightCells, climbCells)) column[i].area = kAreaNull;
      }
    }
  }
}

void filterLowHeightSpans(SolidHeightfield& field, int32_t heightCells) {
  for (int32_t cz = 0; cz < field.depth; ++cz) {
    for (int32_t cx = 0; cx < field.width; ++cx) {
      std::span<SolidSpan> column = field.column(cx, cz);
      for (size_t i = 0; i < column.size(); ++i) {
        if (ceilingAbove(column, i) - column[i].maxY < heightCells) column[i].area = kAreaNull;
      }
    }
  }
}

}  // namespace nav::bake
