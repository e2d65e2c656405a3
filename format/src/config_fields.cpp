/// @file config_fields.cpp
/// What the BakeConfig field table says about a value: the field's value, its limits and their
/// spelling (see config_fields.h).

#include "nav/format/config_fields.h"

#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdlib>

namespace nav {

namespace {

/// A limit's shortest decimal spelling: 0.01 prints as "0.01", 10000 as "10000".
std::string limitText(double value) {
  std::array<char, 32> text{};
  const std::to_chars_result result = std::to_chars(text.data(), text.data() + text.size(), value);
  return std::string(text.data(), result.ptr);
}

/// True when 0 is valid although it lies below the field's minValue.
bool zeroBelowMin(const ConfigField& field) { return field.zeroMeans != nullptr && field.minValue > 0; }

}  // namespace

const ConfigField& configField(ConfigMember member) {
  for (const ConfigField& field : configFields()) {
    if (field.member == member) return field;
  }
  assert(false && "every numeric and boolean member of BakeConfig is in kConfigFields");
  std::abort();
}

double fieldValue(const BakeConfig& config, const ConfigField& field) {
  return std::visit([&config](auto member) { return static_cast<double>(config.*member); }, field.member);
}

bool withinLimits(const ConfigField& field, double value) {
  if (field.zeroMeans != nullptr && value == 0) return true;
  return std::isfinite(value) && value >= field.minValue && value <= field.maxValue;
}

std::string rangeText(const ConfigField& field) {
  const std::string range = limitText(field.minValue) + " .. " + limitText(field.maxValue);
  return zeroBelowMin(field) ? "0, or " + range : range;
}

std::string limitsText(const ConfigField& field) { return rangeText(field) + " " + field.unit; }

const ConfigField* firstInvalidField(const BakeConfig& config) {
  for (const ConfigField& field : configFields()) {
    if (!isSwitch(field) && !withinLimits(field, fieldValue(config, field))) return &field;
  }
  return nullptr;
}

}  // namespace nav
