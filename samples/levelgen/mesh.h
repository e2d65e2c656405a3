#pragma once
/// @file mesh.h
/// Triangle meshes for the sample levels and the solids they are built from: boxes, ramps,
/// stairs, gabled blocks, slabs with holes and one-sided quads. Every face is wound
/// counter-clockwise seen from outside (its normal points out of the solid) and carries a flat
/// normal.
///
/// Threading: plain values and free functions; a Mesh may be used by one thread at a time.

#include <cstdint>
#include <vector>

namespace nav::samples {

/// A position or direction, metres.
struct Vec3 {
  float x = 0;  ///< east
  float y = 0;  ///< up
  float z = 0;  ///< south
};

/// An indexed triangle list with one flat normal per vertex (vertices are not shared between faces).
struct Mesh {
  std::vector<Vec3> positions;    ///< metres
  std::vector<Vec3> normals;      ///< unit length, one per position
  std::vector<uint32_t> indices;  ///< three per triangle, counter-clockwise seen from outside
};

/// An axis-aligned box, metres.
struct Box {
  Vec3 min;  ///< lowest corner
  Vec3 max;  ///< highest corner
};

/// Appends a planar convex polygon (3 or more corners in order around it). The corners are
/// reordered when needed so that the face normal points along `outward`.
void addFacing(Mesh& mesh, const std::vector<Vec3>& corners, Vec3 outward);

/// Appends a closed box with six outward faces.
void addBox(Mesh& mesh, const Box& box);

/// Appends a closed ramp solid on the footprint of `box`: its walkable top rises along +x from
/// box.min.y at x = box.min.x to box.max.y at x = box.max.x; the solid reaches down to `bottomY`
/// (<= box.min.y; below it when the ramp stands in a hole cut in the floor, so that no floor is
/// enclosed under the slope).
void addRampRisingX(Mesh& mesh, const Box& box, float bottomY);

/// Appends `steps` solid step boxes on the footprint of `box`, rising along +z one tread
/// (box depth / steps) at a time: step k (from 1) has its top at box.min.y + k * riser, riser =
/// box height / steps. Every step reaches down to `bottomY` (<= box.min.y).
void addStairsRisingZ(Mesh& mesh, const Box& box, int steps, float bottomY);

/// Appends a closed gabled block on the footprint of `box`: vertical sides from box.min.y up to
/// `eaveY` (box.min.y <= eaveY < box.max.y), then two slopes meeting in a ridge along z at
/// box.max.y over the middle of the footprint (a pentagonal prism).
void addGabledBlock(Mesh& mesh, const Box& box, float eaveY);

/// Appends a slab (a set of closed boxes) covering `slab` minus the rectangles `holes` (only
/// their x and z are used; they must lie inside the slab's footprint and not overlap).
void addSlabWithHoles(Mesh& mesh, const Box& slab, const std::vector<Box>& holes);

/// Appends one single-sided quad (no thickness) facing `outward`.
void addOneSidedQuad(Mesh& mesh, Vec3 a, Vec3 b, Vec3 c, Vec3 d, Vec3 outward);

/// Number of triangles in `mesh`.
inline std::size_t triangleCount(const Mesh& mesh) { return mesh.indices.size() / 3; }

}  // namespace nav::samples
