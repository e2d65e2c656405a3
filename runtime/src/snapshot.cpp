/// @file snapshot.cpp
/// Snapshot: the read side of the tile store - tile lookup by grid key and ref validation.

#include <algorithm>

#include "nav/runtime/nav_mesh.h"

namespace nav::runtime {

namespace {

const detail::TileIndexEntry* findEntry(std::span<const detail::TileIndexEntry> index, const TileKey& key) {
  const auto it = std::lower_bound(index.begin(), index.end(), key,
                                   [](const detail::TileIndexEntry& e, const TileKey& k) { return e.key < k; });
  return it != index.end() && it->key == key ? &*it : nullptr;
}

}  // namespace

std::vector<TileKey> Snapshot::tileKeys() const {
  std::vector<TileKey> keys;
  keys.reserve(index_.size());
  for (const detail::TileIndexEntry& entry : index_) keys.push_back(entry.key);
  return keys;
}

const TileData* Snapshot::tileAt(const TileKey& key) const noexcept {
  const detail::TileIndexEntry* entry = findEntry(index_, key);
  return entry ? &slots_[entry->slot].tile->data : nullptr;
}

uint64_t Snapshot::contentHashAt(const TileKey& key) const noexcept {
  const detail::TileIndexEntry* entry = findEntry(index_, key);
  return entry ? slots_[entry->slot].tile->contentHash : 0;
}

PolyRef Snapshot::polyRef(const TileKey& key, uint32_t polyIndex) const noexcept {
  const detail::TileIndexEntry* entry = findEntry(index_, key);
  if (!entry) return {};
  const detail::SlotEntry& slot = slots_[entry->slot];
  if (polyIndex >= slot.tile->data.polys.size()) return {};
  return encodePolyRef(slot.salt, entry->slot, polyIndex);
}

QueryStatus Snapshot::check(PolyRef ref) const noexcept {
  if (!ref) return QueryStatus::InvalidInput;
  const uint32_t slotIndex = slotOf(ref);
  if (slotIndex >= slots_.size()) return QueryStatus::InvalidInput;
  const detail::SlotEntry& slot = slots_[slotIndex];
  if (slot.salt != saltOf(ref) || !slot.tile) return QueryStatus::StaleRef;
  if (polyIndexOf(ref) >= slot.tile->data.polys.size()) return QueryStatus::InvalidInput;
  return QueryStatus::Ok;
}

std::pair<const TileData*, const Poly*> Snapshot::polyOf(PolyRef ref) const noexcept {
  if (check(ref) != QueryStatus::Ok) return {nullptr, nullptr};
  const TileData& tile = slots_[slotOf(ref)].tile->data;
  return {&tile, &tile.polys[polyIndexOf(ref)]};
}

std::span<const detail::CrossLink> Snapshot::crossLinksOf(PolyRef ref) const noexcept {
  if (check(ref) != QueryStatus::Ok) return {};
  const detail::TileLinks& links = *slots_[slotOf(ref)].links;
  const uint32_t poly = polyIndexOf(ref);
  if (poly + 1 >= links.firstByPoly.size()) return {};
  return std::span<const detail::CrossLink>(links.links).subspan(
      links.firstByPoly[poly], links.firstByPoly[poly + 1] - links.firstByPoly[poly]);
}

void Snapshot::slotsAt(int32_t x, int32_t z, std::vector<uint32_t>& out) const {
  // Binary search on (x, z) alone: the first entry not below (x, z) is the first of its layers.
  // Plain index arithmetic (every nearest-polygon query does this once a grid cell).
  const detail::TileIndexEntry* entries = index_.data();
  size_t lo = 0, count = index_.size();
  while (count > 0) {
    const size_t half = count / 2;
    const TileKey& key = entries[lo + half].key;
    if (key.x < x || (key.x == x && key.z < z)) {
      lo += half + 1;
      count -= half + 1;
    } else {
      count = half;
    }
  }
  for (; lo < index_.size() && entries[lo].key.x == x && entries[lo].key.z == z; ++lo) out.push_back(entries[lo].slot);
}

}  // namespace nav::runtime
