/// @file optimal_grid_test.cpp
/// PathOptions::optimal against an exact visibility-graph shortest path on hand-made grid levels
/// with random holes: four tiles, two of 1 m cells and two of 2 m cells, so that cross-tile
/// portals are halves of the coarse tiles' edges. The visibility graph: the start, the goal and
/// every grid vertex on the walkable region's boundary; an edge where the segment stays on the
/// walkable cells (split at every grid line; a segment through a grid vertex between two
/// diagonal cells needs one of the other two); Dijkstra.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <queue>
#include <random>

#include "core_fixtures.h"

using namespace nav;
using namespace nav::runtime;

namespace {

constexpr int kFine = 16;  // fine cells (1 m) a side: 2 x 2 tiles of 8 m

struct P {
  double x, z;
};

/// The level: fine walkability of 16 x 16 one-metre cells; tiles (1, 0) and (0, 1) are coarse
/// (2 m cells), so their holes cover 2 x 2 fine cells.
struct GridLevel {
  std::vector<uint8_t> walkable = std::vector<uint8_t>(kFine * kFine, 1);

  static bool coarseTile(int i, int j) { return (i / 8 + j / 8) % 2 == 1; }
  bool at(int i, int j) const { return i >= 0 && j >= 0 && i < kFine && j < kFine && walkable[j * kFine + i] != 0; }
  void set(int i, int j, bool value) {
    if (coarseTile(i, j)) {  // the whole coarse cell
      i -= i % 2, j -= j % 2;
      for (int dj = 0; dj < 2; ++dj)
        for (int di = 0; di < 2; ++di) walkable[(j + dj) * kFine + i + di] = value;
    } else {
      walkable[j * kFine + i] = value;
    }
  }
  /// A 2 x 2 block at vertex (vi, vj) with only two diagonal cells walkable: the mesh does not
  /// join them, the closed cells do.
  bool pinch(int vi, int vj) const {
    const bool a = at(vi - 1, vj - 1), b = at(vi, vj - 1), c = at(vi, vj), d = at(vi - 1, vj);
    return (a && c && !b && !d) || (b && d && !a && !c);
  }
};

GridLevel randomLevel(std::mt19937& rng) {
  GridLevel level;
  std::uniform_int_distribution<int> cell(0, kFine - 1), size(1, 3);
  for (int k = 0; k < 14; ++k) {  // rectangles of holes
    const int i0 = cell(rng), j0 = cell(rng), w = size(rng), h = size(rng);
    for (int j = j0; j < std::min(kFine, j0 + h); ++j)
      for (int i = i0; i < std::min(kFine, i0 + w); ++i) level.set(i, j, false);
  }
  for (bool changed = true; changed;) {  // open pinches (a blocked cell of the block walkable again)
    changed = false;
    for (int vj = 1; vj < kFine; ++vj)
      for (int vi = 1; vi < kFine; ++vi) {
        if (!level.pinch(vi, vj)) continue;
        level.set(level.at(vi, vj - 1) ? vi - 1 : vi, vj - 1, true);
        changed = true;
      }
  }
  return level;
}

/// The four tiles of `level` as a mesh.
std::unique_ptr<NavMesh> meshOf(const GridLevel& level) {
  nav::test::GridSpec base;
  auto mesh = std::make_unique<NavMesh>(nav::test::gridParams(base));
  for (int tz = 0; tz < 2; ++tz)
    for (int tx = 0; tx < 2; ++tx) {
      nav::test::GridSpec spec;
      spec.tileX = tx;
      spec.tileZ = tz;
      const bool coarse = GridLevel::coarseTile(tx * 8, tz * 8);
      spec.cells = coarse ? 4 : 8;
      spec.cellM = coarse ? 2.0f : 1.0f;
      const int scale = coarse ? 2 : 1;
      spec.walkable = [&level, tx, tz, scale](int i, int j) {
        return level.at(tx * 8 + i * scale, tz * 8 + j * scale);
      };
      REQUIRE(mesh->addTile(nav::test::makeGridTile(spec)).ok());
    }
  return mesh;
}

bool integral(double v) { return std::fabs(v - std::round(v)) < 1e-9; }

/// True when segment p-q stays on the walkable cells of `level` (see the file comment).
bool visible(const GridLevel& level, P p, P q) {
  std::vector<double> ts{0.0, 1.0};
  auto crossings = [&](double a, double b) {
    if (std::fabs(b - a) < 1e-12) return;
    for (double k = std::ceil(std::min(a, b)); k <= std::floor(std::max(a, b)); k += 1) ts.push_back((k - a) / (b - a));
  };
  crossings(p.x, q.x);
  crossings(p.z, q.z);
  std::sort(ts.begin(), ts.end());
  int lastI = INT32_MIN, lastJ = INT32_MIN;
  for (size_t k = 1; k < ts.size(); ++k) {
    if (ts[k] - ts[k - 1] < 1e-12) continue;
    const double t = (ts[k] + ts[k - 1]) / 2;
    const double x = p.x + (q.x - p.x) * t, z = p.z + (q.z - p.z) * t;
    if (integral(x) || integral(z)) {  // along a grid line: a cell on either side
      const int i = static_cast<int>(std::floor(x)), j = static_cast<int>(std::floor(z));
      const bool ok = integral(x) ? (level.at(int(std::round(x)) - 1, j) || level.at(int(std::round(x)), j))
                                  : (level.at(i, int(std::round(z)) - 1) || level.at(i, int(std::round(z))));
      if (!ok) return false;
      lastI = lastJ = INT32_MIN;
      continue;
    }
    const int i = static_cast<int>(std::floor(x)), j = static_cast<int>(std::floor(z));
    if (!level.at(i, j)) return false;
    if (lastI != INT32_MIN && lastI != i && lastJ != j && !level.at(lastI, j) && !level.at(i, lastJ)) return false;
    lastI = i, lastJ = j;
  }
  return true;
}

/// The exact shortest path length from s to g over the walkable cells (INFINITY: none).
double visibilityGraphLength(const GridLevel& level, P s, P g) {
  std::vector<P> nodes{s, g};
  for (int vj = 0; vj <= kFine; ++vj)
    for (int vi = 0; vi <= kFine; ++vi) {
      int walkable = 0;
      for (int dj = -1; dj <= 0; ++dj)
        for (int di = -1; di <= 0; ++di) walkable += level.at(vi + di, vj + dj);
      if (walkable > 0 && walkable < 4) nodes.push_back({double(vi), double(vj)});
    }
  const size_t n = nodes.size();
  std::vector<double> best(n, INFINITY);
  std::vector<uint8_t> done(n, 0);
  best[0] = 0;
  for (size_t round = 0; round < n; ++round) {  // Dijkstra, dense
    size_t u = n;
    for (size_t i = 0; i < n; ++i)
      if (!done[i] && best[i] < INFINITY && (u == n || best[i] < best[u])) u = i;
    if (u == n) break;
    if (u == 1) return best[1];
    done[u] = 1;
    for (size_t v = 0; v < n; ++v) {
      if (done[v]) continue;
      const double length = std::hypot(nodes[v].x - nodes[u].x, nodes[v].z - nodes[u].z);
      if (best[u] + length < best[v] && visible(level, nodes[u], nodes[v])) best[v] = best[u] + length;
    }
  }
  return best[1];
}

}  // namespace

