/// @file nav_json.cpp
/// JSON spellings of the format's values; see nav_json.h.

#include "nav_json.h"

#include <charconv>
#include <cstdio>
#include <cstdlib>

namespace nav::cli {

double jsonFloat(float value) {
  char text[32] = {};
  std::to_chars_result r = std::to_chars(text, text + sizeof text - 1, value);
  *r.ptr = '\0';
  return std::strtod(text, nullptr);
}

nlohmann::json boundsToJson(const Aabb& box) {
  return {{"min", {jsonFloat(box.min.x), jsonFloat(box.min.y), jsonFloat(box.min.z)}},
          {"max", {jsonFloat(box.max.x), jsonFloat(box.max.y), jsonFloat(box.max.z)}}};
}

nlohmann::json configToJson(const BakeConfig& c) {
  nlohmann::json j;
  j["cell_size_m"] = jsonFloat(c.cellSizeM);
  j["cell_height_m"] = jsonFloat(c.cellHeightM);
  j["agent_height_m"] = jsonFloat(c.agentHeightM);
  j["agent_radius_m"] = jsonFloat(c.agentRadiusM);
  j["agent_climb_m"] = jsonFloat(c.agentClimbM);
  j["max_slope_deg"] = jsonFloat(c.maxSlopeDeg);
  j["max_edge_length_m"] = jsonFloat(c.maxEdgeLengthM);
  j["max_edge_error_cells"] = jsonFloat(c.maxEdgeErrorCells);
  j["region_min_size_cells"] = c.regionMinSizeCells;
  j["region_merge_size_cells"] = c.regionMergeSizeCells;
  j["max_verts_per_poly"] = c.maxVertsPerPoly;
  j["detail_sample_dist_cells"] = jsonFloat(c.detailSampleDistCells);
  j["detail_max_error_cell_heights"] = jsonFloat(c.detailMaxErrorCellHeights);
  j["tile_size_cells"] = c.tileSizeCells;
  j["filter_low_hanging_obstacles"] = c.filterLowHangingObstacles;
  j["filter_ledge_spans"] = c.filterLedgeSpans;
  j["filter_low_height_spans"] = c.filterLowHeightSpans;
  j["partition"] = "watershed";
  return j;
}

std::string hashHex(uint64_t hash) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

}  // namespace nav::cli
