#pragma once
/// @file obstacle_scenario.h
/// `navbench obstacles`' scenario, shared with the obstacle tests (tests/dynamic): boxes placed
/// deterministically on open walkable ground, each oscillating along x or z; the footprints
/// each published mesh version holds (FootprintHistory); a random path query checked against
/// the footprints of the snapshot it ran on.
///
/// Threading: placeObstacles and ObstacleSwing are pure apart from the caller's NavQuery;
/// FootprintHistory is thread-safe (one writer records, any thread reads); checkedRandomPath
/// uses the caller's NavQuery (one per thread).

#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "nav/dynamic/obstacle_shape.h"
#include "nav/format/geometry.h"
#include "nav/format/result.h"
#include "nav/runtime/nav_query.h"

namespace nav::cli {

/// One oscillating obstacle: its centre at rest, the axis it swings along, the swing.
struct ObstacleSwing {
  Vec3 restM;               ///< centre at rest (the box sits on the ground: y = ground + half height)
  bool alongX = true;       ///< swings along x (else along z)
  float amplitudeM = 2.0f;  ///< half the swing, metres
  float periodS = 2.0f;     ///< one full swing, seconds
  /// The centre at time `tS`: rest + amplitude * sin(2 pi t / period) along the axis.
  Vec3 centerAt(double tS) const;
};

/// What placeObstacles needs.
struct PlacementParams {
  int count = 8;                        ///< obstacles
  Vec3 halfExtentsM{0.5f, 0.5f, 0.5f};  ///< box half sizes (the paper's 1 m cubes)
  float agentRadiusM = 0.5f;            ///< footprints grow by this
  float amplitudeM = 2.0f;              ///< swing, see ObstacleSwing
  float periodS = 2.0f;                 ///< see ObstacleSwing
  float spacingM = 0;                   ///< candidate grid step; 0 = from the level's size
};

/// `params.count` swings on open ground: candidates on a grid over the mesh's tiles, kept when a
/// raycast from the centre runs free over the whole swing plus the grown half size (and across
/// it; where too few places are that open, as in the maze's 1 m corridors, along it only),
/// chosen farthest-first (deterministic) so they spread over the level; alternately along x
/// and z. InvalidInput when fewer than count places are open.
Result<std::vector<ObstacleSwing>> placeObstacles(const runtime::NavMesh& mesh, runtime::NavQuery& query,
                                                  const PlacementParams& params);

/// The footprints of every published mesh version (recorded by the thread driving the
/// obstacles right after each update; readers wait for the version they ran on).
class FootprintHistory {
 public:
  /// Records the footprints of `version` (and every later one up to the next record).
  void record(uint64_t version, std::vector<dynamic::Footprint> footprints);
  /// The footprints of `version`; waits until a record at or after it exists.
  std::shared_ptr<const std::vector<dynamic::Footprint>> at(uint64_t version) const;

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable recorded_;
  std::map<uint64_t, std::shared_ptr<const std::vector<dynamic::Footprint>>> byVersion_;
};

/// The outcome of one checked query.
struct CheckedPath {
  bool failed = false;   ///< no random point, or findPath / findStraightPath not Ok / Partial
  bool crosses = false;  ///< a straight-path segment crosses a footprint of its snapshot's version
  uint64_t version = 0;  ///< the snapshot version the query ran on
};

/// Reusable buffers of checkedRandomPath (one per thread).
struct PathScratch {
  std::vector<runtime::PolyRef> corridor;    ///< findPath's corridor
  std::vector<runtime::PathCorner> corners;  ///< findStraightPath's corners
};

/// Tolerance of the crossing test: a segment must enter a footprint shrunk by this (paths hug the
/// cut edges exactly).
inline constexpr float kCrossingToleranceM = 0.02f;

/// Two random points (rngState advances), findPath and findStraightPath between them on one
/// snapshot (a SnapshotHold), each segment tested against history.at(version).
CheckedPath checkedRandomPath(runtime::NavQuery& query, uint64_t& rngState, const FootprintHistory& history,
                              PathScratch& scratch);

/// True when some segment of `corners` crosses one of `footprints` (kCrossingToleranceM).
bool pathCrosses(std::span<const runtime::PathCorner> corners, const std::vector<dynamic::Footprint>& footprints);

}  // namespace nav::cli
