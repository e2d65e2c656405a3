/// @file config_table.cpp
/// docs/baking.md's parameter table from the field table; see config_table.h.

#include "config_table.h"

#include <vector>

#include "config_json.h"
#include "nav/format/config_fields.h"

namespace nav::cli {

namespace {

/// `text` as Markdown code.
std::string code(const std::string& text) { return "`" + text + "`"; }

/// One table row from its cells.
std::string row(const std::vector<std::string>& cells) {
  std::string line = "|";
  for (const std::string& cell : cells) line += " " + cell + " |";
  return line + "\n";
}

/// The "limits" cell: "0.01 .. 10", "0 .. 10000 (0 = no limit)"; "-" for a switch.
std::string limitsCell(const ConfigField& field) {
  if (isSwitch(field)) return "-";
  const std::string range = rangeText(field);
  return field.zeroMeans == nullptr ? range : range + " (0 = " + field.zeroMeans + ")";
}

/// The "effect" cell: the help line, then the details.
std::string effectCell(const ConfigField& field) {
  std::string effect = isSwitch(field) ? std::string("when on, ") + field.help : std::string(field.help);
  effect += ".";
  if (*field.details != '\0') effect += std::string(" ") + field.details;
  return effect;
}

std::string headerRows() {
  std::vector<std::string> cells = {"flag", "JSON key", "unit"};
  for (const ConfigPreset& preset : configPresets()) {
    std::string name = code(preset.name);
    if (preset.synonym != nullptr) name += " = " + code(preset.synonym);
    cells.push_back(name);
  }
  for (const char* title : {"limits", "effect"}) cells.push_back(title);
  std::string separator = "|";
  for (size_t i = 0; i < cells.size(); ++i) separator += "---|";
  return row(cells) + separator + "\n";
}

/// One field's row; `presets` holds each preset's configToJson(), in configPresets() order.
std::string fieldRow(const ConfigField& field, const std::vector<nlohmann::json>& presets) {
  std::vector<std::string> cells = {code(field.flag), code(field.jsonKey), isSwitch(field) ? "bool" : field.unit};
  for (const nlohmann::json& preset : presets) cells.push_back(preset[field.jsonKey].dump());
  cells.push_back(limitsCell(field));
  cells.push_back(effectCell(field));
  return row(cells);
}

std::string partitionRow() {
  const std::string name = code(std::string("\"") + kPartitionName + "\"");
  std::vector<std::string> cells = {"-", code(kPartitionKey), "string"};
  for (size_t i = 0; i < configPresets().size(); ++i) cells.push_back(name);
  cells.push_back("only " + name);
  cells.push_back("region partition method (Recast's distance-field watershed).");
  return row(cells);
}

}  // namespace

std::string configTableMarkdown() {
  std::vector<nlohmann::json> presets;
  for (const ConfigPreset& preset : configPresets()) presets.push_back(configToJson(preset.make()));
  std::string table = headerRows();
  for (const ConfigField& field : configFields()) table += fieldRow(field, presets);
  return table + partitionRow();
}

}  // namespace nav::cli
