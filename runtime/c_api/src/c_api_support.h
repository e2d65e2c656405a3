#pragma once
/// @file c_api_support.h
/// What every C API function shares: the handle structs behind the opaque types, this thread's
/// message (nav_last_error), the mapping of runtime statuses and errors onto nav_status, and the
/// guard that keeps exceptions from crossing the C boundary.
///
/// Threading: the message is thread-local; the handles follow navbake.h's rules (a nav_mesh is
/// shared, a nav_query and a nav_crowd belong to one thread at a time).

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <new>

#include "nav/c/navbake.h"
#include "nav/crowd/crowd.h"
#include "nav/dynamic/obstacle_world.h"
#include "nav/format/result.h"
#include "nav/runtime/nav_mesh.h"
#include "nav/runtime/nav_query.h"
#include "nav/runtime/status.h"

/// The C handle of a mesh: shared ownership, so that queries and crowds made from it keep it alive.
struct nav_mesh {
  std::shared_ptr<nav::runtime::NavMesh> mesh;  ///< never null
  nav::NavHeader header;                        ///< the .nav's header (bake config: agent size for obstacles)
};

/// The C handle of a query: the mesh it reads (kept alive) and the runtime query over it.
struct nav_query {
  std::shared_ptr<nav::runtime::NavMesh> mesh;  ///< declared first: outlives `query`
  nav::runtime::NavQuery query;                 ///< reads *mesh
  /// A query over `owned`.
  explicit nav_query(std::shared_ptr<nav::runtime::NavMesh> owned) noexcept : mesh(std::move(owned)), query(*mesh) {}
};

/// The C handle of a crowd: the mesh it walks (kept alive) and the runtime crowd.
struct nav_crowd {
  std::shared_ptr<nav::runtime::NavMesh> mesh;  ///< declared first: outlives `crowd`
  nav::crowd::Crowd crowd;                      ///< walks *mesh
  /// A crowd over `owned` with `config`.
  nav_crowd(std::shared_ptr<nav::runtime::NavMesh> owned, const nav::crowd::CrowdConfig& config)
      : mesh(std::move(owned)), crowd(*mesh, config) {}
};

/// The C handle of a mesh's dynamic obstacles: the mesh (kept alive) and the obstacle world.
struct nav_obstacles {
  std::shared_ptr<nav::runtime::NavMesh> mesh;  ///< declared first: outlives `world`
  nav::dynamic::ObstacleWorld world;            ///< cuts into *mesh
  /// A world over `owned` with `config`.
  nav_obstacles(std::shared_ptr<nav::runtime::NavMesh> owned, const nav::dynamic::ObstacleConfig& config)
      : mesh(std::move(owned)), world(*mesh, config) {}
};

namespace nav::capi {

/// A generational id (slot index, generation) as the C API's uint64: index low, generation high.
template <class Id>
uint64_t packId(Id id) noexcept {
  return (uint64_t(id.generation) << 32) | id.index;
}
/// The generational id of type Id a C uint64 names (see packId).
template <class Id>
Id unpackId(uint64_t id) noexcept {
  return Id{uint32_t(id & 0xffffffffu), uint32_t(id >> 32)};
}

/// Sets this thread's message to `message` (truncated to the buffer) and returns `status`.
nav_status fail(nav_status status, const char* message) noexcept;
/// fail() with "PREFIX: DETAIL".
nav_status fail(nav_status status, const char* prefix, const char* detail) noexcept;
/// This thread's message (never null).
const char* lastMessage() noexcept;
/// Clears this thread's message and returns NAV_OK.
nav_status succeed() noexcept;
/// Sets this thread's message without changing the status (for NAV_PARTIAL's explanation).
void note(const char* message) noexcept;

/// The nav_status of a runtime query status.
nav_status statusOf(runtime::QueryStatus status) noexcept;
/// fail() with the nav_status of a loader or mesh Error: NAV_IO_ERROR for Io, NAV_OUT_OF_MEMORY
/// for an out-of-memory Limit, `decodeStatus` (NAV_CORRUPT or NAV_INVALID_INPUT) for the rest.
nav_status failWith(const Error& error, nav_status decodeStatus) noexcept;

/// NAV_INVALID_INPUT naming `argument` of `function` as NULL.
nav_status nullArgument(const char* function, const char* argument) noexcept;
/// True when all `count` floats are finite.
bool allFinite(const float* values, size_t count) noexcept;

/// Runs `body` (returns nav_status); a std::bad_alloc becomes NAV_OUT_OF_MEMORY and any other
/// exception NAV_INVALID_INPUT, each with a message naming `function`.
template <class Body>
nav_status guarded(const char* function, Body&& body) noexcept {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    return fail(NAV_OUT_OF_MEMORY, function, "out of memory");
  } catch (...) {
    return fail(NAV_INVALID_INPUT, function, "internal error (an exception was caught)");
  }
}

/// Reads a caller's options struct `in` (its first member `size`, in bytes) over `out`, which
/// holds the defaults: the fields inside `in->size` are copied, the rest keep their defaults.
/// A size below sizeof(size_t), or one beyond sizeof(T) whose extra bytes are not all zero (a
/// newer caller asking for something this library cannot do), is NAV_INVALID_INPUT.
template <class T>
nav_status readSized(const char* function, const T& in, T& out) noexcept {
  if (in.size < sizeof(size_t))
    return fail(NAV_INVALID_INPUT, function,
                "options size is smaller than its size field: set size = sizeof the struct");
  const auto* bytes = reinterpret_cast<const unsigned char*>(&in);
  for (size_t i = sizeof(T); i < in.size; ++i) {
    if (bytes[i] != 0)
      return fail(NAV_INVALID_INPUT, function,
                  "options struct is larger than this library knows and sets fields it does not have");
  }
  const size_t known = in.size < sizeof(T) ? in.size : sizeof(T);
  std::memcpy(reinterpret_cast<unsigned char*>(&out) + sizeof(size_t), bytes + sizeof(size_t), known - sizeof(size_t));
  out.size = sizeof(T);
  return NAV_OK;
}

}  // namespace nav::capi
