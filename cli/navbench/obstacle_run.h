#pragma once
/// @file obstacle_run.h
/// `navbench obstacles`' run, shared with the obstacle tests (tests/dynamic): the swinging boxes
/// of obstacle_scenario.h moved every frame of simulated time and applied with
/// ObstacleWorld::update (each update timed), while K threads run checked random path queries.
///
/// Threading: runObstacles drives the world from the calling thread and starts and joins its own
/// query threads; the mesh must not be changed by anyone else meanwhile.

#include <cstdint>
#include <vector>

#include "nav/dynamic/obstacle_world.h"
#include "obstacle_scenario.h"

namespace nav::cli {

/// How the run goes.
struct ObstacleRunParams {
  double hz = 60;                       ///< frames per simulated second (each moves every obstacle, then updates)
  double seconds = 10;                  ///< simulated time
  int threads = 1;                      ///< query threads
  uint64_t seed = 1;                    ///< the query threads' random points (thread i: seed + i)
  Vec3 halfExtentsM{0.5f, 0.5f, 0.5f};  ///< box half sizes
  /// Before the first frame every query thread has run one query, and after the last it runs
  /// until it has run this many (0: no waiting): tests use it so queries overlap the updates.
  uint64_t minQueriesPerThread = 0;
  /// Frames start on the wall clock's frame boundaries (frame f at f / hz s after the first),
  /// as in a game; false: one after another, as fast as they go.
  bool realtime = false;
};

/// What the run measured.
struct ObstacleRunResult {
  Status status;                       ///< the first failing add or update (the run stops there)
  int obstacles = 0;                   ///< boxes
  int updates = 0;                     ///< frames (one update call each)
  int publishes = 0;                   ///< updates that published a snapshot
  std::vector<double> updateMs;        ///< each update's wall time, milliseconds
  std::vector<double> updateCpuMs;     ///< each update's CPU time on the driving thread, milliseconds
  uint64_t tilesRebuilt = 0;           ///< over every update
  uint64_t queries = 0;                ///< checked path queries over every thread
  uint64_t failedQueries = 0;          ///< queries with no usable result
  uint64_t pathsThroughObstacles = 0;  ///< paths crossing a footprint of their snapshot's version
  dynamic::ObstacleMemory memory;      ///< after the last update
};

/// Adds one box a swing (at its rest pose, applied at once), runs the frames, and leaves the
/// obstacles in the world (the caller removes them).
ObstacleRunResult runObstacles(runtime::NavMesh& mesh, dynamic::ObstacleWorld& world,
                               const std::vector<ObstacleSwing>& swings, const ObstacleRunParams& params,
                               std::vector<dynamic::ObstacleId>& ids);

}  // namespace nav::cli
