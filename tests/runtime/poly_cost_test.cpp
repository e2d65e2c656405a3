/// @file poly_cost_test.cpp
/// The per-polygon cost overlay of A* (nav/runtime/poly_cost.h): building it, an overlay on the
/// direct route that sends A* round the detour, pathCost's analytic costs, a null or empty
/// overlay that changes nothing, stale refs, and the overlay carried by a PathRequest.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "nav/runtime/nav_query.h"
#include "nav/runtime/path_request.h"
#include "nav/runtime/poly_cost.h"
#include "nav/runtime/query_service.h"
#include "service_fixture.h"

using namespace nav;
using namespace nav::runtime;
using nav::test::GridLevel;

namespace {

/// Two routes from cell (0, 2) to cell (10, 2): the direct one along row z = 2, and a detour
/// along row z = 0 (through the columns x = 0 and x = 10), which a wall row z = 1 divides
/// (3x1 tiles of 4 cells, so both routes cross tile borders).
GridLevel twoRoutes() {
  GridLevel level;
  level.rows = {"...........", ".#########.", "..........."};
  return level;
}

/// The polygon of cell (x, z).
PolyRef cellPoly(NavQuery& query, const GridLevel& level, int x, int z) {
  const NearestPoly nearest = query.findNearestPoly(nav::test::cellCenter(level, x, z), QueryFilter{});
  REQUIRE(nearest.status == QueryStatus::Ok);
  return nearest.ref;
}

/// The cells (x, z) of row z from x = x0 to x1, as polygons.
std::vector<PolyRef> rowPolys(NavQuery& query, const GridLevel& level, int z, int x0, int x1) {
  std::vector<PolyRef> polys;
  for (int x = x0; x <= x1; ++x) polys.push_back(cellPoly(query, level, x, z));
  return polys;
}

/// An overlay of `extraCostPerM` on each of `polys`.
std::shared_ptr<const PolyCostOverlay> overlayOn(const std::vector<PolyRef>& polys, float extraCostPerM) {
  std::vector<PolyCostEntry> entries;
  for (const PolyRef ref : polys) entries.push_back({ref, extraCostPerM});
  const PolyCostOverlayResult built = PolyCostOverlay::build(entries);
  REQUIRE(built.status == QueryStatus::Ok);
  return built.overlay;
}

bool contains(const std::vector<PolyRef>& corridor, PolyRef ref) {
  return std::find(corridor.begin(), corridor.end(), ref) != corridor.end();
}

struct Route {
  PathResult result;
  std::vector<PolyRef> corridor;
};

Route findRoute(NavQuery& query, const GridLevel& level, const PathOptions& options) {
  const Vec3 start = nav::test::cellCenter(level, 0, 2), end = nav::test::cellCenter(level, 10, 2);
  Route route;
  route.result = query.findPath(cellPoly(query, level, 0, 2), cellPoly(query, level, 10, 2), start, end, QueryFilter{},
                                route.corridor, options);
  return route;
}

}  // namespace

TEST_CASE("an overlay sums the costs of one ref, drops zeros and rejects bad costs", "[runtime][poly_cost]") {
  const PolyRef a{7}, b{3};
  const std::vector<PolyCostEntry> entries{{a, 0.5f}, {b, 2.0f}, {a, 0.25f}, {PolyRef{9}, 0.0f}, {PolyRef{}, 4.0f}};
  const PolyCostOverlayResult built = PolyCostOverlay::build(entries);
  REQUIRE(built.status == QueryStatus::Ok);
  CHECK(built.overlay->size() == 2);
  CHECK(built.overlay->extraCostPerM(a) == 0.75f);
  CHECK(built.overlay->extraCostPerM(b) == 2.0f);
  CHECK(built.overlay->extraCostPerM(PolyRef{9}) == 0.0f);
  CHECK(built.overlay->extraCostPerM(PolyRef{4}) == 0.0f);
  CHECK(built.overlay->maxExtraCostPerM() == 2.0f);
  for (const float bad : {-1.0f, NAN, INFINITY}) {
    CAPTURE(bad);
    const std::vector<PolyCostEntry> badEntries{{a, 1.0f}, {b, bad}};
    const PolyCostOverlayResult rejected = PolyCostOverlay::build(badEntries);
    CHECK(rejected.status == QueryStatus::InvalidInput);
    CHECK(rejected.overlay == nullptr);
  }
  const std::vector<PolyCostEntry> overflow{{a, 3e38f}, {a, 3e38f}};
  CHECK(PolyCostOverlay::build(overflow).status == QueryStatus::InvalidInput);
  const PolyCostOverlayResult none = PolyCostOverlay::build({});
  REQUIRE(none.status == QueryStatus::Ok);
  CHECK(none.overlay->empty());
}

