/// @file c_api_path_test.cpp
/// nav_find_path's contract on the baked plaza and door_rooms samples: sizes, too-small buffers,
/// NaN, options (size, optimal, area masks), and a query that outlives a replace_tiles and its
/// mesh handle.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "c_api_fixture.h"

using namespace nav::capi::test;

namespace {

const float kPlazaA[3] = {-40, 0, -40};
const float kPlazaB[3] = {40, 0, 40};
const float kWestRoom[3] = {-5, 0, 0};
const float kEastRoom[3] = {5, 0, 0};

}  // namespace

TEST_CASE("C API: a too-small buffer is NAV_BUFFER_TOO_SMALL with the needed count", "[c_api][path]") {
  MeshPtr mesh = loadMesh(bakedSampleBytes("plaza.glb"));
  QueryPtr query = makeQuery(mesh.get());
  const CPath full = findPath(query.get(), kPlazaA, kPlazaB, nullptr);
  REQUIRE(full.status == NAV_OK);
  const size_t needed = full.points.size() / 3;
  REQUIRE(needed >= 3);
  size_t count = 0;
  float length = 0;
  // max_points 0 with a NULL array: the size query.
  CHECK(nav_find_path(query.get(), kPlazaA, kPlazaB, nullptr, nullptr, 0, &count, &length) == NAV_BUFFER_TOO_SMALL);
  CHECK(count == needed);
  CHECK(length == full.lengthM);
  CHECK(std::string(nav_last_error()).find("too small") != std::string::npos);
  // One point short: the prefix is written, nothing past it.
  std::vector<float> points((needed - 1) * 3 + 3, 12345.0f);
  CHECK(nav_find_path(query.get(), kPlazaA, kPlazaB, nullptr, points.data(), needed - 1, &count, &length) ==
        NAV_BUFFER_TOO_SMALL);
  CHECK(count == needed);
  CHECK(std::equal(points.begin(), points.end() - 3, full.points.begin()));
  CHECK(points.back() == 12345.0f);
  // Exactly enough: NAV_OK, an empty message.
  CHECK(nav_find_path(query.get(), kPlazaA, kPlazaB, nullptr, points.data(), needed, &count, &length) == NAV_OK);
  CHECK(std::string(nav_last_error()).empty());
}

TEST_CASE("C API: NaN and infinite coordinates are NAV_INVALID_INPUT", "[c_api][path]") {
  MeshPtr mesh = loadMesh(bakedSampleBytes("plaza.glb"));
  QueryPtr query = makeQuery(mesh.get());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    for (const float bad : {nan, inf, -inf}) {
      float a[3] = {kPlazaA[0], kPlazaA[1], kPlazaA[2]};
      a[axis] = bad;
      CHECK(findPath(query.get(), a, kPlazaB, nullptr).status == NAV_INVALID_INPUT);
      CHECK(findPath(query.get(), kPlazaB, a, nullptr).status == NAV_INVALID_INPUT);
      CHECK(std::string(nav_last_error()).find("finite") != std::string::npos);
    }
  }
  nav_path_options options;
  REQUIRE(nav_path_options_defaults(&options) == NAV_OK);
  options.half_extents[1] = nan;
  CHECK(findPath(query.get(), kPlazaA, kPlazaB, &options).status == NAV_INVALID_INPUT);
}

TEST_CASE("C API: far from the mesh is NAV_NOT_FOUND with a message", "[c_api][path]") {
  MeshPtr mesh = loadMesh(bakedSampleBytes("plaza.glb"));
  QueryPtr query = makeQuery(mesh.get());
  const float far[3] = {500, 0, 500};
  CHECK(findPath(query.get(), kPlazaA, far, nullptr).status == NAV_NOT_FOUND);
  CHECK(std::string(nav_last_error()).find("half_extents") != std::string::npos);
}

