/// @file config_json.cpp
/// BakeConfig <-> JSON and BakeStats -> JSON. The field table below is the one place that names
/// each config field's key, flag and help; navbake's flags and --config both follow it.

#include "nav/bake/config_json.h"

#include <nlohmann/json.hpp>

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace nav::bake {

namespace {

using nlohmann::json;

const std::array<ConfigField, 17> kConfigFields = {{
    {"cellSizeM", "cell_size_m", "--cell-size", "XZ size of a voxel column, metres (0.01 .. 10)", &BakeConfig::cellSizeM},
    {"cellHeightM", "cell_height_m", "--cell-height", "vertical voxel size, metres (0.01 .. 10)", &BakeConfig::cellHeightM},
    {"agentHeightM", "agent_height_m", "--agent-height", "clearance an agent needs above the floor, metres (0.01 .. 100)",
     &BakeConfig::agentHeightM},
    {"agentRadiusM", "agent_radius_m", "--agent-radius", "agent radius; walls are kept this far away, metres (0 .. 100)",
     &BakeConfig::agentRadiusM},
    {"agentClimbM", "agent_climb_m", "--agent-climb", "highest step an agent climbs, metres (0 .. 100)", &BakeConfig::agentClimbM},
    {"maxSlopeDeg", "max_slope_deg", "--max-slope", "steepest walkable floor, degrees (0 .. 89.9)", &BakeConfig::maxSlopeDeg},
    {"maxEdgeLengthM", "max_edge_length_m", "--max-edge-length", "longest contour edge before it is split, metres (0 = no limit .. 10000)",
     &BakeConfig::maxEdgeLengthM},
    {"maxEdgeErrorCells", "max_edge_error_cells", "--max-edge-error", "contour simplification tolerance, cells (0.1 .. 20)",
     &BakeConfig::maxEdgeErrorCells},
    {"regionMinSizeCells", "region_min_size_cells", "--region-min-size",
     "regions with fewer than this squared cells are removed, cells (0 .. 10000)", &BakeConfig::regionMinSizeCells},
    {"regionMergeSizeCells", "region_merge_size_cells", "--region-merge-size",
     "regions with fewer than this squared cells are merged into a neighbour, cells (0 .. 10000)",
     &BakeConfig::regionMergeSizeCells},
    {"maxVertsPerPoly", "max_verts_per_poly", "--verts-per-poly", "most vertices in one polygon (3 .. 8)", &BakeConfig::maxVertsPerPoly},
    {"detailSampleDistCells", "detail_sample_dist_cells", "--detail-sample-dist",
     "detail mesh sample spacing, cells (0 = no samples, else 0.9 .. 1000)", &BakeConfig::detailSampleDistCells},
    {"detailMaxErrorCellHeights", "detail_max_error_cell_heights", "--detail-max-error", "detail mesh height tolerance, cell heights (0 .. 1000)",
     &BakeConfig::detailMaxErrorCellHeights},
    {"tileSizeCells", "tile_size_cells", "--tile-size", "tile width and depth without border, cells (16 .. 4096)",
     &BakeConfig::tileSizeCells},
    {"filterLowHangingObstacles", "filter_low_hanging_obstacles", "--no-filter-low-hanging",
     "turn off: a non-walkable span within climb above a walkable one becomes walkable",
     &BakeConfig::filterLowHangingObstacles},
    {"filterLedgeSpans", "filter_ledge_spans", "--no-filter-ledge-spans",
     "turn off: spans next to a drop deeper than the agent climb are not walkable", &BakeConfig::filterLedgeSpans},
    {"filterLowHeightSpans", "filter_low_height_spans", "--no-filter-low-height",
     "turn off: spans with less clearance than the agent height are not walkable",
     &BakeConfig::filterLowHeightSpans},
}};

constexpr const char* kPartitionKey = "partition";

Error keyError(const std::string& sourceName, const std::string& key, const std::string& problem) {
  return makeError(ErrorKind::InvalidInput, sourceName + ": config key \"" + key + "\" " + problem);
}

Status applyValue(const json& value, float BakeConfig::*member, BakeConfig& config, const std::string& sourceName,
                  const std::string& key) {
  if (!value.is_number()) return keyError(sourceName, key, "must be a number");
  config.*member = value.get<float>();
  return {};
}

Status applyValue(const json& value, int32_t BakeConfig::*member, BakeConfig& config, const std::string& sourceName,
                  const std::string& key) {
  if (!value.is_number_integer()) return keyError(sourceName, key, "must be an integer");
  if (value.is_number_unsigned() ? value.get<uint64_t>() > uint64_t(std::numeric_limits<int32_t>::max())
                                 : std::llabs(value.get<int64_t>()) > std::numeric_limits<int32_t>::max())
    return keyError(sourceName, key, "is out of the 32-bit integer range");
  config.*member = value.get<int32_t>();
  return {};
}

Status applyValue(const json& value, bool BakeConfig::*member, BakeConfig& config, const std::string& sourceName,
                  const std::string& key) {
  if (!value.is_boolean()) return keyError(sourceName, key, "must be true or false");
  config.*member = value.get<bool>();
  return {};
}

Status applyPartition(const json& value, BakeConfig& config, const std::string& sourceName) {
  if (!value.is_string() || value.get<std::string>() != "watershed")
    return keyError(sourceName, kPartitionKey, "must be \"watershed\" (the only partition in this version)");
  config.partition = PartitionKind::Watershed;
  return {};
}

/// A float as the shortest decimal that reads back to the same float (0.1f prints as 0.1).
double shortestDecimal(float value) {
  std::array<char, 32> text{};
  auto [end, ec] = std::to_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc()) return value;
  double out = value;
  std::from_chars(text.data(), end, out);
  return out;
}

json fieldValue(float value) { return shortestDecimal(value); }
json fieldValue(int32_t value) { return value; }
json fieldValue(bool value) { return value; }

const ConfigField* findField(const std::string& key) {
  for (const ConfigField& field : kConfigFields) {
    if (key == field.jsonKey) return &field;
  }
  return nullptr;
}

}  // namespace

