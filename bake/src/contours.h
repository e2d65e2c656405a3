#pragma once
/// @file contours.h
/// Internal to nav::bake: pipeline stage "contours". Traces the boundary of every region of a
/// CompactHeightfield and simplifies it into a polygon outline (holes merged into their outline).
///
/// Threading: pure function of its inputs; call from any thread with its own output.

#include <cstdint>
#include <string>
#include <vector>

#include "compact_heightfield.h"

namespace nav::bake {

/// ContourVertex::flags: the region id on the far side of the edge that starts at this vertex.
inline constexpr uint32_t kContourRegionMask = 0xffff;
/// ContourVertex::flags: the vertex sits on a tile border line between two border regions'
/// corners (Recast's "border vertex"); a candidate for removal.
inline constexpr uint32_t kContourBorderVertex = 0x10000;
/// ContourVertex::flags: the edge that starts at this vertex separates two different areas.
inline constexpr uint32_t kContourAreaBorder = 0x20000;

/// A contour vertex in heightfield cells: x, z on cell corners (0 .. width/depth, border
/// included), y in cell heights above CompactHeightfield::origin.y.
struct ContourVertex {
  int32_t x = 0;       ///< corner column, cells
  int32_t y = 0;       ///< height, cell heights
  int32_t z = 0;       ///< corner row, cells
  uint32_t flags = 0;  ///< kContour* flags and the neighbour region id
};

/// The simplified outline of one region, counter-clockwise seen from above.
struct Contour {
  std::vector<ContourVertex> verts;  ///< simplified polygon; holes already bridged in
  uint16_t region = 0;               ///< region id (never a border region)
  uint8_t area = 0;                  ///< area id of the region
};

/// Parameters of the contour stage, in cells.
struct ContourParams {
  float maxEdgeErrorCells = 1.3f;   ///< largest distance of the raw boundary from the simplified one
  int32_t maxEdgeLengthCells = 0;   ///< wall edges longer than this are split (0 = no limit)
};

/// Every region's contour, in ascending region order.
struct ContourSet {
  std::vector<Contour> contours;  ///< one per traced outline, holes merged in
  int32_t holesMerged = 0;        ///< hole contours bridged into their outline
};

/// Traces and simplifies the contours of every non-border region of `chf`. Anything the stage has
/// to give up on (an unmergeable hole, a contour that collapsed) is appended to `warnings`.
ContourSet buildContours(const CompactHeightfield& chf, const ContourParams& params,
                         std::vector<std::string>& warnings);

/// Twice the signed XZ area of a contour: negative for counter-clockwise seen from above
/// (outlines), positive for holes.
int64_t contourSignedArea2(const std::vector<ContourVertex>& verts);

}  // namespace nav::bake
