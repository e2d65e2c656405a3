/// @file c_api_bytes_test.cpp
/// Loading bad files and bytes through the C API: a missing file is NAV_IO_ERROR, a baked .nav cut
/// at many lengths or with flipped bytes is NAV_CORRUPT (or loads, when a flip lands where the
/// decoder cannot tell), always with a message, never a crash; nav_mesh_replace_tiles rejects
/// the same bytes and leaves the mesh as it was.

#include <catch2/catch.hpp>

#include <fstream>
#include <string>

#include "c_api_fixture.h"
#include "test_paths.h"

using namespace nav::capi::test;

TEST_CASE("C API: a file that cannot be read is NAV_IO_ERROR naming it", "[c_api][bytes]") {
  nav_mesh* mesh = nullptr;
  CHECK(nav_mesh_load("/nonexistent/level.nav", &mesh) == NAV_IO_ERROR);
  CHECK(mesh == nullptr);
  CHECK(std::string(nav_last_error()).find("/nonexistent/level.nav") != std::string::npos);
}

TEST_CASE("C API: a baked .nav loads from a file and from memory", "[c_api][bytes]") {
  const std::vector<uint8_t>& bytes = bakedSampleBytes("plaza.glb");
  const auto path = nav::test::scratchDir("c_api_load_file") / "plaza.nav";
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  nav_mesh* fromFile = nullptr;
  REQUIRE(nav_mesh_load(path.string().c_str(), &fromFile) == NAV_OK);
  CHECK(std::string(nav_last_error()).empty());
  MeshPtr fileMesh(fromFile);
  MeshPtr memoryMesh = loadMesh(bytes);
  size_t fileTiles = 0, memoryTiles = 0, polygons = 0;
  REQUIRE(nav_mesh_tile_count(fileMesh.get(), &fileTiles) == NAV_OK);
  REQUIRE(nav_mesh_tile_count(memoryMesh.get(), &memoryTiles) == NAV_OK);
  REQUIRE(nav_mesh_polygon_count(memoryMesh.get(), &polygons) == NAV_OK);
  CHECK(fileTiles > 0);
  CHECK(fileTiles == memoryTiles);
  CHECK(polygons > 0);
}

TEST_CASE("C API: truncated bytes are NAV_CORRUPT with a message", "[c_api][bytes]") {
  const std::vector<uint8_t>& bytes = bakedSampleBytes("plaza.glb");
  MeshPtr mesh = loadMesh(bytes);
  size_t tilesBefore = 0;
  REQUIRE(nav_mesh_tile_count(mesh.get(), &tilesBefore) == NAV_OK);
  for (const size_t length : {size_t{0}, size_t{1}, size_t{4}, size_t{16}, size_t{63}, bytes.size() / 4,
                              bytes.size() / 2, bytes.size() - 100, bytes.size() - 1}) {
    INFO("cut at " << length << " of " << bytes.size());
    nav_mesh* out = nullptr;
    CHECK(nav_mesh_load_memory(bytes.data(), length, &out) == NAV_CORRUPT);
    CHECK(out == nullptr);
    CHECK(std::string(nav_last_error()).size() > 0);
    CHECK(nav_mesh_replace_tiles(mesh.get(), bytes.data(), length) == NAV_CORRUPT);
    CHECK(std::string(nav_last_error()).size() > 0);
  }
  size_t tilesAfter = 0;
  REQUIRE(nav_mesh_tile_count(mesh.get(), &tilesAfter) == NAV_OK);
  CHECK(tilesAfter == tilesBefore);
}

TEST_CASE("C API: flipped bytes never crash; a rejection is NAV_CORRUPT with a message", "[c_api][bytes]") {
  const std::vector<uint8_t>& bytes = bakedSampleBytes("plaza.glb");
  int rejected = 0;
  for (size_t at = 0; at < bytes.size(); at += bytes.size() / 97 + 1) {
    std::vector<uint8_t> damaged = bytes;
    damaged[at] ^= 0x5a;
    nav_mesh* out = nullptr;
    const nav_status status = nav_mesh_load_memory(damaged.data(), damaged.size(), &out);
    INFO("byte " << at << ": " << nav_status_name(status) << ": " << nav_last_error());
    if (status == NAV_OK) {
      nav_mesh_free(out);
      continue;
    }
    ++rejected;
    CHECK(status == NAV_CORRUPT);
    CHECK(out == nullptr);
    CHECK(std::string(nav_last_error()).size() > 0);
  }
  CHECK(rejected > 80);  // the header and every tile carry checksums
}
