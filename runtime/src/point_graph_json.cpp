/// @file point_graph_json.cpp
/// PointGraph::fromJson / fromFile: the point-graph file (docs/point-graphs.md) read with the
/// runtime's strict JSON reader (json_value.h), every field checked, errors naming the file, the
/// place in the document and the problem.

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <new>
#include <string>

#include "json_value.h"
#include "nav/runtime/point_graph.h"

namespace nav::runtime {

namespace {

using json::Value;

/// Fails with "where: what".
Error fieldError(const std::string& where, const std::string& what) {
  return makeError(ErrorKind::InvalidInput, where + ": " + what);
}

/// A number that fits a float (finite).
bool floatOf(const Value& value, float& out) {
  if (value.kind != Value::Kind::Number) return false;
  if (!(std::abs(value.number) <= std::numeric_limits<float>::max())) return false;
  out = static_cast<float>(value.number);
  return true;
}

/// A non-negative integer below `limit`.
bool indexOf(const Value& value, double limit, uint32_t& out) {
  if (value.kind != Value::Kind::Number || value.number < 0 || value.number >= limit ||
      value.number != static_cast<double>(static_cast<uint64_t>(value.number))) {
    return false;
  }
  out = static_cast<uint32_t>(value.number);
  return true;
}

/// A JSON value as the file writes it, for messages: integers without a fraction.
std::string numberText(const Value& value) {
  if (value.kind != Value::Kind::Number) return "(not a number)";
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value.number);
  return text;
}

Result<std::vector<GraphNode>> readNodes(const Value& root) {
  const Value* nodes = root.find("nodes");
  if (nodes == nullptr || nodes->kind != Value::Kind::Array) return fieldError("nodes", "missing, or not an array");
  if (nodes->items.size() > kMaxGraphNodes)
    return fieldError("nodes", "more than " + std::to_string(kMaxGraphNodes) + " nodes");
  std::vector<GraphNode> out(nodes->items.size());
  for (size_t i = 0; i < out.size(); ++i) {
    const Value& node = nodes->items[i];
    const std::string where = "nodes[" + std::to_string(i) + "]";
    if (node.kind != Value::Kind::Array || node.items.size() != 3) return fieldError(where, "not an array [x, y, z]");
    if (!floatOf(node.items[0], out[i].posM.x) || !floatOf(node.items[1], out[i].posM.y) ||
        !floatOf(node.items[2], out[i].posM.z)) {
      return fieldError(where, "a coordinate is not a finite number");
    }
  }
  if (const Value* areas = root.find("areas")) {
    if (areas->kind != Value::Kind::Array || areas->items.size() != out.size()) {
      return fieldError("areas", "not an array with one area id a node");
    }
    for (size_t i = 0; i < out.size(); ++i) {
      uint32_t area = 0;
      if (!indexOf(areas->items[i], kAreaCount, area) || area == 0) {
        return fieldError("areas[" + std::to_string(i) + "]", "not an area id 1 .. 63");
      }
      out[i].area = static_cast<uint8_t>(area);
    }
  }
  return out;
}

Result<std::vector<GraphEdgeInput>> readEdges(const Value& root, size_t nodeCount) {
  const Value* edges = root.find("edges");
  if (edges == nullptr || edges->kind != Value::Kind::Array) return fieldError("edges", "missing, or not an array");
  if (edges->items.size() > kMaxGraphEdges)
    return fieldError("edges", "more than " + std::to_string(kMaxGraphEdges) + " edges");
  std::vector<GraphEdgeInput> out(edges->items.size());
  for (size_t i = 0; i < out.size(); ++i) {
    const Value& edge = edges->items[i];
    const std::string where = "edges[" + std::to_string(i) + "]";
    if (edge.kind != Value::Kind::Array || (edge.items.size() != 2 && edge.items.size() != 3)) {
      return fieldError(where, "not an array [a, b] or [a, b, cost]");
    }
    for (int end = 0; end < 2; ++end) {
      uint32_t& node = end == 0 ? out[i].a : out[i].b;
      if (!indexOf(edge.items[end], static_cast<double>(nodeCount), node)) {
        return fieldError(where, "node index " + numberText(edge.items[end]) + " is not a node (" +
                                     std::to_string(nodeCount) + " nodes)");
      }
    }
    if (edge.items.size() == 3 && (!floatOf(edge.items[2], out[i].costM) || out[i].costM < 0)) {
      return fieldError(where, "cost is not a finite number >= 0");
    }
  }
  return out;
}

/// The optional "names": one string a node (empty when absent).
Result<std::vector<std::string>> readNames(const Value& root, size_t nodeCount) {
  const Value* names = root.find("names");
  if (names == nullptr) return std::vector<std::string>{};
  if (names->kind != Value::Kind::Array || names->items.size() != nodeCount) {
    return fieldError("names", "not an array with one name a node");
  }
  std::vector<std::string> out;
  out.reserve(nodeCount);
  for (size_t i = 0; i < nodeCount; ++i) {
    if (names->items[i].kind != Value::Kind::String)
      return fieldError("names[" + std::to_string(i) + "]", "not a string");
    out.push_back(names->items[i].text);
  }
  return out;
}

Result<PointGraph> graphOf(const Value& root) {
  if (root.kind != Value::Kind::Object) return fieldError("the document", "not a JSON object");
  for (const json::Member& member : root.members) {
    const std::string& key = member.name;
    if (key != "nodes" && key != "edges" && key != "bidirectional" && key != "areas" && key != "names") {
      return fieldError(key, "unknown member (expected nodes, edges, bidirectional, areas, names)");
    }
  }
  bool bidirectional = true;
  if (const Value* flag = root.find("bidirectional")) {
    if (flag->kind != Value::Kind::Bool) return fieldError("bidirectional", "not true or false");
    bidirectional = flag->boolean;
  }
  Result<std::vector<GraphNode>> nodes = readNodes(root);
  if (!nodes.ok()) return nodes.error();
  Result<std::vector<GraphEdgeInput>> edges = readEdges(root, nodes.value().size());
  if (!edges.ok()) return edges.error();
  Result<std::vector<std::string>> names = readNames(root, nodes.value().size());
  if (!names.ok()) return names.error();
  Result<PointGraph> graph = PointGraph::build(std::move(nodes).value(), edges.value(), bidirectional);
  if (!graph.ok()) return graph.error();
  return std::move(graph).value().withNames(std::move(names).value());
}

}  // namespace

Result<PointGraph> PointGraph::fromJson(std::string_view text, std::string_view sourceName) {
  try {
    const std::string source(sourceName);
    Result<Value> root = json::parse(text);
    if (!root.ok()) return makeError(root.error().kind, source + ": " + root.error().message);
    Result<PointGraph> graph = graphOf(root.value());
    if (!graph.ok()) return makeError(graph.error().kind, source + ": " + graph.error().message);
    return graph;
  } catch (const std::bad_alloc&) {
    return makeError(ErrorKind::Limit, std::string(sourceName) + ": out of memory");
  }
}

Result<PointGraph> PointGraph::fromFile(const std::string& path) {
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) return makeError(ErrorKind::Io, path + ": cannot open for reading");
  std::string text;
  char buffer[1 << 16];
  size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) {
    if (text.size() + got > json::kMaxJsonBytes) return makeError(ErrorKind::Limit, path + ": larger than 256 MiB");
    text.append(buffer, got);
  }
  if (std::ferror(file.get())) return makeError(ErrorKind::Io, path + ": read failed");
  return fromJson(text, path);
}

}  // namespace nav::runtime
