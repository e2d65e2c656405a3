#pragma once
/// @file config_fields.h
/// The table of BakeConfig's numeric and boolean fields: member, JSON key, command-line flag and
/// help. The one place that names them; navbake's flags, --config files and every JSON spelling
/// of a config (bake stats, navinspect) follow it. Dependency-free, so every tool can use it.

#include <span>
#include <variant>

#include "nav/format/bake_config.h"

namespace nav {

/// One numeric or boolean BakeConfig field: its JSON key, its command-line flag and its help.
struct ConfigField {
  const char* fieldName;  ///< the C++ member name validate() reports, e.g. "cellSizeM"
  const char* jsonKey;    ///< snake_case key with unit, e.g. "cell_size_m"
  const char* flag;       ///< long flag, e.g. "--cell-size"; a bool field's flag turns it off
  const char* help;       ///< one line: what it does, unit and limits
  /// The field it reads and writes.
  std::variant<float BakeConfig::*, int32_t BakeConfig::*, bool BakeConfig::*> member;
};

/// Every numeric and boolean field of BakeConfig, in declaration order ("partition" is the
/// only field not listed: a string key, always "watershed" in this version).
std::span<const ConfigField> configFields() noexcept;

}  // namespace nav
