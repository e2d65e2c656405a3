/// @file config_fields.cpp
/// The BakeConfig field table (see config_fields.h).

#include "nav/format/config_fields.h"

#include <array>

namespace nav {

namespace {

const std::array<ConfigField, 17> kConfigFields = {{
    {"cellSizeM", "cell_size_m", "--cell-size", "XZ size of a voxel column, metres (0.01 .. 10)", &BakeConfig::cellSizeM},
    {"cellHeightM", "cell_height_m", "--cell-height", "vertical voxel size, metres (0.01 .. 10)", &BakeConfig::cellHeightM},
    {"agentHeightM", "agent_height_m", "--agent-height", "clearance an agent needs above the floor, metres (0.01 .. 100)",
     &BakeConfig::agentHeightM},
    {"agentRadiusM", "agent_radius_m", "--agent-radius", "agent radius; walls are kept this far away, metres (0 .. 100)",
     &BakeConfig::agentRadiusM},
    {"agentClimbM", "agent_climb_m", "--agent-climb", "highest step an agent climbs, metres (0 .. 100)", &BakeConfig::agentClimbM},
    {"maxSlopeDeg", "max_slope_deg", "--max-slope", "steepest walkable floor, degrees (0 .. 89.9)", &BakeConfig::maxSlopeDeg},
    {"maxEdgeLengthM", "max_edge_length_m", "--max-edge-length", "longest contour edge before it is split, metres (0 = no limit .. 10000)",
     &BakeConfig::maxEdgeLengthM},
    {"maxEdgeErrorCells", "max_edge_error_cells", "--max-edge-error", "contour simplification tolerance, cells (0.1 .. 20)",
     &BakeConfig::maxEdgeErrorCells},
    {"regionMinSizeCells", "region_min_size_cells", "--region-min-size",
     "regions with fewer than this squared cells are removed, cells (0 .. 10000)", &BakeConfig::regionMinSizeCells},
    {"regionMergeSizeCells", "region_merge_size_cells", "--region-merge-size",
     "regions with fewer than this squared cells are merged into a neighbour, cells (0 .. 10000)",
     &BakeConfig::regionMergeSizeCells},
    {"maxVertsPerPoly", "max_verts_per_poly", "--verts-per-poly", "most vertices in one polygon (3 .. 8)", &BakeConfig::maxVertsPerPoly},
    {"detailSampleDistCells", "detail_sample_dist_cells", "--detail-sample-dist",
     "detail mesh sample spacing, cells (0 = no samples, else 0.9 .. 1000)", &BakeConfig::detailSampleDistCells},
    {"detailMaxErrorCellHeights", "detail_max_error_cell_heights", "--detail-max-error", "detail mesh height tolerance, cell heights (0 .. 1000)",
     &BakeConfig::detailMaxErrorCellHeights},
    {"tileSizeCells", "tile_size_cells", "--tile-size", "tile width and depth without border, cells (16 .. 4096)",
     &BakeConfig::tileSizeCells},
    {"filterLowHangingObstacles", "filter_low_hanging_obstacles", "--no-filter-low-hanging",
     "turn off: a non-walkable span within climb above a walkable one becomes walkable",
     &BakeConfig::filterLowHangingObstacles},
    {"filterLedgeSpans", "filter_ledge_spans", "--no-filter-ledge-spans",
     "turn off: spans next to a drop deeper than the agent climb are not walkable", &BakeConfig::filterLedgeSpans},
    {"filterLowHeightSpans", "filter_low_height_spans", "--no-filter-low-height",
     "turn off: spans with less clearance than the agent height are not walkable",
     &BakeConfig::filterLowHeightSpans},
}};

}  // namespace

std::span<const ConfigField> configFields() noexcept { return kConfigFields; }

}  // namespace nav
