#pragma once
/// @file scene_parts.h
/// Small helpers the sample levels share: metres as the mesh's floats, boxes over layout
/// rectangles, empty named nodes.
///
/// Threading: pure functions; safe from any thread.

#include <string>
#include <utility>

#include "courtyard_layout.h"
#include "gltf_writer.h"

namespace nav::samples {

/// A layout coordinate (double, metres) as the mesh's float.
inline float asFloat(double metres) { return static_cast<float>(metres); }

/// The box over rectangle `rect` from height y0 to y1.
inline Box boxOver(const RectXZ& rect, double y0, double y1) {
  return {{asFloat(rect.minX), asFloat(y0), asFloat(rect.minZ)}, {asFloat(rect.maxX), asFloat(y1), asFloat(rect.maxZ)}};
}

/// An empty node called `name`.
inline SceneNode namedNode(std::string name) {
  SceneNode result;
  result.name = std::move(name);
  return result;
}

}  // namespace nav::samples
