#pragma once
/// @file nav_json.h
/// JSON spellings of the format's values, shared by every tool that prints --json: floats as
/// their shortest decimal, boxes as {"min": [x,y,z], "max": [x,y,z]}, hashes as 16-digit
/// lower-case hex strings (BakeConfig: config_json.h). Pure functions, safe from any thread.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

#include "nav/format/geometry.h"

namespace nav::cli {

/// A float as the JSON number with its shortest decimal spelling (0.1f prints as 0.1).
double jsonFloat(float value);
/// {"min": [x, y, z], "max": [x, y, z]}, metres.
nlohmann::json boundsToJson(const Aabb& box);
/// A 64-bit hash as 16 lower-case hex digits.
std::string hashHex(uint64_t hash);

}  // namespace nav::cli
