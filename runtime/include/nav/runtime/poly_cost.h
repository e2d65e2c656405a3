#pragma once
/// @file poly_cost.h
/// PolyCostOverlay: an extra traversal cost per metre for some polygons, on top of the filter's
/// area costs, for findPath and pathCost (nav_query.h). A path leg through polygon p costs
///
///     length x (filter.costOf(area of p) + extraCostPerM(p))
///
/// The extra is >= 0 and finite, so every leg still costs at least its length times the filter's
/// cheapest area cost: A*'s heuristic (straight-line distance x that cost) stays admissible.
/// Overlays are built by callers that know something the mesh does not (the crowd's density
/// field, nav/crowd/density_field.h); the runtime never builds one itself.
///
/// Refs are matched exactly (salt included), so an entry whose tile was replaced or removed
/// matches no polygon of a newer snapshot: a stale entry is harmless and costs nothing.
///
/// Threading: immutable once built; every member is const and safe to call from any number of
/// threads at once. Share one with std::shared_ptr<const PolyCostOverlay> (PathRequest does).

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "nav/runtime/poly_ref.h"
#include "nav/runtime/status.h"

namespace nav::runtime {

/// One polygon's extra cost.
struct PolyCostEntry {
  PolyRef ref;              ///< the polygon
  float extraCostPerM = 0;  ///< extra cost per metre walked through it, >= 0 and finite
};

class PolyCostOverlay;

/// Result of PolyCostOverlay::build.
struct PolyCostOverlayResult {
  QueryStatus status = QueryStatus::InvalidInput;  ///< Ok; InvalidInput for a negative or non-finite cost, OutOfMemory
  std::shared_ptr<const PolyCostOverlay> overlay;  ///< the overlay (null unless Ok)
};

/// Extra cost per metre per polygon, sorted by ref for O(log n) lookups. See the file comment.
class PolyCostOverlay {
 public:
  /// An overlay of `entries` (any order). Entries of one ref add up (in the order given); null
  /// refs and zero costs are dropped. InvalidInput when a cost is negative, NaN or infinite (or
  /// a sum overflows).
  static PolyCostOverlayResult build(std::span<const PolyCostEntry> entries) noexcept;

  /// The extra cost per metre of `ref`: 0 for a polygon the overlay does not name.
  float extraCostPerM(PolyRef ref) const noexcept;
  /// The largest extra cost per metre (0 for an empty overlay).
  float maxExtraCostPerM() const noexcept { return maxExtraCostPerM_; }
  /// Number of polygons with an extra cost.
  size_t size() const noexcept { return refs_.size(); }
  /// True when no polygon has an extra cost.
  bool empty() const noexcept { return refs_.empty(); }

 private:
  PolyCostOverlay() = default;
  std::vector<PolyRef> refs_;          // sorted, unique
  std::vector<float> extraCostsPerM_;  // beside refs_
  float maxExtraCostPerM_ = 0;
};

}  // namespace nav::runtime
