/// @file options.cpp
/// navbake's options and config resolution. The per-field flags come from the one field table in
/// nav/format/config_fields.h, so a new BakeConfig field gets its flag, its JSON key, its limits
/// and its help line in one place.

#include "options.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>
#include <limits>
#include <type_traits>

#include "config_json.h"
#include "config_table.h"
#include "nav/format/config_fields.h"

namespace nav::cli {

namespace {

/// A field's --help line: "XZ size of a voxel column (0.01 .. 10 m)"; "turn off: ..." for a switch.
std::string fieldHelp(const ConfigField& field) {
  if (isSwitch(field)) return std::string("turn off: ") + field.help;
  std::string limits = limitsText(field);
  if (field.zeroMeans != nullptr) limits += std::string("; 0 = ") + field.zeroMeans;
  return std::string(field.help) + " (" + limits + ")";
}

/// Adds the flag of one config field, storing into slot `index` of `options`.
CLI::Option* addFieldOption(CLI::App& app, NavbakeOptions& options, const ConfigField& field, size_t index) {
  return std::visit(
      [&](auto member) -> CLI::Option* {
        using Value = std::remove_reference_t<decltype(std::declval<BakeConfig&>().*member)>;
        if constexpr (std::is_same_v<Value, bool>) {
          return app.add_flag(field.flag, options.offFlags[index], fieldHelp(field))->group("Bake parameters");
        } else if constexpr (std::is_same_v<Value, float>) {
          return app.add_option(field.flag, options.floatValues[index], fieldHelp(field))->group("Bake parameters");
        } else {
          return app.add_option(field.flag, options.intValues[index], fieldHelp(field))->group("Bake parameters");
        }
      },
      field.member);
}

/// The flags that were given, as a JSON object keyed like a --config file.
nlohmann::json givenFlagsAsJson(const NavbakeOptions& options) {
  nlohmann::json given = nlohmann::json::object();
  const auto fields = configFields();
  for (size_t i = 0; i < fields.size(); ++i) {
    if (options.fieldOptions[i]->count() == 0) continue;
    std::visit(
        [&](auto member) {
          using Value = std::remove_reference_t<decltype(std::declval<BakeConfig&>().*member)>;
          if constexpr (std::is_same_v<Value, bool>) {
            given[fields[i].jsonKey] = !options.offFlags[i];
          } else if constexpr (std::is_same_v<Value, float>) {
            given[fields[i].jsonKey] = options.floatValues[i];
          } else {
            given[fields[i].jsonKey] = options.intValues[i];
          }
        },
        fields[i].member);
  }
  return given;
}

/// Rejects a float flag whose value does not fit a float (it would turn into inf silently).
Status checkFloatRange(const NavbakeOptions& options) {
  const auto fields = configFields();
  for (size_t i = 0; i < fields.size(); ++i) {
    if (options.fieldOptions[i]->count() == 0) continue;
    const double value = options.floatValues[i];
    if (std::holds_alternative<float BakeConfig::*>(fields[i].member) &&
        !(std::fabs(value) <= std::numeric_limits<float>::max()))
      return makeError(ErrorKind::InvalidInput, std::string(fields[i].flag) + ": value is not a finite number");
  }
  return {};
}

}  // namespace

void addNavbakeOptions(CLI::App& app, NavbakeOptions& options) {
  app.add_option("INPUT", options.inputPath, "level file: glTF/GLB, OBJ, FBX or any format assimp reads")
      ->required();
  app.add_option("-o,--output", options.outputPath, "the .nav file to write (replaced atomically)")->required();
  app.add_option("--preset", options.preset, "starting config: paper (the default, also called default) or recast-demo")
      ->check(CLI::IsMember(presetNames()));
  app.add_option("--config", options.configPath,
                 "JSON file of config keys (e.g. {\"cell_size_m\": 0.2}); applied over the preset");
  app.add_option("--threads", options.threads, "worker threads; 0 = every core (default)")
      ->check(CLI::Range(0, 1024));
  app.add_flag("--quiet,-q", options.quiet, "no progress bar, no summary line, no notes on stderr");
  app.add_option("--stats-json", options.statsJsonPath, "write bake statistics as JSON to this file");
  app.add_option("--graph-out", options.graphOutPath,
                 "also write the point graph of the level's waypoint nodes (edges where they see each other) "
                 "to this .json file (docs/point-graphs.md)");
  app.add_flag("--incremental", options.incremental,
               "reuse the tiles of the existing OUTPUT whose input is unchanged (same bytes as a full bake)");
  app.add_flag("--json", options.json, "print the statistics JSON on stdout instead of the summary line");
  app.add_flag_callback(
      "--print-config-table",
      [] {
        std::cout << configTableMarkdown();
        throw CLI::Success();
      },
      "print the parameter table of docs/baking.md (made from the config field table) and exit");

  const auto fields = configFields();
  options.floatValues.assign(fields.size(), 0.0);
  options.intValues.assign(fields.size(), 0);
  options.offFlags.assign(fields.size(), false);
  options.fieldOptions.clear();
  for (size_t i = 0; i < fields.size(); ++i) options.fieldOptions.push_back(addFieldOption(app, options, fields[i], i));
}

Result<BakeConfig> resolveConfig(const NavbakeOptions& options) {
  Result<BakeConfig> preset = presetByName(options.preset);
  if (!preset.ok()) return preset.error();
  BakeConfig config = preset.value();
  if (!options.configPath.empty()) {
    if (Status s = applyConfigFile(options.configPath, config); !s.ok()) return s.error();
  }
  if (Status s = checkFloatRange(options); !s.ok()) return s.error();
  if (Status s = applyConfigJson(givenFlagsAsJson(options), config, "command line"); !s.ok()) return s.error();
  if (Status s = validateConfig(config); !s.ok()) return s.error();
  return config;
}

}  // namespace nav::cli
