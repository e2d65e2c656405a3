#pragma once
/// @file loaded_nav.h
/// A .nav read from disk with every tile decoded and validated: what the inspector commands
/// work on. A file that fails to parse or holds one bad tile is an error naming the file.
/// Plain data once loaded; safe to read from many threads.

#include <filesystem>
#include <vector>

#include "nav/format/container.h"

namespace nav::cli {

/// A parsed .nav and its decoded tiles (tiles[i] belongs to file.tiles[i]).
struct LoadedNav {
  NavFile file;                 ///< header, table and bytes
  std::vector<TileData> tiles;  ///< every tile, decoded and validated
};

/// Reads `path`, parses it and decodes every tile; the first problem is the error.
Result<LoadedNav> loadNavWithTiles(const std::filesystem::path& path);

/// Box of every tile's bounds; the header's world bounds when the file has no tiles.
Aabb navmeshBounds(const LoadedNav& nav);

}  // namespace nav::cli
