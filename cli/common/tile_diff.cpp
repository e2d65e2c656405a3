/// @file tile_diff.cpp
/// Matching tiles of two .nav files by grid position; see tile_diff.h.

#include "tile_diff.h"

#include <map>
#include <tuple>

namespace nav::cli {

const char* changeName(TileChange change) {
  switch (change) {
    case TileChange::Added: return "added";
    case TileChange::Removed: return "removed";
    case TileChange::Changed: return "changed";
    case TileChange::Unchanged: return "unchanged";
  }
  return "unknown";
}

std::vector<TileDiffEntry> diffTiles(const LoadedNav& before, const LoadedNav& after) {
  using Key = std::tuple<int32_t, int32_t, uint32_t>;
  std::map<Key, TileDiffEntry> entries;
  for (size_t i = 0; i < before.file.tiles.size(); ++i) {
    const TileRecord& r = before.file.tiles[i];
    TileDiffEntry& e = entries[{r.x, r.z, r.layer}];
    e.x = r.x;
    e.z = r.z;
    e.layer = r.layer;
    e.before = i;
  }
  for (size_t i = 0; i < after.file.tiles.size(); ++i) {
    const TileRecord& r = after.file.tiles[i];
    TileDiffEntry& e = entries[{r.x, r.z, r.layer}];
    e.x = r.x;
    e.z = r.z;
    e.layer = r.layer;
    e.after = i;
  }
  std::vector<TileDiffEntry> result;
  result.reserve(entries.size());
  for (auto& [key, e] : entries) {
    if (!e.before) {
      e.change = TileChange::Added;
    } else if (!e.after) {
      e.change = TileChange::Removed;
    } else {
      bool same = before.file.tiles[*e.before].contentHash == after.file.tiles[*e.after].contentHash;
      e.change = same ? TileChange::Unchanged : TileChange::Changed;
    }
    result.push_back(e);
  }
  return result;
}

}  // namespace nav::cli
