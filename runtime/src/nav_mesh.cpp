/// @file nav_mesh.cpp
/// NavMesh writers and the snapshot publish. A writer holds writerMutex_ while it builds the next
/// snapshot (copy-on-write, see snapshot_builder.h); the publish is a pointer store (current_
/// under publishMutex_, which snapshot() holds only to copy it, and currentRaw_, an atomic). A
/// tile lives as long as any snapshot holding it (shared_ptr ownership).
/// The replaced snapshot goes to retired_, so the last reference a reader drops is never the one
/// that frees it: writers free a retired snapshot once retired_ holds the only reference (no
/// reader can take a new one: readers copy only current_) and no NavQuery's hazard slot pins it.
/// The writer's final decrement is an acquire-release operation on the count the reader's
/// release decremented, so every read the reader made happens before the free.
///
/// Hazard slots (pinCurrent): a NavQuery stores the pointer it read from currentRaw_ into its
/// slot, then reads currentRaw_ again; it uses the snapshot only when both reads agree. All of
/// these, the writer's publish store and the writer's loads of the slots are sequentially
/// consistent, so a writer that retired a snapshot either sees a slot naming it (and keeps it)
/// or the reader's second read saw the newer pointer (and the reader never used the old one).
/// A slot moves off a snapshot with a store after the reader's last read of it, so a writer
/// that no longer sees the snapshot in the slot frees it after those reads.

#include "nav/runtime/nav_mesh.h"

#include <algorithm>
#include <new>
#include <string>

#include "snapshot_builder.h"
#include "snapshot_data.h"
#include "tile_links.h"

