/// @file query_scratch.cpp
/// The node pool and binary-heap open list of NavQuery (a textbook indexed min-heap).

#include "query_scratch.h"

#include <algorithm>

namespace nav::runtime {

void NavQuery::Scratch::beginSearch(uint32_t polygonCount) {
  if (polyNodes.size() < polygonCount) polyNodes.resize(polygonCount);
  if (++stamp == 0) {  // wrapped: old stamps could alias, clear them once
    std::fill(polyNodes.begin(), polyNodes.end(), PolySlot{});
    stamp = 1;
  }
  nodes.clear();
  heap.clear();
}

uint32_t NavQuery::Scratch::addNode(uint32_t dense, PolyRef ref) {
  const auto index = static_cast<uint32_t>(nodes.size());
  SearchNode& node = nodes.emplace_back();
  node.ref = ref;
  polyNodes[dense] = PolySlot{stamp, index};
  return index;
}

void NavQuery::Scratch::push(uint32_t node) {
  heap.push_back(HeapEntry{nodes[node].totalM, node});
  siftUp(heap.size() - 1);
}

uint32_t NavQuery::Scratch::pop() {
  const uint32_t top = heap.front().node;
  nodes[top].heapIndex = UINT32_MAX;
  const HeapEntry last = heap.back();
  heap.pop_back();
  if (!heap.empty()) {
    heap.front() = last;
    siftDown(0);
  }
  return top;
}

void NavQuery::Scratch::decreased(uint32_t node) {
  const uint32_t position = nodes[node].heapIndex;
  heap[position].totalM = nodes[node].totalM;
  siftUp(position);
}

void NavQuery::Scratch::siftUp(size_t position) {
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

void NavQuery::Scratch::siftDown(size_t position) {
  const HeapEntry entry = heap[position];
  const size_t count = heap.size();
  while (true) {
    size_t child = 2 * position + 1;
    if (child >= count) break;
    if (child + 1 < count && heap[child + 1].totalM < heap[child].totalM) ++child;
    if (heap[child].totalM >= entry.totalM) break;
    heap[position] = heap[child];
    nodes[heap[position].node].heapIndex = static_cast<uint32_t>(position);
    position = child;
  }
  heap[position] = entry;
  nodes[entry.node].heapIndex = static_cast<uint32_t>(position);
}

}  // namespace nav::runtime
