#pragma once
/// @file status.h
/// QueryStatus: what every runtime query returns. No exception crosses the runtime's public API;
/// a query reports failure (and partial success) through this enum instead.
///
/// Threading: plain values and pure functions, safe from any thread.

#include <cstdint>

namespace nav::runtime {

/// The outcome of a query. Ok and Partial carry a usable result; BufferTooSmall carries the
/// part of the result that fit; every other value means "no result".
enum class QueryStatus : uint8_t {
  Ok = 0,          ///< complete result
  Partial,         ///< usable but incomplete: goal unreachable or node budget hit; see the result
  NoPath,          ///< no result exists (e.g. start polygon excluded by the filter)
  InvalidInput,    ///< NaN/Inf coordinate, negative extents or radius, null ref, bad argument
  BufferTooSmall,  ///< the caller's output span was too small; it holds the part that fit
  StaleRef,        ///< a PolyRef names a tile that was replaced or removed since it was issued
  NotFound,        ///< nothing matched (no polygon within the search box, empty mesh)
  OutOfMemory,     ///< scratch memory could not grow (std::bad_alloc caught inside)
};

/// A short lower-case name of `status` ("ok", "partial", "stale_ref", ...), for logs and JSON.
const char* toString(QueryStatus status) noexcept;

/// True when `status` carries a result the caller may use (Ok, Partial or BufferTooSmall).
constexpr bool hasResult(QueryStatus status) noexcept {
  return status == QueryStatus::Ok || status == QueryStatus::Partial ||
         status == QueryStatus::BufferTooSmall;
}

}  // namespace nav::runtime
