#pragma once
/// @file tile_cut_input.h
/// Internal to nav::dynamic: the checks cutTile makes on its input before cutting, and the
/// footprints in the form the clipper uses.
///
/// Threading: pure functions.

#include <span>
#include <vector>

#include "cut_mesh.h"
#include "nav/dynamic/tile_cut.h"

namespace nav::dynamic::detail {

/// A checked footprint: its outline counter-clockwise in the (x, z) frame, repeats dropped.
struct PreparedFootprint {
  Ring outline;                                   ///< convex, positive area
  double minX = 0, maxX = 0, minZ = 0, maxZ = 0;  ///< XZ box of the outline, metres
  float minYM = 0;                                ///< blocked height range, metres
  float maxYM = 0;                                ///< see minYM
};

/// The footprints checked (3 .. 32 finite points, convex, positive area, minYM <= maxYM) and
/// prepared; the error names the first bad footprint and what is wrong with it.
Result<std::vector<PreparedFootprint>> prepareFootprints(std::span<const Footprint> footprints);
/// Checks the params (maxVertsPerPoly 3 .. 8, finite tile square, tileSizeM >= 0).
Status checkCutParams(const CutParams& params);

}  // namespace nav::dynamic::detail
