/// @file nav_json.cpp
/// JSON spellings of the format's values; see nav_json.h.

#include "nav_json.h"

#include <charconv>
#include <cstdio>
#include <cstdlib>

namespace nav::cli {

double jsonFloat(float value) {
  char text[32] = {};
  std::to_chars_result r = std::to_chars(text, text + sizeof text - 1, value);
  *r.ptr = '\0';
  return std::strtod(text, nullptr);
}

nlohmann::json boundsToJson(const Aabb& box) {
  return {{"min", {jsonFloat(box.min.x), jsonFloat(box.min.y), jsonFloat(box.min.z)}},
          {"max", {jsonFloat(box.max.x), jsonFloat(box.max.y), jsonFloat(box.max.z)}}};
}

std::string hashHex(uint64_t hash) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

}  // namespace nav::cli
