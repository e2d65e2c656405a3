/// @file point_graph.cpp
/// PointGraph::build (validation, arcs grouped by node in input order) and GraphQuery: nearest
/// node by scan, A* with a binary heap and lazy deletion; the heuristic is the 3D distance times
/// the graph's cheapest cost per metre times the filter's cheapest usable area cost, so it never
/// overestimates and the path found is the cheapest.

#include "nav/runtime/point_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <string>

namespace nav::runtime {

namespace {

float distanceM(const Vec3& a, const Vec3& b) {
  const float dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

bool finitePoint(const Vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

Error edgeError(size_t index, const std::string& what) {
  return makeError(ErrorKind::InvalidInput, "edges[" + std::to_string(index) + "]: " + what);
}

/// The first problem of edge `index`, or an empty string.
std::string edgeProblem(const GraphEdgeInput& edge, size_t nodeCount) {
  for (const uint32_t node : {edge.a, edge.b}) {
    if (node >= nodeCount) {
      return "node index " + std::to_string(node) + " out of range (" + std::to_string(nodeCount) + " nodes)";
    }
  }
  if (edge.a == edge.b) return "joins node " + std::to_string(edge.a) + " to itself";
  if (!std::isfinite(edge.costM)) return "cost is not a finite number";
  return {};
}

/// The cheapest area cost the filter lets a search use (1 when it uses none).
float cheapestUsableCost(const QueryFilter& filter) {
  float cheapest = std::numeric_limits<float>::max();
  const uint64_t usable = filter.usableAreaMask();
  for (int area = 1; area < kAreaCount; ++area) {
    if ((usable >> area) & 1u) cheapest = std::min(cheapest, filter.areaCost[area]);
  }
  return cheapest == std::numeric_limits<float>::max() ? 1.0f : cheapest;
}

bool costsValid(const QueryFilter& filter) {
  return std::all_of(filter.areaCost.begin(), filter.areaCost.end(),
                     [](float cost) { return cost > 0 && std::isfinite(cost); });
}

}  // namespace

Result<PointGraph> PointGraph::build(std::vector<GraphNode> nodes, std::span<const GraphEdgeInput> edges,
                                     bool bidirectional) {
  try {
    if (nodes.size() > kMaxGraphNodes)
      return makeError(ErrorKind::Limit, "more than " + std::to_string(kMaxGraphNodes) + " nodes");
    if (edges.size() * (bidirectional ? 2 : 1) > kMaxGraphEdges) {
      return makeError(ErrorKind::Limit, "more than " + std::to_string(kMaxGraphEdges) + " arcs");
    }
    for (size_t i = 0; i < nodes.size(); ++i) {
      if (!finitePoint(nodes[i].posM))
        return makeError(ErrorKind::InvalidInput, "nodes[" + std::to_string(i) + "]: a coordinate is not finite");
      if (nodes[i].area == 0 || nodes[i].area >= kAreaCount) {
        return makeError(ErrorKind::InvalidInput,
                         "nodes[" + std::to_string(i) + "]: area " + std::to_string(nodes[i].area) + " is not 1 .. 63");
      }
    }
    PointGraph graph;
    std::vector<uint32_t> counts(nodes.size() + 1, 0);
    for (size_t i = 0; i < edges.size(); ++i) {
      if (const std::string problem = edgeProblem(edges[i], nodes.size()); !problem.empty())
        return edgeError(i, problem);
      ++counts[edges[i].a];
      if (bidirectional) ++counts[edges[i].b];
    }
    graph.firstArc_.assign(nodes.size() + 1, 0);
    for (size_t n = 0; n < nodes.size(); ++n) graph.firstArc_[n + 1] = graph.firstArc_[n] + counts[n];
    graph.arcs_.resize(graph.firstArc_.back());
    std::vector<uint32_t> next(graph.firstArc_.begin(), graph.firstArc_.end() - 1);
    float minCostPerM = std::numeric_limits<float>::max();
    for (const GraphEdgeInput& edge : edges) {
      const float lengthM = distanceM(nodes[edge.a].posM, nodes[edge.b].posM);
      const float costM = edge.costM < 0 ? lengthM : edge.costM;
      if (lengthM > 0) minCostPerM = std::min(minCostPerM, costM / lengthM);
      graph.arcs_[next[edge.a]++] = GraphArc{edge.b, costM};
      if (bidirectional) graph.arcs_[next[edge.b]++] = GraphArc{edge.a, costM};
    }
    graph.minCostPerM_ = minCostPerM == std::numeric_limits<float>::max() ? 1.0f : std::min(minCostPerM, 1.0f);
    graph.nodes_ = std::move(nodes);
    return graph;
  } catch (const std::bad_alloc&) {
    return makeError(ErrorKind::Limit, "point graph: out of memory");
  }
}

Result<PointGraph> PointGraph::withNames(std::vector<std::string> names) && {
  if (!names.empty() && names.size() != nodes_.size()) {
    return makeError(ErrorKind::InvalidInput, "names: " + std::to_string(names.size()) + " names for " +
                                                  std::to_string(nodes_.size()) + " nodes");
  }
  names_ = std::move(names);
  return std::move(*this);
}

uint32_t PointGraph::nodeNamed(std::string_view name) const noexcept {
  for (uint32_t i = 0; i < names_.size(); ++i) {
    if (names_[i] == name) return i;
  }
  return nodeCount();
}

GraphQuery::GraphQuery(const PointGraph& graph) : graph_(&graph) {}

NearestNode GraphQuery::findNearestNode(const Vec3& center, const Vec3& halfExtents,
                                        const QueryFilter& filter) const noexcept {
  if (!finitePoint(center) || !finitePoint(halfExtents) || halfExtents.x < 0 || halfExtents.y < 0 ||
      halfExtents.z < 0) {
    return {QueryStatus::InvalidInput, 0};
  }
  NearestNode best;
  float bestM = std::numeric_limits<float>::max();
  const std::span<const GraphNode> nodes = graph_->nodes();
  for (uint32_t i = 0; i < nodes.size(); ++i) {
    const Vec3& p = nodes[i].posM;
    if (std::fabs(p.x - center.x) > halfExtents.x || std::fabs(p.y - center.y) > halfExtents.y ||
        std::fabs(p.z - center.z) > halfExtents.z || !filter.passes(nodes[i].area, kPolyFlagWalk)) {
      continue;
    }
    const float d = distanceM(p, center);
    if (d < bestM) {
      bestM = d;
      best = {QueryStatus::Ok, i};
    }
  }
  return best;
}

GraphPathResult GraphQuery::findPath(uint32_t start, uint32_t goal, const QueryFilter& filter,
                                     std::vector<uint32_t>& path, const PathOptions& options) noexcept {
  GraphPathResult result;
  path.clear();
  const std::span<const GraphNode> nodes = graph_->nodes();
  if (start >= nodes.size() || goal >= nodes.size() || !costsValid(filter)) return result;
  if (!filter.passes(nodes[start].area, kPolyFlagWalk)) {
    result.status = QueryStatus::NoPath;
    return result;
  }
  try {
    if (stamp_.size() < nodes.size()) {
      costM_.resize(nodes.size());
      parent_.resize(nodes.size());
      stamp_.assign(nodes.size(), 0);
    }
    if (++search_ == 0) {
      std::fill(stamp_.begin(), stamp_.end(), 0);
      search_ = 1;
    }
    const float heuristicPerM = graph_->minCostPerM() * cheapestUsableCost(filter);
    const Vec3 goalM = nodes[goal].posM;
    auto heuristic = [&](uint32_t n) { return distanceM(nodes[n].posM, goalM) * heuristicPerM; };
    auto later = [](const std::pair<float, uint32_t>& x, const std::pair<float, uint32_t>& y) { return x > y; };
    open_.clear();
    stamp_[start] = search_;
    costM_[start] = 0;
    parent_[start] = start;
    open_.emplace_back(heuristic(start), start);
    uint32_t touched = 1, nearest = start;
    float nearestM = distanceM(nodes[start].posM, goalM);
    bool reached = false, budgetHit = false;
    while (!open_.empty()) {
      std::pop_heap(open_.begin(), open_.end(), later);
      const auto [f, node] = open_.back();
      open_.pop_back();
      if (f > costM_[node] + heuristic(node)) continue;  // a stale entry: a cheaper one came first
      if (node == goal) {
        reached = true;
        break;
      }
      for (const GraphArc& arc : graph_->arcsOf(node)) {
        const uint8_t area = nodes[arc.to].area;
        if (!filter.passes(area, kPolyFlagWalk)) continue;
        const float costM = costM_[node] + arc.costM * filter.costOf(area);
        if (stamp_[arc.to] == search_ && costM >= costM_[arc.to]) continue;
        if (stamp_[arc.to] != search_) {
          if (options.maxNodes != 0 && touched >= options.maxNodes) {
            budgetHit = true;
            continue;
          }
          ++touched;
          stamp_[arc.to] = search_;
          const float toGoalM = distanceM(nodes[arc.to].posM, goalM);
          if (toGoalM < nearestM) {
            nearestM = toGoalM;
            nearest = arc.to;
          }
        }
        costM_[arc.to] = costM;
        parent_[arc.to] = node;
        open_.emplace_back(costM + heuristic(arc.to), arc.to);
        std::push_heap(open_.begin(), open_.end(), later);
      }
    }
    const uint32_t last = reached ? goal : nearest;
    for (uint32_t n = last;; n = parent_[n]) {
      path.push_back(n);
      if (n == start) break;
    }
    std::reverse(path.begin(), path.end());
    for (size_t i = 1; i < path.size(); ++i) result.lengthM += distanceM(nodes[path[i - 1]].posM, nodes[path[i]].posM);
    result.costM = costM_[last];
    result.nodesTouched = touched;
    result.status = reached ? QueryStatus::Ok : QueryStatus::Partial;
    result.partialReason = reached     ? PartialReason::None
                           : budgetHit ? PartialReason::NodeBudget
                                       : PartialReason::Unreachable;
    return result;
  } catch (const std::bad_alloc&) {
    path.clear();
    result.status = QueryStatus::OutOfMemory;
    return result;
  }
}

}  // namespace nav::runtime
