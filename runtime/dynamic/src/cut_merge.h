#pragma once
/// @file cut_merge.h
/// Internal to nav::dynamic: merging the pieces of one cut polygon back into fewer convex
/// polygons where their union allows it.
///
/// Threading: pure functions.

#include "cut_mesh.h"

namespace nav::dynamic::detail {

/// Merges pairs of Fan polygons of the same source that share an edge (the same two vertices)
/// when their union is convex and has at most `maxVerts` vertices (a shared end vertex that the
/// union leaves straight and no other polygon uses is dropped), longest shared edge first, until
/// no pair merges. Untouched polygons (Copy, Remap) are left as they are.
void mergePieces(CutMesh& mesh, int maxVerts);

}  // namespace nav::dynamic::detail
