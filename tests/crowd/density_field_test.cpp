/// @file density_field_test.cpp
/// DensityField (nav/crowd/density_field.h) with known answers: N agents on a polygon of known
/// area give N / area, counts within a radius (edge included, the sensing agent left out, cells
/// on both sides of zero), the cost overlay's weight x density, order independence.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "nav/crowd/density_field.h"
#include "nav/runtime/nav_query.h"
#include "service_fixture.h"

namespace nav::crowd::test {
namespace {

/// A 4 x 2 room of 2 m cells: every polygon is 4 m^2.
nav::test::GridLevel room() {
  nav::test::GridLevel level;
  level.rows = {"....", "...."};
  level.cellM = 2.0f;
  return level;
}

DensityAgent onCell(runtime::NavQuery& query, const nav::test::GridLevel& level, int x, int z, float dxM, float dzM) {
  Vec3 feet = nav::test::cellCenter(level, x, z);
  feet.x += dxM;
  feet.z += dzM;
  const runtime::NearestPoly nearest = query.findNearestPoly(feet, runtime::QueryFilter{});
  REQUIRE(nearest.status == runtime::QueryStatus::Ok);
  return {feet, nearest.ref};
}

}  // namespace

TEST_CASE("N agents on a polygon of known area give N / area", "[crowd][density]") {
  const nav::test::GridLevel level = room();
  const auto mesh = nav::test::buildGridMesh(level);
  runtime::NavQuery query(*mesh);
  std::vector<DensityAgent> agents{onCell(query, level, 1, 0, -0.5f, 0.0f), onCell(query, level, 1, 0, 0.5f, 0.0f),
                                   onCell(query, level, 1, 0, 0.0f, 0.7f), onCell(query, level, 3, 1, 0.0f, 0.0f)};
  DensityField field;
  field.rebuild(*mesh->snapshot(), agents);
  CHECK(field.polyDensityPerM2(agents[0].poly) == 0.75f);  // 3 agents / 4 m^2
  CHECK(field.polyDensityPerM2(agents[3].poly) == 0.25f);
  CHECK(field.polyDensityPerM2(onCell(query, level, 0, 0, 0, 0).poly) == 0.0f);
  REQUIRE(field.polys().size() == 2);
  CHECK(field.polys()[0].areaM2 == 4.0f);
  CHECK(field.polys()[0].ref < field.polys()[1].ref);

  // The overlay: weight x density per metre, nothing elsewhere; no overlay for a bad weight.
  const auto overlay = field.costOverlay(2.0f);
  REQUIRE(overlay != nullptr);
  CHECK(overlay->size() == 2);
  CHECK(overlay->extraCostPerM(agents[0].poly) == 1.5f);
  CHECK(overlay->extraCostPerM(agents[3].poly) == 0.5f);
  // Smoothing: a 4 m^2 polygon is smaller than a 2 m disc (12.6 m^2), so it takes the density
  // round its centre (3, 1): its own 3 agents, the fourth is 4.5 m away; not so for a 1 m disc.
  const PolyDensity& packed = field.polys()[agents[0].poly == field.polys()[0].ref ? 0 : 1];
  CHECK(packed.centreM == Vec2{3.0f, 1.0f});
  CHECK(field.smoothedDensityPerM2(packed, 2.0f) == 3.0f / (std::numbers::pi_v<float> * 4.0f));
  CHECK(field.smoothedDensityPerM2(packed, 1.0f) == 0.75f);
  CHECK(field.smoothedDensityPerM2(packed, 0.0f) == 0.75f);
  CHECK(field.costOverlay(1.0f, 2.0f)->extraCostPerM(agents[0].poly) == 3.0f / (std::numbers::pi_v<float> * 4.0f));
  CHECK(field.costOverlay(0.0f) == nullptr);
  CHECK(field.costOverlay(NAN) == nullptr);

  // The same agents in another order give the same field; a rebuild forgets the old agents.
  std::reverse(agents.begin(), agents.end());
  DensityField reversed;
  reversed.rebuild(*mesh->snapshot(), agents);
  REQUIRE(reversed.polys().size() == field.polys().size());
  for (size_t i = 0; i < field.polys().size(); ++i) {
    CHECK(reversed.polys()[i].ref == field.polys()[i].ref);
    CHECK(reversed.polys()[i].densityPerM2 == field.polys()[i].densityPerM2);
  }
  reversed.rebuild(*mesh->snapshot(), std::span(agents.data(), 1));
  CHECK(reversed.polyDensityPerM2(agents[1].poly) == 0.0f);
  CHECK(reversed.polyDensityPerM2(agents[0].poly) == 0.25f);
}

TEST_CASE("sensing counts the agents within the radius, edge included", "[crowd][density]") {
  const nav::test::GridLevel level = room();
  const auto mesh = nav::test::buildGridMesh(level);
  // Points round the origin, on both sides of zero (cells -1 and 0), polygons not needed.
  const std::vector<DensityAgent> agents{{{0.0f, 0, 0.0f}, {}},  {{1.0f, 0, 0.0f}, {}},  {{-1.0f, 0, 0.0f}, {}},
                                         {{0.0f, 0, -2.0f}, {}}, {{2.5f, 0, 0.0f}, {}},  {{-1.5f, 0, 1.5f}, {}},
                                         {{NAN, 0, 0.0f}, {}},   {{10.0f, 0, 10.0f}, {}}};
  for (const float cellSizeM : {1.0f, 2.0f, 0.5f}) {
    CAPTURE(cellSizeM);
    DensityField field(cellSizeM);
    field.rebuild(*mesh->snapshot(), agents);
    CHECK(field.agentsWithin({0, 0}, 0.5f) == 1);
    CHECK(field.agentsWithin({0, 0}, 1.0f) == 3);  // (+-1, 0) on the edge
    CHECK(field.agentsWithin({0, 0}, 2.0f) == 4);  // (0, -2) on the edge; (-1.5, 1.5) is 2.12 m away
    CHECK(field.agentsWithin({0, 0}, 2.2f) == 5);
    CHECK(field.agentsWithin({0, 0}, 2.5f) == 6);
    CHECK(field.agentsWithin({0, 0}, 2.5f, 0) == 5);  // the agent sensing is left out
    CHECK(field.agentsWithin({10, 10}, 0.1f) == 1);
    CHECK(field.agentsWithin({5, 5}, 1.0f) == 0);
    CHECK(field.densityAroundPerM2({0, 0}, 1.0f) == 3.0f / std::numbers::pi_v<float>);
    CHECK(field.densityAroundPerM2({0, 0}, 0.0f) == 0.0f);
    CHECK(field.densityAroundPerM2({0, 0}, -1.0f) == 0.0f);
    CHECK(field.agentsWithin({NAN, 0}, 1.0f) == 0);
  }
  CHECK(DensityField(0.0f).cellSizeM() == 0.1f);
  CHECK(DensityField(INFINITY).cellSizeM() == 1.0f);
}

TEST_CASE("a polygon whose tile was replaced is left out of the field", "[crowd][density]") {
  const nav::test::GridLevel level = room();
  auto mesh = nav::test::buildGridMesh(level);
  runtime::NavQuery query(*mesh);
  const std::vector<DensityAgent> agents{onCell(query, level, 0, 0, 0, 0), onCell(query, level, 1, 1, 0, 0)};
  for (int tx = 0; tx < level.tilesX(); ++tx) {
    for (int tz = 0; tz < level.tilesZ(); ++tz)
      REQUIRE(mesh->replaceTile(nav::test::buildGridTile(level, tx, tz)).ok());
  }
  DensityField field;
  field.rebuild(*mesh->snapshot(), agents);
  CHECK(field.polys().empty());
  CHECK(field.agentsWithin({agents[0].feetM.x, agents[0].feetM.z}, 0.1f) == 1);  // the grid still counts it
}

}  // namespace nav::crowd::test
