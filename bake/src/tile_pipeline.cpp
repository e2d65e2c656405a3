/// @file tile_pipeline.cpp
/// The per-tile stage sequence: raster half, then contours, polygons, detail mesh, assembly.

#include "tile_pipeline.h"

#include <chrono>
#include <cmath>
#include <utility>

#include "contours.h"
#include "detail_mesh.h"
#include "poly_mesh.h"
#include "tile_assembly.h"

namespace nav::bake {
namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

ContourParams contourParams(const BakeConfig& config) {
  ContourParams params;
  params.maxEdgeErrorCells = config.maxEdgeErrorCells;
  params.maxEdgeLengthCells = int32_t(config.maxEdgeLengthM / config.cellSizeM);
  return params;
}

}  // namespace

BakedTile bakeTileMesh(const CompactHeightfield& chf, const TileCellRect& rect, const BakeConfig& config) {
  BakedTile out;
  auto start = Clock::now();
  const ContourSet contours = buildContours(chf, contourParams(config), out.warnings);
  out.timings.contoursMs = millisecondsSince(start);

  start = Clock::now();
  const PolyMesh mesh = buildPolyMesh(contours, chf, config.maxVertsPerPoly, out.warnings);
  out.timings.polygonsMs = millisecondsSince(start);

  start = Clock::now();
  const DetailMesh detail =
      buildDetailMesh(mesh, chf, DetailParams{config.detailSampleDistCells, config.detailMaxErrorCellHeights}, out.warnings);
  out.timings.detailMs = millisecondsSince(start);

  start = Clock::now();
  out.tile = assembleTile(rect.tileX, rect.tileZ, mesh, detail, chf);
  out.timings.assembleMs = millisecondsSince(start);
  return out;
}

Result<BakedTile> bakeTile(const RasterLevel& level, const TileCellRect& rect, std::span<const uint32_t> tileTriangles,
                           const BakeConfig& config) {
  RasterTimings rasterTimings;
  Result<CompactHeightfield> chf = level.rasterizeTile(rect, tileTriangles, rasterTimings);
  if (!chf.ok()) return chf.error();
  BakedTile out = bakeTileMesh(chf.value(), rect, config);
  out.timings.raster = rasterTimings;
  return out;
}

}  // namespace nav::bake
