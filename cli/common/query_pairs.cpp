/// @file query_pairs.cpp
/// PAIRS files and --extents values (see query_pairs.h).

#include "query_pairs.h"

#include "nav/format/container.h"

#include <charconv>
#include <cmath>
#include <sstream>
#include <string_view>

namespace nav::cli {
namespace {

/// Splits `line` at spaces, tabs and (when `commas`) commas, and parses each piece as a float.
bool parseFloats(std::string_view line, bool commas, std::vector<float>& out) {
  out.clear();
  size_t i = 0;
  auto separator = [commas](char c) { return c == ' ' || c == '\t' || c == '\r' || (commas && c == ','); };
  while (i < line.size()) {
    while (i < line.size() && separator(line[i])) ++i;
    if (i == line.size()) break;
    size_t end = i;
    while (end < line.size() && !separator(line[end])) ++end;
    float value = 0;
    const auto [ptr, ec] = std::from_chars(line.data() + i, line.data() + end, value);
    if (ec != std::errc() || ptr != line.data() + end || !std::isfinite(value)) return false;
    out.push_back(value);
    i = end;
  }
  return true;
}

}  // namespace

Result<std::vector<QueryPair>> parseQueryPairs(const std::string& text, const std::string& name) {
  std::vector<QueryPair> pairs;
  std::istringstream lines(text);
  std::string line;
  std::vector<float> values;
  for (size_t lineNumber = 1; std::getline(lines, line); ++lineNumber) {
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    if (!parseFloats(line, false, values) || values.size() != 6) {
      return makeError(ErrorKind::InvalidInput, name + ":" + std::to_string(lineNumber) +
                                                    ": expected six numbers 'sx sy sz ex ey ez'");
    }
    pairs.push_back({{values[0], values[1], values[2]}, {values[3], values[4], values[5]}});
  }
  if (pairs.empty()) return makeError(ErrorKind::InvalidInput, name + ": no query pairs in the file");
  return pairs;
}

Result<std::vector<QueryPair>> readQueryPairs(const std::filesystem::path& path) {
  Result<std::vector<uint8_t>> bytes = readFileBytes(path);
  if (!bytes.ok()) return bytes.error();
  const std::vector<uint8_t>& raw = bytes.value();
  return parseQueryPairs(std::string(raw.begin(), raw.end()), path.string());
}

Result<Vec3> parseExtents(const std::string& text, const std::string& option) {
  std::vector<float> values;
  if (!parseFloats(text, true, values) || values.size() != 3 || values[0] < 0 || values[1] < 0 || values[2] < 0) {
    return makeError(ErrorKind::InvalidInput, option + " '" + text + "': expected three numbers >= 0 'X,Y,Z'");
  }
  return Vec3{values[0], values[1], values[2]};
}

}  // namespace nav::cli
