/// @file islands.cpp
/// buildIslands(): union-find over every link of a finished snapshot, then one pass that numbers
/// the islands in dense order and groups their polygons (see islands.h).

#include "islands.h"

#include <numeric>

#include "mesh_access.h"

namespace nav::runtime::detail {

namespace {

/// Disjoint sets over dense polygon indices (union by index, path halving).
class DisjointSets {
 public:
  explicit DisjointSets(uint32_t count) : parent_(count) { std::iota(parent_.begin(), parent_.end(), 0u); }

  uint32_t find(uint32_t x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }
  /// Joins the sets of a and b; the lower root stays the root.
  void join(uint32_t a, uint32_t b) {
    a = find(a);
    b = find(b);
    if (a < b) parent_[b] = a;
    else if (b < a) parent_[a] = b;
  }

 private:
  std::vector<uint32_t> parent_;
};

/// Joins every polygon of the tile in `slot` with each polygon a link leads to.
void joinLinks(const Snapshot& snapshot, uint32_t slot, DisjointSets& sets) {
  const SlotEntry& entry = snapshot.slots()[slot];
  const MeshTile& tile = *entry.tile;
  for (uint32_t p = 0; p < tile.data.polys.size(); ++p) {
    const uint32_t dense = entry.polyBase + p;
    const PolyLinks links = tile.polyLinks[p];
    for (uint32_t k = links.first; k < links.first + links.count; ++k) {
      sets.join(dense, entry.polyBase + tile.internalLinks[k].poly);
    }
    if (!links.hasPortal) continue;
    for (const CrossLink& link : crossLinksOfChecked(snapshot, encodePolyRef(entry.salt, slot, p))) {
      sets.join(dense, snapshot.denseIndexOf(link.target));
    }
  }
}

/// The ref of every polygon, by dense index.
std::vector<PolyRef> refsByDense(const Snapshot& snapshot) {
  std::vector<PolyRef> refs(snapshot.polygonCount());
  const std::span<const SlotEntry> slots = snapshot.slots();
  for (uint32_t slot = 0; slot < slots.size(); ++slot) {
    if (slots[slot].tile == nullptr) continue;
    const auto count = static_cast<uint32_t>(slots[slot].tile->data.polys.size());
    for (uint32_t p = 0; p < count; ++p) refs[slots[slot].polyBase + p] = encodePolyRef(slots[slot].salt, slot, p);
  }
  return refs;
}

/// Adds polygon `poly`'s area and flags to island `island`'s summary (first: its first polygon).
void summarise(IslandTable& table, uint32_t island, const Poly& poly, bool first) {
  if (first) {
    table.areaMask.push_back(0);
    table.flagsAll.push_back(0xffff);
    table.flagsAny.push_back(0);
    table.oddArea.push_back(0);
  }
  if (poly.area < kAreaCount) table.areaMask[island] |= 1ull << poly.area;
  else table.oddArea[island] = 1;
  table.flagsAll[island] &= poly.flags;
  table.flagsAny[island] |= poly.flags;
}

}  // namespace

std::shared_ptr<const IslandTable> buildIslands(const Snapshot& snapshot) {
  const uint32_t count = snapshot.polygonCount();
  DisjointSets sets(count);
  const std::span<const SlotEntry> slots = snapshot.slots();
  for (uint32_t slot = 0; slot < slots.size(); ++slot) {
    if (slots[slot].tile != nullptr) joinLinks(snapshot, slot, sets);
  }
  auto table = std::make_shared<IslandTable>();
  table->islandOf.assign(count, 0);
  // A root is the lowest dense index of its set, so islands numbered as roots are met run in
  // dense order of their first polygon.
  std::vector<uint32_t> islandOfRoot(count, UINT32_MAX);
  std::vector<uint32_t> sizes;
  const std::vector<PolyRef> refs = refsByDense(snapshot);
  for (uint32_t dense = 0; dense < count; ++dense) {
    const uint32_t root = sets.find(dense);
    const bool first = islandOfRoot[root] == UINT32_MAX;
    if (first) {
      islandOfRoot[root] = static_cast<uint32_t>(sizes.size());
      sizes.push_back(0);
    }
    const uint32_t island = islandOfRoot[root];
    table->islandOf[dense] = island;
    ++sizes[island];
    summarise(*table, island, *snapshot.polyOf(refs[dense]).second, first);
  }
  table->firstByIsland.assign(sizes.size() + 1, 0);
  for (size_t i = 0; i < sizes.size(); ++i) table->firstByIsland[i + 1] = table->firstByIsland[i] + sizes[i];
  table->members.resize(count);
  table->memberBoxes.resize(count);
  std::vector<uint32_t> cursor(table->firstByIsland.begin(), table->firstByIsland.end() - 1);
  for (uint32_t dense = 0; dense < count; ++dense) {
    const uint32_t at = cursor[table->islandOf[dense]]++;
    table->members[at] = refs[dense];
    table->memberBoxes[at] = surfaceBoxOf(snapshot, refs[dense]);
  }
  return table;
}

}  // namespace nav::runtime::detail
