/// @file boundary.cpp
/// Wall segments near an agent (see boundary.h).

#include "boundary.h"
#include "vec2_math.h"

#include <algorithm>
#include <cmath>

namespace nav::crowd::detail {
namespace {

/// Polygons visited at most per agent and tick (a local neighbourhood, not a flood fill).
constexpr size_t kMaxVisitedPolys = 64;

/// Distance from `pointM` to polygon `poly` of `tile` in XZ (0 inside).
float distanceToPolyM(const TileData& tile, const Poly& poly, Vec2 pointM) {
  float bestM = 1e30f;
  bool inside = true;
  for (int e = 0; e < poly.vertCount; ++e) {
    const Vec2 a = xz(tile.verts[poly.verts[e]]), b = xz(tile.verts[poly.verts[(e + 1) % poly.vertCount]]);
    const float cross = (b.x - a.x) * (pointM.z - a.z) - (b.z - a.z) * (pointM.x - a.x);
    if (cross < 0) inside = false;  // counter-clockwise from above: inside is to the left
    bestM = std::min(bestM, distanceToSegmentM(pointM, a, b));
  }
  return inside ? 0.0f : bestM;
}

struct Visitor {
  const runtime::Snapshot& snapshot;
  Vec2 centerM;
  float rangeM;
  std::vector<AvoidanceSegment>& out;
  std::vector<runtime::PolyRef>& visited;

  bool seen(runtime::PolyRef ref) const { return std::find(visited.begin(), visited.end(), ref) != visited.end(); }

  void visit(runtime::PolyRef ref, size_t& next) {
    const auto [tile, poly] = snapshot.polyOf(ref);
    if (tile == nullptr) return;
    for (int e = 0; e < poly->vertCount; ++e) {
      const Vec2 a = xz(tile->verts[poly->verts[e]]), b = xz(tile->verts[poly->verts[(e + 1) % poly->vertCount]]);
      const uint16_t code = poly->neighbours[e];
      if (code == kEdgeWall) {
        if (distanceToSegmentM(centerM, a, b) <= rangeM) out.push_back({a, b});
      } else if (isInternal(code)) {
        const runtime::PolyRef neighbour =
            runtime::encodePolyRef(runtime::saltOf(ref), runtime::slotOf(ref), code - 1u);
        const auto [ntile, npoly] = snapshot.polyOf(neighbour);
        if (npoly != nullptr && !seen(neighbour) && visited.size() < kMaxVisitedPolys &&
            distanceToPolyM(*ntile, *npoly, centerM) <= rangeM) {
          visited.push_back(neighbour);
        }
      }
    }
    ++next;
  }
};

}  // namespace

float distanceToSegmentM(Vec2 pointM, Vec2 aM, Vec2 bM) {
  const float ax = bM.x - aM.x, az = bM.z - aM.z, px = pointM.x - aM.x, pz = pointM.z - aM.z;
  const float lengthSq = ax * ax + az * az;
  const float t = lengthSq > 0 ? std::clamp((px * ax + pz * az) / lengthSq, 0.0f, 1.0f) : 0.0f;
  const float dx = px - ax * t, dz = pz - az * t;
  return std::sqrt(dx * dx + dz * dz);
}

void collectWallSegments(const runtime::Snapshot& snapshot, std::span<const runtime::PolyRef> seeds, Vec2 centerM,
                         float rangeM, std::vector<AvoidanceSegment>& out) {
  std::vector<runtime::PolyRef> visited;
  collectWallSegments(snapshot, seeds, centerM, rangeM, out, visited);
}

void collectWallSegments(const runtime::Snapshot& snapshot, std::span<const runtime::PolyRef> seeds, Vec2 centerM,
                         float rangeM, std::vector<AvoidanceSegment>& out, std::vector<runtime::PolyRef>& visited) {
  visited.clear();
  Visitor visitor{snapshot, centerM, rangeM, out, visited};
  for (runtime::PolyRef seed : seeds) {
    if (snapshot.isValid(seed) && !visitor.seen(seed)) visitor.visited.push_back(seed);
  }
  for (size_t next = 0; next < visitor.visited.size();) visitor.visit(visitor.visited[next], next);
}

void moveSegmentsAway(std::span<AvoidanceSegment> segments, Vec2 centerM, float byM) {
  for (AvoidanceSegment& segment : segments) {
    const float ax = segment.bM.x - segment.aM.x, az = segment.bM.z - segment.aM.z;
    const float lengthM = std::sqrt(ax * ax + az * az);
    if (lengthM <= 1e-6f) continue;
    float nx = -az / lengthM, nz = ax / lengthM;  // a unit normal of the segment
    const float side = nx * (centerM.x - segment.aM.x) + nz * (centerM.z - segment.aM.z);
    if (side == 0) continue;
    if (side > 0) nx = -nx, nz = -nz;  // now pointing away from the centre
    segment.aM = {segment.aM.x + nx * byM, segment.aM.z + nz * byM};
    segment.bM = {segment.bM.x + nx * byM, segment.bM.z + nz * byM};
  }
}

}  // namespace nav::crowd::detail
