/// @file snapshot_builder.cpp
/// Copy-on-write construction of the next Snapshot (see snapshot_builder.h).

#include "snapshot_builder.h"

#include <algorithm>

#include "islands.h"
#include "tile_links.h"

namespace nav::runtime {

namespace {

auto lowerBound(std::vector<detail::TileIndexEntry>& index, const TileKey& key) {
  return std::lower_bound(index.begin(), index.end(), key,
                          [](const detail::TileIndexEntry& e, const TileKey& k) { return e.key < k; });
}

constexpr uint32_t kMaxSalt = (1u << kPolyRefSaltBits) - 1;

}  // namespace

SnapshotBuilder::SnapshotBuilder(const Snapshot& previous, uint64_t version)
    : next_(std::make_shared<detail::SnapshotData>(detail::dataOf(previous))) {
  next_->version_ = version;
}

bool SnapshotBuilder::has(const TileKey& key) const {
  auto& index = next_->index_;
  const auto it = lowerBound(index, key);
  return it != index.end() && it->key == key;
}

void SnapshotBuilder::bumpSalt(uint32_t slot) {
  uint32_t& salt = next_->slots_[slot].salt;
  salt = salt >= kMaxSalt ? 1 : salt + 1;
}

uint32_t SnapshotBuilder::takeSlot() {
  detail::SnapshotData& s = *next_;
  if (!s.freeSlots_.empty()) {
    const uint32_t slot = s.freeSlots_.back();
    s.freeSlots_.pop_back();
    return slot;
  }
  if (s.slots_.size() >= kMaxTileSlots) return kMaxTileSlots;
  s.slots_.push_back(detail::SlotEntry{nullptr, nullptr, 1, 0});
  s.tileOwners_.emplace_back();
  s.linkOwners_.emplace_back();
  return static_cast<uint32_t>(s.slots_.size() - 1);
}

bool SnapshotBuilder::put(std::shared_ptr<const detail::MeshTile> tile) {
  detail::SnapshotData& s = *next_;
  const TileKey key{tile->data.x, tile->data.z, tile->data.layer};
  auto it = lowerBound(s.index_, key);
  uint32_t slot = 0;
  if (it != s.index_.end() && it->key == key) {
    slot = it->slot;
    bumpSalt(slot);
  } else {
    slot = takeSlot();
    if (slot == kMaxTileSlots) return false;
    s.index_.insert(it, detail::TileIndexEntry{key, slot});
  }
  s.tileOwners_[slot] = std::move(tile);
  s.linkOwners_[slot].reset();
  changed_.push_back(key);
  return true;
}

bool SnapshotBuilder::remove(const TileKey& key) {
  detail::SnapshotData& s = *next_;
  auto it = lowerBound(s.index_, key);
  if (it == s.index_.end() || it->key != key) return false;
  const uint32_t slot = it->slot;
  s.index_.erase(it);
  bumpSalt(slot);
  s.tileOwners_[slot].reset();
  s.linkOwners_[slot].reset();
  s.freeSlots_.push_back(slot);
  changed_.push_back(key);
  return true;
}

void SnapshotBuilder::refreshSlots(bool links) {
  detail::SnapshotData& s = *next_;
  uint32_t polyBase = 0;
  for (size_t slot = 0; slot < s.slots_.size(); ++slot) {
    detail::SlotEntry& entry = s.slots_[slot];
    entry.tile = s.tileOwners_[slot].get();
    entry.polyBase = polyBase;
    if (entry.tile) polyBase += static_cast<uint32_t>(entry.tile->data.polys.size());
    if (links) entry.links = s.linkOwners_[slot].get();
  }
  s.totalPolys_ = polyBase;
}

void SnapshotBuilder::relink() {
  std::vector<uint32_t> slots;
  for (const TileKey& key : changed_) {
    next_->slotsAt(key.x, key.z, slots);
    next_->slotsAt(key.x + 1, key.z, slots);
    next_->slotsAt(key.x - 1, key.z, slots);
    next_->slotsAt(key.x, key.z + 1, slots);
    next_->slotsAt(key.x, key.z - 1, slots);
  }
  std::sort(slots.begin(), slots.end());
  slots.erase(std::unique(slots.begin(), slots.end()), slots.end());
  for (const uint32_t slot : slots) next_->linkOwners_[slot] = buildTileLinks(*next_, slot);
}

std::shared_ptr<const Snapshot> SnapshotBuilder::finish() {
  if (changed_.empty()) return std::move(next_);  // no tile changed: links and islands hold
  refreshSlots(false);  // tile pointers and salts first: the linker reads them
  relink();
  refreshSlots(true);
  next_->islands_ = detail::buildIslands(*next_);
  return std::move(next_);
}

}  // namespace nav::runtime
