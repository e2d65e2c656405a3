#pragma once
/// @file config_table.h
/// docs/baking.md's parameter table, made from the field table (nav/format/config_fields.h) and
/// the presets (config_json.h): what `navbake --print-config-table` prints, and what a test
/// compares with the lines of docs/baking.md between the two marker comments below.
///
/// Threading: a pure function, safe from any thread.

#include <string>

namespace nav::cli {

/// The line before the table in docs/baking.md.
inline constexpr const char* kConfigTableBegin = "<!-- config-table:begin -->";
/// The line after the table in docs/baking.md.
inline constexpr const char* kConfigTableEnd = "<!-- config-table:end -->";

/// The Markdown table: a header, one row per field of configFields() and one for "partition",
/// every line ending in '\n'. Preset values are spelled as configToJson() spells them.
std::string configTableMarkdown();

}  // namespace nav::cli
