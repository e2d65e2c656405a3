/// @file path_modifiers.cpp
/// Path post-processing after the funnel (see path_modifiers.h): endpoint snapping, raycast
/// simplification and mesh-validated quadratic Bezier smoothing, after the seed paper's modifier
/// pipeline. Every segment the functions emit is either a piece of the input polyline or has been
/// walked over the mesh with NavQuery::raycast.

#include "nav/runtime/path_modifiers.h"

#include <cmath>
#include <optional>
#include <utility>

#include "nav/runtime/bezier.h"
#include "poly_geometry.h"
#include "snapshot_data.h"

namespace nav::runtime {
namespace {

/// A walked point counts as "on the far point's surface" when the polygon the ray ends in holds
/// it within this XZ distance and this height difference (less than any agent height, so a
/// storey above or below never matches).
constexpr float kOnPolyToleranceXzM = 0.01f;
constexpr float kSurfaceToleranceYM = 1.0f;

/// True when polygon `ref` holds `pos` (XZ within tolerance, height within a storey).
bool polyHolds(NavQuery& query, PolyRef ref, const Vec3& pos) {
  const PolyPoint closest = query.closestPointOnPoly(ref, pos);
  if (closest.status != QueryStatus::Ok) return false;
  const float dx = closest.point.x - pos.x, dz = closest.point.z - pos.z;
  return dx * dx + dz * dz <= kOnPolyToleranceXzM * kOnPolyToleranceXzM &&
         std::fabs(closest.point.y - pos.y) <= kSurfaceToleranceYM;
}

/// Walks the mesh from `from` to `to`; the point reached (height from the mesh) when the ray is
/// clear and ends on `to`'s surface, nothing when a wall or a filtered polygon is in the way.
std::optional<PathPoint> walkClear(NavQuery& query, const PathPoint& from, const Vec3& to,
                                   const QueryFilter& filter) {
  const RaycastResult ray = query.raycast(from.poly, from.pos, to, filter);
  if (!hasResult(ray.status) || ray.hit || !ray.lastPoly) return std::nullopt;
  if (!polyHolds(query, ray.lastPoly, to)) return std::nullopt;
  return PathPoint{withSurfaceHeight(query, ray.lastPoly, to), ray.lastPoly};
}

/// The edge polygon `from` shares with `to` (inside a tile or through a cross-tile link).
std::optional<std::pair<Vec3, Vec3>> sharedEdge(const Snapshot& snapshot, PolyRef from, PolyRef to) {
  const std::pair<const TileData*, const Poly*> owner = snapshot.polyOf(from);
  const TileData* tile = owner.first;
  const Poly* poly = owner.second;
  if (tile == nullptr || !snapshot.isValid(to)) return std::nullopt;
  auto vertex = [&](uint32_t i) { return tile->verts[poly->verts[i % poly->vertCount]]; };
  if (slotOf(from) == slotOf(to)) {
    for (uint32_t i = 0; i < poly->vertCount; ++i) {
      if (poly->neighbours[i] == edgeToPoly(polyIndexOf(to))) return std::pair{vertex(i), vertex(i + 1)};
    }
  }
  for (const detail::CrossLink& link : detail::dataOf(snapshot).crossLinksOf(from)) {
    if (link.target != to) continue;
    const Vec3 a = vertex(link.edge), b = vertex(link.edge + 1);
    return std::pair{geo::lerp(a, b, link.tMin), geo::lerp(a, b, link.tMax)};
  }
  return std::nullopt;
}

/// The point of segment a-b closest to p.
Vec3 closestOnSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab{b.x - a.x, b.y - a.y, b.z - a.z};
  const float lengthSq = ab.x * ab.x + ab.y * ab.y + ab.z * ab.z;
  if (lengthSq <= 0.0f) return a;
  const float t = ((p.x - a.x) * ab.x + (p.y - a.y) * ab.y + (p.z - a.z) * ab.z) / lengthSq;
  return geo::lerp(a, b, std::fmin(1.0f, std::fmax(0.0f, t)));
}

/// Handle length of a corner, as a share of its shorter adjacent segment (an end point: of its
/// segment). Below a half, so the two handles of a span never overlap; 0.3 keeps the smoothed
/// path within a few per cent of the funnel path's length (docs/runtime.md).
constexpr float kHandleShare = 0.3f;
/// Rounds in which a failing span's handles are halved before they are set to 0 (corner sharp).
constexpr int kHandleHalvings = 4;

/// One knot per input point, with its full handle (0 where the curve has no tangent).
std::vector<CurveKnot> initialKnots(std::span<const PathPoint> path) {
  std::vector<Vec3> points;
  points.reserve(path.size());
  for (const PathPoint& p : path) points.push_back(p.pos);
  std::vector<CurveKnot> knots(path.size());
  const size_t last = path.size() - 1;
  for (size_t i = 0; i <= last; ++i) {
    const float inM = i > 0 ? geo::dist(points[i - 1], points[i]) : 1e30f;
    const float outM = i < last ? geo::dist(points[i], points[i + 1]) : 1e30f;
    const Vec3 tangent = curveTangent(points, i);
    const bool turnsBack = tangent.x == 0 && tangent.y == 0 && tangent.z == 0;
    knots[i] = {points[i], tangent, turnsBack ? 0.0f : kHandleShare * std::fmin(inM, outM)};
  }
  return knots;
}

/// The points strictly inside span `span` (from path[span] to path[span + 1]), each walked over
/// the mesh from the one before; nothing when a step leaves the mesh. A span whose handles are
/// both 0 is the straight input segment: no points, nothing walked.
std::optional<std::vector<PathPoint>> walkSpan(NavQuery& query, std::span<const PathPoint> path,
                                               std::span<const CurveKnot> knots, size_t span, int segments,
                                               const QueryFilter& filter) {
  const CurveKnot& from = knots[span];
  const CurveKnot& to = knots[span + 1];
  std::vector<PathPoint> walked;
  if (from.handleM == 0.0f && to.handleM == 0.0f) return walked;
  const auto [first, second] = spanPieces(from, to);
  std::vector<Vec3> samples = sampleBezier(first, segments);
  const std::vector<Vec3> rest = sampleBezier(second, segments);
  samples.insert(samples.end(), rest.begin() + 1, rest.end());
  walked.reserve(samples.size());
  PathPoint cursor = path[span];
  for (size_t k = 1; k < samples.size(); ++k) {
    const bool end = k + 1 == samples.size();
    // A sample's own height interpolates the corners' and can be metres off a hilly surface
    // between them; the surface under the previous sample is the better guess of its storey.
    const Vec3 target = end ? path[span + 1].pos : Vec3{samples[k].x, cursor.pos.y, samples[k].z};
    const std::optional<PathPoint> next = walkClear(query, cursor, target, filter);
    if (!next) return std::nullopt;
    cursor = *next;
    if (!end) walked.push_back(cursor);
  }
  return walked;
}

}  // namespace

