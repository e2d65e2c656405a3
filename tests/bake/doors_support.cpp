/// @file doors_support.cpp
/// The door tests' view of a bake (doors_support.h).

#include "doors_support.h"

#include <catch2/catch.hpp>

#include "nav/runtime/nav_query.h"

namespace nav::test {

Vec3 BakedPolygon::centroid() const {
  Vec3 sum;
  for (const Vec3& c : corners) sum = {sum.x + c.x, sum.y + c.y, sum.z + c.z};
  const float n = static_cast<float>(corners.size());
  return {sum.x / n, sum.y / n, sum.z / n};
}

BakedNav loadBaked(std::vector<uint8_t> bytes) {
  Result<NavFile> file = parseNavFile(std::move(bytes));
  if (!file.ok()) FAIL("the baked file does not parse: " << file.error().message);
  BakedNav nav;
  nav.file = std::move(file).value();
  for (size_t t = 0; t < nav.file.tiles.size(); ++t) {
    Result<TileData> tile = nav.file.loadTile(t);
    if (!tile.ok()) FAIL("tile " << t << " does not load: " << tile.error().message);
    for (const Poly& poly : tile.value().polys) {
      BakedPolygon baked;
      baked.area = poly.area;
      for (uint8_t v = 0; v < poly.vertCount; ++v) baked.corners.push_back(tile.value().verts[poly.verts[v]]);
      nav.polygons.push_back(std::move(baked));
    }
  }
  Result<std::unique_ptr<runtime::NavMesh>> mesh = runtime::NavMesh::fromNavFile(nav.file);
  if (!mesh.ok()) FAIL("the runtime does not load the file: " << mesh.error().message);
  nav.mesh = std::move(mesh).value();
  return nav;
}

PathOutcome pathBetween(const BakedNav& nav, const Vec3& start, const Vec3& end, const runtime::QueryFilter& filter) {
  runtime::NavQuery query(*nav.mesh);
  const runtime::NearestPoly from = query.findNearestPoly(start, filter);
  const runtime::NearestPoly to = query.findNearestPoly(end, filter);
  PathOutcome outcome;
  if (from.status != runtime::QueryStatus::Ok || to.status != runtime::QueryStatus::Ok) return outcome;
  std::vector<runtime::PolyRef> corridor;
  const runtime::PathResult path = query.findPath(from.ref, to.ref, from.point, to.point, filter, corridor);
  if (!runtime::hasResult(path.status)) return outcome;
  outcome.found = true;
  outcome.complete = path.complete();
  std::vector<runtime::PathCorner> corners;
  const runtime::StraightPathResult straight = query.findStraightPath(from.point, to.point, corridor, corners);
  if (runtime::hasResult(straight.status) && !corners.empty()) outcome.lastCorner = corners.back().pos;
  const auto snapshot = nav.mesh->snapshot();
  for (const runtime::PolyRef ref : corridor) {
    const Poly* poly = snapshot->polyOf(ref).second;
    outcome.corridorAreas.push_back(poly != nullptr ? poly->area : uint8_t{0});
  }
  return outcome;
}

Aabb boundsOfArea(const BakedNav& nav, uint8_t area) {
  Aabb box;
  for (const BakedPolygon& polygon : nav.polygons) {
    if (polygon.area != area) continue;
    for (const Vec3& c : polygon.corners) box.expand(c);
  }
  return box;
}

}  // namespace nav::test
