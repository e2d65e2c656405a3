/// @file raster_filters_test.cpp
/// The span filters, span merging and compact-heightfield links on hand-built solid
/// heightfields (heights in cell heights), and the config switches that turn filters off.

#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <tuple>
#include <vector>

#include "raster_scene.h"
#include "raster_stages.h"

using nav::bake::SolidHeightfield;
using nav::bake::SolidSpan;

namespace {

/// A width x depth field whose columns hold the given spans (row-major, lowest span first).
SolidHeightfield makeField(int32_t width, int32_t depth, const std::vector<std::vector<SolidSpan>>& columns) {
  SolidHeightfield field;
  field.width = width;
  field.depth = depth;
  field.cellSizeM = 0.1f;
  field.cellHeightM = 0.1f;
  field.columnStart.push_back(0);
  for (const auto& column : columns) {
    field.spans.insert(field.spans.end(), column.begin(), column.end());
    field.columnStart.push_back(static_cast<uint32_t>(field.spans.size()));
  }
  return field;
}

/// A 3 x 3 field with a floor at height `centre` in the middle and `ring` spans around it.
SolidHeightfield ringField(int32_t centreTop, const std::vector<SolidSpan>& ring) {
  std::vector<std::vector<SolidSpan>> columns(9, ring);
  columns[4] = {SolidSpan{0, centreTop, nav::kAreaGround}};
  return makeField(3, 3, columns);
}

}  // namespace

TEST_CASE("low-hanging obstacles within climb become walkable", "[bake][raster][filters]") {
  auto field = makeField(1, 1, {{SolidSpan{0, 1, 1}, SolidSpan{3, 4, 0}, SolidSpan{6, 7, 0}, SolidSpan{20, 30, 0}}});
  nav::bake::filterLowHangingObstacles(field, 5);
  CHECK(field.spans[1].area == 1);  // 3 cells above a walkable top
  CHECK(field.spans[2].area == 0);  // the span below it was not walkable before the filter
  CHECK(field.spans[3].area == 0);  // far above
}

TEST_CASE("ledge spans: drops deeper than climb and steep neighbour ranges", "[bake][raster][filters]") {
  const int32_t height = 20, climb = 5;
  auto flat = ringField(10, {SolidSpan{0, 10, 1}});
  nav::bake::filterLedgeSpans(flat, height, climb);
  CHECK(flat.spans[4].area == 1);

  auto smallDrop = ringField(10, {SolidSpan{0, 6, 1}});
  nav::bake::filterLedgeSpans(smallDrop, height, climb);
  CHECK(smallDrop.spans[4].area == 1);  // 4 cells down: climbable

  auto bigDrop = ringField(10, {SolidSpan{0, 4, 1}});
  nav::bake::filterLedgeSpans(bigDrop, height, climb);
  CHECK(bigDrop.spans[4].area == 0);  // 6 cells down

  std::vector<std::vector<SolidSpan>> columns(9, std::vector<SolidSpan>{SolidSpan{0, 10, 1}});
  columns[4] = {SolidSpan{0, 10, 1}};
  columns[3] = {SolidSpan{0, 6, 1}};   // -x neighbour 4 lower
  columns[5] = {SolidSpan{0, 14, 1}};  // +x neighbour 4 higher: range 8 > climb
  auto steep = makeField(3, 3, columns);
  nav::bake::filterLedgeSpans(steep, height, climb);
  CHECK(steep.spans[4].area == 0);

  auto single = makeField(1, 1, {{SolidSpan{0, 10, 1}}});
  nav::bake::filterLedgeSpans(single, height, climb);
  CHECK(single.spans[0].area == 0);  // outside the field counts as a drop
}

TEST_CASE("low-height spans lose walkability", "[bake][raster][filters]") {
  auto field = makeField(2, 1, {{SolidSpan{0, 1, 1}, SolidSpan{15, 16, 0}}, {SolidSpan{0, 1, 1}, SolidSpan{21, 22, 0}}});
  nav::bake::filterLowHeightSpans(field, 20);
  CHECK(field.spans[0].area == 0);  // 14 cells of clearance
  CHECK(field.spans[2].area == 1);  // 20 cells
}

