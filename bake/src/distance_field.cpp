/// @file distance_field.cpp
/// Distance of every walkable span to the nearest region boundary, as in Recast's
/// rcBuildDistanceField: a two-pass chamfer transform (Borgefors' 2-3 metric over the span
/// graph, diagonals reached through two links) followed by a 3x3 box blur that smooths the
/// field the watershed floods.

#include <algorithm>
#include <limits>

#include "raster_stages.h"

namespace nav::bake {
namespace {

constexpr uint16_t kFar = std::numeric_limits<uint16_t>::max() - 8;

/// Relaxes span `s` from its neighbour in `dir` (+2) and that neighbour's neighbour in `turn` (+3).
void relax(const CompactHeightfield& field, int32_t cx, int32_t cz, uint32_t s, int dir, int turn,
           std::vector<uint16_t>& distances) {
  const int64_t a = field.neighbourSpan(cx, cz, s, dir);
  if (a < 0) return;
  distances[s] = std::min<uint16_t>(distances[s], static_cast<uint16_t>(distances[a] + 2));
  const int32_t ax = cx + kDirOffsetX[dir], az = cz + kDirOffsetZ[dir];
  const int64_t diagonal = field.neighbourSpan(ax, az, static_cast<uint32_t>(a), turn);
  if (diagonal < 0) return;
  distances[s] = std::min<uint16_t>(distances[s], static_cast<uint16_t>(distances[diagonal] + 3));
}

/// True when span `s` has four links to spans of its own area.
bool isInterior(const CompactHeightfield& field, int32_t cx, int32_t cz, uint32_t s) {
  for (int dir = 0; dir < 4; ++dir) {
    const int64_t a = field.neighbourSpan(cx, cz, s, dir);
    if (a < 0 || field.areas[a] != field.areas[s]) return false;
  }
  return true;
}

/// Box blur (3x3 mean over the span graph); spans at most `threshold` from the boundary keep
/// their value. A missing neighbour counts as the centre's own value.
void boxBlur(const CompactHeightfield& field, uint16_t threshold, const std::vector<uint16_t>& in,
             std::vector<uint16_t>& out) {
  out.resize(in.size());
  for (int32_t cz = 0; cz < field.depth; ++cz) {
    for (int32_t cx = 0; cx < field.width; ++cx) {
      const CompactCell& cell = field.cells[static_cast<size_t>(field.cellIndex(cx, cz))];
      for (uint32_t s = cell.firstSpan; s < cell.firstSpan + cell.spanCount; ++s) {
        const uint32_t centre = in[s];
        if (centre <= threshold) {
          out[s] = static_cast<uint16_t>(centre);
          continue;
        }
        uint32_t sum = centre;
        for (int dir = 0; dir < 4; ++dir) {
          const int64_t a = field.neighbourSpan(cx, cz, s, dir);
          if (a < 0) {
            sum += centre * 2;
            continue;
          }
          sum += in[a];
          const int turn = (dir + 1) & 3;
          const int64_t diagonal =
              field.neighbourSpan(cx + kDirOffsetX[dir], cz + kDirOffsetZ[dir], static_cast<uint32_t>(a), turn);
          sum += diagonal >= 0 ? in[diagonal] : centre;
        }
        out[s] = static_cast<uint16_t>((sum + 5) / 9);
      }
    }
  }
}

}  // namespace

void chamferDistances(const CompactHeightfield& field, std::vector<uint16_t>& distances) {
  for (int32_t cz = 0; cz < field.depth; ++cz) {
    for (int32_t cx = 0; cx < field.width; ++cx) {
      const CompactCell& cell = field.cells[static_cast<size_t>(field.cellIndex(cx, cz))];
      for (uint32_t s = cell.firstSpan; s < cell.firstSpan + cell.spanCount; ++s) {
        relax(field, cx, cz, s, 0, 3, distances);  // -x, then -z
        relax(field, cx, cz, s, 3, 2, distances);  // -z, then +x
      }
    }
  }
  for (int32_t cz = field.depth - 1; cz >= 0; --cz) {
    for (int32_t cx = field.width - 1; cx >= 0; --cx) {
      const CompactCell& cell = field.cells[static_cast<size_t>(field.cellIndex(cx, cz))];
      for (uint32_t s = cell.firstSpan + cell.spanCount; s-- > cell.firstSpan;) {
        relax(field, cx, cz, s, 2, 1, distances);  // +x, then +z
        relax(field, cx, cz, s, 1, 0, distances);  // +z, then -x
      }
    }
  }
}

void buildDistanceField(CompactHeightfield& field) {
  std::vector<uint16_t> raw(field.spans.size(), kFar);
  for (int32_t cz = 0; cz < field.depth; ++cz) {
    for (int32_t cx = 0; cx < field.width; ++cx) {
      const CompactCell& cell = field.cells[static_cast<size_t>(field.cellIndex(cx, cz))];
      for (uint32_t s = cell.firstSpan; s < cell.firstSpan + cell.spanCount; ++s) {
        if (!isInterior(field, cx, cz, s)) raw[s] = 0;
      }
    }
  }
  chamferDistances(field, raw);
  boxBlur(field, 2, raw, field.distances);
  field.maxDistance = 0;
  for (const uint16_t d : field.distances) field.maxDistance = std::max(field.maxDistance, d);
}

}  // namespace nav::bake
