/// @file watershed.cpp
/// Watershed region partition of the compact heightfield, after Recast's rcBuildRegions
/// (itself after the classic watershed transform): the tile border strips get their own
/// regions (tagged kBorderRegionBit) so the mesh half cuts exactly at the tile edge; then the
/// distance field is flooded from its highest level down, two distance units a step: existing
/// regions first grow into the newly uncovered spans, and what remains seeds new regions.
/// Finally small islands are removed and small regions merged into their smallest neighbour.
/// Regions never contain spans of two different area ids.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "raster_stages.h"

namespace nav::bake {
namespace {

/// Growth iterations per flood level (Recast's expandIters).
constexpr int kExpandIterationsPerLevel = 8;
/// Largest raw region id before the border bit.
constexpr uint16_t kMaxRegionId = kBorderRegionBit - 1;

bool isBorderRegion(uint16_t region) { return (region & kBorderRegionBit) != 0; }

/// Adds `value` to the sorted set `set`.
void insertSorted(std::vector<uint16_t>& set, uint16_t value) {
  const auto it = std::lower_bound(set.begin(), set.end(), value);
  if (it == set.end() || *it != value) set.insert(it, value);
}

bool containsSorted(const std::vector<uint16_t>& set, uint16_t value) {
  return std::binary_search(set.begin(), set.end(), value);
}

/// The state of one watershed run over a compact heightfield.
class WatershedBuilder {
 public:
  explicit WatershedBuilder(CompactHeightfield& field) : field_(field) {
    field.regions.assign(field.spans.size(), kNoRegion);
    growDistance_.assign(field.spans.size(), 0);
    frontierMark_.assign(field.spans.size(), 0);
  }

  /// Paints the four tile-border strips, each its own region with kBorderRegionBit.
  void paintBorders() {
    const int32_t border = field_.borderCells;
    if (border <= 0) return;
    const int32_t bw = std::min(field_.width, border), bd = std::min(field_.depth, border);
    paintRect(0, bw, 0, field_.depth);
    paintRect(field_.width - bw, field_.width, 0, field_.depth);
    paintRect(0, field_.width, 0, bd);
    paintRect(0, field_.width, field_.depth - bd, field_.depth);
  }

  /// Floods the distance field level by level, then grows regions over what is left.
  /// pending_ holds the unassigned spans uncovered so far (distance >= level), by span index.
  void flood() {
    sortByDistance();
    size_t uncovered = 0;
    pending_.clear();
    int32_t level = (field_.maxDistance + 1) & ~1;
    while (level > 0) {
      level = level >= 2 ? level - 2 : 0;
      const size_t oldCount = pending_.size();
      while (uncovered < byDistance_.size() && field_.distances[byDistance_[uncovered]] >= level) {
        pending_.push_back(byDistance_[uncovered++]);
      }
      mergeUncoveredRuns(oldCount);
      growRegions(kExpandIterationsPerLevel, level);
      seedRegions(level);
    }
    growRegions(0, 0);
  }

  uint16_t nextRegionId() const { return nextRegion_; }

 private:
  /// pending_[oldCount..] holds one run per distance value, each by span index (byDistance_'s
  /// order): merges those runs, then the result into the sorted pending_[..oldCount].
  void mergeUncoveredRuns(size_t oldCount) {
    const auto at = [&](size_t i) { return pending_.begin() + static_cast<std::ptrdiff_t>(i); };
    size_t runStart = oldCount;
    while (runStart < pending_.size()) {
      const uint16_t distance = field_.distances[pending_[runStart]];
      size_t runEnd = runStart + 1;
      while (runEnd < pending_.size() && field_.distances[pending_[runEnd]] == distance) ++runEnd;
      std::inplace_merge(at(oldCount), at(runStart), at(runEnd));
      runStart = runEnd;
    }
    std::inplace_merge(pending_.begin(), at(oldCount), pending_.end());
  }

  int32_t neighbour(uint32_t s, int dir) const { return field_.linkedSpans[s][dir]; }

  /// Paints the spans of cells [x0, x1) x [z0, z1) with a new border region (its id is taken
  /// even when the strip holds no span); only the part within the occupied box can hold any.
  void paintRect(int32_t x0, int32_t x1, int32_t z0, int32_t z1) {
    const uint16_t id = static_cast<uint16_t>(nextRegion_ | kBorderRegionBit);
    ++nextRegion_;
    const CellBox box = field_.cellsToVisit();
    for (int32_t cz = std::max(z0, box.minZ); cz < std::min(z1, box.maxZ + 1); ++cz) {
      for (int32_t cx = std::max(x0, box.minX); cx < std::min(x1, box.maxX + 1); ++cx) {
        const CompactCell& cell = field_.cells[static_cast<size_t>(field_.cellIndex(cx, cz))];
        for (uint32_t s = cell.firstSpan; s < cell.firstSpan + cell.spanCount; ++s) {
          if (field_.areas[s] != kAreaNull) field_.regions[s] = id;
        }
      }
    }
  }

