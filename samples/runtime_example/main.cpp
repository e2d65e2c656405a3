/// @file main.cpp
/// navbake runtime example: the first thing a game programmer copies.
///
///   navbake_runtime_example LEVEL.nav [sx sy sz ex ey ez]
///
/// Loads a baked .nav, finds a smoothed path between two points (two random points on the mesh
/// when none are given) and prints it. It links nav::runtime alone: no baker, no Embree, no
/// assimp, no command-line or JSON library. Nothing here throws; every call reports a status.

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "nav/format/container.h"       // readNavFile: the .nav container
#include "nav/runtime/nav_mesh.h"       // NavMesh: the tiles, shared by every thread
#include "nav/runtime/nav_query.h"      // NavQuery: one per thread, owns its scratch memory
#include "nav/runtime/path_request.h"   // PathRequest -> runPathRequest -> PathResponse

int main(int argc, char** argv) {
  if (argc != 2 && argc != 8) {
    std::fprintf(stderr, "usage: %s LEVEL.nav [sx sy sz ex ey ez]\n", argv[0]);
    return 2;
  }

  // 1. Load the file. readNavFile checks every byte; on failure the message names the file.
  nav::Result<nav::NavFile> file = nav::readNavFile(argv[1]);
  if (!file.ok()) {
    std::fprintf(stderr, "%s\n", file.error().message.c_str());
    return 2;
  }

  // 2. Build the mesh once at level load. Keep it alive as long as anything queries it; it may
  //    be shared by any number of threads, and tiles may be swapped in while they query.
  nav::Result<std::unique_ptr<nav::runtime::NavMesh>> mesh = nav::runtime::NavMesh::fromNavFile(file.value());
  if (!mesh.ok()) {
    std::fprintf(stderr, "%s\n", mesh.error().message.c_str());
    return 2;
  }

  // 3. One NavQuery per thread (it is not thread-safe; it reuses its memory between calls).
  nav::runtime::NavQuery query(*mesh.value());

  // 4. Describe the request: where from, where to, and what to do with the path afterwards.
  nav::runtime::PathRequest request;
  if (argc == 8) {
    request.start = {std::strtof(argv[2], nullptr), std::strtof(argv[3], nullptr), std::strtof(argv[4], nullptr)};
    request.end = {std::strtof(argv[5], nullptr), std::strtof(argv[6], nullptr), std::strtof(argv[7], nullptr)};
  } else {
    uint64_t seed = 2024;  // any value: the same seed gives the same points on the same mesh
    request.start = query.findRandomPoint(request.filter, seed).point;
    request.end = query.findRandomPoint(request.filter, seed).point;
  }
  request.halfExtents = {2.0f, 4.0f, 2.0f};  // how far from the mesh a point may be (metres)
  request.modifiers.funnel = true;           // string-pull through the corridor: the shortest path
  request.modifiers.smooth = nav::runtime::SmoothQuality::Medium;  // round corners with Bezier curves
  // Smoothing never leaves the mesh: a funnelled path hugs wall corners, and a curve there would
  // cut into the wall, so those corners stay sharp. For rounder (slightly longer) paths, try
  // funnel = false (portal midpoints) with simplify = true (drop waypoints you can see past).
  // request.filter.excludeArea(2);          // e.g. keep this agent out of area 2 ("water")

  // 5. Run it. The status says what happened: Ok (reached), Partial (goal unreachable: the path
  //    leads as close as possible), NotFound (a point is not near the mesh), InvalidInput (NaN).
  const nav::runtime::PathResponse path = nav::runtime::runPathRequest(query, request);
  std::printf("status %s, %zu points, %.2f m, %zu corridor polygons, %u A* nodes\n",
              nav::runtime::toString(path.status), path.points.size(), path.lengthM, path.corridor.size(),
              path.nodesTouched);
  for (const nav::Vec3& p : path.points) std::printf("  %.3f %.3f %.3f\n", p.x, p.y, p.z);

  // 6. In a game, hand path.points to the agent's steering. For many agents, submit requests to a
  //    nav::runtime::QueryService (query_service.h): a thread pool with futures or callbacks, where
  //    a new request for an agent cancels its old one. To drop goals no path can reach before
  //    asking for one, NavQuery::areConnected(a, b) answers from the mesh's islands in O(1).
  return nav::runtime::hasResult(path.status) ? 0 : 1;
}
