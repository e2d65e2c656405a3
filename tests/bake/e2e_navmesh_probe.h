#pragma once
/// @file e2e_navmesh_probe.h
/// A small, independent reader of baked navmeshes for the end-to-end tests: "is there a polygon
/// at P (at P's height)?" and "are polygons A and B connected?". It decodes the tiles with the
/// format library and walks neighbour codes itself (portal edges are matched across tiles by
/// overlapping XZ segments on the shared tile boundary), so the bake is judged without the
/// runtime. Deliberately simple (linear scans): test scenes are small.
///
/// Threading: a ProbeMesh is immutable after loading; the functions only read it.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <vector>

#include "nav/format/container.h"
#include "nav/format/result.h"

namespace nav::test {

/// Every tile of a .nav, decoded.
struct ProbeMesh {
  NavHeader header;             ///< the file's header
  std::vector<TileData> tiles;  ///< decoded tiles, in table order
};

/// One polygon: tile index into ProbeMesh::tiles and polygon index in that tile.
struct ProbePoly {
  int32_t tile = -1;  ///< index into ProbeMesh::tiles
  int32_t poly = -1;  ///< index into TileData::polys
  friend bool operator==(const ProbePoly&, const ProbePoly&) = default;
};

/// Parses .nav bytes and decodes every tile.
Result<ProbeMesh> loadProbeMesh(std::vector<uint8_t> navBytes);
/// Reads a .nav file and decodes every tile.
Result<ProbeMesh> loadProbeMesh(const std::filesystem::path& navPath);

/// The polygon whose XZ outline contains p and whose surface height there is closest to p.y,
/// if that height is within maxHeightDiffM of p.y.
std::optional<ProbePoly> polygonAt(const ProbeMesh& mesh, const Vec3& p, float maxHeightDiffM = 0.5f);

/// Surface height of polygon `ref` at (x, z) from its detail triangles (or its own vertices when
/// it has none); nullopt when (x, z) is outside it.
std::optional<float> surfaceHeightAt(const ProbeMesh& mesh, ProbePoly ref, float x, float z);

/// Every polygon reachable from `start` over internal edges and portal edges.
std::vector<ProbePoly> reachableFrom(const ProbeMesh& mesh, ProbePoly start);

/// True when a walk over polygon edges leads from the polygon at `a` to the polygon at `b`
/// (false when either point has no polygon).
bool connected(const ProbeMesh& mesh, const Vec3& a, const Vec3& b);

/// The area id of polygon `ref`.
uint8_t areaOf(const ProbeMesh& mesh, ProbePoly ref);

/// The area id named `name` in the header's area table, or nullopt.
std::optional<uint8_t> areaIdNamed(const ProbeMesh& mesh, const std::string& name);

}  // namespace nav::test
