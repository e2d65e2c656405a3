#pragma once
/// @file status.h
/// QueryStatus: what every runtime query returns. No exception crosses the runtime's public API;
/// a query reports failure (and partial success) through this enum instead. PartialReason says
/// why a path result is Partial.
///
/// Threading: plain values and pure functions, safe from any thread.

#include <cstdint>

namespace nav::runtime {

/// The outcome of a query. Ok and Partial carry a usable result; BufferTooSmall carries the
/// part of the result that fit; every other value means "no result".
enum class QueryStatus : uint8_t {
  Ok = 0,          ///< complete result
  Partial,         ///< usable but incomplete: the result's PartialReason says why
  NoPath,          ///< no result exists (e.g. start polygon excluded by the filter)
  InvalidInput,    ///< NaN/Inf coordinate, negative extents or radius, null ref, bad argument
  BufferTooSmall,  ///< the caller's output span was too small; it holds the part that fit
  StaleRef,        ///< a PolyRef names a tile that was replaced or removed since it was issued
  NotFound,        ///< nothing matched (no polygon within the search box, empty mesh)
  OutOfMemory,     ///< scratch memory could not grow (std::bad_alloc caught inside)
  Cancelled,       ///< the request was cancelled or superseded before it ran (QueryService)
};

/// Why a path stops short of its goal (what makes a path result Partial).
enum class PartialReason : uint8_t {
  None = 0,     ///< it does not: the path reaches the end polygon (or there is no path result)
  Unreachable,  ///< no path joins the end polygon: it lies on another island, or the filter cuts it off
  NodeBudget,   ///< the search stopped at its node budget before it reached the end polygon
};

/// A short lower-case name of `status` ("ok", "partial", "stale_ref", ...), for logs and JSON.
const char* toString(QueryStatus status) noexcept;
/// A short lower-case name of `reason` ("none", "unreachable", "node_budget"), for logs and JSON.
const char* toString(PartialReason reason) noexcept;

/// True when `status` carries a result the caller may use (Ok, Partial or BufferTooSmall).
constexpr bool hasResult(QueryStatus status) noexcept {
  return status == QueryStatus::Ok || status == QueryStatus::Partial ||
         status == QueryStatus::BufferTooSmall;
}

}  // namespace nav::runtime
