/// @file bake_config.cpp
/// BakeConfig presets, and validation against the limits of the field table (config_fields.h).

#include "nav/format/bake_config.h"
#include "nav/format/config_fields.h"

namespace nav {

BakeConfig paperPreset() { return BakeConfig{}; }

BakeConfig recastDemoPreset() {
  BakeConfig c;
  c.cellSizeM = 0.3f;
  c.cellHeightM = 0.2f;
  c.agentHeightM = 2.0f;
  c.agentRadiusM = 0.6f;
  c.agentClimbM = 0.9f;
  c.maxSlopeDeg = 45.0f;
  c.maxEdgeLengthM = 12.0f;
  return c;
}

namespace {

/// "config field cellSizeM = -1.000000 is out of range (0.01 .. 10 m)".
Error rangeError(const ConfigField& field, double value) {
  return makeError(ErrorKind::InvalidInput, std::string("config field ") + field.fieldName + " = " +
                                                std::to_string(value) + " is out of range (" + limitsText(field) + ")");
}

}  // namespace

Status validate(const BakeConfig& c) {
  if (const ConfigField* field = firstInvalidField(c)) return rangeError(*field, fieldValue(c, *field));
  if (c.partition != PartitionKind::Watershed)
    return makeError(ErrorKind::InvalidInput,
                     std::string("config field ") + kPartitionKey + ": only " + kPartitionName + " is supported");
  return {};
}

}  // namespace nav
