/// @file stats_json.cpp
/// BakeStats as JSON; see stats_json.h.

#include "stats_json.h"

namespace nav::cli {

nlohmann::json statsToJson(const bake::BakeStats& stats) {
  nlohmann::json timings = nlohmann::json::object();
  for (const auto& [stage, ms] : stats.timingsMs) timings[stage] = ms;
  return nlohmann::json{{"tiles_total", stats.tilesTotal},
                        {"tiles_baked", stats.tilesBaked},
                        {"tiles_reused", stats.tilesReused},
                        {"threads", stats.threads},
                        {"polygons", stats.polygons},
                        {"walkable_area_m2", stats.walkableAreaM2},
                        {"dropped_triangles", stats.droppedTriangles},
                        {"warnings", stats.warnings},
                        {"timings_ms", timings}};
}

}  // namespace nav::cli
