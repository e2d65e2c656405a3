#pragma once
/// @file diff_svg.h
/// The picture of a tile diff, for code review: the navmeshes from above (x to the right, z
/// down), the tile grid, the after-file's polygons filled, the before-file's polygons of removed
/// and changed tiles as dashed outlines, added/removed/changed tiles shaded in distinct colours,
/// a legend and a title naming both files. Pure function; safe from any thread.

#include <string>
#include <vector>

#include "tile_diff.h"

namespace nav::cli {

/// A self-contained SVG 1.1 document of the diff.
std::string renderDiffSvg(const LoadedNav& before, const LoadedNav& after, const std::vector<TileDiffEntry>& diff,
                          const std::string& beforeName, const std::string& afterName);

}  // namespace nav::cli