  bool unassigned(uint32_t s, int32_t level) const {
    return field_.regions[s] == kNoRegion && field_.areas[s] != kAreaNull && field_.distances[s] >= level;
  }

  /// Walkable spans without a region, by distance (highest first), then by index.
  void sortByDistance() {
    std::vector<uint32_t> count(static_cast<size_t>(field_.maxDistance) + 2, 0);
    for (uint32_t s = 0; s < field_.spans.size(); ++s) {
      if (unassigned(s, 0)) ++count[field_.maxDistance - field_.distances[s] + 1u];
    }
    for (size_t d = 1; d < count.size(); ++d) count[d] += count[d - 1];
    byDistance_.resize(count.back());
    for (uint32_t s = 0; s < field_.spans.size(); ++s) {
      if (unassigned(s, 0)) byDistance_[count[field_.maxDistance - field_.distances[s]]++] = s;
    }
  }

  /// Grows existing (non-border) regions into the pending spans, one ring a pass (every pass
  /// reads the previous state, so the order of spans never matters). 0 iterations = no limit.
  /// The first pass looks at every pending span; a later pass only at the pending neighbours of
  /// the spans the pass before it painted, as nothing else around the others changed.
  void growRegions(int maxIterations, int32_t level) {
    pending_.erase(std::remove_if(pending_.begin(), pending_.end(),
                                  [&](uint32_t s) { return field_.regions[s] != kNoRegion; }),
                   pending_.end());
    updates_.clear();
    for (const uint32_t s : pending_) addGrowth(s);
    for (int iteration = 1; !updates_.empty(); ++iteration) {
      for (const GrowUpdate& u : updates_) {
        field_.regions[u.span] = u.region;
        growDistance_[u.span] = u.distance;
      }
      if (maxIterations > 0 && iteration >= maxIterations) break;
      collectFrontier(level);
      updates_.clear();
      for (const uint32_t s : frontier_) addGrowth(s);
    }
    // pending_ may still list spans painted above; seedRegions and the next call skip them.
  }

  void addGrowth(uint32_t s) {
    const GrowUpdate update = bestGrowth(s);
    if (update.region != kNoRegion) updates_.push_back(update);
  }

  /// frontier_ = the pending spans (unassigned, uncovered at `level`) next to a span in updates_.
  void collectFrontier(int32_t level) {
    ++frontierStamp_;
    frontier_.clear();
    for (const GrowUpdate& u : updates_) {
      for (const int32_t a : field_.linkedSpans[u.span]) {
        if (a < 0 || frontierMark_[a] == frontierStamp_ || !unassigned(static_cast<uint32_t>(a), level)) continue;
        frontierMark_[a] = frontierStamp_;
        frontier_.push_back(static_cast<uint32_t>(a));
      }
    }
  }

  struct GrowUpdate {
    uint32_t span = 0;
    uint16_t region = kNoRegion;
    uint16_t distance = 0;
  };

  GrowUpdate bestGrowth(uint32_t s) const {
    GrowUpdate best{s, kNoRegion, 0xffff};
    for (int dir = 0; dir < 4; ++dir) {
      const int32_t a = neighbour(s, dir);
      if (a < 0 || field_.areas[a] != field_.areas[s]) continue;
      const uint16_t region = field_.regions[a];
      if (region == kNoRegion || isBorderRegion(region)) continue;
      if (growDistance_[a] + 2 < best.distance) {
        best.region = region;
        best.distance = static_cast<uint16_t>(growDistance_[a] + 2);
      }
    }
    return best;
  }

  void seedRegions(int32_t level) {
    for (const uint32_t s : pending_) {
      if (field_.regions[s] != kNoRegion || nextRegion_ >= kMaxRegionId) continue;
      if (floodFrom(s, level, nextRegion_)) ++nextRegion_;
    }
  }

  /// True when a neighbour (straight or diagonal) of `s` with the same area already belongs to a
  /// region other than `region`: `s` then stays unassigned so two regions never fuse.
  bool touchesOtherRegion(uint32_t s, uint16_t region) const {
    for (int dir = 0; dir < 4; ++dir) {
      const int32_t a = neighbour(s, dir);
      if (a < 0 || field_.areas[a] != field_.areas[s]) continue;
      const uint16_t r = field_.regions[a];
      if (r != kNoRegion && r != region && !isBorderRegion(r)) return true;
      const int32_t diagonal = neighbour(static_cast<uint32_t>(a), (dir + 1) & 3);
      if (diagonal < 0 || field_.areas[diagonal] != field_.areas[s]) continue;
      const uint16_t rd = field_.regions[diagonal];
      if (rd != kNoRegion && rd != region && !isBorderRegion(rd)) return true;
    }
    return false;
  }

