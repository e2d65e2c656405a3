#pragma once
/// @file crowd_scenarios.h
/// The start and goal points of `navbench crowd`'s scenarios on a level centred on the origin
/// (the plaza, docs/samples.md). Threading: pure functions apart from the caller's NavQuery.

#include <cstdint>
#include <string>
#include <vector>

#include "nav/format/geometry.h"
#include "nav/format/result.h"
#include "nav/runtime/nav_query.h"

namespace nav::cli {

/// The scenario names, in the order the docs list them.
inline const std::vector<std::string> kCrowdScenarios = {"convergence", "opposing", "crossing", "random"};

/// One agent's start and first goal, metres.
struct CrowdTrip {
  Vec3 startM;  ///< feet point
  Vec3 goalM;   ///< target
};

/// A small seeded generator (a 64-bit LCG): the same seed gives the same points on every platform.
class ScenarioRandom {
 public:
  /// A generator seeded with `seed`.
  explicit ScenarioRandom(uint64_t seed) : state_(seed * 6364136223846793005ull + 1442695040888963407ull) {}
  /// A uniform float in [0, 1).
  float unit();

 private:
  uint64_t state_;
};

/// The scenario's `agents` trips (agents of radius `radiusM`), each start on the mesh: grids and
/// rings 2 radii + 0.9 m apart, random starts at least 2 radii + 0.1 m apart; an InvalidInput
/// error when they cannot all be placed.
Result<std::vector<CrowdTrip>> scenarioTrips(const std::string& scenario, int agents, float radiusM,
                                             ScenarioRandom& random, runtime::NavQuery& query);

/// A random point on the mesh within the level (|x|, |z| <= 45 m), or a failed status after many tries.
Result<Vec3> randomPointOnMesh(ScenarioRandom& random, runtime::NavQuery& query);

}  // namespace nav::cli
