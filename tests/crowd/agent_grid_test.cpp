// The neighbour grid (runtime/crowd/src/agent_grid.h) against a brute-force search: for sparse,
// dense and clustered agents, with removed slots and a far outlier that makes the cells grow,
// every query returns exactly the nearest maxCount within the range, nearest first, ties by
// index, whatever the cell size the build chose.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "agent_grid.h"

namespace nav::crowd::test {
namespace {

/// The nearest `maxCount` of `points` within `rangeM` of `center`, except `self`, by brute force.
std::vector<uint32_t> bruteForce(const std::vector<Vec2>& points, const std::vector<uint8_t>& present, Vec2 center,
                                 float rangeM, uint32_t self, size_t maxCount) {
  std::vector<std::pair<float, uint32_t>> found;
  for (uint32_t i = 0; i < points.size(); ++i) {
    if (!present[i] || i == self) continue;
    const float dx = points[i].x - center.x, dz = points[i].z - center.z;
    const float distanceM = std::sqrt(dx * dx + dz * dz);
    if (distanceM <= rangeM) found.emplace_back(distanceM, i);
  }
  std::sort(found.begin(), found.end());
  if (found.size() > maxCount) found.resize(maxCount);
  std::vector<uint32_t> out;
  for (const auto& [distanceM, index] : found) out.push_back(index);
  return out;
}

/// A seeded LCG in [0, 1).
struct Unit {
  uint64_t state;
  float next() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<float>(state >> 40) / static_cast<float>(1ull << 24);
  }
};

void checkAgainstBruteForce(const std::vector<Vec2>& points, const std::vector<uint8_t>& present) {
  detail::AgentGrid grid;
  grid.build(points, present, 10, 4.0f);
  std::vector<uint32_t> out;
  detail::AgentGrid::Scratch scratch;
  for (uint32_t i = 0; i < points.size(); i += 3) {
    for (const auto& [rangeM, maxCount] : {std::pair{4.0f, size_t{10}}, std::pair{5.0f, size_t{18}},
                                           std::pair{0.65f, size_t{12}}, std::pair{50.0f, size_t{3}}}) {
      grid.query(points[i], rangeM, i, maxCount, out, scratch);
      CAPTURE(i, rangeM, maxCount);
      REQUIRE(out == bruteForce(points, present, points[i], rangeM, i, maxCount));
    }
  }
  // A point outside every cell, and a range of zero.
  grid.query({-500.0f, 3.0f}, 600.0f, UINT32_MAX, 5, out, scratch);
  CHECK(out == bruteForce(points, present, {-500.0f, 3.0f}, 600.0f, UINT32_MAX, 5));
  grid.query(points[0], 0.0f, 0, 5, out, scratch);
  CHECK(out == bruteForce(points, present, points[0], 0.0f, 0, 5));
}

TEST_CASE("the neighbour grid returns the nearest within range, ties by index", "[crowd][grid]") {
  Unit unit{3};
  std::vector<Vec2> points;
  std::vector<uint8_t> present;
  SECTION("sparse: 300 agents on 100 x 100 m") {
    for (int i = 0; i < 300; ++i) points.push_back({unit.next() * 100 - 50, unit.next() * 100 - 50});
  }
  SECTION("dense: 2,000 agents on 30 x 30 m, with exact copies and a lattice (ties)") {
    for (int i = 0; i < 1500; ++i) points.push_back({unit.next() * 30, unit.next() * 30});
    for (int i = 0; i < 400; ++i) points.push_back({static_cast<float>(i % 20), static_cast<float>(i / 20)});
    for (int i = 0; i < 100; ++i) points.push_back(points[static_cast<size_t>(i) * 7]);
  }
  SECTION("a cluster and a far outlier: the cells grow") {
    for (int i = 0; i < 500; ++i) points.push_back({unit.next() * 5, unit.next() * 5});
    points.push_back({100000.0f, -100000.0f});
  }
  present.assign(points.size(), 1);
  for (size_t i = 5; i < present.size(); i += 11) present[i] = 0;  // removed slots
  checkAgainstBruteForce(points, present);
}

TEST_CASE("the neighbour grid with no agent present returns nothing", "[crowd][grid]") {
  detail::AgentGrid grid;
  const std::vector<Vec2> points{{1, 1}, {2, 2}};
  const std::vector<uint8_t> present{0, 0};
  grid.build(points, present, 10, 4.0f);
  std::vector<uint32_t> out{7};
  detail::AgentGrid::Scratch scratch;
  grid.query({1, 1}, 10.0f, UINT32_MAX, 10, out, scratch);
  CHECK(out.empty());
}

}  // namespace
}  // namespace nav::crowd::test
