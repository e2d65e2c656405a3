/// @file status.cpp
/// Names of the query statuses.

#include "nav/runtime/status.h"

namespace nav::runtime {

const char* toString(QueryStatus status) noexcept {
  switch (status) {
    case QueryStatus::Ok: return "ok";
    case QueryStatus::Partial: return "partial";
    case QueryStatus::NoPath: return "no_path";
    case QueryStatus::InvalidInput: return "invalid_input";
    case QueryStatus::BufferTooSmall: return "buffer_too_small";
    case QueryStatus::StaleRef: return "stale_ref";
    case QueryStatus::NotFound: return "not_found";
    case QueryStatus::OutOfMemory: return "out_of_memory";
  }
  return "unknown";
}

}  // namespace nav::runtime
