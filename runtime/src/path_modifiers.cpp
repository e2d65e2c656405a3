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
  const auto [tile, poly] = snapshot.polyOf(from);
  if (tile == nullptr || !snapshot.isValid(to)) return std::nullopt;
  auto vertex = [&](uint32_t i) { return tile->verts[poly->verts[i % poly->vertCount]]; };
  if (slotOf(from) == slotOf(to)) {
    for (uint32_t i = 0; i < poly->vertCount; ++i) {
      if (poly->neighbours[i] == edgeToPoly(polyIndexOf(to))) return std::pair{vertex(i), vertex(i + 1)};
    }
  }
  for (const detail::CrossLink& link : snapshot.crossLinksOf(from)) {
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

/// Samples of `piece` after its start, walked from `cursor`; nothing when one step leaves the mesh.
std::optional<std::vector<PathPoint>> walkPiece(NavQuery& query, const BezierPiece& piece, int segments,
                                                PathPoint cursor, const QueryFilter& filter) {
  const std::vector<Vec3> samples = sampleBezier(piece, segments);
  std::vector<PathPoint> walked;
  walked.reserve(samples.size() - 1);
  for (size_t k = 1; k < samples.size(); ++k) {
    const std::optional<PathPoint> next = walkClear(query, cursor, samples[k], filter);
    if (!next) return std::nullopt;
    cursor = *next;
    walked.push_back(cursor);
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
    std::vector<Vec3> corners;
    corners.reserve(path.size());
    for (const PathPoint& p : path) corners.push_back(p.pos);
    const std::vector<BezierPiece> pieces = bezierPiecesThroughCorners(corners);

    out.push_back(path.front());
    // After a kept corner the next piece starts at the midpoint of the following segment; the
    // midpoint is emitted only when that piece is smoothed (else it would be a collinear point).
    std::optional<PathPoint> join;
    for (size_t i = 0; i < pieces.size(); ++i) {
      if (auto walked = walkPiece(query, pieces[i], segments, join ? *join : out.back(), filter)) {
        if (join) out.push_back(*join);
        out.insert(out.end(), walked->begin(), walked->end());
        ++counted.piecesSmoothed;
        join.reset();
        continue;
      }
      // The curve would leave the mesh: keep the corner (the original polyline there).
      const PathPoint& corner = path[i + 1];
      out.push_back(corner);
      counted.keptCorners.push_back(static_cast<uint32_t>(i + 1));
      const bool lastPiece = i + 1 == pieces.size();
      join = lastPiece ? std::nullopt : walkClear(query, corner, pieces[i].p2, filter);
      if (lastPiece) out.push_back(path.back());
    }
    out.back() = path.back();  // the final sample is the end point up to rounding: make it exact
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
