/// @file span_filters.cpp
/// The three solid-heightfield filters of Recast's pipeline (rcFilterLowHangingWalkableObstacles,
/// rcFilterLedgeSpans, rcFilterWalkableLowHeightSpans), written over SolidHeightfield columns.
/// Heights are in cell heights; "free space" of a span runs from its top to the next span's bottom.
/// Each visits only the columns that may hold spans (SolidHeightfield::columnsToVisit).

#include <algorithm>
#include <array>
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

/// Lowest floor step from `floorY` into a neighbour column that an agent fits through, and the
/// range of neighbour floors within climb; neighbours outside the field count as a drop.
struct NeighbourDrop {
  int32_t lowestStep = kOpenSky;  ///< min (neighbour floor - floorY) over passable gaps
  int32_t reachableMin = 0;       ///< lowest reachable neighbour floor
  int32_t reachableMax = 0;       ///< highest reachable neighbour floor
};

/// A walkable span's floor, the bottom of the solid above it, and the agent limits, cells.
struct LedgeProbe {
  int32_t floorY = 0;
  int32_t ceilingY = 0;
  int32_t heightCells = 0;
  int32_t climbCells = 0;
};

/// Measures the neighbour column spans[begin, end) (lowest first) for `probe` into `drop`.
void measureNeighbour(const SolidSpan* spans, uint32_t begin, uint32_t end, const LedgeProbe& probe,
                      NeighbourDrop& drop) {
  // The gap below the neighbour's lowest span: treated as a floor just below the drop limit.
  const int32_t firstCeiling = begin == end ? kOpenSky : spans[begin].minY;
  const int32_t belowFloor = -probe.climbCells;
  if (std::min(probe.ceilingY, firstCeiling) - std::max(probe.floorY, belowFloor) > probe.heightCells) {
    drop.lowestStep = std::min(drop.lowestStep, belowFloor - probe.floorY);
  }
  // Floors rise with j: past ceilingY - heightCells no gap leaves the agent its height.
  const int32_t highestFloor = probe.ceilingY - probe.heightCells;
  for (uint32_t j = begin; j < end && spans[j].maxY < highestFloor; ++j) {
    const int32_t neighbourFloor = spans[j].maxY;
    const int32_t neighbourCeiling = j + 1 < end ? spans[j + 1].minY : kOpenSky;
    if (std::min(probe.ceilingY, neighbourCeiling) - std::max(probe.floorY, neighbourFloor) <= probe.heightCells) {
      continue;
    }
    drop.lowestStep = std::min(drop.lowestStep, neighbourFloor - probe.floorY);
    if (std::abs(neighbourFloor - probe.floorY) <= probe.climbCells) {
      drop.reachableMin = std::min(drop.reachableMin, neighbourFloor);
      drop.reachableMax = std::max(drop.reachableMax, neighbourFloor);
    }
  }
}

/// The cell index of column (cx, cz)'s neighbour in each direction, or -1 outside the field.
std::array<int64_t, 4> neighbourColumns(const SolidHeightfield& field, int32_t cx, int32_t cz) {
  std::array<int64_t, 4> columns{};
  for (int dir = 0; dir < 4; ++dir) {
    const int32_t nx = cx + kDirOffsetX[dir], nz = cz + kDirOffsetZ[dir];
    const bool inField = nx >= 0 && nz >= 0 && nx < field.width && nz < field.depth;
    columns[dir] = inField ? int64_t{nx} + int64_t{nz} * field.width : -1;
  }
  return columns;
}

bool isLedge(const SolidHeightfield& field, const std::array<int64_t, 4>& neighbours, const LedgeProbe& probe) {
  NeighbourDrop drop;
  drop.reachableMin = drop.reachableMax = probe.floorY;
  const uint32_t* columnStart = field.columnStart.data();
  for (const int64_t n : neighbours) {
    if (n < 0) {
      drop.lowestStep = std::min(drop.lowestStep, -probe.climbCells - probe.floorY);
    } else {
      measureNeighbour(field.spans.data(), columnStart[n], columnStart[n + 1], probe, drop);
    }
    if (drop.lowestStep < -probe.climbCells) return true;  // a drop: the other neighbours cannot undo it
  }
  return drop.reachableMax - drop.reachableMin > probe.climbCells;
}

}  // namespace

void filterLowHangingObstacles(SolidHeightfield& field, int32_t climbCells) {
  const CellBox box = field.columnsToVisit();
  for (int32_t cz = box.minZ; cz <= box.maxZ; ++cz) {
    for (int32_t cx = box.minX; cx <= box.maxX; ++cx) {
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
  LedgeProbe probe;
  probe.heightCells = heightCells;
  probe.climbCells = climbCells;
  const CellBox box = field.columnsToVisit();
  for (int32_t cz = box.minZ; cz <= box.maxZ; ++cz) {
    for (int32_t cx = box.minX; cx <= box.maxX; ++cx) {
      const size_t c = static_cast<size_t>(cx) + static_cast<size_t>(cz) * static_cast<size_t>(field.width);
      const uint32_t end = field.columnStart[c + 1];
      if (field.columnStart[c] == end) continue;
      const std::array<int64_t, 4> neighbours = neighbourColumns(field, cx, cz);
      for (uint32_t i = field.columnStart[c]; i < end; ++i) {
        SolidSpan& span = field.spans[i];
        if (span.area == kAreaNull) continue;
        probe.floorY = span.maxY;
        probe.ceilingY = i + 1 < end ? field.spans[i + 1].minY : kOpenSky;
        if (isLedge(field, neighbours, probe)) span.area = kAreaNull;  // reads no area: order free
      }
    }
  }
}

void filterLowHeightSpans(SolidHeightfield& field, int32_t heightCells) {
  const CellBox box = field.columnsToVisit();
  for (int32_t cz = box.minZ; cz <= box.maxZ; ++cz) {
    for (int32_t cx = box.minX; cx <= box.maxX; ++cx) {
      std::span<SolidSpan> column = field.column(cx, cz);
      for (size_t i = 0; i < column.size(); ++i) {
        if (ceilingAbove(column, i) - column[i].maxY < heightCells) column[i].area = kAreaNull;
      }
    }
  }
}

}  // namespace nav::bake
