#pragma once
/// @file cut_links.h
/// Internal to nav::dynamic: the neighbour codes of the cut polygons.
///
/// Threading: pure functions.

#include <cstdint>
#include <vector>

#include "cut_mesh.h"
#include "nav/dynamic/tile_cut.h"

namespace nav::dynamic::detail {

/// Per output polygon, the neighbour code of each edge: an edge lying on a wall edge of its
/// source polygon stays a wall; one lying on a portal edge keeps that portal code (when the
/// params give a tile square, only if it lies on that side of the square); any other edge links
/// to the polygon holding the same two vertices the other way round, else it is a wall (the
/// footprint's outline). Links are symmetric.
std::vector<std::vector<uint16_t>> deriveNeighbours(const CutMesh& mesh, const TileData& original,
                                                    const CutParams& params);

}  // namespace nav::dynamic::detail
