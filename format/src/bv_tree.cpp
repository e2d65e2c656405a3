/// @file bv_tree.cpp
/// The tile BV tree: a classic top-down bounding volume hierarchy (median split along the longest
/// axis of the node's box), stored depth first like Detour's, so a query skips a subtree by
/// jumping -index nodes ahead.

#include "nav/format/bv_tree.h"

#include <algorithm>
#include <numeric>

namespace nav {
namespace {

float axisCentre(const Aabb& box, int axis) {
  if (axis == 0) return box.min.x + box.max.x;
  if (axis == 1) return box.min.y + box.max.y;
  return box.min.z + box.max.z;
}

int longestAxis(const Aabb& box) {
  const float ex = box.max.x - box.min.x, ey = box.max.y - box.min.y, ez = box.max.z - box.min.z;
  if (ex >= ey && ex >= ez) return 0;
  return ey >= ez ? 1 : 2;
}

void subdivide(std::span<const Aabb> boxes, std::vector<uint32_t>& items, size_t begin, size_t end,
               std::vector<BvNode>& nodes) {
  const size_t nodeIndex = nodes.size();
  nodes.emplace_back();
  if (end - begin == 1) {
    nodes[nodeIndex].bounds = boxes[items[begin]];
    nodes[nodeIndex].index = int32_t(items[begin]);
    return;
  }
  Aabb bounds;
  for (size_t i = begin; i < end; ++i) bounds.expand(boxes[items[i]]);
  const int axis = longestAxis(bounds);
  std::sort(items.begin() + long(begin), items.begin() + long(end), [&](uint32_t a, uint32_t b) {
    const float ca = axisCentre(boxes[a], axis), cb = axisCentre(boxes[b], axis);
    return ca < cb || (ca == cb && a < b);
  });
  const size_t middle = begin + (end - begin) / 2;
  subdivide(boxes, items, begin, middle, nodes);
  subdivide(boxes, items, middle, end, nodes);
  nodes[nodeIndex].bounds = bounds;
  nodes[nodeIndex].index = -int32_t(nodes.size() - nodeIndex);
}

}  // namespace

std::vector<BvNode> buildBvTree(std::span<const Aabb> boxes) {
  std::vector<BvNode> nodes;
  if (boxes.empty()) return nodes;
  std::vector<uint32_t> items(boxes.size());
  std::iota(items.begin(), items.end(), 0u);
  nodes.reserve(boxes.size() * 2);
  subdivide(boxes, items, 0, items.size(), nodes);
  return nodes;
}

void growBoundsAndBuildBvTree(TileData& tile) {
  std::vector<Aabb> polyBoxes(tile.polys.size());
  for (size_t p = 0; p < tile.polys.size(); ++p) {
    const Poly& poly = tile.polys[p];
    for (int i = 0; i < poly.vertCount; ++i) polyBoxes[p].expand(tile.verts[poly.verts[i]]);
    if (p < tile.detailMeshes.size()) {
      const DetailSubMesh& sub = tile.detailMeshes[p];
      for (uint32_t v = 0; v < sub.vertCount; ++v) polyBoxes[p].expand(tile.detailVerts[sub.vertBase + v]);
    }
    tile.bounds.expand(polyBoxes[p]);
  }
  for (const Vec3& v : tile.verts) tile.bounds.expand(v);
  tile.bvTree = buildBvTree(polyBoxes);
}

}  // namespace nav