TEST_CASE("merging spans keeps the top's area unless tops are within climb", "[bake][raster][merge]") {
  std::vector<SolidSpan> wallOverFloor{{0, 1, 1}, {0, 20, 0}};
  nav::bake::mergeColumnSpans(wallOverFloor, 5);
  REQUIRE(wallOverFloor.size() == 1);
  CHECK(wallOverFloor[0].maxY == 20);
  CHECK(wallOverFloor[0].area == 0);

  std::vector<SolidSpan> curbOnFloor{{0, 1, 1}, {0, 3, 0}};
  nav::bake::mergeColumnSpans(curbOnFloor, 5);
  REQUIRE(curbOnFloor.size() == 1);
  CHECK(curbOnFloor[0].maxY == 3);
  CHECK(curbOnFloor[0].area == 1);

  std::vector<SolidSpan> apart{{10, 12, 0}, {0, 1, 1}, {12, 13, 2}};
  nav::bake::mergeColumnSpans(apart, 5);
  REQUIRE(apart.size() == 2);  // [0,1] and [10,13] (touching spans merge)
  CHECK(apart[0].maxY == 1);
  CHECK(apart[1].minY == 10);
  CHECK(apart[1].maxY == 13);
  CHECK(apart[1].area == 2);
}

TEST_CASE("a merged column does not depend on the order of its spans", "[bake][raster][merge]") {
  // Columns of 2..40 spans from a small range of heights and areas, so that many share minY, many
  // share (minY, maxY) with different areas, and tops fall within and beyond climb of each other;
  // the long ones take std::sort's path, the short ones insertion sort's. Every shuffle must
  // merge to the same spans as the column sorted by (minY, maxY, area).
  std::mt19937 rng(7);
  std::uniform_int_distribution<int32_t> base(-3, 6), thick(1, 8);
  std::uniform_int_distribution<int> area(0, 3);
  int shuffles = 0;
  for (int column = 0; column < 400; ++column) {
    std::vector<SolidSpan> spans(static_cast<size_t>(2 + column % 39));
    for (SolidSpan& span : spans) {
      span.minY = base(rng);
      span.maxY = span.minY + thick(rng);
      span.area = static_cast<uint8_t>(area(rng));
    }
    std::vector<SolidSpan> expected = spans;
    std::sort(expected.begin(), expected.end(), [](const SolidSpan& a, const SolidSpan& b) {
      return std::tie(a.minY, a.maxY, a.area) < std::tie(b.minY, b.maxY, b.area);
    });
    nav::bake::mergeColumnSpans(expected, 2);
    for (int k = 0; k < 6; ++k) {
      std::shuffle(spans.begin(), spans.end(), rng);
      std::vector<SolidSpan> merged = spans;
      nav::bake::mergeColumnSpans(merged, 2);
      REQUIRE(merged.size() == expected.size());
      for (size_t i = 0; i < merged.size(); ++i) {
        INFO("column " << column << " span " << i);
        CHECK(merged[i].minY == expected[i].minY);
        CHECK(merged[i].maxY == expected[i].maxY);
        CHECK(merged[i].area == expected[i].area);
      }
      ++shuffles;
    }
  }
  CHECK(shuffles == 2400);
}

TEST_CASE("compact links need a step within climb and shared clearance", "[bake][raster][compact]") {
  const nav::bake::AgentCells agent{20, 5, 0};
  auto field = makeField(3, 1, {{SolidSpan{0, 10, 1}}, {SolidSpan{0, 15, 1}}, {SolidSpan{0, 21, 1}}});
  nav::bake::CompactHeightfield compact;
  nav::bake::buildCompactHeightfield(field, agent, compact);
  REQUIRE(compact.spans.size() == 3);
  CHECK(compact.spans[0].floorY == 10);
  CHECK(compact.spans[0].clearance == 0xffff);
  CHECK(compact.neighbourSpan(0, 0, 0, 2) == 1);  // +x: 5 up
  CHECK(compact.neighbourSpan(1, 0, 1, 2) == -1);  // +x: 6 up
  CHECK(compact.neighbourSpan(1, 0, 1, 0) == 0);  // -x: 5 down

  auto lowRoof = makeField(2, 1, {{SolidSpan{0, 10, 1}, SolidSpan{40, 41, 0}}, {SolidSpan{0, 12, 1}, SolidSpan{31, 32, 0}}});
  nav::bake::CompactHeightfield squeezed;
  nav::bake::buildCompactHeightfield(lowRoof, agent, squeezed);
  CHECK(squeezed.spans[0].clearance == 30);
  CHECK(squeezed.neighbourSpan(0, 0, 0, 2) == -1);  // shared gap 12..31 = 19 < 20
}