  bool floodFrom(uint32_t seed, int32_t level, uint16_t region) {
    const int32_t lowest = level >= 2 ? level - 2 : 0;
    const uint8_t area = field_.areas[seed];
    stack_.clear();
    stack_.push_back(seed);
    field_.regions[seed] = region;
    growDistance_[seed] = 0;
    int64_t painted = 0;
    while (!stack_.empty()) {
      const uint32_t s = stack_.back();
      stack_.pop_back();
      if (touchesOtherRegion(s, region)) {
        field_.regions[s] = kNoRegion;
        continue;
      }
      ++painted;
      for (int dir = 0; dir < 4; ++dir) {
        const int32_t a = neighbour(s, dir);
        if (a < 0 || field_.areas[a] != area || field_.distances[a] < lowest || field_.regions[a] != kNoRegion) continue;
        field_.regions[a] = region;
        growDistance_[a] = 0;
        stack_.push_back(static_cast<uint32_t>(a));
      }
    }
    return painted > 0;
  }

  CompactHeightfield& field_;
  std::vector<uint16_t> growDistance_;  ///< steps from the flooded core, for growth priority
  std::vector<uint32_t> byDistance_;  ///< unassigned walkable spans, highest distance first
  std::vector<uint32_t> pending_;     ///< uncovered spans still without a region, by index
  std::vector<GrowUpdate> updates_;
  std::vector<uint32_t> frontier_;      ///< spans a growth pass looks at after the first
  std::vector<uint32_t> frontierMark_;  ///< per span: frontierStamp_ when in frontier_
  uint32_t frontierStamp_ = 0;
  std::vector<uint32_t> stack_;
  uint16_t nextRegion_ = 1;
};

/// A region's size and who it touches, for removal and merging.
struct RegionInfo {
  uint16_t id = 0;                   ///< current id (merged regions share one)
  uint8_t area = kAreaNull;          ///< area id of its spans
  int64_t spanCount = 0;             ///< spans in the region
  bool overlapsItself = false;       ///< two of its spans in one column: never merged
  bool visited = false;              ///< island walk bookkeeping
  std::vector<uint16_t> neighbours;  ///< ids of adjacent regions; 0 = a wall or drop
  std::vector<uint16_t> floors;      ///< ids of regions above or below it in some column
};

/// Region adjacency and sizes, then small-island removal, merging, and id compaction.
class RegionMerger {
 public:
  RegionMerger(CompactHeightfield& field, uint16_t regionIdCount) : field_(field), regions_(regionIdCount) {
    for (uint16_t i = 0; i < regionIdCount; ++i) regions_[i].id = i;
    collect();
  }

  void removeSmallIslands(int64_t minAreaCells) {
    std::vector<uint16_t> island;
    for (size_t i = 1; i < regions_.size(); ++i) {
      RegionInfo& start = regions_[i];
      if (start.id == 0 || start.visited || start.spanCount == 0) continue;
      island.assign(1, static_cast<uint16_t>(i));
      start.visited = true;
      int64_t cells = 0;
      bool touchesTileBorder = false;
      for (size_t k = 0; k < island.size(); ++k) {
        const RegionInfo& region = regions_[island[k]];
        cells += region.spanCount;
        for (const uint16_t n : region.neighbours) {
          if (isBorderRegion(n)) {
            touchesTileBorder = true;
            continue;
          }
          if (n == 0 || regions_[n].visited || regions_[n].id == 0) continue;
          regions_[n].visited = true;
          island.push_back(n);
        }
      }
      if (cells >= minAreaCells || touchesTileBorder) continue;
      for (const uint16_t r : island) {
        regions_[r].spanCount = 0;
        regions_[r].id = 0;
      }
    }
  }

  void mergeSmallRegions(int64_t mergeAreaCells) {
    bool merged = true;
    while (merged) {
      merged = false;
      for (size_t i = 1; i < regions_.size(); ++i) {
        RegionInfo& region = regions_[i];
        if (region.id == 0 || region.spanCount == 0 || region.overlapsItself) continue;
        const bool touchesWall = containsSorted(region.neighbours, 0);
        if (region.spanCount > mergeAreaCells && touchesWall) continue;
        const uint16_t target = smallestMergeableNeighbour(region);
        if (target == region.id) continue;
        mergeInto(target, region.id);
        merged = true;
      }
    }
  }

