/// @file config_json.cpp
/// BakeConfig <-> JSON and the presets by name, following the field table of
/// nav/format/config_fields.h (the one place that names each field's key, flag, unit and limits).

#include "config_json.h"

#include <array>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "nav/format/config_fields.h"
#include "nav_json.h"

namespace nav::cli {

namespace {

using nlohmann::json;

constexpr std::array<ConfigPreset, 2> kPresets = {{
    {"paper", "default", &paperPreset},
    {"recast-demo", nullptr, &recastDemoPreset},
}};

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
  if (!value.is_string() || value.get<std::string>() != kPartitionName)
    return keyError(sourceName, kPartitionKey,
                    std::string("must be \"") + kPartitionName + "\" (the only partition in this version)");
  config.partition = PartitionKind::Watershed;
  return {};
}

json jsonValue(float value) { return jsonFloat(value); }
json jsonValue(int32_t value) { return value; }
json jsonValue(bool value) { return value; }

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
    std::visit([&](auto member) { out[field.jsonKey] = jsonValue(config.*member); }, field.member);
  }
  out[kPartitionKey] = kPartitionName;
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
    Status s =
        std::visit([&](auto member) { return applyValue(value, member, config, sourceName, key); }, field->member);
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
  const ConfigField* field = firstInvalidField(config);
  if (field == nullptr) return status;
  return makeError(status.error().kind,
                   status.error().message + " (key " + field->jsonKey + ", flag " + field->flag + ")");
}

std::span<const ConfigPreset> configPresets() { return kPresets; }

std::vector<std::string> presetNames() {
  std::vector<std::string> names;
  for (const ConfigPreset& preset : kPresets) {
    names.push_back(preset.name);
    if (preset.synonym != nullptr) names.push_back(preset.synonym);
  }
  return names;
}

Result<BakeConfig> presetByName(const std::string& name) {
  for (const ConfigPreset& preset : kPresets) {
    if (name == preset.name || (preset.synonym != nullptr && name == preset.synonym)) return preset.make();
  }
  std::string known;
  for (const std::string& presetName : presetNames()) known += (known.empty() ? "" : ", ") + presetName;
  return makeError(ErrorKind::InvalidInput, "unknown preset \"" + name + "\" (known: " + known + ")");
}

}  // namespace nav::cli
