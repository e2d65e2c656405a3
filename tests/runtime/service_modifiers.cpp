/// @file service_modifiers.cpp
/// Path modifiers: Bezier continuity, smoothing that stays on the mesh and keeps the corners it
/// must, raycast simplification, endpoint snapping, heights from the mesh.

#include <catch2/catch.hpp>

#include <cmath>

#include "nav/format/tile.h"
#include "nav/runtime/bezier.h"
#include "nav/runtime/nav_query.h"
#include "nav/runtime/path_modifiers.h"
#include "nav/runtime/path_request.h"
#include "service_fixture.h"

using namespace nav;
using namespace nav::runtime;
using nav::test::GridLevel;

namespace {

/// A one-cell-wide L: along z = 0 from x = 0 to 7, then up x = 7 to z = 7 (2x2 tiles of 4 cells).
GridLevel lCorridor() {
  GridLevel level;
  level.rows = {"........", "#######.", "#######.", "#######.",
                "#######.", "#######.", "#######.", "#######."};
  return level;
}

/// A 12 x 12 room with a 4 x 4 block in the middle (3x3 tiles of 4 cells).
GridLevel roomWithBlock() {
  GridLevel level;
  for (int z = 0; z < 12; ++z) level.rows.push_back(z >= 4 && z < 8 ? "....####...." : "............");
  return level;
}

float dist(const Vec3& a, const Vec3& b) { return std::hypot(a.x - b.x, a.y - b.y, a.z - b.z); }

PathPoint pointOnMesh(NavQuery& query, const Vec3& p) {
  const NearestPoly nearest = query.findNearestPoly(p, QueryFilter{});
  REQUIRE(nearest.status == QueryStatus::Ok);
  return {nearest.point, nearest.ref};
}

/// Every point has a polygon right under it, and every segment walks clear over the mesh from
/// the polygon the path names for its first point.
void requireOnMesh(NavQuery& query, const std::vector<Vec3>& points, const std::vector<PolyRef>& polys) {
  REQUIRE(points.size() == polys.size());
  const Vec3 tinyBox{0.001f, 0.05f, 0.001f};
  for (const Vec3& p : points) {
    const NearestPoly under = query.findNearestPoly(p, tinyBox, QueryFilter{});
    INFO("point " << p.x << " " << p.y << " " << p.z);
    REQUIRE(under.status == QueryStatus::Ok);
    CHECK(std::fabs(under.point.y - p.y) < 0.01f);
  }
  for (size_t i = 1; i < points.size(); ++i) {
    const RaycastResult ray = query.raycast(polys[i - 1], points[i - 1], points[i], QueryFilter{});
    INFO("segment " << i << " from " << points[i - 1].x << " " << points[i - 1].z << " to " << points[i].x << " "
                    << points[i].z);
    CHECK_FALSE(ray.hit);
  }
}

void requireOnMesh(NavQuery& query, const std::vector<PathPoint>& path) {
  std::vector<Vec3> points;
  std::vector<PolyRef> polys;
  for (const PathPoint& p : path) {
    points.push_back(p.pos);
    polys.push_back(p.poly);
  }
  requireOnMesh(query, points, polys);
}

float distanceToPolyline(const std::vector<Vec3>& points, const Vec3& p) {
  float best = 1e30f;
  for (size_t i = 1; i < points.size(); ++i) {
    const Vec3 a = points[i - 1], b = points[i];
    const Vec3 ab{b.x - a.x, b.y - a.y, b.z - a.z};
    const float lengthSq = ab.x * ab.x + ab.y * ab.y + ab.z * ab.z;
    float t = lengthSq > 0 ? ((p.x - a.x) * ab.x + (p.y - a.y) * ab.y + (p.z - a.z) * ab.z) / lengthSq : 0.0f;
    t = std::fmin(1.0f, std::fmax(0.0f, t));
    best = std::fmin(best, dist(p, {a.x + ab.x * t, a.y + ab.y * t, a.z + ab.z * t}));
  }
  return best;
}

std::vector<Vec3> positions(const std::vector<PathPoint>& path) {
  std::vector<Vec3> out;
  for (const PathPoint& p : path) out.push_back(p.pos);
  return out;
}

}  // namespace

