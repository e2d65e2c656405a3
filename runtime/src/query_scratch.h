#pragma once
/// @file query_scratch.h
/// Internal: the scratch memory one NavQuery owns - the A* node pool with a per-polygon lookup
/// (dense polygon index -> node, reset in O(1) by a search stamp), the open list (a binary
/// min-heap on f with decrease-key, keys stored in the heap array), and reusable work vectors. Everything grows on demand and
/// is kept between queries, so warm queries do not allocate.

#include <cstdint>
#include <vector>

#include "nav/runtime/nav_query.h"

namespace nav::runtime {

/// One A* node: a polygon reached at `pos` (entry point on its portal).
struct SearchNode {
  PolyRef ref;                 ///< polygon
  Vec3 pos;                    ///< where the search entered the polygon
  float costM = 0;             ///< g: cost from the start
  float totalM = 0;            ///< f = g + heuristic
  uint32_t parent = UINT32_MAX;  ///< parent node index, UINT32_MAX for the start
  uint32_t heapIndex = UINT32_MAX;  ///< position in the open heap, UINT32_MAX when not in it
  bool closed = false;         ///< expanded
};

/// Per-query scratch: see the file comment.
struct NavQuery::Scratch {
  std::vector<SearchNode> nodes;
  /// An open-list entry: the node's f beside its index, so sifting reads only the heap array.
  struct HeapEntry {
    float totalM;
    uint32_t node;
  };
  std::vector<HeapEntry> heap;
  /// A polygon's node, valid while `stamp` equals the search stamp (one cache line holds 8).
  struct PolySlot {
    uint32_t stamp = 0;
    uint32_t node = 0;
  };
  std::vector<PolySlot> polyNodes;   // by dense polygon index
  uint32_t stamp = 0;
  std::vector<uint32_t> work;        // path reconstruction, BFS queues
  std::vector<PolyRef> shortcut;     // findPath's straight-line corridor
  std::vector<Vec3> portalLeft, portalRight;  // funnel portals

  /// Starts a search over `polygonCount` polygons: empties the pool (O(1) amortised).
  void beginSearch(uint32_t polygonCount);
  /// Node of dense polygon `dense`, or UINT32_MAX.
  uint32_t nodeOf(uint32_t dense) const {
    const PolySlot& slot = polyNodes[dense];
    return slot.stamp == stamp ? slot.node : UINT32_MAX;
  }
  /// Creates the node of dense polygon `dense`.
  uint32_t addNode(uint32_t dense, PolyRef ref);

  /// Open list operations (min-heap on totalM).
  void push(uint32_t node);
  uint32_t pop();
  void decreased(uint32_t node);
  bool openEmpty() const { return heap.empty(); }

 private:
  void siftUp(size_t position);
  void siftDown(size_t position);
};

}  // namespace nav::runtime
