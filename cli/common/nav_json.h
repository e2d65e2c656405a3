#pragma once
/// @file nav_json.h
/// JSON spellings of the format's values, shared by every tool that prints --json: BakeConfig
/// as snake_case keys with units ("cell_size_m"), boxes as {"min": [x,y,z], "max": [x,y,z]},
/// hashes as 16-digit lower-case hex strings. Pure functions, safe from any thread.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

#include "nav/format/bake_config.h"
#include "nav/format/geometry.h"

namespace nav::cli {

/// A float as the JSON number with its shortest decimal spelling (0.1f prints as 0.1).
double jsonFloat(float value);
/// {"min": [x, y, z], "max": [x, y, z]}, metres.
nlohmann::json boundsToJson(const Aabb& box);
/// Every BakeConfig field under its snake_case key with units, e.g. "cell_size_m", "max_slope_deg".
nlohmann::json configToJson(const BakeConfig& config);
/// A 64-bit hash as 16 lower-case hex digits.
std::string hashHex(uint64_t hash);

}  // namespace nav::cli