TEST_CASE("Bezier pieces through corners are C1 where they join", "[runtime][service][bezier]") {
  const std::vector<Vec3> polyline = {{0, 0, 0}, {4, 0, 0}, {4, 1, 3}, {9, 0, 5}, {9, 0, 9}};
  const std::vector<BezierPiece> pieces = bezierPiecesThroughCorners(polyline);
  REQUIRE(pieces.size() == 3);
  CHECK(evaluateBezier(pieces.front(), 0.0f) == polyline.front());
  CHECK(evaluateBezier(pieces.back(), 1.0f) == polyline.back());
  for (size_t i = 0; i < pieces.size(); ++i) CHECK(pieces[i].p1 == polyline[i + 1]);  // corner = control point
  for (size_t i = 1; i < pieces.size(); ++i) {
    const Vec3 endOfPrevious = evaluateBezier(pieces[i - 1], 1.0f), startOfNext = evaluateBezier(pieces[i], 0.0f);
    CHECK(dist(endOfPrevious, startOfNext) < 1e-6f);  // C0
    const Vec3 d0 = bezierDerivative(pieces[i - 1], 1.0f), d1 = bezierDerivative(pieces[i], 0.0f);
    CHECK(dist(d0, d1) < 1e-5f);  // C1: equal first derivatives, not only directions
  }
  // The formula itself: B(0.5) = p0/4 + p1/2 + p2/4.
  const Vec3 mid = evaluateBezier({{0, 0, 0}, {2, 0, 2}, {4, 0, 0}}, 0.5f);
  CHECK(mid.x == Approx(2.0f));
  CHECK(mid.z == Approx(1.0f));
  CHECK(sampleBezier(pieces[0], bezierSegmentsFor(SmoothQuality::Medium)).size() == 9);
  CHECK(bezierSegmentsFor(SmoothQuality::Low) < bezierSegmentsFor(SmoothQuality::Medium));
  CHECK(bezierSegmentsFor(SmoothQuality::Medium) < bezierSegmentsFor(SmoothQuality::High));
}

TEST_CASE("raycast simplification keeps the L corner and drops collinear points", "[runtime][service][simplify]") {
  auto mesh = test::buildGridMesh(lCorridor());
  REQUIRE(mesh);
  NavQuery query(*mesh);
  const std::vector<PathPoint> path = {pointOnMesh(query, {0.5f, 0, 0.5f}), pointOnMesh(query, {3.5f, 0, 0.5f}),
                                       pointOnMesh(query, {7.5f, 0, 0.5f}), pointOnMesh(query, {7.5f, 0, 4.5f}),
                                       pointOnMesh(query, {7.5f, 0, 7.5f})};
  const std::vector<PathPoint> simplified = simplifyByRaycast(query, path, QueryFilter{});
  REQUIRE(simplified.size() == 3);
  CHECK(simplified[0].pos == path[0].pos);
  CHECK(simplified[1].pos == path[2].pos);  // the corner: A cannot see past it
  CHECK(simplified[2].pos == path[4].pos);
  requireOnMesh(query, simplified);
}

TEST_CASE("smoothing after the funnel keeps corners that touch walls, within 1 cm", "[runtime][service][smooth]") {
  auto mesh = test::buildGridMesh(roomWithBlock());
  REQUIRE(mesh);
  NavQuery query(*mesh);
  PathRequest request;
  request.start = {1.5f, 0, 6.0f};
  request.end = {10.5f, 0, 6.5f};
  const PathResponse straight = runPathRequest(query, request);
  REQUIRE(straight.status == QueryStatus::Ok);
  REQUIRE(straight.points.size() >= 4);  // around the block: two corners at least

  std::vector<PathPoint> funnelled;
  for (size_t i = 0; i < straight.points.size(); ++i) funnelled.push_back({straight.points[i], straight.polys[i]});
  SmoothStats stats;
  const std::vector<PathPoint> smoothed = smoothBezier(query, funnelled, SmoothQuality::High, QueryFilter{}, &stats);
  REQUIRE_FALSE(stats.keptCorners.empty());  // a curve round the block's corner would cut into it
  if (stats.piecesSmoothed == 0) CHECK(positions(smoothed) == positions(funnelled));  // no extra points
  for (uint32_t corner : stats.keptCorners) {
    CHECK(distanceToPolyline(positions(smoothed), funnelled[corner].pos) < 0.01f);
  }
  requireOnMesh(query, smoothed);

  request.modifiers.smooth = SmoothQuality::High;
  const PathResponse viaRequest = runPathRequest(query, request);
  REQUIRE(viaRequest.status == QueryStatus::Ok);
  CHECK(viaRequest.points.size() == smoothed.size());
}