  /// Renumbers the surviving regions 1..n and writes them to the spans; returns n.
  uint16_t writeCompactIds() {
    std::vector<uint16_t> newId(regions_.size(), 0);
    uint16_t count = 0;
    for (size_t i = 1; i < regions_.size(); ++i) {
      if (regions_[i].id == 0 || regions_[i].spanCount == 0) continue;  // removed or merged away
      newId[i] = ++count;
    }
    for (uint16_t& r : field_.regions) {
      if (r != kNoRegion && !isBorderRegion(r)) r = newId[regions_[r].id];
    }
    return count;
  }

 private:
  void collect() {
    const CellBox box = field_.cellsToVisit();
    for (int32_t cz = box.minZ; cz <= box.maxZ; ++cz) {
      for (int32_t cx = box.minX; cx <= box.maxX; ++cx) {
        const CompactCell& cell = field_.cells[static_cast<size_t>(field_.cellIndex(cx, cz))];
        for (uint32_t s = cell.firstSpan; s < cell.firstSpan + cell.spanCount; ++s) {
          collectSpan(s);
          collectFloors(cell, s);
        }
      }
    }
  }

  void collectSpan(uint32_t s) {
    const uint16_t r = field_.regions[s];
    if (r == kNoRegion || isBorderRegion(r)) return;
    RegionInfo& region = regions_[r];
    ++region.spanCount;
    region.area = field_.areas[s];
    for (int dir = 0; dir < 4; ++dir) {
      const int32_t a = field_.linkedSpans[s][dir];
      const uint16_t other = a < 0 ? kNoRegion : field_.regions[a];
      if (other != r) insertSorted(region.neighbours, other);
    }
  }

  void collectFloors(const CompactCell& cell, uint32_t s) {
    const uint16_t r = field_.regions[s];
    if (r == kNoRegion || isBorderRegion(r)) return;
    for (uint32_t t = s + 1; t < cell.firstSpan + cell.spanCount; ++t) {
      const uint16_t other = field_.regions[t];
      if (other == kNoRegion || isBorderRegion(other)) continue;
      if (other == r) {
        regions_[r].overlapsItself = true;
        continue;
      }
      insertSorted(regions_[r].floors, other);
      insertSorted(regions_[other].floors, r);
    }
  }

  bool canMerge(const RegionInfo& a, const RegionInfo& b) const {
    return a.area == b.area && !containsSorted(a.floors, b.id) && !containsSorted(b.floors, a.id);
  }

  uint16_t smallestMergeableNeighbour(const RegionInfo& region) const {
    uint16_t best = region.id;
    int64_t bestCount = INT64_MAX;
    for (const uint16_t n : region.neighbours) {
      if (n == 0 || isBorderRegion(n)) continue;
      const RegionInfo& other = regions_[n];
      if (other.id == 0 || other.overlapsItself || other.spanCount == 0) continue;
      if (other.spanCount < bestCount && canMerge(region, other)) {
        bestCount = other.spanCount;
        best = other.id;
      }
    }
    return best;
  }

  /// Merges region `from` into `into` and renames `from` everywhere.
  void mergeInto(uint16_t into, uint16_t from) {
    RegionInfo& target = regions_[into];
    RegionInfo& source = regions_[from];
    target.spanCount += source.spanCount;
    source.spanCount = 0;
    for (const uint16_t n : source.neighbours) insertSorted(target.neighbours, n);
    for (const uint16_t f : source.floors) insertSorted(target.floors, f);
    source.neighbours.clear();
    source.floors.clear();
    for (RegionInfo& region : regions_) {
      if (region.id == from) region.id = into;
      rename(region.neighbours, from, into);
      rename(region.floors, from, into);
    }
    target.neighbours.erase(std::remove(target.neighbours.begin(), target.neighbours.end(), into),
                            target.neighbours.end());
  }

  static void rename(std::vector<uint16_t>& set, uint16_t from, uint16_t into) {
    const auto it = std::lower_bound(set.begin(), set.end(), from);
    if (it == set.end() || *it != from) return;
    set.erase(it);
    insertSorted(set, into);
  }

  CompactHeightfield& field_;
  std::vector<RegionInfo> regions_;
};

}  // namespace

void buildWatershedRegions(CompactHeightfield& field, int32_t minRegionAreaCells, int32_t mergeRegionAreaCells) {
  WatershedBuilder builder(field);
  builder.paintBorders();
  builder.flood();
  RegionMerger merger(field, builder.nextRegionId());
  merger.removeSmallIslands(minRegionAreaCells);
  merger.mergeSmallRegions(mergeRegionAreaCells);
  field.regionCount = merger.writeCompactIds();
}

}  // namespace nav::bake
