#pragma once
/// @file query_scratch.h
/// Internal: the scratch memory one NavQuery owns - the A* node pool with a per-polygon lookup
/// (dense polygon index -> node, reset in O(1) by a search stamp), the open list (least f
/// first: an unsorted array while short, then a binary min-heap with decrease-key, keys stored
/// beside the node indices), the terms findPath derives
/// from the last filter it saw, and reusable work vectors. Everything grows
/// on demand and is kept between queries, so warm queries do not allocate.
///
/// Threading: owned by one NavQuery, used by one thread at a time (like the NavQuery).

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "nav/runtime/nav_query.h"
#include "optimal_search.h"

namespace nav::runtime {

/// One A* node: a polygon reached at `pos` (entry point on its portal). 32 bytes, the fields the
/// search reads together side by side.
struct SearchNode {
  Vec3 pos;                         ///< where the search entered the polygon
  float costM = 0;                  ///< g: cost from the start
  PolyRef ref;                      ///< polygon
  uint32_t parent = UINT32_MAX;     ///< parent node index, UINT32_MAX for the start
  uint32_t heapIndex = UINT32_MAX;  ///< position in the open list, UINT32_MAX when not in it
};

/// What findPath needs to know about a filter beyond its per-polygon test.
struct FilterTerms {
  bool costsValid = false;      ///< every area cost is > 0 and finite
  float heuristicScale = 1.0f;  ///< the cheapest cost of a usable area (keeps A*'s heuristic admissible)
};

/// The A* node pool and open list (a search's state; NavQuery::Scratch holds one).
struct SearchPool {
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

  /// Starts a search over `polygonCount` polygons: empties the pool (O(1) amortised).
  void beginSearch(uint32_t polygonCount);
  /// Node of dense polygon `dense`, or UINT32_MAX.
  uint32_t nodeOf(uint32_t dense) const {
    const PolySlot& slot = polyNodes[dense];
    return slot.stamp == stamp ? slot.node : UINT32_MAX;
  }
  /// Creates `node` as the node of dense polygon `dense` (not in the open list: heapIndex unset).
  uint32_t addNode(uint32_t dense, const SearchNode& node) {
    const auto index = static_cast<uint32_t>(nodes.size());
    nodes.push_back(node);
    polyNodes[dense] = PolySlot{stamp, index};
    return index;
  }
  /// Creates the node of dense polygon `dense`, polygon `ref`, with no parent and zero cost.
  uint32_t addNode(uint32_t dense, PolyRef ref) { return addNode(dense, SearchNode{{}, 0, ref, UINT32_MAX, UINT32_MAX}); }

  /// FilterTerms of `filter`, worked out again only when its area costs or masks changed since
  /// the last call (a query loop usually passes the same filter every time).
  const FilterTerms& termsOf(const QueryFilter& filter);

  /// Open list operations (least f = totalM first). While the list is short it is an unsorted
  /// array: push and decrease-key store in place, pop scans for the least f (ties: the earliest
  /// entry), which costs fewer (and better predicted) branches than a heap's sifting on the few
  /// open nodes of a typical search. Once it outgrows kLinearOpenMax it becomes a binary min-heap
  /// for the rest of the search, so long searches stay O(log n) an operation.
  static constexpr size_t kLinearOpenMax = 32;
  void push(uint32_t node, float totalM) {
    heap.push_back(HeapEntry{totalM, node});
    nodes[node].heapIndex = static_cast<uint32_t>(heap.size() - 1);
    if (heapOrdered) {
      siftUp(heap.size() - 1);
    } else if (heap.size() > kLinearOpenMax) {
      makeHeap();
    }
  }
  /// Removes and returns the node of least f.
  uint32_t pop() {
    size_t least = 0;
    if (!heapOrdered) {
      for (size_t i = 1; i < heap.size(); ++i) {
        if (heap[i].totalM < heap[least].totalM) least = i;
      }
    }
    const uint32_t top = heap[least].node;
    nodes[top].heapIndex = UINT32_MAX;
    const HeapEntry last = heap.back();
    heap.pop_back();
    if (least < heap.size()) {
      heap[least] = last;
      nodes[last.node].heapIndex = static_cast<uint32_t>(least);
      if (heapOrdered) siftDown(least);
    }
    return top;
  }
  /// Lowers the f of a node in the open list.
  void decreased(uint32_t node, float totalM) {
    const uint32_t position = nodes[node].heapIndex;
    heap[position].totalM = totalM;
    if (heapOrdered) siftUp(position);
  }
  bool openEmpty() const { return heap.empty(); }
  /// True once the open list is a heap (see push); beginSearch makes it a short list again.
  /// Read-only outside SearchPool (tests look at it).
  bool heapOrdered = false;