namespace nav::runtime {

namespace {

std::string keyName(int32_t x, int32_t z, uint32_t layer) {
  return "tile (" + std::to_string(x) + ", " + std::to_string(z) + ", layer " + std::to_string(layer) + ")";
}

Error tileError(const TileData& tile, const std::string& what) {
  return makeError(ErrorKind::InvalidInput, keyName(tile.x, tile.z, tile.layer) + ": " + what);
}

}  // namespace

NavMesh::NavMesh(const NavMeshParams& params) : params_(params) {
  auto empty = std::make_shared<detail::SnapshotData>();
  empty->params_ = params;
  empty->version_ = 1;
  current_ = std::move(empty);
  currentRaw_.store(current_.get());
}

NavMesh::~NavMesh() = default;

const TileData& PreparedTile::data() const noexcept { return tile_->data; }

uint64_t PreparedTile::contentHash() const noexcept { return tile_->contentHash; }

NavMeshParams NavMesh::paramsFor(const NavHeader& header) {
  NavMeshParams params;
  params.areas = header.areas;
  params.grid = header.grid;
  params.linkClimbM = header.config.agentClimbM;
  params.linkToleranceM = std::max(0.05f, header.config.cellSizeM * 0.5f);
  return params;
}

std::shared_ptr<const Snapshot> NavMesh::snapshot() const noexcept {
  std::lock_guard lock(publishMutex_);
  return current_;
}

uint64_t NavMesh::version() const noexcept { return version_.load(std::memory_order_acquire); }

detail::ReaderSlot* NavMesh::registerReader() const noexcept {
  try {
    std::lock_guard lock(readersMutex_);
    for (const std::unique_ptr<detail::ReaderSlot>& slot : readers_) {
      if (!slot->inUse) {
        slot->inUse = true;
        return slot.get();
      }
    }
    readers_.push_back(std::make_unique<detail::ReaderSlot>());
    readers_.back()->inUse = true;
    return readers_.back().get();
  } catch (...) {  // bad_alloc, or the mutex failing
    return nullptr;
  }
}

void NavMesh::unregisterReader(detail::ReaderSlot* slot) const noexcept {
  if (slot == nullptr) return;
  slot->reading.store(nullptr);
  std::lock_guard lock(readersMutex_);
  slot->inUse = false;
}

const Snapshot* NavMesh::pinCurrent(detail::ReaderSlot& slot) const noexcept {
  const Snapshot* current = currentRaw_.load();
  while (true) {
    slot.reading.store(current);
    const Snapshot* again = currentRaw_.load();
    if (again == current) return current;
    current = again;  // a writer published in between: pin the newer one
  }
}

bool NavMesh::pinned(const Snapshot* snapshot) const noexcept {
  std::lock_guard lock(readersMutex_);
  return std::any_of(readers_.begin(), readers_.end(),
                     [&](const std::unique_ptr<detail::ReaderSlot>& slot) { return slot->reading.load() == snapshot; });
}

Status NavMesh::edit(const std::function<Status(SnapshotBuilder&)>& change) noexcept {
  try {
    std::lock_guard writer(writerMutex_);
    // Only writers replace current_, and we are the only writer: reading it needs no lock.
    SnapshotBuilder builder(*current_, current_->version() + 1);
    if (Status s = change(builder); !s.ok()) return s;
    std::shared_ptr<const Snapshot> next = builder.finish();
    const uint64_t version = next->version();
    retired_.reserve(retired_.size() + 1);  // so the push below cannot throw after the publish
    std::shared_ptr<const Snapshot> old;
    {
      std::lock_guard publish(publishMutex_);
      old = std::move(current_);
      current_ = std::move(next);
      currentRaw_.store(current_.get());
      version_.store(version, std::memory_order_release);
    }
    retired_.push_back(std::move(old));
    reclaimLocked();
    return {};
  } catch (const std::bad_alloc&) {
    return makeError(ErrorKind::Limit, "navmesh update: out of memory");
  } catch (...) {
    return makeError(ErrorKind::Internal, "navmesh update: unexpected failure");
  }
}

size_t NavMesh::reclaimLocked() noexcept {
  // use_count() == 1: only retired_ holds it, and no reader can obtain it again; not pinned: no
  // NavQuery reads it (and none can pin it again: it is no longer current).
  std::erase_if(retired_, [&](const std::shared_ptr<const Snapshot>& s) { return s.use_count() == 1 && !pinned(s.get()); });
  return retired_.size();
}

size_t NavMesh::reclaim() noexcept {
  std::lock_guard writer(writerMutex_);
  return reclaimLocked();
}

Result<PreparedTile> NavMesh::prepareTile(TileData tile, uint64_t contentHash) noexcept {
  try {
    if (Status s = validateTile(tile); !s.ok()) return tileError(tile, s.error().message);
    PreparedTile prepared;
    prepared.tile_ = makeMeshTile(std::move(tile), contentHash);
    return prepared;
  } catch (const std::bad_alloc&) {
    return makeError(ErrorKind::Limit, "prepareTile: out of memory");
  }
}

Status NavMesh::addTile(const PreparedTile& tile) noexcept {
  if (!tile.valid()) return makeError(ErrorKind::InvalidInput, "addTile: empty PreparedTile");
  return edit([&](SnapshotBuilder& builder) -> Status {
    const TileData& data = tile.data();
    if (builder.has({data.x, data.z, data.layer})) return tileError(data, "already resident (use replaceTile)");
    if (!builder.put(tile.tile_)) return tileError(data, "too many tiles resident");
    return {};
  });
}

Status NavMesh::replaceTile(const PreparedTile& tile) noexcept {
  if (!tile.valid()) return makeError(ErrorKind::InvalidInput, "replaceTile: empty PreparedTile");
  return edit([&](SnapshotBuilder& builder) -> Status {
    if (!builder.put(tile.tile_)) return tileError(tile.data(), "too many tiles resident");
    return {};
  });
}

Status NavMesh::replaceTiles(std::span<const PreparedTile> tiles) noexcept {
  if (tiles.empty()) return {};
  try {
    std::vector<TileKey> keys;
    keys.reserve(tiles.size());
    for (const PreparedTile& tile : tiles) {
      if (!tile.valid()) return makeError(ErrorKind::InvalidInput, "replaceTiles: empty PreparedTile");
      keys.push_back({tile.data().x, tile.data().z, tile.data().layer});
    }
    std::sort(keys.begin(), keys.end());
    if (auto twice = std::adjacent_find(keys.begin(), keys.end()); twice != keys.end()) {
      return makeError(ErrorKind::InvalidInput,
                       "replaceTiles: " + keyName(twice->x, twice->z, twice->layer) + " given twice");
    }
  } catch (const std::bad_alloc&) {
    return makeError(ErrorKind::Limit, "replaceTiles: out of memory");
  }
  return edit([&](SnapshotBuilder& builder) -> Status {
    for (const PreparedTile& tile : tiles) {
      if (!builder.put(tile.tile_)) return tileError(tile.data(), "too many tiles resident");
    }
    return {};
  });
}

Status NavMesh::addTile(TileData tile, uint64_t contentHash) noexcept {
  Result<PreparedTile> prepared = prepareTile(std::move(tile), contentHash);
  if (!prepared.ok()) return prepared.error();
  return addTile(prepared.value());
}

Status NavMesh::replaceTile(TileData tile, uint64_t contentHash) noexcept {
  Result<PreparedTile> prepared = prepareTile(std::move(tile), contentHash);
  if (!prepared.ok()) return prepared.error();
  return replaceTile(prepared.value());
}

Status NavMesh::removeTile(int32_t x, int32_t z, uint32_t layer) noexcept {
  return edit([&](SnapshotBuilder& builder) -> Status {
    if (!builder.remove({x, z, layer})) return makeError(ErrorKind::InvalidInput, keyName(x, z, layer) + ": not resident");
    return {};
  });
}

}  // namespace nav::runtime
