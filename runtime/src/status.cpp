/// @file status.cpp
/// Names of the query statuses and partial reasons.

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
    case QueryStatus::Cancelled:
      return "cancelled";
  }
  return "unknown";
}

const char* toString(PartialReason reason) noexcept {
  switch (reason) {
    case PartialReason::None:
      return "none";
    case PartialReason::Unreachable:
      return "unreachable";
    case PartialReason::NodeBudget:
      return "node_budget";
  }
  return "unknown";
}

}  // namespace nav::runtime
