/// @file cmd_query.cpp
/// `navinspect query FILE.nav --pairs PAIRS [--extents X,Y,Z] [--smooth none|low|medium|high]
/// [--close-door NAME ...] [--json]`: runs one path request per line of PAIRS (`sx sy sz ex ey ez`)
/// through the runtime (nearest polygons, A*, funnel, optional Bezier smoothing) and prints each
/// path; the doors named by --close-door are closed first (NavMesh::setDoorOpen). A FILE ending
/// in .json is a point graph (docs/point-graphs.md): each pair goes from the usable node nearest
/// its start to the one nearest its end, with the same JSON ("corridor_polygons" counts the
/// path's nodes, "points" are their positions). The JSON is
/// a contract (docs/format.md, "Looking inside: navinspect"): an array, one object per line in
/// order, with "found", "complete", "length_m", "corridor_polygons", "nodes" and "points"
/// ([[x, y, z], ...]).

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <map>
#include <memory>

#include "commands.h"
#include "nav/format/container.h"
#include "nav/runtime/nav_mesh.h"
#include "nav/runtime/nav_query.h"
#include "nav/runtime/path_request.h"
#include "nav/runtime/point_graph.h"
#include "query_pairs.h"

namespace nav::cli {

namespace {

constexpr const char* kTool = "navinspect";

struct QueryOptions {
  std::string path;
  std::string pairsPath;
  std::string extents = "2,4,2";
  std::string smooth = "none";
  std::vector<std::string> closedDoors;
  bool json = false;
  bool optimal = false;
};

runtime::SmoothQuality smoothQualityOf(const std::string& name) {
  static const std::map<std::string, runtime::SmoothQuality> kByName = {
      {"none", runtime::SmoothQuality::None},
      {"low", runtime::SmoothQuality::Low},
      {"medium", runtime::SmoothQuality::Medium},
      {"high", runtime::SmoothQuality::High}};
  return kByName.at(name);  // CLI11 checked membership
}

nlohmann::json responseToJson(const runtime::PathResponse& response) {
  nlohmann::json points = nlohmann::json::array();
  for (const Vec3& p : response.points) points.push_back({p.x, p.y, p.z});
  return {{"found", response.found()},      {"complete", response.complete()},
          {"length_m", response.lengthM},   {"corridor_polygons", response.corridor.size()},
          {"nodes", response.nodesTouched}, {"points", std::move(points)}};
}

void printHuman(size_t line, const runtime::PathResponse& response) {
  std::printf("%zu: %s, %s, %.3f m, %zu polygons, %u nodes, %zu points\n", line,
              response.found() ? "found" : "not found", response.complete() ? "complete" : "incomplete",
              response.lengthM, response.corridor.size(), response.nodesTouched, response.points.size());
}

/// One pair on a point graph, as a PathResponse-like JSON object.
nlohmann::json graphPathToJson(const runtime::PointGraph& graph, runtime::GraphQuery& query, const QueryPair& pair,
                               const Vec3& extents) {
  const runtime::NearestNode start = query.findNearestNode(pair.start, extents, {});
  const runtime::NearestNode end = query.findNearestNode(pair.end, extents, {});
  std::vector<uint32_t> path;
  runtime::GraphPathResult result;
  if (start.status == runtime::QueryStatus::Ok && end.status == runtime::QueryStatus::Ok) {
    result = query.findPath(start.node, end.node, {}, path);
  }
  const bool found = result.status == runtime::QueryStatus::Ok || result.status == runtime::QueryStatus::Partial;
  nlohmann::json points = nlohmann::json::array();
  for (const uint32_t node : path) {
    const Vec3& p = graph.nodes()[node].posM;
    points.push_back({p.x, p.y, p.z});
  }
  return {{"found", found},
          {"complete", result.complete()},
          {"length_m", found ? result.lengthM : 0.0f},
          {"corridor_polygons", path.size()},
          {"nodes", result.nodesTouched},
          {"points", std::move(points)}};
}

int runGraphQuery(const QueryOptions& options, const std::vector<QueryPair>& pairs, const Vec3& extents) {
  if (!options.closedDoors.empty()) {
    return fail(kTool, makeError(ErrorKind::InvalidInput, options.path + ": --close-door: a point graph has no doors"));
  }
  Result<runtime::PointGraph> graph = runtime::PointGraph::fromFile(options.path);
  if (!graph.ok()) return fail(kTool, graph.error());
  runtime::GraphQuery query(graph.value());
  nlohmann::json out = nlohmann::json::array();
  for (size_t i = 0; i < pairs.size(); ++i) {
    nlohmann::json path = graphPathToJson(graph.value(), query, pairs[i], extents);
    if (!options.json) {
      std::printf("%zu: %s, %s, %.3f m, %zu nodes on the path, %u nodes searched\n", i + 1,
                  path["found"].get<bool>() ? "found" : "not found",
                  path["complete"].get<bool>() ? "complete" : "incomplete", path["length_m"].get<double>(),
                  path["points"].size(), path["nodes"].get<unsigned>());
    }
    out.push_back(std::move(path));
  }
  if (options.json) std::cout << out.dump() << '\n';
  return kExitOk;
}

bool isPointGraphPath(const std::string& path) {
  return path.size() >= 5 &&
         (path.compare(path.size() - 5, 5, ".json") == 0 || path.compare(path.size() - 5, 5, ".JSON") == 0);
}

int runQuery(const QueryOptions& options) {
  Result<Vec3> extents = parseExtents(options.extents, "--extents");
  if (!extents.ok()) return fail(kTool, extents.error());
  Result<std::vector<QueryPair>> pairs = readQueryPairs(options.pairsPath);
  if (!pairs.ok()) return fail(kTool, pairs.error());
  if (isPointGraphPath(options.path)) return runGraphQuery(options, pairs.value(), extents.value());
  Result<NavFile> file = readNavFile(options.path);
  if (!file.ok()) return fail(kTool, file.error());
  Result<std::unique_ptr<runtime::NavMesh>> mesh = runtime::NavMesh::fromNavFile(file.value());
  if (!mesh.ok()) return fail(kTool, mesh.error());
  for (const std::string& door : options.closedDoors) {
    if (Status s = mesh.value()->setDoorOpen(door, false); !s.ok()) {
      return fail(kTool,
                  makeError(ErrorKind::InvalidInput, options.path + ": --close-door: no door named '" + door + "'"));
    }
  }

  runtime::NavQuery query(*mesh.value());
  runtime::PathRequest request;
  request.halfExtents = extents.value();
  request.modifiers.smooth = smoothQualityOf(options.smooth);
  request.optimal = options.optimal;
  nlohmann::json out = nlohmann::json::array();
  for (size_t i = 0; i < pairs.value().size(); ++i) {
    request.start = pairs.value()[i].start;
    request.end = pairs.value()[i].end;
    const runtime::PathResponse response = runtime::runPathRequest(query, request);
    if (options.json) {
      out.push_back(responseToJson(response));
    } else {
      printHuman(i + 1, response);
    }
  }
  if (options.json) std::cout << out.dump() << '\n';
  return kExitOk;
}

}  // namespace

Subcommand addQueryCommand(CLI::App& app) {
  auto options = std::make_shared<QueryOptions>();
  CLI::App* sub = app.add_subcommand("query", "find a path for each line of a PAIRS file");
  sub->add_option("FILE", options->path, ".nav file (or point graph .json) to query")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--pairs", options->pairsPath, "file with one query a line: sx sy sz ex ey ez (metres)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--extents", options->extents, "nearest-polygon search half extents X,Y,Z in metres (default 2,4,2)");
  sub->add_option("--smooth", options->smooth, "Bezier smoothing: none (default), low, medium or high")
      ->check(CLI::IsMember({"none", "low", "medium", "high"}));
  sub->add_option("--close-door", options->closedDoors, "close this door (by name) before the queries; repeatable")
      ->take_all()
      ->expected(1);
  sub->add_flag("--optimal", options->optimal,
                "the shortest any-angle path (PathOptions::optimal; uniform area costs, else the default search)");
  sub->add_flag("--json", options->json,
                "print a JSON array, one {found, complete, length_m, corridor_polygons, nodes, points} a line");
  return Subcommand{sub, [options] { return runQuery(*options); }};
}

}  // namespace nav::cli
