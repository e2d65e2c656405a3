#pragma once
/// @file stats_json.h
/// BakeStats as JSON: the --stats-json object of navbake. Part of nav_cli_bake, the piece of
/// cli/common that links nav::bake (navinspect does not).
///
/// Threading: a pure function over plain data, safe from any thread.

#include <nlohmann/json.hpp>

#include "nav/bake/bake.h"

namespace nav::cli {

/// BakeStats as the --stats-json object: tiles_total, tiles_baked, tiles_reused, threads,
/// polygons, walkable_area_m2, dropped_triangles, warnings and timings_ms (every key of
/// BakeStats::timingsMs). Callers add their own timings (import, write) to "timings_ms".
nlohmann::json statsToJson(const bake::BakeStats& stats);

}  // namespace nav::cli
