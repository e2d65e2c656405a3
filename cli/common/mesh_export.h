#pragma once
/// @file mesh_export.h
/// The navmesh as a triangle mesh for Blender or an engine: one mesh per tile named
/// "tile_<x>_<z>_<layer>", from the detail triangles where a polygon has them, else a fan over
/// the polygon. Writers for Wavefront OBJ and glTF 2.0 (.gltf with an embedded base64 buffer, or
/// the binary .glb container), written by hand from the Khronos spec. Pure functions.

#include <cstdint>
#include <string>
#include <vector>

#include "loaded_nav.h"

namespace nav::cli {

/// One tile's triangles: positions (metres, +Y up) and counter-clockwise index triples.
struct TileMesh {
  std::string name;              ///< "tile_<x>_<z>_<layer>"
  std::vector<Vec3> positions;   ///< vertex positions
  std::vector<uint32_t> indices; ///< three per triangle
};

/// One TileMesh per tile of `nav`, in file order.
std::vector<TileMesh> navmeshTriangles(const LoadedNav& nav);
/// The meshes as OBJ text: one "o" object per tile.
std::string writeObj(const std::vector<TileMesh>& meshes, const std::string& sourceName);
/// The meshes as glTF 2.0: one node and mesh per tile. `binary` selects GLB, else .gltf JSON
/// with the buffer embedded as a base64 data URI.
std::vector<uint8_t> writeGltf(const std::vector<TileMesh>& meshes, bool binary);

}  // namespace nav::cli
