/// @file point_graph_test.cpp
/// PointGraph and GraphQuery: A* costs equal a plain Dijkstra's on random graphs (with explicit
/// costs, areas, excluded areas and area costs), partial paths, node budgets, nearest nodes; the
/// JSON reader's accepted forms, its one-line errors, and random corruptions of a valid file that
/// never crash it.

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <queue>
#include <random>

#include "nav/runtime/point_graph.h"
#include "test_paths.h"

using namespace nav;
using namespace nav::runtime;

namespace {

/// Dijkstra's cheapest cost from `start` to every node under `filter` (infinity: unreachable).
std::vector<double> dijkstra(const PointGraph& graph, uint32_t start, const QueryFilter& filter) {
  std::vector<double> cost(graph.nodeCount(), std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  cost[start] = 0;
  open.emplace(0.0, start);
  while (!open.empty()) {
    const auto [c, n] = open.top();
    open.pop();
    if (c > cost[n]) continue;
    for (const GraphArc& arc : graph.arcsOf(n)) {
      const uint8_t area = graph.nodes()[arc.to].area;
      if (!filter.passes(area, kPolyFlagWalk)) continue;
      const double next = c + double(arc.costM) * filter.costOf(area);
      if (next < cost[arc.to]) {
        cost[arc.to] = next;
        open.emplace(next, arc.to);
      }
    }
  }
  return cost;
}

/// A random graph: `count` nodes in a 100 m square (areas 1 .. 3), each joined to a few random
/// others; costs the distance or (a third of them) up to 3x it, or less than it (a tenth).
PointGraph randomGraph(uint32_t count, uint64_t seed, bool bidirectional) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> coord(0.0f, 100.0f);
  std::vector<GraphNode> nodes(count);
  for (GraphNode& node : nodes) {
    node.posM = {coord(rng), coord(rng) * 0.05f, coord(rng)};
    node.area = static_cast<uint8_t>(1 + rng() % 3);
  }
  std::vector<GraphEdgeInput> edges;
  for (uint32_t a = 0; a < count; ++a) {
    for (int k = 0; k < 3; ++k) {
      const auto b = static_cast<uint32_t>(rng() % count);
      if (b == a) continue;
      GraphEdgeInput edge{a, b, -1.0f};
      const auto kind = rng() % 10;
      if (kind < 3)
        edge.costM = std::hypot(nodes[a].posM.x - nodes[b].posM.x, nodes[a].posM.z - nodes[b].posM.z) * 3.0f;
      if (kind == 9) edge.costM = 0.5f;
      edges.push_back(edge);
    }
  }
  Result<PointGraph> graph = PointGraph::build(std::move(nodes), edges, bidirectional);
  REQUIRE(graph.ok());
  return std::move(graph).value();
}

/// The cost of `path` under `filter`, summed arc by arc (the cheapest arc between two nodes).
double pathCost(const PointGraph& graph, const std::vector<uint32_t>& path, const QueryFilter& filter) {
  double total = 0;
  for (size_t i = 1; i < path.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (const GraphArc& arc : graph.arcsOf(path[i - 1])) {
      if (arc.to == path[i]) best = std::min(best, double(arc.costM) * filter.costOf(graph.nodes()[arc.to].area));
    }
    total += best;
  }
  return total;
}

}  // namespace

TEST_CASE("point graph paths are the cheapest on random graphs (a plain Dijkstra agrees)", "[runtime][graph]") {
  for (const bool bidirectional : {true, false}) {
    const PointGraph graph = randomGraph(300, bidirectional ? 7 : 8, bidirectional);
    GraphQuery query(graph);
    QueryFilter plain;
    QueryFilter picky;
    picky.excludeArea(3).setAreaCost(2, 2.5f);
    std::mt19937_64 rng(42);
    int complete = 0;
    for (const QueryFilter* filter : {&plain, &picky}) {
      for (int pair = 0; pair < 150; ++pair) {
        const auto start = static_cast<uint32_t>(rng() % graph.nodeCount());
        const auto goal = static_cast<uint32_t>(rng() % graph.nodeCount());
        if (!filter->passes(graph.nodes()[start].area, kPolyFlagWalk)) continue;
        const std::vector<double> best = dijkstra(graph, start, *filter);
        std::vector<uint32_t> path;
        const GraphPathResult result = query.findPath(start, goal, *filter, path);
        CAPTURE(bidirectional, pair, start, goal);
        REQUIRE(!path.empty());
        CHECK(path.front() == start);
        if (std::isinf(best[goal])) {
          CHECK(result.status == QueryStatus::Partial);
          CHECK(result.partialReason == PartialReason::Unreachable);
          continue;
        }
        ++complete;
        REQUIRE(result.status == QueryStatus::Ok);
        CHECK(path.back() == goal);
        CHECK(result.costM == Approx(best[goal]).epsilon(1e-5).margin(1e-4));
        CHECK(pathCost(graph, path, *filter) == Approx(best[goal]).epsilon(1e-5).margin(1e-4));
        for (const uint32_t n : path) CHECK(filter->passes(graph.nodes()[n].area, kPolyFlagWalk));
      }
    }
    CHECK(complete > 100);
  }
}

