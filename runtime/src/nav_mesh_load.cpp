/// @file nav_mesh_load.cpp
/// Loading a NavMesh from a .nav (whole or tile by tile) and swapping in a newer .nav:
/// tiles are matched by (x, z, layer) and compared by their content hash.

#include <new>
#include <string>

#include "nav/runtime/nav_mesh.h"
#include "snapshot_builder.h"
#include "tile_links.h"

namespace nav::runtime {

namespace {

std::string tileName(const TileRecord& record) {
  return "tile (" + std::to_string(record.x) + ", " + std::to_string(record.z) + ", layer " +
         std::to_string(record.layer) + ")";
}

}  // namespace

Result<std::unique_ptr<NavMesh>> NavMesh::fromNavFile(const NavFile& file) {
  try {
    auto mesh = std::make_unique<NavMesh>(paramsFor(file.header));
    Result<UpdateReport> loaded = mesh->updateFrom(file);
    if (!loaded.ok()) return loaded.error();
    return mesh;
  } catch (const std::bad_alloc&) {
    return makeError(ErrorKind::Limit, "navmesh load: out of memory");
  }
}

Status NavMesh::addTileFromFile(const NavFile& file, size_t index) noexcept {
  try {
    if (index >= file.tiles.size()) return makeError(ErrorKind::InvalidInput, "addTileFromFile: no tile " + std::to_string(index));
    Result<TileData> tile = file.loadTile(index);
    if (!tile.ok()) return tile.error();
    return replaceTile(std::move(tile).value(), file.tiles[index].contentHash);
  } catch (const std::bad_alloc&) {
    return makeError(ErrorKind::Limit, "addTileFromFile: out of memory");
  }
}

Result<UpdateReport> NavMesh::updateFrom(const NavFile& newer) noexcept {
  try {
    UpdateReport report;
    // Decode outside the writer lock: only the snapshot build and publish are serialised.
    const std::shared_ptr<const Snapshot> current = snapshot();
    std::vector<std::shared_ptr<const detail::MeshTile>> incoming;
    for (size_t i = 0; i < newer.tiles.size(); ++i) {
      const TileRecord& record = newer.tiles[i];
      const TileKey key{record.x, record.z, record.layer};
      if (current->tileAt(key) && current->contentHashAt(key) == record.contentHash) continue;
      Result<TileData> tile = newer.loadTile(i);
      if (!tile.ok()) return makeError(tile.error().kind, tileName(record) + ": " + tile.error().message);
      incoming.push_back(makeMeshTile(std::move(tile).value(), record.contentHash));
    }
    Status applied = edit([&](SnapshotBuilder& builder) -> Status {
      report = UpdateReport{};
      for (const auto& tile : incoming) {
        const TileKey key{tile->data.x, tile->data.z, tile->data.layer};
        (builder.has(key) ? report.replaced : report.added).push_back(key);
        if (!builder.put(tile)) return makeError(ErrorKind::Limit, "navmesh update: too many tiles resident");
      }
      for (const TileKey& key : current->tileKeys()) {
        if (newer.findTile(key.x, key.z, key.layer) >= 0) continue;
        if (builder.remove(key)) report.removed.push_back(key);
      }
      report.unchanged = newer.tiles.size() - incoming.size();
      return {};
    });
    if (!applied.ok()) return applied.error();
    return report;
  } catch (const std::bad_alloc&) {
    return makeError(ErrorKind::Limit, "navmesh update: out of memory");
  }
}

}  // namespace nav::runtime