Vec3 withSurfaceHeight(NavQuery& query, PolyRef poly, Vec3 pos) noexcept {
  const PolyHeight height = query.getPolyHeight(poly, pos);
  if (height.status == QueryStatus::Ok) {
    pos.y = height.heightM;
    return pos;
  }
  const PolyPoint closest = query.closestPointOnPoly(poly, pos);
  if (closest.status == QueryStatus::Ok) pos.y = closest.point.y;
  return pos;
}

int bezierSegmentsFor(SmoothQuality quality) noexcept {
  switch (quality) {
    case SmoothQuality::None: return 0;
    case SmoothQuality::Low: return 4;
    case SmoothQuality::Medium: return 8;
    case SmoothQuality::High: return 16;
  }
  return 0;
}

PathPoint snapEndpoint(NavQuery& query, EndpointSnap mode, const Vec3& requested, PathPoint onPoly,
                       PolyRef next) noexcept {
  switch (mode) {
    case EndpointSnap::Original:
      return {requested, onPoly.poly};
    case EndpointSnap::Surface:
      return onPoly;
    case EndpointSnap::Connection: {
      const auto edge = sharedEdge(*query.snapshot(), onPoly.poly, next);
      if (!edge) return onPoly;
      return {withSurfaceHeight(query, onPoly.poly, closestOnSegment(requested, edge->first, edge->second)), onPoly.poly};
    }
  }
  return onPoly;
}

