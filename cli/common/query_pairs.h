#pragma once
/// @file query_pairs.h
/// Reading a PAIRS file for `navinspect query` and `navbench query`: one query a line,
/// `sx sy sz ex ey ez` (metres, whitespace separated); empty lines and lines starting with '#'
/// are skipped.
///
/// Threading: pure functions.

#include <filesystem>
#include <string>
#include <vector>

#include "nav/format/geometry.h"
#include "nav/format/result.h"

namespace nav::cli {

/// A query's start and end point.
struct QueryPair {
  Vec3 start;  ///< sx sy sz, metres
  Vec3 end;    ///< ex ey ez, metres
};

/// Parses PAIRS text; `name` (the path) prefixes every error, with the line number.
Result<std::vector<QueryPair>> parseQueryPairs(const std::string& text, const std::string& name);
/// Reads and parses a PAIRS file; the error names the file (and the line).
Result<std::vector<QueryPair>> readQueryPairs(const std::filesystem::path& path);
/// Parses "X,Y,Z" (three finite numbers >= 0) as half extents; the error names `option`.
Result<Vec3> parseExtents(const std::string& text, const std::string& option);

}  // namespace nav::cli
