/// @file obstacle_world.cpp
/// ObstacleWorld: obstacle records, the tiles under each footprint, the originals kept of those
/// tiles, and the apply step (recut every dirty tile from its original, one replaceTiles).

#include "nav/dynamic/obstacle_world.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace nav::dynamic {

namespace {

using runtime::PreparedTile;
using runtime::TileKey;

Error invalid(const std::string& what) { return makeError(ErrorKind::InvalidInput, what); }

bool emptyBox(const Aabb& box) { return !(box.min.x <= box.max.x && box.min.z <= box.max.z); }

Aabb gridBox(const TileGrid& grid) {
  Aabb box;
  box.min = {grid.originX, -1e30f, grid.originZ};
  box.max = {grid.originX + grid.tileSizeM * static_cast<float>(grid.tilesX), 1e30f,
             grid.originZ + grid.tileSizeM * static_cast<float>(grid.tilesZ)};
  return box;
}

/// The grid columns (or rows) [first, last] a span [lo, hi] of metres touches, clamped.
std::pair<int32_t, int32_t> cellSpan(float lo, float hi, float origin, float size, int32_t count) {
  const auto first = static_cast<int32_t>(std::floor((lo - origin) / size));
  const auto last = static_cast<int32_t>(std::floor((hi - origin) / size));
  return {std::max(first, 0), std::min(last, count - 1)};
}

size_t tileBytes(const TileData& tile) {
  return sizeof(TileData) + tile.verts.capacity() * sizeof(Vec3) + tile.polys.capacity() * sizeof(Poly) +
         tile.detailMeshes.capacity() * sizeof(DetailSubMesh) + tile.detailVerts.capacity() * sizeof(Vec3) +
         tile.detailTris.capacity() * sizeof(DetailTri) + tile.bvTree.capacity() * sizeof(BvNode);
}

void insertSorted(std::vector<TileKey>& keys, const std::vector<TileKey>& more) {
  keys.insert(keys.end(), more.begin(), more.end());
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
}

}  // namespace

ObstacleConfig ObstacleConfig::fromHeader(const NavHeader& header) noexcept {
  ObstacleConfig config;
  config.agentRadiusM = header.config.agentRadiusM;
  config.agentHeightM = header.config.agentHeightM;
  config.agentClimbM = header.config.agentClimbM;
  config.maxVertsPerPoly = header.config.maxVertsPerPoly;
  config.levelBounds = header.worldBounds;
  return config;
}

Status ObstacleConfig::validate() const {
  if (!(std::isfinite(agentRadiusM) && agentRadiusM >= 0))
    return invalid("obstacle config: agentRadiusM must be finite and >= 0");
  if (!(std::isfinite(agentHeightM) && agentHeightM > 0))
    return invalid("obstacle config: agentHeightM must be finite and > 0");
  if (!(std::isfinite(agentClimbM) && agentClimbM >= 0))
    return invalid("obstacle config: agentClimbM must be finite and >= 0");
  if (maxVertsPerPoly < 3 || maxVertsPerPoly > kMaxVertsPerPoly)
    return invalid("obstacle config: maxVertsPerPoly must be 3 .. 8");
  if (!(std::isfinite(updateIntervalS) && updateIntervalS >= 0))
    return invalid("obstacle config: updateIntervalS must be finite and >= 0");
  return {};
}

double ObstacleMemory::bytesPerObstacle() const noexcept {
  if (obstacles == 0) return 0;
  return static_cast<double>(recordBytes + originalTileBytes + cutTileBytes) / static_cast<double>(obstacles);
}

ObstacleWorld::ObstacleWorld(runtime::NavMesh& mesh, const ObstacleConfig& config)
    : mesh_(mesh), config_(config),
      levelBounds_(emptyBox(config.levelBounds) ? gridBox(mesh.params().grid) : config.levelBounds) {}

Status ObstacleWorld::checkAdmissible(const Footprint& footprint) const {
  const Aabb box = footprintBounds(footprint);
  const float widthM = box.max.x - box.min.x;
  const float depthM = box.max.z - box.min.z;
  if (widthM > levelBounds_.max.x - levelBounds_.min.x || depthM > levelBounds_.max.z - levelBounds_.min.z) {
    return invalid("obstacle: footprint " + std::to_string(widthM) + " x " + std::to_string(depthM) +
                   " m is larger than the level");
  }
  return {};
}

