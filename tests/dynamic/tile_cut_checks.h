#pragma once
/// @file tile_cut_checks.h
/// What every tile-cut test checks on a cut tile (format validation, convex polygons of one
/// winding, symmetric internal neighbours over the same two vertices, portal edges on the tile
/// border only, no polygon centroid inside a footprint), and footprint builders.

#include <span>
#include <string>

#include "nav/dynamic/tile_cut.h"
#include "nav/format/tile.h"

namespace nav::test {

/// Twice the signed XZ area of polygon `poly` (> 0: counter-clockwise with x right, z up).
double twiceAreaXZ(const TileData& tile, const Poly& poly);
/// The XZ centroid of polygon `poly` (y: the mean of its vertices).
Vec3 centroidXZ(const TileData& tile, const Poly& poly);
/// True when p lies inside the convex outline, farther than `marginM` from its edges.
bool insideOutline(const std::vector<Vec3>& outline, const Vec3& p, double marginM);
/// True when the segment a-b passes through the outline shrunk by `marginM`.
bool segmentCrossesOutline(const std::vector<Vec3>& outline, const Vec3& a, const Vec3& b, double marginM);

/// "" when `tile` passes every check, else what failed first. `winding` is +1 or -1: the sign
/// every polygon's area must have.
std::string cutTileProblem(const TileData& tile, std::span<const dynamic::Footprint> footprints,
                           const dynamic::CutParams& params, int winding);

/// A box footprint centred at (cx, cz), half sizes hx, hz, turned by angleRad about +Y.
dynamic::Footprint boxFootprint(float cx, float cz, float hx, float hz, float angleRad, float minYM, float maxYM);
/// A regular n-gon footprint of circumradius r centred at (cx, cz) (a cylinder's outline).
dynamic::Footprint ngonFootprint(float cx, float cz, float r, int n, float minYM, float maxYM);
/// The outline's area, square metres.
double outlineArea(const dynamic::Footprint& footprint);

}  // namespace nav::test
