#pragma once
/// @file poly_mesh.h
/// Internal to nav::bake: pipeline stage "polygons". Triangulates every contour, merges the
/// triangles into convex polygons, welds vertices, links neighbouring polygons and marks portal
/// edges on the tile boundary. Coordinates stay in heightfield cells until tile assembly.
///
/// Threading: pure function of its inputs; call from any thread with its own output.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "compact_heightfield.h"
#include "contours.h"
#include "nav/format/tile.h"

namespace nav::bake {

/// A welded polygon-mesh vertex: x, z on cell corners, y in cell heights (heightfield frame).
struct MeshVertex {
  int32_t x = 0;  ///< corner column, cells
  int32_t y = 0;  ///< height, cell heights
  int32_t z = 0;  ///< corner row, cells
};

/// A convex polygon of the tile, counter-clockwise seen from above.
struct MeshPoly {
  std::array<uint16_t, kMaxVertsPerPoly> verts{};       ///< indices into PolyMesh::verts
  std::array<uint16_t, kMaxVertsPerPoly> neighbours{};  ///< edge codes: kEdgeWall, edgeToPoly(), edgeToPortal()
  uint8_t vertCount = 0;   ///< 3 .. maxVertsPerPoly
  uint8_t area = 0;        ///< area id
  uint16_t region = 0;     ///< region the polygon came from (the detail stage samples it)
};

/// The polygons of one tile, in heightfield cell coordinates.
struct PolyMesh {
  std::vector<MeshVertex> verts;  ///< welded vertices
  std::vector<MeshPoly> polys;    ///< convex polygons
  int32_t triangulationFailures = 0;  ///< contours whose triangulation gave up part-way
};

/// Builds the convex polygons of `contours` (from `chf`, which gives the tile border) with at most
/// `maxVertsPerPoly` vertices each. Every contour that cannot be fully triangulated is counted in
/// PolyMesh::triangulationFailures and described in `warnings`; its triangles so far are kept.
PolyMesh buildPolyMesh(const ContourSet& contours, const CompactHeightfield& chf, int32_t maxVertsPerPoly,
                       std::vector<std::string>& warnings);

/// Triangulates a simple polygon (counter-clockwise seen from above, collinear vertices allowed)
/// by ear clipping, shortest diagonal first; when no strict ear is left, a looser rule that accepts
/// touching diagonals is tried. Returns false (keeping the triangles found) if both fail.
bool triangulatePolygon(const std::vector<MeshVertex>& polygon, std::vector<std::array<uint16_t, 3>>& triangles);

}  // namespace nav::bake
