/// @file islands.cpp
/// buildTileParts(): a flood fill over a tile's internal links, once per cooked tile.
/// buildIslands(): union-find over the snapshot's tile parts, joined by cross-tile links, on
/// every finished snapshot (see islands.h).

#include "islands.h"

#include <numeric>

#include "mesh_access.h"

namespace nav::runtime::detail {

namespace {

/// Disjoint sets over indices 0 .. count-1; the lowest index of a set is its root.
class DisjointSets {
 public:
  explicit DisjointSets(uint32_t count) : parent_(count) { std::iota(parent_.begin(), parent_.end(), 0u); }

  /// The root of x's set.
  uint32_t find(uint32_t x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];  // path halving
      x = parent_[x];
    }
    return x;
  }
  /// Joins the sets of a and b.
  void join(uint32_t a, uint32_t b) {
    a = find(a);
    b = find(b);
    if (a < b) parent_[b] = a;
    else if (b < a) parent_[a] = b;
  }

 private:
  std::vector<uint32_t> parent_;
};

/// Joins, for the tile in `slot`, the part of each portal polygon with the part of every polygon
/// its cross-tile links lead to (snapshot-wide part indices, table.firstPartBySlot).
void joinAcrossTiles(const Snapshot& snapshot, const IslandTable& table, uint32_t slot, DisjointSets& sets) {
  const SlotEntry& entry = detail::dataOf(snapshot).slots()[slot];
  const MeshTile& tile = *entry.tile;
  for (const auto& side : tile.portalEdges) {
    for (const auto& [poly, edge] : side) {
      const uint32_t from = table.firstPartBySlot[slot] + tile.parts.partOf[poly];
      for (const CrossLink& link : crossLinksOfChecked(snapshot, encodePolyRef(entry.salt, slot, poly))) {
        if (link.edge != edge) continue;
        const uint32_t targetSlot = slotOf(link.target);
        const MeshTile& target = *detail::dataOf(snapshot).slots()[targetSlot].tile;
        sets.join(from, table.firstPartBySlot[targetSlot] + target.parts.partOf[polyIndexOf(link.target)]);
      }
    }
  }
}

}  // namespace

TileParts buildTileParts(const MeshTile& tile) {
  const auto count = static_cast<uint32_t>(tile.data.polys.size());
  TileParts parts;
  parts.partOf.assign(count, UINT16_MAX);
  parts.polys.reserve(count);
  parts.boxes.reserve(count);
  parts.firstByPart.push_back(0);
  std::vector<uint16_t> stack;
  for (uint32_t seed = 0; seed < count; ++seed) {
    if (parts.partOf[seed] != UINT16_MAX) continue;
    const auto part = static_cast<uint16_t>(parts.count());
    parts.summary.emplace_back();
    parts.partBoxes.push_back(tile.surfaceBoxes[seed]);
    parts.partOf[seed] = part;
    stack.push_back(static_cast<uint16_t>(seed));
    while (!stack.empty()) {
      const uint16_t poly = stack.back();
      stack.pop_back();
      parts.polys.push_back(poly);
      parts.boxes.push_back(tile.surfaceBoxes[poly]);
      parts.partBoxes[part].expand(tile.surfaceBoxes[poly]);
      parts.summary[part].add(tile.data.polys[poly]);
      const PolyLinks links = tile.polyLinks[poly];
      for (uint32_t k = links.first; k < links.first + links.count; ++k) {
        const uint16_t next = tile.internalLinks[k].poly;
        if (parts.partOf[next] == UINT16_MAX) parts.partOf[next] = part, stack.push_back(next);
      }
    }
    parts.firstByPart.push_back(static_cast<uint32_t>(parts.polys.size()));
  }
  return parts;
}

std::shared_ptr<const IslandTable> buildIslands(const Snapshot& snapshot) {
  auto table = std::make_shared<IslandTable>();
  const std::span<const SlotEntry> slots = detail::dataOf(snapshot).slots();
  uint32_t partCount = 0;
  table->firstPartBySlot.resize(slots.size());
  for (uint32_t slot = 0; slot < slots.size(); ++slot) {
    table->firstPartBySlot[slot] = partCount;
    if (slots[slot].tile != nullptr) partCount += slots[slot].tile->parts.count();
  }
  DisjointSets sets(partCount);
  for (uint32_t slot = 0; slot < slots.size(); ++slot) {
    if (slots[slot].tile != nullptr) joinAcrossTiles(snapshot, *table, slot, sets);
  }
  // Number the islands as their roots (lowest part index) are met, then group parts by island.
  table->islandOfPart.assign(partCount, UINT32_MAX);
  for (uint32_t part = 0; part < partCount; ++part) {
    uint32_t& island = table->islandOfPart[sets.find(part)];
    if (island == UINT32_MAX) island = table->islandCount(), table->summary.emplace_back();
    table->islandOfPart[part] = island;
  }
  table->firstByIsland.assign(table->islandCount() + 1, 0);
  for (uint32_t part = 0; part < partCount; ++part) ++table->firstByIsland[table->islandOfPart[part] + 1];
  std::partial_sum(table->firstByIsland.begin(), table->firstByIsland.end(), table->firstByIsland.begin());
  table->parts.resize(partCount);
  table->partBoxes.resize(partCount);
  std::vector<uint32_t> cursor(table->firstByIsland.begin(), table->firstByIsland.end() - 1);
  for (uint32_t slot = 0; slot < slots.size(); ++slot) {
    if (slots[slot].tile == nullptr) continue;
    const TileParts& parts = slots[slot].tile->parts;
    for (uint32_t part = 0; part < parts.count(); ++part) {
      const uint32_t island = table->islandOfPart[table->firstPartBySlot[slot] + part];
      table->partBoxes[cursor[island]] = parts.partBoxes[part];
      table->parts[cursor[island]++] = PartAt{slot, part};
      table->summary[island].add(parts.summary[part]);
    }
  }
  return table;
}

}  // namespace nav::runtime::detail
