/// @file config_json.cpp
/// BakeConfig <-> JSON and BakeStats -> JSON, following the field table of
/// nav/format/config_fields.h (the one place that names each field's key, flag and help).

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
  for (const ConfigField& field : configFields()) {
    if (key == field.jsonKey) return &field;
  }
  return nullptr;
}

}  // namespace

json configToJson(const BakeConfig& config) {
  json out = json::object();
  for (const ConfigField& field : configFields()) {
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
  for (const ConfigField& field : configFields()) {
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
