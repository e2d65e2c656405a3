/// @file density_field.cpp
/// DensityField (density_field.h): agents counted per polygon (sorted by ref, the area from the
/// polygon's XZ outline, shoelace formula) and bucketed into a square grid (sorted by cell, then
/// agent index) for counts within a radius, the cells the circle's box touches read row by row.

#include "nav/crowd/density_field.h"

#include <algorithm>
#include <cmath>
#include <new>
#include <numbers>

namespace nav::crowd {
namespace {

bool finite(const Vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

/// The polygon's area in the XZ plane, m^2.
float polyAreaM2(const TileData& tile, const Poly& poly) {
  double twiceArea = 0;
  for (int i = 0; i < poly.vertCount; ++i) {
    const Vec3& a = tile.verts[poly.verts[i]];
    const Vec3& b = tile.verts[poly.verts[(i + 1) % poly.vertCount]];
    twiceArea += static_cast<double>(a.x) * b.z - static_cast<double>(b.x) * a.z;
  }
  return static_cast<float>(std::fabs(twiceArea) * 0.5);
}

/// The polygon's XZ centre (vertex mean).
Vec2 polyCentreM(const TileData& tile, const Poly& poly) {
  float x = 0, z = 0;
  for (int i = 0; i < poly.vertCount; ++i) {
    x += tile.verts[poly.verts[i]].x;
    z += tile.verts[poly.verts[i]].z;
  }
  return {x / static_cast<float>(poly.vertCount), z / static_cast<float>(poly.vertCount)};
}

/// Grid coordinate of `v` metres, clamped to 31 bits so that packing cannot overflow.
int32_t cellCoordinate(float v, float cellSizeM) {
  const float c = std::floor(v / cellSizeM);
  return static_cast<int32_t>(std::clamp(c, -1073741824.0f, 1073741823.0f));
}

int64_t packCell(int32_t row, int32_t column) {
  return static_cast<int64_t>(row) * (int64_t{1} << 32) + (static_cast<int64_t>(column) + (int64_t{1} << 31));
}

}  // namespace

DensityField::DensityField(float cellSizeM) noexcept
    : cellSizeM_(std::isfinite(cellSizeM) ? std::max(cellSizeM, 0.1f) : 1.0f) {}

int64_t DensityField::cellOf(float x, float z) const noexcept {
  return packCell(cellCoordinate(z, cellSizeM_), cellCoordinate(x, cellSizeM_));
}

void DensityField::rebuild(const runtime::Snapshot& snapshot, std::span<const DensityAgent> agents) {
  rebuildPolys(snapshot, agents);
  rebuildCells(agents);
}

void DensityField::rebuildPolys(const runtime::Snapshot& snapshot, std::span<const DensityAgent> agents) {
  scratch_.clear();
  for (const DensityAgent& agent : agents) {
    if (agent.poly && finite(agent.feetM)) scratch_.push_back(agent.poly);
  }
  std::sort(scratch_.begin(), scratch_.end());
  polys_.clear();
  for (size_t i = 0; i < scratch_.size();) {
    size_t end = i;
    while (end < scratch_.size() && scratch_[end] == scratch_[i]) ++end;
    const auto [tile, poly] = snapshot.polyOf(scratch_[i]);
    const float areaM2 = tile != nullptr ? polyAreaM2(*tile, *poly) : 0.0f;
    if (areaM2 > 0) {
      const auto count = static_cast<uint32_t>(end - i);
      polys_.push_back({scratch_[i], count, areaM2, static_cast<float>(count) / areaM2, polyCentreM(*tile, *poly)});
    }
    i = end;
  }
}

void DensityField::rebuildCells(std::span<const DensityAgent> agents) {
  cells_.clear();
  for (uint32_t i = 0; i < agents.size(); ++i) {
    const Vec3& feet = agents[i].feetM;
    if (finite(feet)) cells_.push_back({cellOf(feet.x, feet.z), i, {feet.x, feet.z}});
  }
  std::sort(cells_.begin(), cells_.end(), [](const CellAgent& a, const CellAgent& b) {
    return a.cell != b.cell ? a.cell < b.cell : a.index < b.index;
  });
}

float DensityField::polyDensityPerM2(runtime::PolyRef ref) const noexcept {
  const auto it = std::lower_bound(polys_.begin(), polys_.end(), ref,
                                   [](const PolyDensity& p, runtime::PolyRef r) { return p.ref < r; });
  return it != polys_.end() && it->ref == ref ? it->densityPerM2 : 0.0f;
}

uint32_t DensityField::agentsWithin(Vec2 centreM, float radiusM, uint32_t excludeIndex) const noexcept {
  if (!std::isfinite(centreM.x) || !std::isfinite(centreM.z) || !std::isfinite(radiusM) || radiusM < 0) return 0;
  const float radiusSq = radiusM * radiusM;
  const int32_t rowMin = cellCoordinate(centreM.z - radiusM, cellSizeM_);
  const int32_t rowMax = cellCoordinate(centreM.z + radiusM, cellSizeM_);
  const int32_t columnMin = cellCoordinate(centreM.x - radiusM, cellSizeM_);
  const int32_t columnMax = cellCoordinate(centreM.x + radiusM, cellSizeM_);
  uint32_t count = 0;
  for (int32_t row = rowMin; row <= rowMax; ++row) {
    const int64_t first = packCell(row, columnMin), last = packCell(row, columnMax);
    auto it = std::lower_bound(cells_.begin(), cells_.end(), first,
                               [](const CellAgent& a, int64_t cell) { return a.cell < cell; });
    for (; it != cells_.end() && it->cell <= last; ++it) {
      const float dx = it->positionM.x - centreM.x, dz = it->positionM.z - centreM.z;
      if (it->index != excludeIndex && dx * dx + dz * dz <= radiusSq) ++count;
    }
  }
  return count;
}

float DensityField::densityAroundPerM2(Vec2 centreM, float radiusM, uint32_t excludeIndex) const noexcept {
  if (!std::isfinite(radiusM) || radiusM <= 0) return 0.0f;
  const float areaM2 = std::numbers::pi_v<float> * radiusM * radiusM;
  return static_cast<float>(agentsWithin(centreM, radiusM, excludeIndex)) / areaM2;
}

float DensityField::smoothedDensityPerM2(const PolyDensity& poly, float smoothingRadiusM) const noexcept {
  if (!std::isfinite(smoothingRadiusM) || smoothingRadiusM <= 0) return poly.densityPerM2;
  const float discM2 = std::numbers::pi_v<float> * smoothingRadiusM * smoothingRadiusM;
  return poly.areaM2 < discM2 ? densityAroundPerM2(poly.centreM, smoothingRadiusM) : poly.densityPerM2;
}

std::shared_ptr<const runtime::PolyCostOverlay> DensityField::costOverlay(float costWeight,
                                                                          float smoothingRadiusM) const noexcept {
  if (!std::isfinite(costWeight) || costWeight <= 0) return nullptr;
  try {
    std::vector<runtime::PolyCostEntry> entries;
    entries.reserve(polys_.size());
    for (const PolyDensity& p : polys_)
      entries.push_back({p.ref, costWeight * smoothedDensityPerM2(p, smoothingRadiusM)});
    return runtime::PolyCostOverlay::build(entries).overlay;  // null when a product overflowed
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}

}  // namespace nav::crowd
