/// @file poly_cost.cpp
/// PolyCostOverlay (poly_cost.h): the entries sorted by ref (stable, so the costs of one ref add
/// up in the order given), then looked up by binary search.

#include "nav/runtime/poly_cost.h"

#include <algorithm>
#include <cmath>
#include <new>

namespace nav::runtime {

PolyCostOverlayResult PolyCostOverlay::build(std::span<const PolyCostEntry> entries) noexcept {
  PolyCostOverlayResult result;
  for (const PolyCostEntry& entry : entries) {
    if (!std::isfinite(entry.extraCostPerM) || entry.extraCostPerM < 0) return result;
  }
  try {
    std::vector<PolyCostEntry> sorted;
    sorted.reserve(entries.size());
    for (const PolyCostEntry& entry : entries) {
      if (entry.ref && entry.extraCostPerM > 0) sorted.push_back(entry);
    }
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const PolyCostEntry& a, const PolyCostEntry& b) { return a.ref < b.ref; });
    std::shared_ptr<PolyCostOverlay> overlay(new PolyCostOverlay);
    for (const PolyCostEntry& entry : sorted) {
      if (!overlay->refs_.empty() && overlay->refs_.back() == entry.ref) {
        overlay->extraCostsPerM_.back() += entry.extraCostPerM;
      } else {
        overlay->refs_.push_back(entry.ref);
        overlay->extraCostsPerM_.push_back(entry.extraCostPerM);
      }
    }
    for (const float cost : overlay->extraCostsPerM_) {
      if (!std::isfinite(cost)) return result;
      overlay->maxExtraCostPerM_ = std::max(overlay->maxExtraCostPerM_, cost);
    }
    result.status = QueryStatus::Ok;
    result.overlay = std::move(overlay);
  } catch (const std::bad_alloc&) {
    result.status = QueryStatus::OutOfMemory;
  }
  return result;
}

float PolyCostOverlay::extraCostPerM(PolyRef ref) const noexcept {
  const auto it = std::lower_bound(refs_.begin(), refs_.end(), ref);
  if (it == refs_.end() || *it != ref) return 0.0f;
  return extraCostsPerM_[static_cast<size_t>(it - refs_.begin())];
}

}  // namespace nav::runtime
