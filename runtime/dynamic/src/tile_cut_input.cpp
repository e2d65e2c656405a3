/// @file tile_cut_input.cpp
/// cutTile's input checks: a footprint must be a convex polygon (every turn the same way and the
/// turns adding up to one full turn, so a star or a doubled loop is rejected), with 3 .. 32
/// finite points and positive area; it is stored counter-clockwise in the (x, z) frame whatever
/// way it was given.

#include "tile_cut_input.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace nav::dynamic::detail {

namespace {

constexpr size_t kMaxOutlinePoints = 32;
constexpr double kMinOutlineAreaM2 = 1e-6;
constexpr double kRepeatM = 1e-6;

Error footprintError(size_t index, const std::string& what) {
  return makeError(ErrorKind::InvalidInput, "cutTile: footprint " + std::to_string(index) + " " + what);
}

bool finitePoint(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.z); }

/// The outline's points without consecutive repeats.
Ring withoutRepeats(const std::vector<Vec3>& outline) {
  Ring ring;
  for (const Vec3& v : outline) {
    CutPoint p{v.x, 0, v.z, -1};
    if (!ring.empty() && std::hypot(ring.back().x - p.x, ring.back().z - p.z) < kRepeatM) continue;
    ring.push_back(p);
  }
  while (ring.size() > 1 && std::hypot(ring.back().x - ring.front().x, ring.back().z - ring.front().z) < kRepeatM) {
    ring.pop_back();
  }
  return ring;
}

/// True when every turn of the ring goes the same way and the turns add up to one full turn.
bool isConvex(const Ring& ring) {
  const size_t n = ring.size();
  double turning = 0;
  int sign = 0;
  for (size_t i = 0; i < n; ++i) {
    const CutPoint& a = ring[i];
    const CutPoint& b = ring[(i + 1) % n];
    const CutPoint& c = ring[(i + 2) % n];
    const double cross = orientXZ(a, b, c);
    const double dot = (b.x - a.x) * (c.x - b.x) + (b.z - a.z) * (c.z - b.z);
    const double scale = std::hypot(b.x - a.x, b.z - a.z) * std::hypot(c.x - b.x, c.z - b.z);
    if (std::fabs(cross) > 1e-9 * scale) {
      const int turn = cross > 0 ? 1 : -1;
      if (sign != 0 && turn != sign) return false;
      sign = turn;
    } else if (dot < 0) {
      return false;  // the outline doubles back on itself
    }
    turning += std::atan2(cross, dot);
  }
  return sign != 0 && std::fabs(std::fabs(turning) - 2 * std::numbers::pi) < 1e-3;
}

Result<PreparedFootprint> prepareOne(const Footprint& footprint, size_t index) {
  if (footprint.outline.size() < 3 || footprint.outline.size() > kMaxOutlinePoints) {
    return footprintError(index, "has " + std::to_string(footprint.outline.size()) + " outline points (3 .. 32)");
  }
  if (!std::all_of(footprint.outline.begin(), footprint.outline.end(), finitePoint)) {
    return footprintError(index, "has a non-finite outline point");
  }
  if (!std::isfinite(footprint.minYM) || !std::isfinite(footprint.maxYM) || footprint.minYM > footprint.maxYM) {
    return footprintError(index, "has a bad height range (minYM must be <= maxYM, both finite)");
  }
  PreparedFootprint out;
  out.outline = withoutRepeats(footprint.outline);
  if (out.outline.size() < 3) return footprintError(index, "has fewer than 3 distinct outline points");
  const double twiceArea = twiceAreaXZ(out.outline);
  if (std::fabs(twiceArea) * 0.5 < kMinOutlineAreaM2) return footprintError(index, "has zero area");
  if (!isConvex(out.outline)) return footprintError(index, "is not convex");
  if (twiceArea < 0) std::reverse(out.outline.begin(), out.outline.end());
  out.minX = out.maxX = out.outline[0].x;
  out.minZ = out.maxZ = out.outline[0].z;
  for (const CutPoint& p : out.outline) {
    out.minX = std::min(out.minX, p.x);
    out.maxX = std::max(out.maxX, p.x);
    out.minZ = std::min(out.minZ, p.z);
    out.maxZ = std::max(out.maxZ, p.z);
  }
  out.minYM = footprint.minYM;
  out.maxYM = footprint.maxYM;
  return out;
}

}  // namespace

Result<std::vector<PreparedFootprint>> prepareFootprints(std::span<const Footprint> footprints) {
  std::vector<PreparedFootprint> prepared;
  prepared.reserve(footprints.size());
  for (size_t i = 0; i < footprints.size(); ++i) {
    Result<PreparedFootprint> one = prepareOne(footprints[i], i);
    if (!one.ok()) return one.error();
    prepared.push_back(std::move(one).value());
  }
  return prepared;
}

Status checkCutParams(const CutParams& params) {
  if (params.maxVertsPerPoly < 3 || params.maxVertsPerPoly > 8) {
    return makeError(ErrorKind::InvalidInput,
                     "cutTile: maxVertsPerPoly " + std::to_string(params.maxVertsPerPoly) + " not in 3 .. 8");
  }
  if (!std::isfinite(params.tileMinX) || !std::isfinite(params.tileMinZ) || !std::isfinite(params.tileSizeM) ||
      params.tileSizeM < 0) {
    return makeError(ErrorKind::InvalidInput, "cutTile: the tile square is not finite or has a negative size");
  }
  return {};
}

}  // namespace nav::dynamic::detail