std::span<const ConfigField> configFields() { return kConfigFields; }

json configToJson(const BakeConfig& config) {
  json out = json::object();
  for (const ConfigField& field : kConfigFields) {
    std::visit([&](auto member) { out[field.jsonKey] = fieldValue(config.*member); }, field.member);
  }
  out[kPartitionKey] = "watershed";
  return out;
}

Status applyConfigJson(const json& input, BakeConfig& config, const std::string& sourceName) {
  if (!input.is_object()) return makeError(ErrorKind::InvalidInput, sourceName + ": a config must be a JSON object");
  for (const auto& [key, value] : input.items()) {
    if (key == kPartitionKey) {
      if (Status s = applyPartition(value, config, sourceName); !s.ok()) return s;
      continue;
    }
    const ConfigField* field = findField(key);
    if (field == nullptr) return keyError(sourceName, key, "is unknown (see docs/baking.md for the keys)");
    Status s = std::visit([&](auto member) { return applyValue(value, member, config, sourceName, key); }, field->member);
    if (!s.ok()) return s;
  }
  return {};
}

Status applyConfigFile(const std::filesystem::path& path, BakeConfig& config) {
  const std::string name = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    return makeError(ErrorKind::InvalidInput, name + ": is a directory, not a JSON config file");
  std::ifstream in(path, std::ios::binary);
  if (!in) return makeError(ErrorKind::InvalidInput, name + ": cannot open the config file");
  std::stringstream text;
  text << in.rdbuf();
  json parsed = json::parse(text.str(), nullptr, /*allow_exceptions=*/false);
  if (parsed.is_discarded()) return makeError(ErrorKind::InvalidInput, name + ": not valid JSON");
  return applyConfigJson(parsed, config, name);
}

Status validateConfig(const BakeConfig& config) {
  Status status = validate(config);
  if (status.ok()) return status;
  const std::string& message = status.error().message;
  for (const ConfigField& field : kConfigFields) {
    if (message.find(std::string(field.fieldName) + " ") != std::string::npos)
      return makeError(status.error().kind,
                       message + " (key " + field.jsonKey + ", flag " + field.flag + ")");
  }
  return status;
}

Result<BakeConfig> presetByName(const std::string& name) {
  if (name == "paper") return paperPreset();
  if (name == "recast-demo") return recastDemoPreset();
  return makeError(ErrorKind::InvalidInput, "unknown preset \"" + name + "\" (known: paper, recast-demo)");
}

json statsToJson(const BakeStats& stats) {
  json timings = json::object();
  for (const auto& [stage, ms] : stats.timingsMs) timings[stage] = ms;
  return json{{"tiles_total", stats.tilesTotal},
              {"tiles_baked", stats.tilesBaked},
              {"tiles_reused", stats.tilesReused},
              {"threads", stats.threads},
              {"polygons", stats.polygons},
              {"walkable_area_m2", stats.walkableAreaM2},
              {"dropped_triangles", stats.droppedTriangles},
              {"warnings", stats.warnings},
              {"timings_ms", timings}};
}

}  // namespace nav::bake