TEST_CASE("point graph queries: partial to the nearest reached node, budgets, rejected starts, nearest nodes",
          "[runtime][graph]") {
  // 0 - 1 - 2 in a line along x, 3 apart from them; node 2 is water.
  std::vector<GraphNode> nodes{{{0, 0, 0}}, {{10, 0, 0}}, {{20, 0, 0}, 3}, {{18, 0, 30}}};
  const std::vector<GraphEdgeInput> edges{{0, 1}, {1, 2}};
  Result<PointGraph> built = PointGraph::build(nodes, edges, true);
  REQUIRE(built.ok());
  GraphQuery query(built.value());
  std::vector<uint32_t> path;
  GraphPathResult result = query.findPath(0, 2, {}, path);
  REQUIRE(result.status == QueryStatus::Ok);
  CHECK(path == std::vector<uint32_t>{0, 1, 2});
  CHECK(result.lengthM == Approx(20.0f));
  result = query.findPath(0, 3, {}, path);
  CHECK(result.status == QueryStatus::Partial);
  CHECK(path == std::vector<uint32_t>{0, 1, 2});  // node 2 is nearest to node 3 of those reached
  QueryFilter dry;
  dry.excludeArea(3);
  result = query.findPath(0, 2, dry, path);
  CHECK(result.status == QueryStatus::Partial);
  CHECK(path == std::vector<uint32_t>{0, 1});
  CHECK(query.findPath(2, 0, dry, path).status == QueryStatus::NoPath);
  PathOptions budget;
  budget.maxNodes = 2;
  result = query.findPath(0, 2, {}, path, budget);
  CHECK(result.status == QueryStatus::Partial);
  CHECK(result.partialReason == PartialReason::NodeBudget);
  CHECK(query.findPath(0, 9, {}, path).status == QueryStatus::InvalidInput);

  CHECK(query.findNearestNode({9, 0, 1}, {2, 2, 2}, {}).node == 1);
  CHECK(query.findNearestNode({19, 0, 0}, {2, 2, 2}, dry).status == QueryStatus::NotFound);
  CHECK(query.findNearestNode({std::nanf(""), 0, 0}, {2, 2, 2}, {}).status == QueryStatus::InvalidInput);
}

TEST_CASE("the point graph JSON: accepted forms", "[runtime][graph][json]") {
  Result<PointGraph> graph = PointGraph::fromJson(
      R"({"nodes": [[0, 0, 0], [3, 0, 4], [3e0, 0.0, -4.5E+0]], "edges": [[0, 1], [1, 2, 7.25]],
          "bidirectional": false, "areas": [1, 2, 1]})",
      "mem.json");
  REQUIRE(graph.ok());
  CHECK(graph.value().nodeCount() == 3);
  CHECK(graph.value().arcCount() == 2);
  REQUIRE(graph.value().arcsOf(0).size() == 1);
  CHECK(graph.value().arcsOf(0)[0].costM == Approx(5.0f));  // the distance when no cost is given
  CHECK(graph.value().arcsOf(1)[0].costM == 7.25f);
  CHECK(graph.value().arcsOf(2).empty());  // one-way
  CHECK(graph.value().nodes()[1].area == 2);
  Result<PointGraph> twoWay = PointGraph::fromJson(R"({"nodes": [[0,0,0],[1,0,0]], "edges": [[0,1]]})", "b.json");
  REQUIRE(twoWay.ok());
  CHECK(twoWay.value().arcCount() == 2);  // bidirectional by default
}

