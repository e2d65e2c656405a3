#pragma once
/// @file tile_diff.h
/// Which tiles differ between two .nav files: tiles are matched by (x, z, layer) and compared by
/// content hash (the hash of the raw tile blob), so "changed" means the cooked bytes differ.
/// Pure function over loaded files; safe from any thread.

#include <cstdint>
#include <optional>
#include <vector>

#include "loaded_nav.h"

namespace nav::cli {

/// How a tile differs between the before file (A) and the after file (B).
enum class TileChange : uint8_t {
  Added,      ///< only in B
  Removed,    ///< only in A
  Changed,    ///< in both, content hashes differ
  Unchanged,  ///< in both, same content hash
};

/// The name used in JSON and text output: "added", "removed", "changed", "unchanged".
const char* changeName(TileChange change);

/// One tile position and what happened to it.
struct TileDiffEntry {
  int32_t x = 0;                  ///< tile grid column
  int32_t z = 0;                  ///< tile grid row
  uint32_t layer = 0;             ///< layer
  TileChange change = TileChange::Unchanged;  ///< what happened
  std::optional<size_t> before;   ///< index of the tile in A, if present
  std::optional<size_t> after;    ///< index of the tile in B, if present
};

/// Every tile position of A and B, sorted by (x, z, layer).
std::vector<TileDiffEntry> diffTiles(const LoadedNav& before, const LoadedNav& after);

}  // namespace nav::cli
