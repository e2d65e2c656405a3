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

/// `distance` (span `s`'s) relaxed from its neighbour in `dir` (+2) and that neighbour's
/// neighbour in `turn` (+3). Both lie in other cells, so `distances[s]` itself is not read.
inline uint16_t relaxed(const CompactHeightfield& field, const uint16_t* distances, uint32_t s, int dir, int turn,
                        uint16_t distance) {
  const int32_t a = field.linkedSpans[s][dir];
  if (a < 0) return distance;
  distance = std::min<uint16_t>(distance, static_cast<uint16_t>(distances[a] + 2));
  const int32_t diagonal = field.linkedSpans[static_cast<uint32_t>(a)][turn];
  if (diagonal < 0) return distance;
  return std::min<uint16_t>(distance, static_cast<uint16_t>(distances[diagonal] + 3));
}

/// True when span `s` has four links to spans of its own area.
bool isInterior(const CompactHeightfield& field, uint32_t s) {
  for (const int32_t a : field.linkedSpans[s]) {
    if (a < 0 || field.areas[a] != field.areas[s]) return false;
  }
  return true;
}

/// Box blur (3x3 mean over the span graph); spans at most `threshold` from the boundary keep
/// their value. A missing neighbour counts as the centre's own value.
void boxBlur(const CompactHeightfield& field, uint16_t threshold, const std::vector<uint16_t>& in,
             std::vector<uint16_t>& out) {
  out.resize(in.size());
  for (uint32_t s = 0; s < in.size(); ++s) {
    const uint32_t centre = in[s];
    if (centre <= threshold) {
      out[s] = static_cast<uint16_t>(centre);
      continue;
    }
    uint32_t sum = centre;
    for (int dir = 0; dir < 4; ++dir) {
      const int32_t a = field.linkedSpans[s][dir];
      if (a < 0) {
        sum += centre * 2;
        continue;
      }
      sum += in[a];
      const int32_t diagonal = field.linkedSpans[static_cast<uint32_t>(a)][(dir + 1) & 3];
      sum += diagonal >= 0 ? in[diagonal] : centre;
    }
    out[s] = static_cast<uint16_t>((sum + 5) / 9);
  }
}

}  // namespace

// Spans are stored cell by cell in row order (cx fastest), so walking span indices up and down
// is the chamfer's forward (-x, -z first) and backward (+x, +z first) raster order.
void chamferDistances(const CompactHeightfield& field, std::vector<uint16_t>& distances) {
  const uint32_t spanCount = static_cast<uint32_t>(field.spans.size());
  uint16_t* d = distances.data();
  for (uint32_t s = 0; s < spanCount; ++s) {
    const uint16_t viaMinusX = relaxed(field, d, s, 0, 3, d[s]);  // -x, then -z
    d[s] = relaxed(field, d, s, 3, 2, viaMinusX);                 // -z, then +x
  }
  for (uint32_t s = spanCount; s-- > 0;) {
    const uint16_t viaPlusX = relaxed(field, d, s, 2, 1, d[s]);  // +x, then +z
    d[s] = relaxed(field, d, s, 1, 0, viaPlusX);                 // +z, then -x
  }
}

void buildDistanceField(CompactHeightfield& field) {
  std::vector<uint16_t> raw(field.spans.size(), kFar);
  for (uint32_t s = 0; s < raw.size(); ++s) {
    if (!isInterior(field, s)) raw[s] = 0;
  }
  chamferDistances(field, raw);
  boxBlur(field, 2, raw, field.distances);
  field.maxDistance = 0;
  for (const uint16_t d : field.distances) field.maxDistance = std::max(field.maxDistance, d);
}

}  // namespace nav::bake
