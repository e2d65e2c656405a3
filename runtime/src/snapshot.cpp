/// @file snapshot.cpp
/// Snapshot: the read side of the tile store - tile lookup by grid key and ref validation.

#include <algorithm>

#include "nav/runtime/nav_mesh.h"
#include "snapshot_data.h"

namespace nav::runtime {

namespace {

const detail::TileIndexEntry* findEntry(std::span<const detail::TileIndexEntry> index, const TileKey& key) {
  const auto it = std::lower_bound(index.begin(), index.end(), key,
                                   [](const detail::TileIndexEntry& e, const TileKey& k) { return e.key < k; });
  return it != index.end() && it->key == key ? &*it : nullptr;
}

}  // namespace

uint64_t Snapshot::version() const noexcept { return detail::dataOf(*this).version_; }

const NavMeshParams& Snapshot::params() const noexcept { return detail::dataOf(*this).params_; }

const AreaState& Snapshot::areaState() const noexcept { return detail::dataOf(*this).areaState_; }

size_t Snapshot::tileCount() const noexcept { return detail::dataOf(*this).index_.size(); }

uint32_t Snapshot::polygonCount() const noexcept { return detail::dataOf(*this).totalPolys_; }

std::vector<TileKey> Snapshot::tileKeys() const {
  const std::span<const detail::TileIndexEntry> index = detail::dataOf(*this).index();
  std::vector<TileKey> keys;
  keys.reserve(index.size());
  for (const detail::TileIndexEntry& entry : index) keys.push_back(entry.key);
  return keys;
}

const TileData* Snapshot::tileAt(const TileKey& key) const noexcept {
  const detail::SnapshotData& data = detail::dataOf(*this);
  const detail::TileIndexEntry* entry = findEntry(data.index_, key);
  return entry ? &data.slots_[entry->slot].tile->data : nullptr;
}

uint64_t Snapshot::contentHashAt(const TileKey& key) const noexcept {
  const detail::SnapshotData& data = detail::dataOf(*this);
  const detail::TileIndexEntry* entry = findEntry(data.index_, key);
  return entry ? data.slots_[entry->slot].tile->contentHash : 0;
}

PolyRef Snapshot::polyRef(const TileKey& key, uint32_t polyIndex) const noexcept {
  const detail::SnapshotData& data = detail::dataOf(*this);
  const detail::TileIndexEntry* entry = findEntry(data.index_, key);
  if (!entry) return {};
  const detail::SlotEntry& slot = data.slots_[entry->slot];
  if (polyIndex >= slot.tile->data.polys.size()) return {};
  return encodePolyRef(slot.salt, entry->slot, polyIndex);
}

QueryStatus Snapshot::check(PolyRef ref) const noexcept {
  const detail::SnapshotData& data = detail::dataOf(*this);
  if (!ref) return QueryStatus::InvalidInput;
  const uint32_t slotIndex = slotOf(ref);
  if (slotIndex >= data.slots_.size()) return QueryStatus::InvalidInput;
  const detail::SlotEntry& slot = data.slots_[slotIndex];
  if (slot.salt != saltOf(ref) || !slot.tile) return QueryStatus::StaleRef;
  if (polyIndexOf(ref) >= slot.tile->data.polys.size()) return QueryStatus::InvalidInput;
  return QueryStatus::Ok;
}

std::pair<const TileData*, const Poly*> Snapshot::polyOf(PolyRef ref) const noexcept {
  const detail::SnapshotData& data = detail::dataOf(*this);
  if (check(ref) != QueryStatus::Ok) return {nullptr, nullptr};
  const TileData& tile = data.slots_[slotOf(ref)].tile->data;
  return {&tile, &tile.polys[polyIndexOf(ref)]};
}

std::span<const detail::CrossLink> detail::SnapshotData::crossLinksOf(PolyRef ref) const noexcept {
  if (check(ref) != QueryStatus::Ok) return {};
  const detail::TileLinks& links = *slots_[slotOf(ref)].links;
  const uint32_t poly = polyIndexOf(ref);
  if (poly + 1 >= links.firstByPoly.size()) return {};
  return std::span<const detail::CrossLink>(links.links).subspan(
      links.firstByPoly[poly], links.firstByPoly[poly + 1] - links.firstByPoly[poly]);
}

void detail::SnapshotData::slotsAt(int32_t x, int32_t z, std::vector<uint32_t>& out) const {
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
