/// @file query_scratch.cpp
/// The node pool of NavQuery (its open list, a short unsorted array that turns into a textbook
/// indexed min-heap, is inline in query_scratch.h) and the cached filter terms of findPath.

#include "query_scratch.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace nav::runtime {

namespace {

bool costsValid(const QueryFilter& filter) {
  for (const float cost : filter.areaCost) {
    if (!(cost > 0) || !std::isfinite(cost)) return false;
  }
  return filter.closedDoorCostM >= 0 && filter.entryCostM >= 0 && std::isfinite(filter.entryCostM);
}

/// The cheapest cost multiplier a filter can apply: scales the heuristic to stay admissible.
float cheapestCost(const QueryFilter& filter) {
  float cheapest = std::numeric_limits<float>::max();
  const uint64_t usable = filter.usableAreaMask();
  for (int area = 0; area < kAreaCount; ++area) {
    if ((usable >> area) & 1u) cheapest = std::min(cheapest, filter.areaCost[area]);
  }
  return cheapest == std::numeric_limits<float>::max() ? 1.0f : cheapest;
}

/// True when a and b have the same terms: the same area and door costs (bit for bit) and area masks.
bool sameTerms(const QueryFilter& a, const QueryFilter& b) {
  return a.includeAreaMask == b.includeAreaMask && a.excludeAreaMask == b.excludeAreaMask &&
         std::memcmp(&a.closedDoorCostM, &b.closedDoorCostM, sizeof(float)) == 0 &&
         std::memcmp(&a.entryCostM, &b.entryCostM, sizeof(float)) == 0 &&
         std::memcmp(a.areaCost.data(), b.areaCost.data(), sizeof(a.areaCost)) == 0;
}

}  // namespace

void SearchPool::beginSearch(uint32_t polygonCount) {
  if (polyNodes.size() < polygonCount) polyNodes.resize(polygonCount);
  if (++stamp == 0) {  // wrapped: old stamps could alias, clear them once
    std::fill(polyNodes.begin(), polyNodes.end(), PolySlot{});
    stamp = 1;
  }
  nodes.clear();
  heap.clear();
  heapOrdered = false;
}

const FilterTerms& SearchPool::termsOf(const QueryFilter& filter) {
  if (termsKnown_ && sameTerms(filter, termsFilter_)) return terms_;
  termsFilter_ = filter;
  terms_.costsValid = costsValid(filter);
  terms_.heuristicScale = cheapestCost(filter);
  termsKnown_ = true;
  return terms_;
}

}  // namespace nav::runtime