std::vector<PathPoint> portalMidpointPath(NavQuery& query, std::span<const PolyRef> corridor,
                                          const PathPoint& start, const PathPoint& end) noexcept {
  try {
    std::vector<PathPoint> path{start};
    for (size_t i = 1; i < corridor.size(); ++i) {
      const auto edge = sharedEdge(*query.snapshot(), corridor[i - 1], corridor[i]);
      if (!edge) continue;  // no shared edge (should not happen on an A* corridor): skip the portal
      path.push_back({withSurfaceHeight(query, corridor[i], geo::lerp(edge->first, edge->second, 0.5f)), corridor[i]});
    }
    path.push_back(end);
    return path;
  } catch (...) {  // std::bad_alloc: an empty path tells the caller (runPathRequest: OutOfMemory)
    return {};
  }
}

std::vector<PathPoint> simplifyByRaycast(NavQuery& query, std::span<const PathPoint> path,
                                         const QueryFilter& filter) noexcept {
  try {
    if (path.size() < 3) return {path.begin(), path.end()};
    std::vector<PathPoint> kept{path.front()};
    for (size_t i = 1; i + 1 < path.size(); ++i) {
      // path[i] is needed unless the last kept point sees the point after it over the mesh.
      if (!walkClear(query, kept.back(), path[i + 1].pos, filter)) kept.push_back(path[i]);
    }
    kept.push_back(path.back());
    return kept;
  } catch (...) {  // std::bad_alloc: an empty path tells the caller (runPathRequest: OutOfMemory)
    return {};
  }
}

std::vector<PathPoint> smoothBezier(NavQuery& query, std::span<const PathPoint> path,
                                    SmoothQuality quality, const QueryFilter& filter,
                                    SmoothStats* stats) noexcept {
  SmoothStats counted;
  std::vector<PathPoint> out;
  try {
    const int segments = bezierSegmentsFor(quality);
    if (segments == 0 || path.size() < 3) return {path.begin(), path.end()};
    std::vector<CurveKnot> knots = initialKnots(path);
    const size_t spans = path.size() - 1;
    std::vector<std::optional<std::vector<PathPoint>>> walked(spans);
    std::vector<bool> dirty(spans, true);
    // Shrink the handles of every span that leaves the mesh until all spans stay on it. Handles
    // only shrink and a span with both handles 0 always passes, so this ends.
    for (int round = 0;; ++round) {
      for (size_t s = 0; s < spans; ++s) {
        if (dirty[s]) walked[s] = walkSpan(query, path, knots, s, segments, filter);
        dirty[s] = false;
      }
      std::vector<bool> shrink(knots.size(), false);
      for (size_t s = 0; s < spans; ++s) {
        if (!walked[s]) shrink[s] = shrink[s + 1] = true;
      }
      bool allClear = true;
      for (size_t k = 0; k < knots.size(); ++k) {
        if (!shrink[k]) continue;
        allClear = false;
        knots[k].handleM = round < kHandleHalvings ? knots[k].handleM * 0.5f : 0.0f;
        if (k > 0) dirty[k - 1] = true;
        if (k < spans) dirty[k] = true;
      }
      if (allClear) break;
    }
    out.push_back(path.front());
    for (size_t s = 0; s < spans; ++s) {
      if (!walked[s]->empty()) counted.piecesSmoothed += 2;
      out.insert(out.end(), walked[s]->begin(), walked[s]->end());
      out.push_back(path[s + 1]);
    }
    for (size_t i = 1; i < spans; ++i) {
      if (knots[i].handleM == 0.0f) counted.keptCorners.push_back(static_cast<uint32_t>(i));
    }
    out.front() = path.front();  // the end points are exactly the input's
    out.back() = path.back();
  } catch (...) {  // std::bad_alloc: an empty path tells the caller (runPathRequest: OutOfMemory)
    return {};
  }
  if (stats != nullptr) *stats = std::move(counted);
  return out;
}

double polylineLengthM(std::span<const PathPoint> path) noexcept {
  double length = 0;
  for (size_t i = 1; i < path.size(); ++i) length += geo::dist(path[i - 1].pos, path[i].pos);
  return length;
}

}  // namespace nav::runtime
