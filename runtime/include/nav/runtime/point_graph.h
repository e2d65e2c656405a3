#pragma once
/// @file point_graph.h
/// PointGraph: a waypoint network (nodes with positions and areas, edges with costs) for the
/// places a navmesh does not suit (the paper's curved path network), and GraphQuery, its A*.
/// The file format is docs/point-graphs.md:
///   {"nodes": [[x, y, z], ...], "edges": [[a, b], ...] or [[a, b, cost], ...], "bidirectional": true}
/// with optional "areas" (an area id a node) and "names" (a string a node).
/// Queries follow the navmesh's rules: a QueryFilter decides which nodes may be used (their area)
/// and what reaching one costs (its area's cost multiplier), PathOptions::maxNodes bounds the
/// search, an unreachable goal gives a Partial path to the reached node nearest the goal.
///
/// Threading: a PointGraph is immutable once built and may be read by any number of threads; a
/// GraphQuery holds one search's scratch and belongs to one thread at a time.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "nav/format/geometry.h"
#include "nav/format/result.h"
#include "nav/format/tile.h"
#include "nav/runtime/nav_query.h"
#include "nav/runtime/query_filter.h"
#include "nav/runtime/status.h"

namespace nav::runtime {

/// A node of a point graph.
struct GraphNode {
  Vec3 posM;                   ///< position, metres
  uint8_t area = kAreaGround;  ///< area id (1 .. kAreaCount-1): filters include or exclude it
};
/// An edge as given to PointGraph::build.
struct GraphEdgeInput {
  uint32_t a = 0;       ///< from node
  uint32_t b = 0;       ///< to node
  float costM = -1.0f;  ///< cost, metres (>= 0); negative = the 3D distance between the nodes
};
/// An edge as stored: from the node whose arcs hold it to `to`.
struct GraphArc {
  uint32_t to = 0;  ///< target node
  float costM = 0;  ///< cost before the target's area cost multiplier, metres
};

/// Most nodes and edges a graph may have.
inline constexpr uint32_t kMaxGraphNodes = 1u << 24;
/// See kMaxGraphNodes.
inline constexpr uint32_t kMaxGraphEdges = 1u << 26;

/// The waypoint network. Built once (build / fromJson / fromFile), then immutable.
class PointGraph {
 public:
  /// An empty graph.
  PointGraph() = default;
  /// A graph of `nodes` and `edges` (each also reversed when `bidirectional`). The error names
  /// the first bad node or edge: a non-finite position, an area outside 1 .. 63, an index out of
  /// range, an edge from a node to itself, a NaN or infinite cost, too many nodes or edges.
  static Result<PointGraph> build(std::vector<GraphNode> nodes, std::span<const GraphEdgeInput> edges,
                                  bool bidirectional);
  /// Parses the JSON format above; errors read "SOURCE: where: what" (e.g. "graph.json: edges[3]:
  /// node index 12 out of range (9 nodes)"). Optional "areas": [id, ...] gives each node's area.
  static Result<PointGraph> fromJson(std::string_view text, std::string_view sourceName);
  /// Reads and parses the file at `path` (errors name the file).
  static Result<PointGraph> fromFile(const std::string& path);

  /// Number of nodes.
  uint32_t nodeCount() const noexcept { return static_cast<uint32_t>(nodes_.size()); }
  /// Number of directed arcs (a bidirectional edge counts twice).
  uint32_t arcCount() const noexcept { return static_cast<uint32_t>(arcs_.size()); }
  /// The nodes.
  std::span<const GraphNode> nodes() const noexcept { return nodes_; }
  /// The arcs leaving `node` (< nodeCount()).
  std::span<const GraphArc> arcsOf(uint32_t node) const noexcept {
    return std::span<const GraphArc>(arcs_).subspan(firstArc_[node], firstArc_[node + 1] - firstArc_[node]);
  }
  /// The node names (the file's "names"), empty when it has none.
  std::span<const std::string> names() const noexcept { return names_; }
  /// This graph with node names (one a node, or none); an error when the count differs.
  Result<PointGraph> withNames(std::vector<std::string> names) &&;
  /// The node called `name` (the first), or nodeCount() when none is.
  uint32_t nodeNamed(std::string_view name) const noexcept;
  /// The smallest ratio of an arc's cost to the distance it spans (<= 1 when some arc costs less
  /// than its length; 1 for a graph without arcs): scales the A* heuristic to stay admissible.
  float minCostPerM() const noexcept { return minCostPerM_; }

 private:
  std::vector<GraphNode> nodes_;
  std::vector<uint32_t> firstArc_{0};  // node count + 1 offsets into arcs_
  std::vector<GraphArc> arcs_;
  std::vector<std::string> names_;
  float minCostPerM_ = 1.0f;
};

/// Result of GraphQuery::findNearestNode.
struct NearestNode {
  QueryStatus status = QueryStatus::NotFound;  ///< Ok, NotFound (no usable node in the box) or InvalidInput
  uint32_t node = 0;                           ///< the node (when Ok)
};

/// Result of GraphQuery::findPath: the nodes start .. last in the caller's vector.
struct GraphPathResult {
  QueryStatus status = QueryStatus::InvalidInput;     ///< Ok, Partial, NoPath, InvalidInput, OutOfMemory
  PartialReason partialReason = PartialReason::None;  ///< why it is Partial
  float costM = 0;                                    ///< the path's cost (area costs applied), metres
  float lengthM = 0;                                  ///< the 3D length of the node polyline, metres
  uint32_t nodesTouched = 0;                          ///< nodes the search reached (the work done)
  /// True when the path reaches the goal node.
  bool complete() const noexcept { return status == QueryStatus::Ok; }
};

/// A* over one PointGraph, with reusable scratch. One GraphQuery per thread.
class GraphQuery {
 public:
  /// A query over `graph`, which must outlive it.
  explicit GraphQuery(const PointGraph& graph);
  /// The usable node nearest `center` (3D distance) inside the box center +- halfExtents.
  NearestNode findNearestNode(const Vec3& center, const Vec3& halfExtents, const QueryFilter& filter) const noexcept;
  /// The cheapest path from node `start` to node `goal` under `filter` (area costs: reaching a
  /// node costs the arc's cost times the node's area cost). Unreachable goal: Partial, to the
  /// reached node nearest the goal; a start node the filter rejects: NoPath.
  GraphPathResult findPath(uint32_t start, uint32_t goal, const QueryFilter& filter, std::vector<uint32_t>& path,
                           const PathOptions& options = {}) noexcept;

 private:
  const PointGraph* graph_;
  std::vector<float> costM_;                      // per node: best cost found this search
  std::vector<uint32_t> parent_;                  // per node: the node it was reached from
  std::vector<uint32_t> stamp_;                   // per node: the search that last touched it
  std::vector<std::pair<float, uint32_t>> open_;  // heap of (f, node), lazy deletion
  uint32_t search_ = 0;
};

}  // namespace nav::runtime
