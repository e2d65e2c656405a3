/// @file service_modifiers_test.cpp
/// Path modifiers: Bezier continuity, funnel + smoothing that rounds corners, stays on the mesh
/// and keeps the corners it must, raycast simplification, endpoint snapping, heights from the mesh.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "nav/format/tile.h"
#include "nav/runtime/bezier.h"
#include "nav/runtime/nav_query.h"
#include "nav/runtime/path_modifiers.h"
#include "nav/runtime/path_request.h"
#include "nav/bake/bake.h"
#include "nav/bake/import.h"
#include "nav/format/container.h"
#include "service_fixture.h"
#include "test_paths.h"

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


/// Two 2-cell-wide corridors joined at x = 6..8: a U-turn round the wall block x 0..6, z 2..5.
GridLevel uTurn() {
  GridLevel level;
  level.rows = {"........", "........", "######..", "######..", "######..", "........", "........"};
  return level;
}

/// Largest angle between consecutive segments of `points`, degrees.
double maxTurnDeg(const std::vector<Vec3>& points) {
  double worst = 0;
  for (size_t i = 2; i < points.size(); ++i) {
    const Vec3 a = points[i - 2], b = points[i - 1], c = points[i];
    const double ux = b.x - a.x, uz = b.z - a.z, vx = c.x - b.x, vz = c.z - b.z;
    const double cosine = (ux * vx + uz * vz) / (std::hypot(ux, uz) * std::hypot(vx, vz));
    worst = std::max(worst, std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / std::numbers::pi);
  }
  return worst;
}

/// The funnelled path of `request` (smoothing off) as PathPoints.
std::vector<PathPoint> funnelPath(NavQuery& query, PathRequest request) {
  request.modifiers.smooth = SmoothQuality::None;
  const PathResponse response = runPathRequest(query, request);
  REQUIRE(response.status == QueryStatus::Ok);
  std::vector<PathPoint> path;
  for (size_t i = 0; i < response.points.size(); ++i) path.push_back({response.points[i], response.polys[i]});
  return path;
}

/// Funnel + smooth at every quality: more points than the funnel, on the mesh, through every
/// funnel corner (1 cm), a length within 5 % of the funnel's; at High no turn above `maxTurnAtHighDeg`.
void checkSmoothedFunnel(NavQuery& query, const PathRequest& request, double maxTurnAtHighDeg) {
  const std::vector<PathPoint> funnelled = funnelPath(query, request);
  REQUIRE(funnelled.size() >= 3);
  for (SmoothQuality quality : {SmoothQuality::Low, SmoothQuality::Medium, SmoothQuality::High}) {
    INFO("quality " << static_cast<int>(quality));
    SmoothStats stats;
    const std::vector<PathPoint> smoothed = smoothBezier(query, funnelled, quality, QueryFilter{}, &stats);
    CHECK(stats.keptCorners.empty());
    CHECK(smoothed.size() > funnelled.size());
    CHECK(smoothed.front().pos == funnelled.front().pos);
    CHECK(smoothed.back().pos == funnelled.back().pos);
    for (const PathPoint& corner : funnelled) CHECK(distanceToPolyline(positions(smoothed), corner.pos) < 0.01f);
    const double ratio = polylineLengthM(smoothed) / polylineLengthM(funnelled);
    CHECK(ratio >= 1.0 - 1e-4);  // the funnel path is the shortest through its corners
    CHECK(ratio < 1.05);
    requireOnMesh(query, smoothed);
    if (quality == SmoothQuality::High) {
      CHECK(maxTurnDeg(positions(funnelled)) > maxTurnAtHighDeg);  // the funnel path breaks the bound
      CHECK(maxTurnDeg(positions(smoothed)) < maxTurnAtHighDeg);
      PathRequest viaRequest = request;
      viaRequest.modifiers.smooth = SmoothQuality::High;
      CHECK(positions(smoothed) == runPathRequest(query, viaRequest).points);  // the pipeline smooths the same
    }
  }
}

}  // namespace

