#pragma once
/// @file config_fields.h
/// The one table of BakeConfig's numeric and boolean fields: member, JSON key, command-line flag,
/// unit, limits and help. validate(), the JSON reader and writer (navbake --config, navinspect
/// info), navbake's flags and the parameter table of docs/baking.md are all made from it, and a
/// test checks that the docs match. A field's default is its initializer in BakeConfig.
/// Dependency-free, so every tool can use it.

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <variant>

#include "nav/format/bake_config.h"
#include "nav/format/tile.h"

namespace nav {

/// A pointer to one numeric or boolean member of BakeConfig.
using ConfigMember = std::variant<float BakeConfig::*, int32_t BakeConfig::*, bool BakeConfig::*>;

/// One numeric or boolean BakeConfig field: its names, unit, limits and help.
struct ConfigField {
  const char* fieldName;  ///< the C++ member name validate() reports, e.g. "cellSizeM"
  const char* jsonKey;    ///< snake_case key with unit, e.g. "cell_size_m"
  const char* flag;       ///< long flag, e.g. "--cell-size"; a bool field's flag turns it off
  const char* unit;       ///< "m", "degrees", "cells", ...; "" for a bool field
  double minValue;        ///< smallest valid value, in `unit` (unused for a bool field)
  double maxValue;        ///< largest valid value, in `unit` (unused for a bool field)
  /// What 0 means when it means something of its own (then 0 is valid even below minValue), else
  /// nullptr.
  const char* zeroMeans;
  const char* help;     ///< what the field does, one line without unit or limits (--help)
  const char* details;  ///< what docs/baking.md says beyond `help`, or ""
  ConfigMember member;  ///< the field it reads and writes
};

/// Every numeric and boolean field of BakeConfig, in declaration order ("partition" is the only
/// field not listed: a string key, always kPartitionName in this version).
// One row per field, its parts on lines of their own.
// clang-format off
inline constexpr std::array<ConfigField, 17> kConfigFields = {{
    {"cellSizeM", "cell_size_m", "--cell-size", "m", 0.01, 10, nullptr,
     "XZ size of a voxel column",
     "Smaller = more accurate outlines and narrow gaps kept, but memory and time grow with 1/size².",
     &BakeConfig::cellSizeM},
    {"cellHeightM", "cell_height_m", "--cell-height", "m", 0.01, 10, nullptr,
     "vertical voxel size",
     "The resolution of floor heights, steps and clearances.",
     &BakeConfig::cellHeightM},
    {"agentHeightM", "agent_height_m", "--agent-height", "m", 0.01, 100, nullptr,
     "clearance an agent needs above the floor",
     "Floors with less free space above (low ceilings, tunnels) are not walkable.",
     &BakeConfig::agentHeightM},
    {"agentRadiusM", "agent_radius_m", "--agent-radius", "m", 0, 100, nullptr,
     "agent radius; walls are kept this far away",
     "The walkable area is eroded by this much from walls and drops; gaps narrower than 2 x radius close.",
     &BakeConfig::agentRadiusM},
    {"agentClimbM", "agent_climb_m", "--agent-climb", "m", 0, 100, nullptr,
     "highest step an agent climbs",
     "Up or down; taller ledges disconnect.",
     &BakeConfig::agentClimbM},
    {"maxSlopeDeg", "max_slope_deg", "--max-slope", "degrees", 0, 89.9, nullptr,
     "steepest walkable floor",
     "Steeper triangles are not walkable.",
     &BakeConfig::maxSlopeDeg},
    {"maxEdgeLengthM", "max_edge_length_m", "--max-edge-length", "m", 0, 10000, "no limit",
     "longest contour edge before it is split",
     "Splitting keeps polygons from becoming long slivers.",
     &BakeConfig::maxEdgeLengthM},
    {"maxEdgeErrorCells", "max_edge_error_cells", "--max-edge-error", "cells", 0.1, 20, nullptr,
     "contour simplification tolerance",
     "How far a simplified contour may deviate from the voxel outline; larger = fewer vertices, coarser outline.",
     &BakeConfig::maxEdgeErrorCells},
    {"regionMinSizeCells", "region_min_size_cells", "--region-min-size", "cells", 0, 10000, nullptr,
     "regions with fewer than this squared cells are removed",
     "The side of a square: 8 means 64 cells. Removes isolated specks (on tables, ledges).",
     &BakeConfig::regionMinSizeCells},
    {"regionMergeSizeCells", "region_merge_size_cells", "--region-merge-size", "cells", 0, 10000, nullptr,
     "regions with fewer than this squared cells are merged into a neighbour",
     "The side of a square: 20 means 400 cells. Gives fewer, larger polygons.",
     &BakeConfig::regionMergeSizeCells},
    {"maxVertsPerPoly", "max_verts_per_poly", "--verts-per-poly", "vertices", 3, kMaxVertsPerPoly, nullptr,
     "most vertices in one polygon",
     "Every polygon is convex.",
     &BakeConfig::maxVertsPerPoly},
    {"detailSampleDistCells", "detail_sample_dist_cells", "--detail-sample-dist", "cells", 0.9, 1000,
     "no samples, only the polygon outline",
     "detail mesh sample spacing",
     "Larger = fewer height samples, a coarser fit of uneven floors.",
     &BakeConfig::detailSampleDistCells},
    {"detailMaxErrorCellHeights", "detail_max_error_cell_heights", "--detail-max-error", "cell heights", 0, 1000,
     nullptr,
     "detail mesh height tolerance",
     "How far the detail mesh may deviate from the voxel surface in height.",
     &BakeConfig::detailMaxErrorCellHeights},
    {"tileSizeCells", "tile_size_cells", "--tile-size", "cells", 16, 4096, nullptr,
     "tile width and depth without border",
     "Tiles are the unit of parallelism, memory and incremental reuse: smaller tiles = more parallel, finer "
     "reuse, more portal edges.",
     &BakeConfig::tileSizeCells},
    {"filterLowHangingObstacles", "filter_low_hanging_obstacles", "--no-filter-low-hanging", "", 0, 0, nullptr,
     "a non-walkable span at most agent_climb_m above a walkable one becomes walkable",
     "Kerbs, stair noses.",
     &BakeConfig::filterLowHangingObstacles},
    {"filterLedgeSpans", "filter_ledge_spans", "--no-filter-ledge-spans", "", 0, 0, nullptr,
     "spans next to a drop deeper than agent_climb_m are not walkable",
     "",
     &BakeConfig::filterLedgeSpans},
    {"filterLowHeightSpans", "filter_low_height_spans", "--no-filter-low-height", "", 0, 0, nullptr,
     "spans with less than agent_height_m clearance are not walkable",
     "",
     &BakeConfig::filterLowHeightSpans},
}};
// clang-format on

/// The JSON key of BakeConfig::partition.
inline constexpr const char* kPartitionKey = "partition";
/// The only partition of this version, as the JSON value of kPartitionKey.
inline constexpr const char* kPartitionName = "watershed";

/// Every numeric and boolean field of BakeConfig (kConfigFields).
constexpr std::span<const ConfigField> configFields() noexcept { return kConfigFields; }

/// The table's entry for `member`, e.g. configField(&BakeConfig::tileSizeCells).
const ConfigField& configField(ConfigMember member);

/// True for a bool field: a switch with no unit and no limits.
constexpr bool isSwitch(const ConfigField& field) noexcept {
  return std::holds_alternative<bool BakeConfig::*>(field.member);
}

/// The field's value in `config` as a double (a bool as 0 or 1).
double fieldValue(const BakeConfig& config, const ConfigField& field);

/// True when `value` is a valid value of the numeric field: finite and within
/// [minValue, maxValue], or 0 where zeroMeans says what 0 means.
bool withinLimits(const ConfigField& field, double value);

/// The numeric field's valid values without unit: "0.01 .. 10", or "0, or 0.9 .. 1000" where 0
/// is valid below minValue.
std::string rangeText(const ConfigField& field);

/// rangeText() with the unit: "0.01 .. 10 m", the limits validate() reports.
std::string limitsText(const ConfigField& field);

/// The first numeric field of `config` outside its limits, or nullptr when all are within them.
const ConfigField* firstInvalidField(const BakeConfig& config);

}  // namespace nav