TEST_CASE("smoothing portal-midpoint paths curves them and stays on the mesh", "[runtime][service][smooth]") {
  auto mesh = test::buildGridMesh(roomWithBlock());
  REQUIRE(mesh);
  NavQuery query(*mesh);
  PathRequest request;
  request.start = {0.5f, 0, 0.5f};
  request.end = {11.5f, 0, 11.5f};
  request.modifiers.funnel = false;
  const PathResponse midpoints = runPathRequest(query, request);
  REQUIRE(midpoints.status == QueryStatus::Ok);
  std::vector<PathPoint> path;
  for (size_t i = 0; i < midpoints.points.size(); ++i) path.push_back({midpoints.points[i], midpoints.polys[i]});

  for (SmoothQuality quality : {SmoothQuality::Low, SmoothQuality::Medium, SmoothQuality::High}) {
    SmoothStats stats;
    const std::vector<PathPoint> smoothed = smoothBezier(query, path, quality, QueryFilter{}, &stats);
    INFO("quality " << static_cast<int>(quality));
    CHECK(stats.piecesSmoothed > 0);
    CHECK(smoothed.size() > path.size());
    CHECK(smoothed.front().pos == path.front().pos);
    CHECK(smoothed.back().pos == path.back().pos);
    CHECK(polylineLengthM(smoothed) <= polylineLengthM(path) + 1e-3);  // rounding corners never lengthens
    for (uint32_t corner : stats.keptCorners) {
      CHECK(distanceToPolyline(positions(smoothed), path[corner].pos) < 0.01f);
    }
    requireOnMesh(query, smoothed);
  }
}

TEST_CASE("output heights come from the mesh on a ramp", "[runtime][service][smooth]") {
  GridLevel level = roomWithBlock();
  level.slopeYPerX = 0.1f;
  auto mesh = test::buildGridMesh(level);
  REQUIRE(mesh);
  NavQuery query(*mesh);
  PathRequest request;
  request.start = {0.5f, 0.2f, 0.5f};
  request.end = {11.5f, 1.0f, 11.5f};
  request.modifiers.funnel = false;
  request.modifiers.smooth = SmoothQuality::Medium;
  const PathResponse response = runPathRequest(query, request);
  REQUIRE(response.status == QueryStatus::Ok);
  for (const Vec3& p : response.points) CHECK(p.y == Approx(0.1f * p.x).margin(0.002f));
}

TEST_CASE("endpoint snapping: original, surface, connection", "[runtime][service][snap]") {
  auto mesh = test::buildGridMesh(lCorridor());
  REQUIRE(mesh);
  NavQuery query(*mesh);
  PathRequest request;
  request.start = {0.5f, 0.3f, 0.4f};
  request.end = {7.5f, 0.3f, 7.5f};

  const PathResponse surface = runPathRequest(query, request);
  REQUIRE(surface.status == QueryStatus::Ok);
  CHECK(surface.points.front().y == Approx(0.0f).margin(1e-4));
  CHECK(surface.points.back().y == Approx(0.0f).margin(1e-4));

  request.modifiers.startSnap = EndpointSnap::Original;
  const PathResponse original = runPathRequest(query, request);
  REQUIRE(original.status == QueryStatus::Ok);
  CHECK(original.points.front() == request.start);

  request.modifiers.startSnap = EndpointSnap::Connection;
  request.modifiers.endSnap = EndpointSnap::Connection;
  const PathResponse connection = runPathRequest(query, request);
  REQUIRE(connection.status == QueryStatus::Ok);
  // The first cell (x 0..1) leaves through its +x edge at x = 1; the last (z 7..8) enters
  // through its -z edge at z = 7.
  CHECK(connection.points.front().x == Approx(1.0f));
  CHECK(connection.points.front().z == Approx(0.4f));
  CHECK(connection.points.back().z == Approx(7.0f));
  CHECK(connection.points.back().x == Approx(7.5f));
}

TEST_CASE("path requests report bad input and unreachable goals with a status", "[runtime][service]") {
  GridLevel level;
  level.rows = {"...#....", "...#....", "...#....", "...#...."};  // two islands
  auto mesh = test::buildGridMesh(level);
  REQUIRE(mesh);
  NavQuery query(*mesh);
  PathRequest request;
  request.start = {0.5f, 0, 0.5f};
  request.end = {6.5f, 0, 2.5f};
  const PathResponse partial = runPathRequest(query, request);
  CHECK(partial.status == QueryStatus::Partial);
  CHECK(partial.found);
  CHECK_FALSE(partial.complete);
  REQUIRE_FALSE(partial.points.empty());
  CHECK(partial.points.back().x <= 3.0f);  // ends on the start's island

  request.end = {std::nanf(""), 0, 0};
  CHECK(runPathRequest(query, request).status == QueryStatus::InvalidInput);
  request.end = {500, 0, 500};
  const PathResponse far = runPathRequest(query, request);
  CHECK(far.status == QueryStatus::NotFound);
  CHECK_FALSE(far.found);
  CHECK(far.points.empty());
}
