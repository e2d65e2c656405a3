#pragma once
/// @file config_json.h
/// BakeConfig <-> JSON (snake_case keys with units, e.g. "cell_size_m"), the table of config
/// fields that the command-line flags and docs/baking.md follow, and BakeStats as JSON.
/// These are the keys `navbake --config FILE.json` reads and `navinspect info` prints.
///
/// Threading: pure functions over plain data, safe from any thread.

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <variant>

#include "nav/bake/bake.h"
#include "nav/format/bake_config.h"
#include "nav/format/config_fields.h"
#include "nav/format/result.h"

namespace nav::bake {

/// The BakeConfig field table lives in nav::format (nav/format/config_fields.h); these names
/// keep it reachable as nav::bake::ConfigField / nav::bake::configFields().
using nav::ConfigField;
using nav::configFields;

/// The config as a JSON object with every key of configFields() plus "partition".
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

/// The preset called `name` ("paper" or "recast-demo"); an error lists the known names.
Result<BakeConfig> presetByName(const std::string& name);

/// BakeStats as the --stats-json object: tiles_total, tiles_baked, tiles_reused, threads,
/// polygons, walkable_area_m2, dropped_triangles, warnings and timings_ms (every key of
/// BakeStats::timingsMs). Callers add their own timings (import, write) to "timings_ms".
nlohmann::json statsToJson(const BakeStats& stats);

}  // namespace nav::bake
