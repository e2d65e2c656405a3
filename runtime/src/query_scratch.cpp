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
  nodes[node].heapIndex = static_cast<uint32_t>(heap.size());
  heap.push_back(node);
  siftUp(heap.size() - 1);
}

uint32_t NavQuery::Scratch::pop() {
  const uint32_t top = heap.front();
  nodes[top].heapIndex = UINT32_MAX;
  const uint32_t last = heap.back();
  heap.pop_back();
  if (!heap.empty()) {
    heap.front() = last;
    nodes[last].heapIndex = 0;
    siftDown(0);
  }
  return top;
}

void NavQuery::Scratch::decreased(uint32_t node) { siftUp(nodes[node].heapIndex); }

void NavQuery::Scratch::siftUp(size_t position) {
  const uint32_t node = heap[position];
  const float key = nodes[node].totalM;
  while (position > 0) {
    const size_t parent = (position - 1) / 2;
    if (nodes[heap[parent]].totalM <= key) break;
    heap[position] = heap[parent];
    nodes[heap[position]].heapIndex = static_cast<uint32_t>(position);
    position = parent;
  }
  heap[position] = node;
  nodes[node].heapIndex = static_cast<uint32_t>(position);
}

void NavQuery::Scratch::siftDown(size_t position) {
  const uint32_t node = heap[position];
  const float key = nodes[node].totalM;
  const size_t count = heap.size();
  while (true) {
    size_t child = 2 * position + 1;
    if (child >= count) break;
    if (child + 1 < count && nodes[heap[child + 1]].totalM < nodes[heap[child]].totalM) ++child;
    if (nodes[heap[child]].totalM >= key) break;
    heap[position] = heap[child];
    nodes[heap[position]].heapIndex = static_cast<uint32_t>(position);
    position = child;
  }
  heap[position] = node;
  nodes[node].heapIndex = static_cast<uint32_t>(position);
}

}  // namespace nav::runtime
