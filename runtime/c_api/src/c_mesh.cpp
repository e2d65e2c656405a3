/// @file c_mesh.cpp
/// The C API's mesh functions: load from a file or memory, free, hot swap, counts.

#include <utility>
#include <vector>

#include "c_api_support.h"
#include "nav/format/container.h"

using nav::capi::fail;
using nav::capi::failWith;
using nav::capi::guarded;
using nav::capi::nullArgument;
using nav::capi::succeed;

namespace {

// A new handle for the mesh holding every tile of `file`.
nav_status meshFromFile(const nav::NavFile& file, nav_mesh** out) {
  nav::Result<std::unique_ptr<nav::runtime::NavMesh>> mesh = nav::runtime::NavMesh::fromNavFile(file);
  if (!mesh.ok()) return failWith(mesh.error(), NAV_CORRUPT);
  auto* handle = new nav_mesh{std::shared_ptr<nav::runtime::NavMesh>(std::move(mesh).value()), file.header};
  *out = handle;
  return succeed();
}

// The .nav in `size` bytes at `bytes`, parsed (copied first).
nav::Result<nav::NavFile> parseBytes(const void* bytes, size_t size) {
  const auto* first = static_cast<const uint8_t*>(bytes);
  return nav::parseNavFile(std::vector<uint8_t>(first, first + size), "<memory>");
}

// NAV_OK when `file`'s tiles lie on `mesh`'s tile grid (same origin and tile size): a re-bake
// of the mesh's level. Tiles of another grid would be filed at the wrong places.
nav_status checkSameGrid(const nav::runtime::NavMesh& mesh, const nav::NavFile& file) {
  const nav::TileGrid& current = mesh.params().grid;
  const nav::TileGrid newer = nav::runtime::NavMesh::paramsFor(file.header).grid;
  if (current.originX != newer.originX || current.originZ != newer.originZ || current.tileSizeM != newer.tileSizeM) {
    return fail(NAV_INVALID_INPUT,
                "nav_mesh_replace_tiles: the .nav's tile grid (origin, tile size) differs from the mesh's: "
                "it takes a re-bake of the same level; load another level with nav_mesh_load_memory");
  }
  return NAV_OK;
}

}  // namespace

extern "C" {

nav_status nav_mesh_load(const char* path, nav_mesh** out) {
  if (out == nullptr) return nullArgument("nav_mesh_load", "out");
  *out = nullptr;
  if (path == nullptr) return nullArgument("nav_mesh_load", "path");
  return guarded("nav_mesh_load", [&] {
    // Any failure to get the bytes (missing, a folder, no permission) is NAV_IO_ERROR.
    nav::Result<std::vector<uint8_t>> bytes = nav::readFileBytes(path);
    if (!bytes.ok()) return fail(NAV_IO_ERROR, bytes.error().message.c_str());
    nav::Result<nav::NavFile> file = nav::parseNavFile(std::move(bytes).value(), path);
    if (!file.ok()) return failWith(file.error(), NAV_CORRUPT);
    return meshFromFile(file.value(), out);
  });
}

nav_status nav_mesh_load_memory(const void* bytes, size_t size, nav_mesh** out) {
  if (out == nullptr) return nullArgument("nav_mesh_load_memory", "out");
  *out = nullptr;
  if (bytes == nullptr) return nullArgument("nav_mesh_load_memory", "bytes");
  return guarded("nav_mesh_load_memory", [&] {
    nav::Result<nav::NavFile> file = parseBytes(bytes, size);
    if (!file.ok()) return failWith(file.error(), NAV_CORRUPT);
    return meshFromFile(file.value(), out);
  });
}

void nav_mesh_free(nav_mesh* mesh) { delete mesh; }

nav_status nav_mesh_replace_tiles(nav_mesh* mesh, const void* nav_bytes, size_t size) {
  if (mesh == nullptr) return nullArgument("nav_mesh_replace_tiles", "mesh");
  if (nav_bytes == nullptr) return nullArgument("nav_mesh_replace_tiles", "nav_bytes");
  return guarded("nav_mesh_replace_tiles", [&] {
    nav::Result<nav::NavFile> file = parseBytes(nav_bytes, size);
    if (!file.ok()) return failWith(file.error(), NAV_CORRUPT);
    if (const nav_status status = checkSameGrid(*mesh->mesh, file.value()); status != NAV_OK) return status;
    nav::Result<nav::runtime::UpdateReport> report = mesh->mesh->updateFrom(file.value());
    if (!report.ok()) return failWith(report.error(), NAV_CORRUPT);
    return succeed();
  });
}

nav_status nav_mesh_tile_count(const nav_mesh* mesh, size_t* count) {
  if (mesh == nullptr) return nullArgument("nav_mesh_tile_count", "mesh");
  if (count == nullptr) return nullArgument("nav_mesh_tile_count", "count");
  *count = mesh->mesh->snapshot()->tileCount();
  return succeed();
}

nav_status nav_mesh_polygon_count(const nav_mesh* mesh, size_t* count) {
  if (mesh == nullptr) return nullArgument("nav_mesh_polygon_count", "mesh");
  if (count == nullptr) return nullArgument("nav_mesh_polygon_count", "count");
  *count = mesh->mesh->snapshot()->polygonCount();
  return succeed();
}

}  // extern "C"