TEST_CASE("an overlay on the direct route's polygons makes A* take the detour", "[runtime][poly_cost]") {
  const GridLevel level = twoRoutes();
  const auto mesh = nav::test::buildGridMesh(level);
  NavQuery query(*mesh);
  const std::vector<PolyRef> direct = rowPolys(query, level, 2, 0, 10);
  const std::vector<PolyRef> detourRow = rowPolys(query, level, 0, 1, 9);

  const Route plain = findRoute(query, level, {});
  REQUIRE(plain.result.status == QueryStatus::Ok);
  CHECK(plain.corridor == direct);

  // 1 per metre on the direct row's inner cells: the direct route costs 19, the detour less.
  const auto overlay = overlayOn(std::vector<PolyRef>(direct.begin() + 1, direct.end() - 1), 1.0f);
  PathOptions options;
  options.costOverlay = overlay.get();
  const Route avoided = findRoute(query, level, options);
  REQUIRE(avoided.result.status == QueryStatus::Ok);
  for (const PolyRef ref : detourRow) CHECK(contains(avoided.corridor, ref));
  for (size_t i = 1; i + 1 < direct.size(); ++i) CHECK_FALSE(contains(avoided.corridor, direct[i]));

  // A light overlay (cheaper than the detour's extra length) leaves the direct route.
  const auto light = overlayOn(std::vector<PolyRef>(direct.begin() + 1, direct.end() - 1), 0.1f);
  options.costOverlay = light.get();
  CHECK(findRoute(query, level, options).corridor == direct);
}

TEST_CASE("pathCost gives the analytic cost and ranks the routes as A* does", "[runtime][poly_cost]") {
  const GridLevel level = twoRoutes();
  const auto mesh = nav::test::buildGridMesh(level);
  NavQuery query(*mesh);
  const std::vector<PolyRef> direct = rowPolys(query, level, 2, 0, 10);
  const Vec3 start = nav::test::cellCenter(level, 0, 2), end = nav::test::cellCenter(level, 10, 2);
  const QueryFilter filter;

  // Cell centres on one row: every entry point lies on the line, legs of 0.5, 1 x 9, 0.5 m.
  const PathCostResult plain = query.pathCost(direct, start, end, filter);
  REQUIRE(plain.status == QueryStatus::Ok);
  CHECK(plain.cost == 10.0f);
  const auto overlay = overlayOn(std::vector<PolyRef>(direct.begin() + 1, direct.end() - 1), 1.0f);
  const PathCostResult dear = query.pathCost(direct, start, end, filter, overlay.get());
  REQUIRE(dear.status == QueryStatus::Ok);
  CHECK(dear.cost == 19.0f);  // 0.5 + 9 x (1 + 1) + 0.5
  // The area cost multiplies as the overlay adds: area 0 at cost 2 gives 2 x 10 without it.
  QueryFilter doubled;
  doubled.setAreaCost(kAreaGround, 2.0f);
  CHECK(query.pathCost(direct, start, end, doubled).cost == 20.0f);
  CHECK(query.pathCost(direct, start, end, doubled, overlay.get()).cost == 29.0f);  // 1 + 9 x 3 + 1

  // The corridor A* picks under the overlay costs less than the direct one, and more without it.
  PathOptions options;
  options.costOverlay = overlay.get();
  const Route avoided = findRoute(query, level, options);
  REQUIRE(avoided.result.status == QueryStatus::Ok);
  const PathCostResult detour = query.pathCost(avoided.corridor, start, end, filter, overlay.get());
  REQUIRE(detour.status == QueryStatus::Ok);
  CHECK(detour.cost < dear.cost);
  CHECK(detour.cost > plain.cost);
  CHECK(query.pathCost(avoided.corridor, start, end, filter).cost == detour.cost);  // no overlay on the detour

  // A one-polygon corridor costs its straight leg; bad corridors are refused.
  CHECK(query.pathCost(std::span(direct.data(), 1), start, nav::test::cellCenter(level, 0, 2), filter).cost == 0.0f);
  CHECK(query.pathCost({}, start, end, filter).status == QueryStatus::InvalidInput);
  const std::vector<PolyRef> gap{direct[0], direct[2]};
  CHECK(query.pathCost(gap, start, end, filter).status == QueryStatus::InvalidInput);
  CHECK(query.pathCost(direct, {NAN, 0, 0}, end, filter).status == QueryStatus::InvalidInput);
  const std::vector<PolyRef> withNull{direct[0], PolyRef{}};
  CHECK(query.pathCost(withNull, start, end, filter).status == QueryStatus::InvalidInput);
}