Result<std::vector<TileKey>> ObstacleWorld::tilesUnder(const Footprint& footprint) const {
  const TileGrid& grid = mesh_.params().grid;
  if (!(grid.tileSizeM > 0)) return invalid("obstacle: the mesh has no tile grid");
  const Aabb box = footprintBounds(footprint);
  const auto [x0, x1] = cellSpan(box.min.x, box.max.x, grid.originX, grid.tileSizeM, grid.tilesX);
  const auto [z0, z1] = cellSpan(box.min.z, box.max.z, grid.originZ, grid.tileSizeM, grid.tilesZ);
  std::vector<TileKey> keys;
  const std::shared_ptr<const runtime::Snapshot> snapshot = mesh_.snapshot();
  for (const TileKey& key : snapshot->tileKeys()) {
    if (key.x < x0 || key.x > x1 || key.z < z0 || key.z > z1) continue;
    const auto held = tiles_.find(key);
    const Aabb& bounds = held != tiles_.end() ? held->second.original.data().bounds : snapshot->tileAt(key)->bounds;
    if (bounds.max.y < footprint.minYM || bounds.min.y > footprint.maxYM) continue;  // a layer above or below
    keys.push_back(key);
  }
  if (keys.empty()) return invalid("obstacle: the footprint touches no tile of the level (outside it)");
  return keys;
}

ObstacleWorld::Obstacle* ObstacleWorld::live(ObstacleId id) noexcept {
  if (id.index >= slots_.size()) return nullptr;
  Obstacle& slot = slots_[id.index];
  return slot.live && slot.generation == id.generation ? &slot : nullptr;
}

bool ObstacleWorld::contains(ObstacleId id) const noexcept {
  return id.index < slots_.size() && slots_[id.index].live && slots_[id.index].generation == id.generation;
}

const Footprint* ObstacleWorld::footprint(ObstacleId id) const noexcept {
  return contains(id) ? &slots_[id.index].footprint : nullptr;
}

std::vector<Footprint> ObstacleWorld::footprints() const {
  std::vector<Footprint> all;
  for (const Obstacle& slot : slots_) {
    if (slot.live) all.push_back(slot.footprint);
  }
  return all;
}

Status ObstacleWorld::captureOriginals(const std::vector<TileKey>& tiles) {
  std::vector<std::pair<TileKey, PreparedTile>> originals;  // all or nothing
  const std::shared_ptr<const runtime::Snapshot> snapshot = mesh_.snapshot();
  for (const TileKey& key : tiles) {
    if (tiles_.contains(key)) continue;
    const TileData* resident = snapshot->tileAt(key);
    if (resident == nullptr) return invalid("obstacle: a tile under it is no longer resident");
    Result<PreparedTile> original = runtime::NavMesh::prepareTile(*resident, snapshot->contentHashAt(key));
    if (!original.ok()) return original.error();
    originals.emplace_back(key, original.value());
  }
  for (auto& [key, original] : originals) tiles_[key] = TileState{original, original, {}};
  return {};
}

void ObstacleWorld::attach(uint32_t slot, const std::vector<TileKey>& tiles) {
  for (const TileKey& key : tiles) tiles_.at(key).obstacles.push_back(slot);
  insertSorted(dirty_, tiles);
}

void ObstacleWorld::detach(uint32_t slot, const std::vector<TileKey>& tiles) {
  for (const TileKey& key : tiles) std::erase(tiles_.at(key).obstacles, slot);
  insertSorted(dirty_, tiles);
}

Result<ObstacleId> ObstacleWorld::addObstacle(const ObstacleShape& shape, const ObstaclePose& pose) {
  if (Status s = config_.validate(); !s.ok()) return s.error();
  if (Status s = validateObstacle(shape, pose); !s.ok()) return s.error();
  Footprint footprint = obstacleFootprint(shape, pose, {config_.agentRadiusM, config_.agentHeightM});
  if (Status s = checkAdmissible(footprint); !s.ok()) return s.error();
  Result<std::vector<TileKey>> tiles = tilesUnder(footprint);
  if (!tiles.ok()) return tiles.error();
  if (Status s = captureOriginals(tiles.value()); !s.ok()) return s.error();
  const uint32_t index = freeSlots_.empty() ? static_cast<uint32_t>(slots_.size()) : freeSlots_.back();
  if (freeSlots_.empty()) {
    slots_.emplace_back();
  } else {
    freeSlots_.pop_back();
  }
  attach(index, tiles.value());
  Obstacle& slot = slots_[index];
  slot.shape = shape;
  slot.pose = pose;
  slot.footprint = std::move(footprint);
  slot.tiles = std::move(tiles).value();
  slot.live = true;
  ++liveCount_;
  return ObstacleId{index, slot.generation};
}

