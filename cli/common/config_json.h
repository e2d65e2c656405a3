#pragma once
/// @file config_json.h
/// BakeConfig <-> JSON, following the field table of nav/format/config_fields.h (snake_case keys
/// with units, e.g. "cell_size_m"), the presets by name, and validation whose message names the
/// key and the flag. These are the keys `navbake --config FILE.json` reads and
/// `navinspect info` prints.
///
/// Threading: pure functions over plain data, safe from any thread.

#include <nlohmann/json.hpp>

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "nav/format/bake_config.h"
#include "nav/format/result.h"

namespace nav::cli {

/// The config as a JSON object with every key of configFields() plus "partition"; floats as
/// their shortest decimal (jsonFloat).
nlohmann::json configToJson(const BakeConfig& config);

/// Overwrites the fields of `config` named in the JSON object `json`. An unknown key, a value of
/// the wrong type or a non-object is an error naming `sourceName` and the key. Does not validate.
Status applyConfigJson(const nlohmann::json& json, BakeConfig& config, const std::string& sourceName);

/// Reads a JSON config file and applies it over `config` (see applyConfigJson); the error names
/// the file (unreadable, not JSON, unknown key, wrong type).
Status applyConfigFile(const std::filesystem::path& path, BakeConfig& config);

/// nav::validate(), with the offending field's JSON key and flag added to the message
/// ("... (key cell_size_m, flag --cell-size)").
Status validateConfig(const BakeConfig& config);

/// A named starting config for `--preset`.
struct ConfigPreset {
  const char* name;      ///< e.g. "paper"
  const char* synonym;   ///< another name for the same preset (e.g. "default"), or nullptr
  BakeConfig (*make)();  ///< makes the config
};

/// Every preset: paper (also called default), recast-demo.
std::span<const ConfigPreset> configPresets();

/// Every name --preset takes, synonyms included: paper, default, recast-demo.
std::vector<std::string> presetNames();

/// The preset called `name` (a name or a synonym); an error lists the known names.
Result<BakeConfig> presetByName(const std::string& name);

}  // namespace nav::cli