TEST_CASE("a null or empty overlay gives the same search as none", "[runtime][poly_cost]") {
  const GridLevel level = twoRoutes();
  const auto mesh = nav::test::buildGridMesh(level);
  NavQuery query(*mesh);
  // A zero overlay on the direct route is dropped: an empty overlay.
  const auto zero = overlayOn(rowPolys(query, level, 2, 0, 10), 0.0f);
  REQUIRE(zero->empty());
  const Route plain = findRoute(query, level, {});
  PathOptions options;
  options.costOverlay = zero.get();
  const Route withEmpty = findRoute(query, level, options);
  CHECK(withEmpty.corridor == plain.corridor);
  CHECK(withEmpty.result.nodesTouched == plain.result.nodesTouched);
  CHECK(withEmpty.result.status == plain.result.status);

  // An overlay on polygons off both routes changes nothing either (its entries are looked up).
  const auto elsewhere = overlayOn({PolyRef{12345}}, 5.0f);
  options.costOverlay = elsewhere.get();
  const Route unrelated = findRoute(query, level, options);
  CHECK(unrelated.corridor == plain.corridor);
  CHECK(unrelated.result.nodesTouched == plain.result.nodesTouched);
}

TEST_CASE("an overlay entry whose tile was replaced costs nothing", "[runtime][poly_cost]") {
  const GridLevel level = twoRoutes();
  auto mesh = nav::test::buildGridMesh(level);
  NavQuery query(*mesh);
  const std::vector<PolyRef> old = rowPolys(query, level, 2, 1, 9);
  const auto overlay = overlayOn(old, 1.0f);
  // Replace every tile with the same content: every ref gets a new salt.
  for (int tx = 0; tx < level.tilesX(); ++tx) {
    REQUIRE(mesh->replaceTile(nav::test::buildGridTile(level, tx, 0)).ok());
  }
  REQUIRE_FALSE(query.isValid(old[0]));
  const Route plain = findRoute(query, level, {});
  PathOptions options;
  options.costOverlay = overlay.get();
  const Route stale = findRoute(query, level, options);
  REQUIRE(stale.result.status == QueryStatus::Ok);
  CHECK(stale.corridor == plain.corridor);
  CHECK(stale.result.nodesTouched == plain.result.nodesTouched);
  const Vec3 start = nav::test::cellCenter(level, 0, 2), end = nav::test::cellCenter(level, 10, 2);
  CHECK(query.pathCost(stale.corridor, start, end, QueryFilter{}, overlay.get()).cost == 10.0f);
  CHECK(query.pathCost(old, start, end, QueryFilter{}).status == QueryStatus::StaleRef);
}

TEST_CASE("a PathRequest carries its overlay to runPathRequest and to QueryService workers", "[runtime][poly_cost]") {
  const GridLevel level = twoRoutes();
  auto mesh = nav::test::buildGridMesh(level);
  NavQuery query(*mesh);
  const std::vector<PolyRef> direct = rowPolys(query, level, 2, 0, 10);
  const PolyRef detourMiddle = cellPoly(query, level, 5, 0);
  PathRequest request;
  request.start = nav::test::cellCenter(level, 0, 2);
  request.end = nav::test::cellCenter(level, 10, 2);
  CHECK(runPathRequest(query, request).corridor == direct);
  request.costOverlay = overlayOn(std::vector<PolyRef>(direct.begin() + 1, direct.end() - 1), 1.0f);
  CHECK(contains(runPathRequest(query, request).corridor, detourMiddle));

  QueryServiceConfig config;
  config.threads = 2;
  QueryService service(*mesh, config);
  PendingPath pending = service.submit(request);
  request.costOverlay.reset();  // the request in the queue keeps its own reference
  const PathResponse response = pending.response.get();
  REQUIRE(response.status == QueryStatus::Ok);
  CHECK(contains(response.corridor, detourMiddle));
}
