/// @file bake_config.cpp
/// BakeConfig presets and validation. Limits are documented in docs/baking.md.

#include "nav/format/bake_config.h"
#include "nav/format/tile.h"

#include <cmath>

namespace nav {

BakeConfig paperPreset() { return BakeConfig{}; }

BakeConfig recastDemoPreset() {
  BakeConfig c;
  c.cellSizeM = 0.3f;
  c.cellHeightM = 0.2f;
  c.agentHeightM = 2.0f;
  c.agentRadiusM = 0.6f;
  c.agentClimbM = 0.9f;
  c.maxSlopeDeg = 45.0f;
  c.maxEdgeLengthM = 12.0f;
  return c;
}

namespace {

Status rangeError(const char* field, double value, const char* limits) {
  return makeError(ErrorKind::InvalidInput, std::string("config field ") + field + " = " +
                                                std::to_string(value) + " is out of range (" + limits + ")");
}

bool inRange(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

}  // namespace

Status validate(const BakeConfig& c) {
  if (!inRange(c.cellSizeM, 0.01, 10)) return rangeError("cellSizeM", c.cellSizeM, "0.01 .. 10 m");
  if (!inRange(c.cellHeightM, 0.01, 10)) return rangeError("cellHeightM", c.cellHeightM, "0.01 .. 10 m");
  if (!inRange(c.agentHeightM, 0.01, 100)) return rangeError("agentHeightM", c.agentHeightM, "0.01 .. 100 m");
  if (!inRange(c.agentRadiusM, 0, 100)) return rangeError("agentRadiusM", c.agentRadiusM, "0 .. 100 m");
  if (!inRange(c.agentClimbM, 0, 100)) return rangeError("agentClimbM", c.agentClimbM, "0 .. 100 m");
  if (!inRange(c.maxSlopeDeg, 0, 89.9)) return rangeError("maxSlopeDeg", c.maxSlopeDeg, "0 .. 89.9 degrees");
  if (!inRange(c.maxEdgeLengthM, 0, 10000)) return rangeError("maxEdgeLengthM", c.maxEdgeLengthM, "0 .. 10000 m");
  if (!inRange(c.maxEdgeErrorCells, 0.1, 20)) return rangeError("maxEdgeErrorCells", c.maxEdgeErrorCells, "0.1 .. 20 cells");
  if (!inRange(c.regionMinSizeCells, 0, 10000)) return rangeError("regionMinSizeCells", c.regionMinSizeCells, "0 .. 10000 cells");
  if (!inRange(c.regionMergeSizeCells, 0, 10000)) return rangeError("regionMergeSizeCells", c.regionMergeSizeCells, "0 .. 10000 cells");
  if (!inRange(c.maxVertsPerPoly, 3, kMaxVertsPerPoly)) return rangeError("maxVertsPerPoly", c.maxVertsPerPoly, "3 .. 8");
  if (!(c.detailSampleDistCells == 0 || inRange(c.detailSampleDistCells, 0.9, 1000)))
    return rangeError("detailSampleDistCells", c.detailSampleDistCells, "0, or 0.9 .. 1000 cells");
  if (!inRange(c.detailMaxErrorCellHeights, 0, 1000))
    return rangeError("detailMaxErrorCellHeights", c.detailMaxErrorCellHeights, "0 .. 1000 cell heights");
  if (!inRange(c.tileSizeCells, 16, 4096)) return rangeError("tileSizeCells", c.tileSizeCells, "16 .. 4096 cells");
  if (c.partition != PartitionKind::Watershed)
    return makeError(ErrorKind::InvalidInput, "config field partition: only watershed is supported");
  return {};
}

}  // namespace nav
