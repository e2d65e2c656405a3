/// @file raster_level_input_test.cpp
/// RasterLevel::create on a malformed InputMesh (a library caller's, not the importer's): each
/// fault gives its one InvalidInput error, found on any thread count, whichever triangle has it.

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "nav/bake/input_mesh.h"
#include "nav/format/bake_config.h"
#include "raster_pipeline.h"

namespace {

/// A 20 x 20 grid of 1 m floor quads: 800 triangles; the tests put a fault in the first, a
/// middle or the last one.
nav::bake::InputMesh floorGrid() {
  nav::bake::InputMesh mesh;
  constexpr int kSide = 20;
  for (int z = 0; z <= kSide; ++z) {
    for (int x = 0; x <= kSide; ++x) mesh.verts.push_back({float(x), 0, float(z)});
  }
  for (int z = 0; z < kSide; ++z) {
    for (int x = 0; x < kSide; ++x) {
      const uint32_t v = uint32_t(z * (kSide + 1) + x);
      for (const uint32_t k : {v, v + kSide + 1, v + kSide + 2, v, v + kSide + 2, v + 1}) mesh.indices.push_back(k);
      mesh.triAreas.insert(mesh.triAreas.end(), 2, nav::kAreaGround);
    }
  }
  for (const nav::Vec3& p : mesh.verts) mesh.bounds.expand(p);
  return mesh;
}

/// The error create() gives for `mesh` on `threads` threads, or "" when it succeeds.
std::string createError(const nav::bake::InputMesh& mesh, int threads) {
  auto level = nav::bake::RasterLevel::create(mesh, nav::recastDemoPreset(), threads);
  if (level.ok()) return "";
  CHECK(level.error().kind == nav::ErrorKind::InvalidInput);
  return level.error().message;
}

}  // namespace

TEST_CASE("RasterLevel::create accepts a sound mesh", "[bake][raster][input]") {
  const nav::bake::InputMesh mesh = floorGrid();
  for (const int threads : {1, 2}) REQUIRE(createError(mesh, threads).empty());
}

TEST_CASE("RasterLevel::create rejects each kind of malformed mesh with its own message", "[bake][raster][input]") {
  for (const int threads : {1, 2}) {
    for (const size_t triangle : {size_t{0}, size_t{437}, size_t{799}}) {
      CAPTURE(threads, triangle);
      nav::bake::InputMesh badIndex = floorGrid();
      badIndex.indices[3 * triangle + 1] = uint32_t(badIndex.verts.size());
      REQUIRE(createError(badIndex, threads) == "mesh index out of range");

      nav::bake::InputMesh nanVertex = floorGrid();
      nanVertex.verts[nanVertex.indices[3 * triangle + 2]].y = std::numeric_limits<float>::quiet_NaN();
      REQUIRE(createError(nanVertex, threads) == "mesh has a NaN or infinite vertex");

      nav::bake::InputMesh infVertex = floorGrid();
      infVertex.verts[infVertex.indices[3 * triangle]].x = -std::numeric_limits<float>::infinity();
      REQUIRE(createError(infVertex, threads) == "mesh has a NaN or infinite vertex");

      nav::bake::InputMesh outside = floorGrid();
      outside.verts[outside.indices[3 * triangle]].z = outside.bounds.max.z + 1.0f;
      REQUIRE(createError(outside, threads) == "mesh bounds do not contain every vertex");
    }
  }
  nav::bake::InputMesh infiniteBounds = floorGrid();
  infiniteBounds.bounds.max.y = std::numeric_limits<float>::infinity();
  REQUIRE(createError(infiniteBounds, 1) == "mesh bounds are not finite");

  nav::bake::InputMesh noAreas = floorGrid();
  noAreas.triAreas.pop_back();
  REQUIRE(createError(noAreas, 1) == "mesh has 799 area ids for 800 triangles");

  // Two faults at once: the message goes by kind (index, then vertex), not by which thread
  // found its fault first.
  nav::bake::InputMesh both = floorGrid();
  both.verts[both.indices[0]].y = std::numeric_limits<float>::quiet_NaN();
  both.indices[3 * 799] = uint32_t(both.verts.size() + 7);
  for (const int threads : {1, 2, 4}) REQUIRE(createError(both, threads) == "mesh index out of range");
}
