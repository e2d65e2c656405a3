/// @file crowd_metrics_test.cpp
/// measureOverlaps (the sweep along x) against every pair, and its threshold count.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "nav/crowd/crowd_metrics.h"

namespace {

nav::crowd::AgentView viewAt(float xM, float zM, float radiusM) {
  nav::crowd::AgentView view;
  view.feetM = {xM, 0, zM};
  view.params.radiusM = radiusM;
  return view;
}

}  // namespace

TEST_CASE("measureOverlaps: the deepest pair and the pairs over the threshold", "[crowd][metrics]") {
  using nav::crowd::measureOverlaps;
  CHECK(measureOverlaps({}, 0.02f).maxPenetrationM == 0);
  const std::vector<nav::crowd::AgentView> pair = {viewAt(0, 0, 0.3f), viewAt(0.5f, 0, 0.3f)};
  CHECK(measureOverlaps(pair, 0.02f).maxPenetrationM == Approx(0.1f));
  CHECK(measureOverlaps(pair, 0.02f).pairsOverThreshold == 1);
  CHECK(measureOverlaps(pair, 0.2f).pairsOverThreshold == 0);
  const std::vector<nav::crowd::AgentView> apart = {viewAt(0, 0, 0.3f), viewAt(0, 0.7f, 0.3f)};
  CHECK(measureOverlaps(apart, 0.0f).maxPenetrationM == 0);
}

TEST_CASE("measureOverlaps: the sweep finds what comparing every pair finds", "[crowd][metrics]") {
  std::vector<nav::crowd::AgentView> views;
  uint32_t state = 12345;
  auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return static_cast<float>(state >> 8) / 16777216.0f;
  };
  for (int i = 0; i < 300; ++i) views.push_back(viewAt(next() * 10, next() * 10, 0.1f + 0.4f * next()));
  float deepestM = 0;
  uint32_t over = 0;
  for (size_t i = 0; i < views.size(); ++i) {
    for (size_t j = i + 1; j < views.size(); ++j) {
      const float dM = std::hypot(views[j].feetM.x - views[i].feetM.x, views[j].feetM.z - views[i].feetM.z);
      const float overlapM = views[i].params.radiusM + views[j].params.radiusM - dM;
      deepestM = std::max(deepestM, overlapM);
      if (overlapM > 0.02f) ++over;
    }
  }
  const nav::crowd::OverlapMeasure measure = nav::crowd::measureOverlaps(views, 0.02f);
  CHECK(measure.maxPenetrationM == deepestM);
  CHECK(measure.pairsOverThreshold == over);
  CHECK(over > 0);
}
