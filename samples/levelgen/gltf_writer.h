#pragma once
/// @file gltf_writer.h
/// A minimal glTF 2.0 binary (.glb) writer: one node per named feature, each with one mesh of
/// POSITION + NORMAL + indices, plus the node `extras` navbake reads as area tags. The bytes
/// depend only on the scene (no timestamps, sorted JSON keys), so regenerating is reproducible.
///
/// Threading: plain values and free functions; safe to call from any thread on distinct scenes.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "mesh.h"
#include "nav/format/result.h"

namespace nav::samples {

/// One named feature of a level.
struct SceneNode {
  std::string name;     ///< node name, e.g. "water" or "ramp_25deg"
  Mesh mesh;            ///< world-space triangles (the node has an identity transform)
  std::string navArea;  ///< when not empty: extras {"nav_area": navArea}
  bool navExclude = false;  ///< when true: extras {"nav_exclude": true}
  std::string navDoor;      ///< when not empty: extras {"nav_door": navDoor} (a door volume of that name)
};

/// A whole level: nodes in file order.
struct Scene {
  std::vector<SceneNode> nodes;  ///< every node is a root of the single glTF scene
};

/// The .glb bytes of `scene` (glTF 2.0, little-endian, metres, +Y up).
std::vector<uint8_t> encodeGlb(const Scene& scene);

/// Writes `bytes` to `path` through a temporary file in the same folder and a rename, so a
/// failure never leaves a half-written file. Errors name the file.
Status writeFileAtomically(const std::filesystem::path& path, const std::vector<uint8_t>& bytes);

}  // namespace nav::samples