TEST_CASE("optimal: lengths equal the visibility graph's on grid levels with holes", "[runtime][optimal]") {
  std::mt19937 rng(21);
  int compared = 0, shorter = 0;
  for (int levelIndex = 0; levelIndex < 30; ++levelIndex) {
    const GridLevel level = randomLevel(rng);
    const auto mesh = meshOf(level);
    NavQuery query(*mesh);
    std::uniform_real_distribution<double> coord(0.05, kFine - 0.05);
    for (int pair = 0; pair < 80; ++pair) {
      const P s{coord(rng), coord(rng)}, g{coord(rng), coord(rng)};
      if (!level.at(int(s.x), int(s.z)) || !level.at(int(g.x), int(g.z))) continue;
      const NearestPoly a = query.findNearestPoly({float(s.x), 0, float(s.z)}, {});
      const NearestPoly b = query.findNearestPoly({float(g.x), 0, float(g.z)}, {});
      REQUIRE(a.status == QueryStatus::Ok);
      REQUIRE(b.status == QueryStatus::Ok);
      PathOptions options;
      options.optimal = true;
      std::vector<PolyRef> corridor;
      const PathResult path = query.findPath(a.ref, b.ref, a.point, b.point, {}, corridor, options);
      const double exact = visibilityGraphLength(level, {a.point.x, a.point.z}, {b.point.x, b.point.z});
      INFO("level " << levelIndex << " pair " << pair << " from " << a.point.x << "," << a.point.z << " to "
                    << b.point.x << "," << b.point.z);
      CHECK(path.optimal);
      if (exact == INFINITY) {
        CHECK(path.status == QueryStatus::Partial);
        CHECK(path.partialReason == PartialReason::Unreachable);
        continue;
      }
      REQUIRE(path.status == QueryStatus::Ok);
      std::vector<PathCorner> corners;
      REQUIRE(query.findStraightPath(a.point, b.point, corridor, corners).status == QueryStatus::Ok);
      const double length = nav::test::pathLength(corners);
      CHECK(std::fabs(length - exact) <= 1e-4 * std::max(1.0, exact));
      const auto normal = nav::test::queryPath(query, a.point, b.point);
      CHECK(length <= normal.lengthM * (1 + 1e-5) + 1e-5);
      if (length < normal.lengthM - 1e-3) ++shorter;
      ++compared;
    }
  }
  WARN("optimal = visibility graph on " << compared << " pairs, shorter than the default path on " << shorter);
  CHECK(compared > 200);
}
