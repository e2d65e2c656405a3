#pragma once
/// @file levelgen_support.h
/// What the sample-level tests read back: a .glb imported with assimp (as navbake does) into
/// world-space triangles tagged with their node, plus a brute-force two-sided ray cast.
///
/// Threading: plain values; each test builds its own.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace nav::test::levelgen {

/// A position or direction, metres.
struct V3 {
  double x = 0, y = 0, z = 0;  ///< metres
};

/// One imported triangle.
struct Triangle {
  V3 a, b, c;         ///< corners in file order (counter-clockwise seen from outside)
  V3 storedNormal;    ///< the file's NORMAL at corner a
  std::string node;   ///< name of the node whose mesh holds it
  V3 lo, hi;          ///< axis-aligned bounds of the corners
};

/// An imported level.
struct Level {
  std::vector<Triangle> triangles;                          ///< every node, transforms applied
  std::map<std::string, std::map<std::string, std::string>> extras;  ///< node -> key -> value text
  std::vector<std::string> nodeNames;                       ///< in file order
};

/// Imports `path` with assimp (triangulated, nothing else); nullopt on failure (see `error`).
std::optional<Level> importWithAssimp(const std::filesystem::path& path, std::string* error = nullptr);

/// The nearest hit of a ray (both faces count, as with Embree).
struct Hit {
  double distance = 0;  ///< metres along the unit direction
  V3 normal;            ///< geometric normal from the winding (unit)
  std::string node;     ///< the hit triangle's node
};

/// Casts from `origin` along the unit `direction` up to `maxDistance`, skipping `skipNode`.
std::optional<Hit> castRay(const Level& level, V3 origin, V3 direction, double maxDistance = 1e6,
                           const std::string& skipNode = "");

/// The geometric (winding) normal of a triangle, unit length.
V3 windingNormal(const Triangle& triangle);

/// Counts the 0.5 m columns over [0, sizeX] x [0, sizeZ] holding an up-facing surface that lies
/// inside a closed solid at least 1 m wide both ways and 2 m tall: a floor a Recast-class
/// voxelizer would call walkable although nothing can reach it. Each one is reported with
/// a line in `report` when given.
int enclosedFloorColumns(const Level& level, double sizeX, double sizeZ, std::string* report = nullptr);

/// Reads a whole file.
std::vector<uint8_t> readBytes(const std::filesystem::path& path);

}  // namespace nav::test::levelgen
