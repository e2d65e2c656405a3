/// @file compact_build.cpp
/// Builds the compact heightfield (Recast's rcBuildCompactHeightfield): one CompactSpan per
/// walkable solid span, its floor height and the free space above it, and links to the first
/// span of each 4-neighbour cell that an agent can step to (floor step within climb, shared
/// free space at least the agent height).

#include <algorithm>
#include <array>
#include <cstdlib>
#include <limits>

#include "raster_stages.h"

namespace nav::bake {
namespace {

constexpr int32_t kMaxClearance = 0xffff;

/// Copies the walkable spans of cell c (whose CompactCell is already reset) into `out`, from
/// span index `next` on; returns the next free index.
uint32_t copyCell(const SolidHeightfield& field, size_t c, uint32_t next, CompactHeightfield& out) {
  const uint32_t end = field.columnStart[c + 1];
  out.cells[c].firstSpan = next;
  for (uint32_t i = field.columnStart[c]; i < end; ++i) {
    const SolidSpan& solid = field.spans[i];
    if (solid.area == kAreaNull) continue;
    CompactSpan& span = out.spans[next];
    span = CompactSpan{};
    span.floorY = solid.maxY;
    const int64_t ceiling = i + 1 < end ? field.spans[i + 1].minY : int64_t{kMaxClearance} + span.floorY;
    span.clearance = static_cast<int32_t>(std::clamp<int64_t>(ceiling - span.floorY, 0, kMaxClearance));
    out.areas[next] = solid.area;
    ++next;
  }
  out.cells[c].spanCount = next - out.cells[c].firstSpan;
  return next;
}

void copyWalkableSpans(const SolidHeightfield& field, CompactHeightfield& out) {
  const size_t cellCount = static_cast<size_t>(field.width) * static_cast<size_t>(field.depth);
  out.cells.assign(cellCount, CompactCell{});
  size_t walkable = 0;
  for (const SolidSpan& span : field.spans) walkable += span.area != kAreaNull ? 1 : 0;
  out.spans.resize(walkable);
  out.areas.resize(walkable);
  // Cells in index order (cx + cz * width), as the solid columns; an empty cell's firstSpan is
  // the next span's index, inside the box and outside it.
  const CellBox box = field.columnsToVisit();
  const auto width = static_cast<size_t>(field.width);
  uint32_t next = 0;
  size_t c = 0;
  const auto skipTo = [&](size_t end) {
    for (; c < end; ++c) out.cells[c].firstSpan = next;
  };
  for (int32_t cz = box.minZ; cz <= box.maxZ; ++cz) {
    skipTo(static_cast<size_t>(cz) * width + static_cast<size_t>(box.minX));
    for (; c <= static_cast<size_t>(cz) * width + static_cast<size_t>(box.maxX); ++c) next = copyCell(field, c, next, out);
  }
  skipTo(cellCount);
}

/// Index within the neighbour cell of the first span reachable from `span`, or kNoNeighbour.
uint8_t findNeighbourLayer(const CompactHeightfield& field, const CompactSpan& span, const CompactCell& neighbour,
                           const AgentCells& agent) {
  const int64_t ceiling = int64_t{span.floorY} + span.clearance;
  const uint32_t layers = std::min<uint32_t>(neighbour.spanCount, kNoNeighbour);
  for (uint32_t k = 0; k < layers; ++k) {
    const CompactSpan& other = field.spans[neighbour.firstSpan + k];
    const int64_t bottom = std::max(span.floorY, other.floorY);
    const int64_t top = std::min(ceiling, int64_t{other.floorY} + other.clearance);
    if (top - bottom >= agent.heightCells && std::abs(other.floorY - span.floorY) <= agent.climbCells) {
      return static_cast<uint8_t>(k);
    }
  }
  return kNoNeighbour;
}

/// Fills neighbourLayer and linkedSpans of every span.
void linkNeighbours(CompactHeightfield& field, const AgentCells& agent) {
  field.linkedSpans.assign(field.spans.size(), {-1, -1, -1, -1});
  std::array<int32_t, 4> cellStep{};  // index offset of the neighbour cell per direction
  for (int dir = 0; dir < 4; ++dir) cellStep[dir] = kDirOffsetX[dir] + kDirOffsetZ[dir] * field.width;
  const CellBox box = field.cellsToVisit();
  for (int32_t cz = box.minZ; cz <= box.maxZ; ++cz) {
    for (int32_t cx = box.minX; cx <= box.maxX; ++cx) {
      const int32_t c = field.cellIndex(cx, cz);
      const CompactCell& cell = field.cells[static_cast<size_t>(c)];
      if (cell.spanCount == 0) continue;
      const std::array<bool, 4> inField = {cx > 0, cz + 1 < field.depth, cx + 1 < field.width, cz > 0};
      for (uint32_t s = cell.firstSpan; s < cell.firstSpan + cell.spanCount; ++s) {
        CompactSpan& span = field.spans[s];
        for (int dir = 0; dir < 4; ++dir) {
          span.neighbourLayer[dir] = kNoNeighbour;
          if (!inField[dir]) continue;
          const CompactCell& neighbour = field.cells[static_cast<size_t>(c + cellStep[dir])];
          if (neighbour.spanCount == 0) continue;
          // Between two one-span columns the link test is symmetric: towards -x and -z the
          // neighbour (already linked) holds the answer in the opposite direction.
          const bool reverseKnown = (dir == 0 || dir == 3) && cell.spanCount == 1 && neighbour.spanCount == 1;
          const uint8_t layer = reverseKnown ? field.spans[neighbour.firstSpan].neighbourLayer[(dir + 2) & 3]
                                             : findNeighbourLayer(field, span, neighbour, agent);
          span.neighbourLayer[dir] = layer;
          if (layer != kNoNeighbour) field.linkedSpans[s][dir] = static_cast<int32_t>(neighbour.firstSpan + layer);
        }
      }
    }
  }
}

}  // namespace

void buildCompactHeightfield(const SolidHeightfield& field, const AgentCells& agent, CompactHeightfield& out) {
  out.width = field.width;
  out.depth = field.depth;
  out.borderCells = field.borderCells;
  out.cellSizeM = field.cellSizeM;
  out.cellHeightM = field.cellHeightM;
  out.origin = field.origin;
  out.walkableHeightCells = agent.heightCells;
  out.walkableClimbCells = agent.climbCells;
  out.walkableRadiusCells = agent.radiusCells;
  out.occupied = field.occupied;
  copyWalkableSpans(field, out);
  linkNeighbours(out, agent);
  out.distances.assign(out.spans.size(), 0);
  out.regions.assign(out.spans.size(), kNoRegion);
  out.maxDistance = 0;
  out.regionCount = 0;
}

}  // namespace nav::bake