 private:
  /// Orders the whole open list into a heap (Floyd's bottom-up construction).
  void makeHeap() {
    heapOrdered = true;
    for (size_t i = heap.size() / 2; i-- > 0;) siftDown(i);
  }
  void siftUp(size_t position) {
    const HeapEntry entry = heap[position];
    while (position > 0) {
      const size_t parent = (position - 1) / 2;
      if (heap[parent].totalM <= entry.totalM) break;
      heap[position] = heap[parent];
      nodes[heap[position].node].heapIndex = static_cast<uint32_t>(position);
      position = parent;
    }
    heap[position] = entry;
    nodes[entry.node].heapIndex = static_cast<uint32_t>(position);
  }
  /// The textbook sift-down (the smaller child moves up while it is below the entry; ties keep
  /// the left child and stop at an equal key), inline: pop() runs it once per expanded node.
  void siftDown(size_t position) {
    HeapEntry* const entries = heap.data();
    SearchNode* const nodeData = nodes.data();
    const size_t count = heap.size();
    const HeapEntry entry = entries[position];
    while (true) {
      size_t child = 2 * position + 1;
      if (child >= count) break;
      if (child + 1 < count && entries[child + 1].totalM < entries[child].totalM) ++child;
      if (entries[child].totalM >= entry.totalM) break;
      entries[position] = entries[child];
      nodeData[entries[position].node].heapIndex = static_cast<uint32_t>(position);
      position = child;
    }
    entries[position] = entry;
    nodeData[entry.node].heapIndex = static_cast<uint32_t>(position);
  }

  QueryFilter termsFilter_;  // the filter terms_ belongs to (area costs and masks compared)
  FilterTerms terms_;
  bool termsKnown_ = false;
};

/// Per-query scratch: see the file comment.
struct NavQuery::Scratch : SearchPool {
  std::vector<uint32_t> work;        // path reconstruction, BFS queues
  std::vector<PolyRef> shortcut;     // findPath's straight-line corridor
  std::vector<PolyRef> corridor;     // findPath's corridor before it is copied into a caller's vector
  /// The refs of `corridor`'s first `corridorCount` entries are valid in the snapshot of version
  /// `corridorVersion` (findPath wrote them from it; 0 = none): findStraightPath skips
  /// Snapshot::check on a corridor equal to them.
  uint64_t corridorVersion = 0;
  size_t corridorCount = 0;
  std::vector<Vec3> portalLeft, portalRight;  // funnel portals
  OptimalScratch optimal;                     // the optimal search's nodes (PathOptions::optimal)
  std::vector<PolyRef> optimalCorridor;       // its corridor before it is copied out
  std::vector<PolyRef> fallbackCorridor;      // the default search's partial corridor it ends on

  /// True when `refs` are exactly the refs findPath last wrote from `snapshot` (the usual
  /// findPath -> findStraightPath sequence): they are valid there, no need to check each again.
  bool holdsCorridorOf(const Snapshot& snapshot, std::span<const PolyRef> refs) const {
    return corridorVersion != 0 && corridorVersion == snapshot.version() && refs.size() == corridorCount &&
           corridorCount <= corridor.size() && std::equal(refs.begin(), refs.end(), corridor.begin());
  }
};

}  // namespace nav::runtime