TEST_CASE("filter switches in the config are honoured", "[bake][raster][filters]") {
  nav::test::SceneBuilder lowCeiling;
  lowCeiling.floor(0, 0, 10, 10, 0).ceiling(2, 2, 8, 8, 1.5f);
  auto config = nav::test::singleTileConfig();
  config.agentRadiusM = 0;  // spans under the roof have no links (too low), so erosion would remove them too
  CHECK_FALSE(nav::test::rasterize(lowCeiling.mesh(), config).walkable(5, 0, 5));
  config.filterLowHeightSpans = false;
  CHECK(nav::test::rasterize(lowCeiling.mesh(), config).walkable(5, 0, 5));

  nav::test::SceneBuilder platform;
  platform.floor(0, 0, 10, 10, 0).box({3, -0.2f, 3}, {7, 1.0f, 7});
  auto noErosion = nav::test::singleTileConfig();
  noErosion.agentRadiusM = 0;
  // The platform's edge cell (x in [3.0, 3.1)) sits next to a 1 m drop.
  CHECK_FALSE(nav::test::rasterize(platform.mesh(), noErosion).walkable(3.05f, 1.0f, 5));
  noErosion.filterLedgeSpans = false;
  CHECK(nav::test::rasterize(platform.mesh(), noErosion).walkable(3.05f, 1.0f, 5));
}

TEST_CASE("the ledge and low-height filters give the same areas in either order", "[bake][raster][filters]") {
  // The bake runs low-height before ledge (Recast the other way round) so that the ledge filter
  // skips the spans already cleared. That is only sound while neither reads an area: random
  // fields of stacked spans, some walkable, some with low clearance, some at drops, must come
  // out the same both ways.
  std::mt19937 rng(5);
  std::uniform_int_distribution<int32_t> gap(0, 14), thick(1, 6), count(0, 4);
  std::uniform_int_distribution<int> walkable(0, 3);
  int cleared = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<std::vector<SolidSpan>> columns(36);
    for (auto& column : columns) {
      int32_t y = gap(rng) - 4;
      for (int32_t n = count(rng); n > 0; --n) {
        const int32_t top = y + thick(rng);
        column.push_back(SolidSpan{y, top, static_cast<uint8_t>(walkable(rng) > 0 ? nav::kAreaGround : nav::kAreaNull)});
        y = top + 1 + gap(rng);
      }
    }
    const auto original = makeField(6, 6, columns);
    auto ledgeFirst = original, lowFirst = original, ledgeOnly = original, lowOnly = original;
    nav::bake::filterLedgeSpans(ledgeOnly, 8, 3);
    nav::bake::filterLowHeightSpans(lowOnly, 8);
    nav::bake::filterLedgeSpans(ledgeFirst, 8, 3);
    nav::bake::filterLowHeightSpans(ledgeFirst, 8);
    nav::bake::filterLowHeightSpans(lowFirst, 8);
    nav::bake::filterLedgeSpans(lowFirst, 8, 3);
    for (size_t s = 0; s < lowFirst.spans.size(); ++s) {
      INFO("trial " << trial << " span " << s);
      REQUIRE(lowFirst.spans[s].area == ledgeFirst.spans[s].area);
      // Walkable spans that only one of the filters clears: both take part in the result.
      if (original.spans[s].area != nav::kAreaNull && ledgeOnly.spans[s].area != lowOnly.spans[s].area) ++cleared;
    }
  }
  CHECK(cleared > 100);
}
