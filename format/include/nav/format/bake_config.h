#pragma once
/// @file bake_config.h
/// BakeConfig: every parameter of a bake, with units in the names. Stored in each .nav file so
/// that a file says how it was made. Defaults are the seed paper's Recast graph table;
/// recastDemoPreset() gives RecastDemo's defaults. Each field's key, flag, unit, limits and help
/// are in one table, nav/format/config_fields.h; docs/baking.md's parameter table is made from it.

#include <cstdint>
#include <string>
#include <vector>

#include "nav/format/result.h"
#include "nav/format/tile.h"

namespace nav {

/// How regions are partitioned. Only watershed is implemented in v1.
enum class PartitionKind : uint8_t {
  Watershed = 0,  ///< Recast's distance-field watershed
};

/// The authored parameters of a bake. Plain data; copy freely.
struct BakeConfig {
  float cellSizeM = 0.1f;             ///< XZ size of a voxel column, metres
  float cellHeightM = 0.1f;           ///< vertical voxel size, metres
  float agentHeightM = 2.0f;          ///< clearance an agent needs above the floor, metres
  float agentRadiusM = 0.5f;          ///< agent radius; the mesh is eroded by it, metres
  float agentClimbM = 0.5f;           ///< highest step an agent climbs, metres
  float maxSlopeDeg = 30.0f;          ///< steepest walkable floor, degrees
  float maxEdgeLengthM = 20.0f;       ///< longest contour edge before it is split, metres (0 = no limit)
  float maxEdgeErrorCells = 1.3f;     ///< contour simplification tolerance, cells
  int32_t regionMinSizeCells = 8;     ///< regions smaller than this squared (area) are removed, cells
  int32_t regionMergeSizeCells = 20;  ///< regions smaller than this squared (area) are merged, cells
  int32_t maxVertsPerPoly = 6;        ///< polygon vertex limit
  float detailSampleDistCells = 6.0f;      ///< detail mesh sample spacing, cells (0 = no detail samples)
  float detailMaxErrorCellHeights = 1.0f;  ///< detail mesh height tolerance, cell heights
  int32_t tileSizeCells = 128;             ///< tile width and depth in cells, without border
  bool filterLowHangingObstacles = true;  ///< a non-walkable span just above a walkable one becomes walkable
  bool filterLedgeSpans = true;           ///< spans next to a drop deeper than agentClimbM are not walkable
  bool filterLowHeightSpans = true;       ///< spans with less than agentHeightM clearance are not walkable
  PartitionKind partition = PartitionKind::Watershed;  ///< region partitioning method

  friend bool operator==(const BakeConfig&, const BakeConfig&) = default;
};

/// The seed paper's Recast graph table (the default-constructed BakeConfig).
BakeConfig paperPreset();
/// RecastDemo's defaults: the config of ../shared/reference/*_recastdemo.json.
BakeConfig recastDemoPreset();
/// Checks every field against its limits in the field table (config_fields.h); the message names
/// the field, its value and its limits.
Status validate(const BakeConfig& config);
/// The config's bytes exactly as the .nav header stores them (docs/format.md); also what input
/// hashes cover, so a new field is hashed as soon as it is written.
std::vector<uint8_t> encodeBakeConfig(const BakeConfig& config);

}  // namespace nav