TEST_CASE("Bezier spline through a polyline passes every point and is C1", "[runtime][service][bezier]") {
  const std::vector<Vec3> polyline = {{0, 0, 0}, {4, 0, 0}, {4, 1, 3}, {9, 0, 5}, {9, 0, 9}};
  std::vector<CurveKnot> knots;
  for (size_t i = 0; i < polyline.size(); ++i) knots.push_back({polyline[i], curveTangent(polyline, i), 0.8f});
  CHECK(dist(curveTangent(polyline, 0), {1, 0, 0}) < 1e-6f);
  CHECK(dist(curveTangent(polyline, 4), {0, 0, 1}) < 1e-6f);
  const Vec3 t1 = curveTangent(polyline, 1);
  CHECK(std::hypot(t1.x, t1.y, t1.z) == Approx(1.0f));
  std::vector<BezierPiece> pieces;
  for (size_t i = 0; i + 1 < knots.size(); ++i) {
    const auto [first, second] = spanPieces(knots[i], knots[i + 1]);
    CHECK(evaluateBezier(first, 0.0f) == polyline[i]);  // interpolates every point
    CHECK(evaluateBezier(second, 1.0f) == polyline[i + 1]);
    pieces.push_back(first);
    pieces.push_back(second);
  }
  for (size_t i = 1; i < pieces.size(); ++i) {
    INFO("join " << i);
    CHECK(dist(evaluateBezier(pieces[i - 1], 1.0f), evaluateBezier(pieces[i], 0.0f)) < 1e-6f);  // C0
    const Vec3 d0 = bezierDerivative(pieces[i - 1], 1.0f), d1 = bezierDerivative(pieces[i], 0.0f);
    CHECK(dist(d0, d1) < 1e-3f);  // C1: equal first derivatives, so equal tangent directions too
    CHECK(std::hypot(d0.x, d0.y, d0.z) > 0.1f);
  }
  // At a point the tangent is the knot's: the curve leaves a corner along the bisector.
  const Vec3 d = bezierDerivative(pieces[2], 0.0f);
  CHECK(dist(d, {2 * 0.8f * t1.x, 2 * 0.8f * t1.y, 2 * 0.8f * t1.z}) < 1e-5f);
  // Handles of 0 give the straight segment.
  const auto [flatA, flatB] = spanPieces({polyline[0], knots[0].tangent, 0.0f}, {polyline[1], knots[1].tangent, 0.0f});
  for (const BezierPiece& flat : {flatA, flatB}) {
    for (const Vec3& p : sampleBezier(flat, 8)) CHECK((p.y == 0.0f && p.z == 0.0f && p.x >= 0.0f && p.x <= 4.0f));
  }
  // A path turning back on itself has no tangent there.
  const std::vector<Vec3> reversal = {{0, 0, 0}, {2, 0, 0}, {0, 0, 0}};
  CHECK(curveTangent(reversal, 1) == Vec3{0, 0, 0});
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

TEST_CASE("funnel + smooth rounds the corners of an L, a U-turn and a block", "[runtime][service][smooth]") {
  struct Case {
    const char* name;
    GridLevel level;
    Vec3 start, end;
  };
  const Case cases[] = {
      {"one-cell L corridor", lCorridor(), {0.5f, 0, 0.5f}, {7.5f, 0, 7.5f}},
      {"two-cell U-turn", uTurn(), {0.5f, 0, 0.5f}, {0.5f, 0, 6.5f}},
      {"round a block in a room", roomWithBlock(), {1.5f, 0, 6.0f}, {10.5f, 0, 6.5f}},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    auto mesh = test::buildGridMesh(c.level);
    REQUIRE(mesh);
    NavQuery query(*mesh);
    PathRequest request;
    request.start = c.start;
    request.end = c.end;
    checkSmoothedFunnel(query, request, 30.0);
  }
}

TEST_CASE("funnel + smooth over a 3 m hill: samples follow the surface, not the chord", "[runtime][service][smooth]") {
  GridLevel level = lCorridor();
  level.humpM = 3.0f;  // the chord from the start to the corner runs up to ~2 m under the hilltop
  auto mesh = test::buildGridMesh(level);
  REQUIRE(mesh);
  NavQuery query(*mesh);
  PathRequest request;
  request.start = {0.5f, 0, 0.5f};
  request.end = {7.5f, 0, 7.5f};
  const std::vector<PathPoint> funnelled = funnelPath(query, request);
  SmoothStats stats;
  const std::vector<PathPoint> smoothed = smoothBezier(query, funnelled, SmoothQuality::High, QueryFilter{}, &stats);
  CHECK(stats.keptCorners.empty());
  CHECK(smoothed.size() > funnelled.size());
  for (const PathPoint& p : smoothed) {  // the mesh is linear across each cell
    const float x0 = std::floor(p.pos.x), share = p.pos.x - x0;
    const float meshY = (1 - share) * level.floorY(x0) + share * level.floorY(x0 + 1);
    CHECK(p.pos.y == Approx(meshY).margin(0.002f));
  }
  requireOnMesh(query, smoothed);
}

TEST_CASE("a corner with no room on its open side is kept sharp", "[runtime][service][smooth]") {
  auto mesh = test::buildGridMesh(lCorridor());
  REQUIRE(mesh);
  NavQuery query(*mesh);
  // The corner sits 0.1 mm inside the L's outer corner (8, 0): a curve through it along any
  // tangent between the two walls leaves the mesh at once, however short its handles.
  const std::vector<PathPoint> path = {pointOnMesh(query, {0.5f, 0, 0.5f}), pointOnMesh(query, {7.9999f, 0, 0.0001f}),
                                       pointOnMesh(query, {7.5f, 0, 7.5f})};
  SmoothStats stats;
  const std::vector<PathPoint> smoothed = smoothBezier(query, path, SmoothQuality::High, QueryFilter{}, &stats);
  CHECK(stats.keptCorners == std::vector<uint32_t>{1});
  CHECK(positions(smoothed) == positions(path));
  // The same corner moved into the open: rounded.
  const std::vector<PathPoint> roomy = {path[0], pointOnMesh(query, {7.4f, 0, 0.6f}), path[2]};
  const std::vector<PathPoint> rounded = smoothBezier(query, roomy, SmoothQuality::High, QueryFilter{}, &stats);
  CHECK(stats.keptCorners.empty());
  CHECK(rounded.size() > roomy.size());
  requireOnMesh(query, rounded);
}

TEST_CASE("courtyard: long funnelled paths smooth and stay on the mesh", "[runtime][service][smooth][level]") {
  Result<bake::ImportedLevel> level = bake::importLevel(nav::test::samplePath("courtyard.glb"));
  REQUIRE(level.ok());
  bake::BakeOptions options;
  options.threads = 2;
  Result<bake::BakeResult> baked = bake::bakeLevel(level.value().mesh, BakeConfig{}, options);
  REQUIRE(baked.ok());
  Result<std::vector<uint8_t>> bytes = encodeNavFile(baked.value().header, baked.value().tiles);
  REQUIRE(bytes.ok());
  Result<NavFile> file = parseNavFile(std::move(bytes).value(), "courtyard");
  REQUIRE(file.ok());
  Result<std::unique_ptr<NavMesh>> mesh = NavMesh::fromNavFile(file.value());
  REQUIRE(mesh.ok());
  NavQuery query(*mesh.value());

  uint64_t rng = 7;
  int longPaths = 0, changed = 0;
  double worstRatio = 1.0;
  for (int pair = 0; pair < 40; ++pair) {
    const RandomPoint a = query.findRandomPoint(QueryFilter{}, rng), b = query.findRandomPoint(QueryFilter{}, rng);
    REQUIRE(a.status == QueryStatus::Ok);
    REQUIRE(b.status == QueryStatus::Ok);
    PathRequest request;
    request.start = a.point;
    request.end = b.point;
    const PathResponse funnel = runPathRequest(query, request);
    if (funnel.status != QueryStatus::Ok || funnel.points.size() < 4 || funnel.lengthM < 20.0) continue;
    ++longPaths;
    request.modifiers.smooth = SmoothQuality::High;
    const PathResponse smooth = runPathRequest(query, request);
    REQUIRE(smooth.status == QueryStatus::Ok);
    if (smooth.points.size() > funnel.points.size()) ++changed;
    for (const Vec3& corner : funnel.points) {
      INFO("corner " << corner.x << " " << corner.y << " " << corner.z);
      CHECK(distanceToPolyline(smooth.points, corner) < 0.01f);
    }
    requireOnMesh(query, smooth.points, smooth.polys);
    worstRatio = std::max(worstRatio, smooth.lengthM / funnel.lengthM);
  }
  INFO("long paths " << longPaths << ", smoothed " << changed << ", worst length ratio " << worstRatio);
  REQUIRE(longPaths >= 5);
  CHECK(changed == longPaths);
  CHECK(worstRatio < 1.05);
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
    CHECK(polylineLengthM(smoothed) < 1.05 * polylineLengthM(path));  // through every point: a little longer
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
  CHECK(partial.partialReason == PartialReason::Unreachable);
  CHECK(partial.found());
  CHECK(partial.startPoly);
  CHECK(partial.endPoly);
  CHECK_FALSE(partial.complete());
  REQUIRE_FALSE(partial.points.empty());
  CHECK(partial.points.back().x <= 3.0f);  // ends on the start's island

  request.end = {std::nanf(""), 0, 0};
  CHECK(runPathRequest(query, request).status == QueryStatus::InvalidInput);
  request.end = {500, 0, 500};
  const PathResponse far = runPathRequest(query, request);
  CHECK(far.status == QueryStatus::NotFound);
  CHECK_FALSE(far.found());
  CHECK(far.points.empty());
}
