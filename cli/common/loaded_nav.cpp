/// @file loaded_nav.cpp
/// Loading a .nav with all its tiles decoded; see loaded_nav.h.

#include "loaded_nav.h"

namespace nav::cli {

Result<LoadedNav> loadNavWithTiles(const std::filesystem::path& path) {
  Result<NavFile> file = readNavFile(path);
  if (!file.ok()) return file.error();
  LoadedNav nav;
  nav.file = std::move(file).value();
  nav.tiles.reserve(nav.file.tiles.size());
  for (size_t i = 0; i < nav.file.tiles.size(); ++i) {
    Result<TileData> tile = nav.file.loadTile(i);
    if (!tile.ok()) return tile.error();
    nav.tiles.push_back(std::move(tile).value());
  }
  return nav;
}

Aabb navmeshBounds(const LoadedNav& nav) {
  Aabb box;
  for (const TileRecord& r : nav.file.tiles) box.expand(r.bounds);
  return box.empty() ? nav.file.header.worldBounds : box;
}

}  // namespace nav::cli
