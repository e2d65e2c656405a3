#pragma once
/// @file import.h
/// Level import through assimp: glTF/GLB, OBJ, FBX and every other format assimp reads.
/// Node transforms applied, faces triangulated; area tags from node/material names or glTF
/// extras ("nav_exclude" removes geometry, other tags become named area ids); door nodes become
/// InputMesh::doors (docs/baking.md, "Doors").
///
/// Threading: importLevel() is safe to call from any thread (each call has its own importer);
/// concurrent calls take turns while assimp reads, because assimp's logger is process-wide.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "nav/bake/input_mesh.h"
#include "nav/format/result.h"

namespace nav::bake {

/// What the importer dropped or changed.
struct ImportStats {
  int64_t trianglesRead = 0;      ///< triangles assimp produced
  int64_t droppedNonFinite = 0;   ///< dropped: a NaN or Inf coordinate
  int64_t droppedDegenerate = 0;  ///< dropped: zero area
  int64_t excluded = 0;           ///< removed by nav_exclude tags
  int64_t doorTriangles = 0;      ///< triangles of door volumes (their corners make the volume, not geometry)
  int64_t markerTriangles = 0;    ///< triangles of waypoint nodes (markers, not geometry)
  /// assimp's warnings while reading ("assimp: ..."), e.g. faces it dropped for bad indices;
  /// one line each, at most 20 plus a count of the rest.
  std::vector<std::string> warnings;
};

/// An imported level.
struct ImportedLevel {
  InputMesh mesh;     ///< the usable triangles
  ImportStats stats;  ///< what was dropped
};

/// Reads `path`. Errors (unreadable, unsupported, no usable triangle, a door name too long or
/// given to two volumes, more than 62 area names and doors) name the file, and the node where
/// one is to blame.
Result<ImportedLevel> importLevel(const std::filesystem::path& path);

}  // namespace nav::bake
