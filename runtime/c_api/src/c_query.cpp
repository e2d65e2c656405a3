/// @file c_query.cpp
/// The C API's queries: nav_query handles, path options, nav_find_path over runPathRequest.

#include <new>

#include "c_api_support.h"
#include "nav/runtime/path_request.h"

using nav::capi::allFinite;
using nav::capi::fail;
using nav::capi::guarded;
using nav::capi::nullArgument;
using nav::capi::succeed;

namespace {

constexpr const char* kFindPath = "nav_find_path";

// The defaults of nav_path_options (those of PathRequest).
nav_path_options defaultPathOptions() noexcept {
  nav_path_options options{};
  options.size = sizeof(nav_path_options);
  options.half_extents[0] = nav::runtime::kDefaultHalfExtents.x;
  options.half_extents[1] = nav::runtime::kDefaultHalfExtents.y;
  options.half_extents[2] = nav::runtime::kDefaultHalfExtents.z;
  options.funnel = 1;
  options.simplify = 0;
  options.smooth = NAV_SMOOTH_NONE;
  options.optimal = 0;
  options.include_area_mask = ~0ull;
  options.exclude_area_mask = 0;
  options.max_nodes = 0;
  return options;
}

// Checks `options` and fills `request`'s search box, filter and modifiers from it.
nav_status applyOptions(const nav_path_options& options, nav::runtime::PathRequest& request) noexcept {
  if (!allFinite(options.half_extents, 3) || options.half_extents[0] < 0 || options.half_extents[1] < 0 ||
      options.half_extents[2] < 0) {
    return fail(NAV_INVALID_INPUT, kFindPath, "half_extents must be finite and >= 0");
  }
  if (options.smooth < NAV_SMOOTH_NONE || options.smooth > NAV_SMOOTH_HIGH) {
    return fail(NAV_INVALID_INPUT, kFindPath, "smooth must be a nav_smooth_quality (0 .. 3)");
  }
  request.halfExtents = {options.half_extents[0], options.half_extents[1], options.half_extents[2]};
  request.modifiers.funnel = options.funnel != 0;
  request.modifiers.simplify = options.simplify != 0;
  request.modifiers.smooth = static_cast<nav::runtime::SmoothQuality>(options.smooth);
  request.optimal = options.optimal != 0;
  request.filter.includeAreaMask = options.include_area_mask;
  request.filter.excludeAreaMask = options.exclude_area_mask;
  request.maxNodes = options.max_nodes;
  return NAV_OK;
}

// The message of a path result that is not NAV_OK.
const char* pathMessage(const nav::runtime::PathResponse& path) noexcept {
  switch (path.status) {
    case nav::runtime::QueryStatus::Partial:
      return path.partialReason == nav::runtime::PartialReason::NodeBudget
                 ? "nav_find_path: partial path: the node budget (max_nodes) ran out"
                 : "nav_find_path: partial path: the end is not reachable from the start";
    case nav::runtime::QueryStatus::NotFound:
      return "nav_find_path: no polygon within half_extents of the start or the end";
    case nav::runtime::QueryStatus::NoPath:
      return "nav_find_path: no path (the start polygon is excluded)";
    case nav::runtime::QueryStatus::StaleRef:
      return "nav_find_path: the mesh changed during the query";
    case nav::runtime::QueryStatus::OutOfMemory:
      return "nav_find_path: out of memory";
    default:
      return "nav_find_path: the query rejected its input";
  }
}

// Copies `path`'s points into the caller's array and sets its outputs and status.
nav_status writePath(const nav::runtime::PathResponse& path, float* points_xyz, size_t max_points, size_t* point_count,
                     float* length_m) noexcept {
  *point_count = path.points.size();
  *length_m = static_cast<float>(path.lengthM);
  const size_t written = path.points.size() < max_points ? path.points.size() : max_points;
  for (size_t i = 0; i < written; ++i) {
    points_xyz[3 * i + 0] = path.points[i].x;
    points_xyz[3 * i + 1] = path.points[i].y;
    points_xyz[3 * i + 2] = path.points[i].z;
  }
  if (path.points.size() > max_points) {
    return fail(NAV_BUFFER_TOO_SMALL, kFindPath, "points_xyz is too small: *point_count points are needed");
  }
  const nav_status status = nav::capi::statusOf(path.status);
  if (status == NAV_OK) return succeed();
  return fail(status, pathMessage(path));
}

}  // namespace

extern "C" {

nav_status nav_query_create(const nav_mesh* mesh, nav_query** out) {
  if (out == nullptr) return nullArgument("nav_query_create", "out");
  *out = nullptr;
  if (mesh == nullptr) return nullArgument("nav_query_create", "mesh");
  return guarded("nav_query_create", [&] {
    *out = new nav_query(mesh->mesh);
    return succeed();
  });
}

void nav_query_free(nav_query* query) { delete query; }

nav_status nav_path_options_defaults(nav_path_options* options) {
  if (options == nullptr) return nullArgument("nav_path_options_defaults", "options");
  *options = defaultPathOptions();
  return succeed();
}

nav_status nav_find_path(nav_query* query, const float start[3], const float end[3], const nav_path_options* options,
                         float* points_xyz, size_t max_points, size_t* point_count, float* length_m) {
  if (query == nullptr) return nullArgument(kFindPath, "query");
  if (start == nullptr) return nullArgument(kFindPath, "start");
  if (end == nullptr) return nullArgument(kFindPath, "end");
  if (point_count == nullptr) return nullArgument(kFindPath, "point_count");
  if (length_m == nullptr) return nullArgument(kFindPath, "length_m");
  *point_count = 0;
  *length_m = 0;
  if (points_xyz == nullptr && max_points > 0) return nullArgument(kFindPath, "points_xyz (with max_points > 0)");
  if (!allFinite(start, 3) || !allFinite(end, 3))
    return fail(NAV_INVALID_INPUT, kFindPath, "start and end must be finite");
  nav_path_options resolved = defaultPathOptions();
  if (options != nullptr) {
    if (const nav_status status = nav::capi::readSized(kFindPath, *options, resolved); status != NAV_OK) return status;
  }
  return guarded(kFindPath, [&] {
    nav::runtime::PathRequest request;
    request.start = {start[0], start[1], start[2]};
    request.end = {end[0], end[1], end[2]};
    if (const nav_status status = applyOptions(resolved, request); status != NAV_OK) return status;
    const nav::runtime::PathResponse path = nav::runtime::runPathRequest(query->query, request);
    return writePath(path, points_xyz, max_points, point_count, length_m);
  });
}

}  // extern "C"