TEST_CASE("the point graph JSON: bad files give one line naming the file and the problem", "[runtime][graph][json]") {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"", "line 1, column 1: unexpected end"},
      {"{\"nodes\": [[0,0,0]], \"edges\": []", "expected ',' or '}'"},
      {"{\"nodes\": [[0,0,0],[1,0,0]], \"edges\": [[0,2]]}", "edges[0]: node index 2"},
      {"{\"nodes\": [[0,0,0],[1,0,0]], \"edges\": [[0,-1]]}", "edges[0]: node index"},
      {"{\"nodes\": [[0,0,0],[1,0,0]], \"edges\": [[0,0.5]]}", "edges[0]: node index"},
      {"{\"nodes\": [[0,0,0],[1,0,0]], \"edges\": [[1,1]]}", "edges[0]: joins node 1 to itself"},
      {"{\"nodes\": [[0,0,0],[1,0,0]], \"edges\": [[0,1,-2]]}", "edges[0]: cost is not a finite number >= 0"},
      {"{\"nodes\": [[0,NaN,0]], \"edges\": []}", "expected a JSON value"},
      {"{\"nodes\": [[0,1e999,0]], \"edges\": []}", "out of range"},
      {"{\"nodes\": [[0,1e39,0]], \"edges\": []}", "nodes[0]: a coordinate is not a finite number"},
      {"{\"nodes\": [[0,0]], \"edges\": []}", "nodes[0]: not an array [x, y, z]"},
      {"{\"edges\": []}", "nodes: missing"},
      {"{\"nodes\": []}", "edges: missing"},
      {"{\"nodes\": [], \"edges\": [], \"extra\": 1}", "extra: unknown member"},
      {"{\"nodes\": [], \"edges\": [], \"nodes\": []}", "appears twice"},
      {"{\"nodes\": [[0,0,0]], \"edges\": [], \"areas\": [0]}", "areas[0]: not an area id"},
      {"{\"nodes\": [], \"edges\": [], \"bidirectional\": 1}", "bidirectional: not true or false"},
      {"[1, 2]", "not a JSON object"},
      {"{\"nodes\": [], \"edges\": []} x", "unexpected text after"},
      {std::string(100, '['), "nested deeper than 64"},
      {"{\"nodes\": \"\\u12\"}", "four hex digits"},
  };
  for (const auto& [text, expected] : cases) {
    CAPTURE(text);
    Result<PointGraph> graph = PointGraph::fromJson(text, "bad.json");
    REQUIRE_FALSE(graph.ok());
    CHECK(graph.error().message.rfind("bad.json: ", 0) == 0);
    CHECK(graph.error().message.find(expected) != std::string::npos);
    CHECK(graph.error().message.find('\n') == std::string::npos);
  }
  Result<PointGraph> missing = PointGraph::fromFile("/nonexistent/graph.json");
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error().kind == ErrorKind::Io);
  CHECK(missing.error().message.find("/nonexistent/graph.json") != std::string::npos);
}

TEST_CASE("the point graph reader survives random corruption of a valid file", "[runtime][graph][json]") {
  const std::string valid =
      R"({"nodes": [[0, 0, 0], [3, 0, 4], [6, 0.5, 8], [-2.5, 1e1, 3]], "edges": [[0, 1], [1, 2, 7.25], [2, 3]],)"
      R"( "bidirectional": true, "areas": [1, 2, 1, 1]})";
  std::mt19937_64 rng(1234);
  const std::string alphabet = "{}[],:\"\\0123456789.-+eEtruefalsnl \n";
  int accepted = 0;
  for (int i = 0; i < 20000; ++i) {
    std::string text = valid;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits && !text.empty(); ++e) {
      const size_t at = rng() % text.size();
      switch (rng() % 4) {
        case 0:
          text[at] = alphabet[rng() % alphabet.size()];
          break;
        case 1:
          text.erase(at, 1 + rng() % 8);
          break;
        case 2:
          text.insert(at, 1, alphabet[rng() % alphabet.size()]);
          break;
        default:
          text.resize(at);
          break;
      }
    }
    Result<PointGraph> graph = PointGraph::fromJson(text, "fuzz.json");
    if (graph.ok()) {
      ++accepted;
      for (uint32_t n = 0; n < graph.value().nodeCount(); ++n) {
        for (const GraphArc& arc : graph.value().arcsOf(n)) CHECK(arc.to < graph.value().nodeCount());
      }
    } else {
      CHECK(!graph.error().message.empty());
    }
  }
  CHECK(accepted > 0);
  CHECK(PointGraph::fromJson(valid, "valid.json").ok());
}
