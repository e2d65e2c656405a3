#pragma once
/// @file detour_crowd.h
/// `navbench crowd --engine detour`: the scenario's trips in DetourCrowd (Debian's
/// librecast-dev) on Recast's solo navmesh of the level's geometry baked with the .nav's config
/// (recast_solo.h), measured as the navbake engine is (crowd_report.h). Without Recast in the
/// build, detourCrowdAvailable() is false and runDetourCrowd() says what to install.
///
/// Threading: runDetourCrowd() runs on the calling thread (DetourCrowd is single-threaded) and
/// uses the caller's NavQuery.

#include <vector>

#include "crowd_report.h"
#include "crowd_scenarios.h"
#include "nav/format/bake_config.h"
#include "nav/format/result.h"
#include "nav/runtime/nav_query.h"

namespace nav::cli {

/// True when navbench was built with DetourCrowd (Debian's librecast-dev).
bool detourCrowdAvailable();

/// Bakes options.levelPath with Recast (config `navConfig`, the .nav's), puts the `trips` (points
/// on the .nav's mesh, `navQuery`) on Detour's mesh with findNearestPoly and runs them for
/// options.ticks ticks of dtCrowd::update, timing each update. A random scenario's agent gets a
/// new goal from `random` (a point on the .nav's mesh) when it arrives. The replay file is
/// opened once every agent is placed: an error before that writes nothing. Errors: an unreadable
/// level, a failed Recast bake, an agent or goal with no Detour polygon near it (InvalidInput),
/// a replay file that cannot be written (Io).
Result<CrowdRunResult> runDetourCrowd(const BenchCrowdOptions& options, const BakeConfig& navConfig,
                                      const std::vector<CrowdTrip>& trips, ScenarioRandom& random,
                                      runtime::NavQuery& navQuery);

}  // namespace nav::cli