TEST_CASE("C API: path options: size, optimal, smoothing, area masks", "[c_api][path][options]") {
  MeshPtr mesh = loadMesh(bakedSampleBytes("door_rooms.glb"));
  QueryPtr query = makeQuery(mesh.get());
  nav_path_options options;
  REQUIRE(nav_path_options_defaults(&options) == NAV_OK);
  CHECK(options.size == sizeof(nav_path_options));
  const CPath byDefault = findPath(query.get(), kWestRoom, kEastRoom, nullptr);
  REQUIRE(byDefault.status == NAV_OK);
  CHECK(findPath(query.get(), kWestRoom, kEastRoom, &options).points == byDefault.points);

  SECTION("optimal: the shortest path (here the straight one through the door)") {
    options.optimal = 1;
    const CPath optimal = findPath(query.get(), kWestRoom, kEastRoom, &options);
    REQUIRE(optimal.status == NAV_OK);
    CHECK(optimal.lengthM <= byDefault.lengthM + 1e-4f);
    CHECK(optimal.points.front() == byDefault.points.front());
    CHECK(optimal.points.back() == byDefault.points.back());
  }
  SECTION("a size below the size field, or unknown trailing fields set, is NAV_INVALID_INPUT") {
    options.size = 2;
    CHECK(findPath(query.get(), kWestRoom, kEastRoom, &options).status == NAV_INVALID_INPUT);
    struct Newer {
      nav_path_options known;
      uint32_t future;
    } newer{};
    newer.known = options;
    newer.known.size = sizeof(Newer);
    newer.future = 0;  // a newer caller's field at its default: accepted
    CHECK(findPath(query.get(), kWestRoom, kEastRoom, &newer.known).status == NAV_OK);
    newer.future = 1;
    CHECK(findPath(query.get(), kWestRoom, kEastRoom, &newer.known).status == NAV_INVALID_INPUT);
  }
  SECTION("an older caller's smaller struct: the fields past its size take their defaults") {
    MeshPtr plaza = loadMesh(bakedSampleBytes("plaza.glb"));
    QueryPtr plazaQuery = makeQuery(plaza.get());
    const float corner[3] = {-40, 0, -40};
    const float opposite[3] = {40, 0, 40};
    options.max_nodes = 2;  // past the size below: ignored
    options.size = offsetof(nav_path_options, max_nodes);
    CHECK(findPath(plazaQuery.get(), corner, opposite, &options).status == NAV_OK);
    options.size = sizeof(nav_path_options);
    CHECK(findPath(plazaQuery.get(), corner, opposite, &options).status == NAV_PARTIAL);
    CHECK(std::string(nav_last_error()).find("max_nodes") != std::string::npos);
  }
  SECTION("smoothing adds points; a bad quality is rejected") {
    options.smooth = NAV_SMOOTH_HIGH;
    CHECK(findPath(query.get(), kWestRoom, kEastRoom, &options).points.size() >= byDefault.points.size());
    options.smooth = 7;
    CHECK(findPath(query.get(), kWestRoom, kEastRoom, &options).status == NAV_INVALID_INPUT);
  }
  SECTION("excluding the door's area makes the path partial") {
    uint8_t door = 0;
    REQUIRE(nav_mesh_door_id(mesh.get(), 0, &door) == NAV_OK);
    options.exclude_area_mask = 1ull << door;
    CHECK(findPath(query.get(), kWestRoom, kEastRoom, &options).status == NAV_PARTIAL);
    CHECK(std::string(nav_last_error()).find("not reachable") != std::string::npos);
    options.exclude_area_mask = 0;
    options.include_area_mask = ~(1ull << door);
    CHECK(findPath(query.get(), kWestRoom, kEastRoom, &options).status == NAV_PARTIAL);
  }
}

TEST_CASE("C API: a query sees replace_tiles at its next call and outlives its mesh handle", "[c_api][path][swap]") {
  // Two bakes of door_rooms on one grid: a thinner agent's path hugs the door's corners closer.
  MeshPtr mesh = loadMesh(bakedSampleBytes("door_rooms.glb"));
  QueryPtr query = makeQuery(mesh.get());
  const float a[3] = {-5, 0, 3};
  const float b[3] = {5, 0, 3};
  const CPath before = findPath(query.get(), a, b, nullptr);
  REQUIRE(before.status == NAV_OK);
  const std::vector<uint8_t>& thin = bakedSampleBytes("door_rooms.glb", 0.3f);
  REQUIRE(nav_mesh_replace_tiles(mesh.get(), thin.data(), thin.size()) == NAV_OK);
  const CPath after = findPath(query.get(), a, b, nullptr);
  CHECK(after.status == NAV_OK);
  CHECK(after.points != before.points);
  CHECK(after.lengthM < before.lengthM);
  // The handle is released; the query keeps the mesh alive and answers as before.
  mesh.reset();
  const CPath released = findPath(query.get(), a, b, nullptr);
  CHECK(released.status == NAV_OK);
  CHECK(released.points == after.points);
}

TEST_CASE("C API: replace_tiles refuses another level's grid, nothing changed", "[c_api][path][swap]") {
  MeshPtr mesh = loadMesh(bakedSampleBytes("door_rooms.glb"));
  QueryPtr query = makeQuery(mesh.get());
  const CPath before = findPath(query.get(), kWestRoom, kEastRoom, nullptr);
  const std::vector<uint8_t>& plaza = bakedSampleBytes("plaza.glb");
  CHECK(nav_mesh_replace_tiles(mesh.get(), plaza.data(), plaza.size()) == NAV_INVALID_INPUT);
  CHECK(std::string(nav_last_error()).find("tile grid") != std::string::npos);
  CHECK(findPath(query.get(), kWestRoom, kEastRoom, nullptr).points == before.points);
}
