/// @file c_api_support.cpp
/// The C API's message buffer and status mapping (c_api_support.h).

#include "c_api_support.h"

#include <cmath>
#include <cstdio>
#include <string_view>

namespace nav::capi {
namespace {

// This thread's message: a fixed buffer, so that reporting a failure never allocates.
thread_local char tMessage[512] = "";

}  // namespace

void note(const char* message) noexcept { std::snprintf(tMessage, sizeof tMessage, "%s", message); }

nav_status fail(nav_status status, const char* message) noexcept {
  note(message);
  return status;
}

nav_status fail(nav_status status, const char* prefix, const char* detail) noexcept {
  std::snprintf(tMessage, sizeof tMessage, "%s: %s", prefix, detail);
  return status;
}

nav_status succeed() noexcept {
  tMessage[0] = '\0';
  return NAV_OK;
}

const char* lastMessage() noexcept { return tMessage; }

nav_status statusOf(runtime::QueryStatus status) noexcept {
  switch (status) {
    case runtime::QueryStatus::Ok:
      return NAV_OK;
    case runtime::QueryStatus::Partial:
      return NAV_PARTIAL;
    case runtime::QueryStatus::NoPath:
    case runtime::QueryStatus::NotFound:
    case runtime::QueryStatus::Cancelled:
      return NAV_NOT_FOUND;
    case runtime::QueryStatus::BufferTooSmall:
      return NAV_BUFFER_TOO_SMALL;
    case runtime::QueryStatus::StaleRef:
      return NAV_STALE;
    case runtime::QueryStatus::OutOfMemory:
      return NAV_OUT_OF_MEMORY;
    case runtime::QueryStatus::InvalidInput:
      break;
  }
  return NAV_INVALID_INPUT;
}

nav_status failWith(const Error& error, nav_status decodeStatus) noexcept {
  nav_status status = decodeStatus;
  if (error.kind == ErrorKind::Io) {
    status = NAV_IO_ERROR;
  } else if (error.kind == ErrorKind::Limit &&
             std::string_view(error.message).find("out of memory") != std::string_view::npos) {
    status = NAV_OUT_OF_MEMORY;
  }
  return fail(status, error.message.c_str());
}

nav_status nullArgument(const char* function, const char* argument) noexcept {
  std::snprintf(tMessage, sizeof tMessage, "%s: %s is NULL", function, argument);
  return NAV_INVALID_INPUT;
}

bool allFinite(const float* values, size_t count) noexcept {
  for (size_t i = 0; i < count; ++i) {
    if (!std::isfinite(values[i])) return false;
  }
  return true;
}

}  // namespace nav::capi

extern "C" {

uint32_t nav_abi_version(void) { return NAV_ABI_VERSION; }

const char* nav_last_error(void) { return nav::capi::lastMessage(); }

const char* nav_status_name(nav_status status) {
  switch (status) {
    case NAV_OK:
      return "ok";
    case NAV_PARTIAL:
      return "partial";
    case NAV_NOT_FOUND:
      return "not_found";
    case NAV_INVALID_INPUT:
      return "invalid_input";
    case NAV_BUFFER_TOO_SMALL:
      return "buffer_too_small";
    case NAV_IO_ERROR:
      return "io_error";
    case NAV_CORRUPT:
      return "corrupt";
    case NAV_STALE:
      return "stale";
    case NAV_OUT_OF_MEMORY:
      return "out_of_memory";
  }
  return "unknown";
}

}  // extern "C"
