/// @file cmd_query.cpp
/// `navinspect query FILE.nav --pairs PAIRS [--extents X,Y,Z] [--smooth none|low|medium|high]
/// [--close-door NAME ...] [--json]`: runs one path request per line of PAIRS (`sx sy sz ex ey ez`)
/// through the runtime (nearest polygons, A*, funnel, optional Bezier smoothing) and prints each
/// path; the doors named by --close-door are closed first (NavMesh::setDoorOpen). The JSON is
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

int runQuery(const QueryOptions& options) {
  Result<Vec3> extents = parseExtents(options.extents, "--extents");
  if (!extents.ok()) return fail(kTool, extents.error());
  Result<std::vector<QueryPair>> pairs = readQueryPairs(options.pairsPath);
  if (!pairs.ok()) return fail(kTool, pairs.error());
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
  sub->add_option("FILE", options->path, ".nav file to query")->required()->check(CLI::ExistingFile);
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