Status ObstacleWorld::moveObstacle(ObstacleId id, const ObstaclePose& pose) {
  Obstacle* slot = live(id);
  if (slot == nullptr) return invalid("moveObstacle: stale or unknown obstacle id");
  if (Status s = validateObstacle(slot->shape, pose); !s.ok()) return s;
  Footprint footprint = obstacleFootprint(slot->shape, pose, {config_.agentRadiusM, config_.agentHeightM});
  if (Status s = checkAdmissible(footprint); !s.ok()) return s;
  Result<std::vector<TileKey>> tiles = tilesUnder(footprint);
  if (!tiles.ok()) return tiles.error();
  if (Status s = captureOriginals(tiles.value()); !s.ok()) return s;
  detach(id.index, slot->tiles);
  attach(id.index, tiles.value());
  slot->pose = pose;
  slot->footprint = std::move(footprint);
  slot->tiles = std::move(tiles).value();
  return {};
}

Status ObstacleWorld::removeObstacle(ObstacleId id) {
  Obstacle* slot = live(id);
  if (slot == nullptr) return invalid("removeObstacle: stale or unknown obstacle id");
  detach(id.index, slot->tiles);
  slot->live = false;
  slot->tiles.clear();
  slot->footprint = {};
  slot->generation = slot->generation == UINT32_MAX ? 1 : slot->generation + 1;
  freeSlots_.push_back(id.index);
  --liveCount_;
  return {};
}

Result<PreparedTile> ObstacleWorld::cutOne(const TileKey& key, const TileState& state) const {
  if (state.obstacles.empty()) return state.original;
  std::vector<Footprint> footprints;
  footprints.reserve(state.obstacles.size());
  for (uint32_t slot : state.obstacles) footprints.push_back(slots_[slot].footprint);
  const CutParams params = cutParamsFor(mesh_.params().grid, key.x, key.z, config_.maxVertsPerPoly);
  Result<TileData> cut = cutTile(state.original.data(), footprints, params);
  if (!cut.ok()) return cut.error();
  return runtime::NavMesh::prepareTile(std::move(cut).value(), 0);
}

UpdateStats ObstacleWorld::apply() {
  const auto start = std::chrono::steady_clock::now();
  UpdateStats stats;
  std::vector<PreparedTile> batch;
  batch.reserve(dirty_.size());
  for (const TileKey& key : dirty_) {
    Result<PreparedTile> tile = cutOne(key, tiles_.at(key));
    if (!tile.ok()) {
      stats.status = tile.error();
      stats.version = mesh_.version();
      return stats;
    }
    batch.push_back(tile.value());
  }
  stats.status = mesh_.replaceTiles(batch);
  if (stats.status.ok()) {
    for (size_t i = 0; i < dirty_.size(); ++i) {
      auto state = tiles_.find(dirty_[i]);
      state->second.current = batch[i];
      if (state->second.obstacles.empty()) tiles_.erase(state);  // back to its original
    }
    stats.tilesRebuilt = static_cast<uint32_t>(batch.size());
    stats.published = !batch.empty();
    dirty_.clear();
  }
  stats.version = mesh_.version();
  stats.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return stats;
}

UpdateStats ObstacleWorld::update(double nowS) {
  UpdateStats stats;
  stats.version = mesh_.version();
  if (!std::isfinite(nowS)) {
    stats.status = invalid("ObstacleWorld::update: time is not finite");
    return stats;
  }
  constexpr double kClockSlackS = 1e-9;  // k/60 - j/60 may round just below (k - j)/60
  if (dirty_.empty() || (appliedOnce_ && nowS - lastApplyS_ < config_.updateIntervalS - kClockSlackS)) return stats;
  lastApplyS_ = nowS;
  appliedOnce_ = true;
  return apply();
}

UpdateStats ObstacleWorld::flush() {
  if (dirty_.empty()) {
    UpdateStats stats;
    stats.version = mesh_.version();
    return stats;
  }
  return apply();
}

ObstacleMemory ObstacleWorld::memory() const {
  ObstacleMemory memory;
  memory.obstacles = liveCount_;
  memory.recordBytes = slots_.capacity() * sizeof(Obstacle);
  for (const Obstacle& slot : slots_) {
    memory.recordBytes += slot.footprint.outline.capacity() * sizeof(Vec3) + slot.tiles.capacity() * sizeof(TileKey);
  }
  for (const auto& [key, state] : tiles_) {
    memory.recordBytes += sizeof(TileState) + state.obstacles.capacity() * sizeof(uint32_t);
    memory.originalTileBytes += tileBytes(state.original.data());
    if (&state.current.data() != &state.original.data()) memory.cutTileBytes += tileBytes(state.current.data());
    ++memory.tilesHeld;
  }
  return memory;
}

}  // namespace nav::dynamic
