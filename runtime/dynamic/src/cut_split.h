#pragma once
/// @file cut_split.h
/// Internal to nav::dynamic: splitting convex polygons that hold more vertices than a polygon may
/// (the clipper and the T-junction repair add vertices) into convex pieces along diagonals.
///
/// Threading: pure functions.

#include "cut_mesh.h"

namespace nav::dynamic::detail {

/// Splits every changed polygon (detail plan not Copy) with more than `maxVerts` vertices, and
/// every polygon with more than kMaxVertsPerPoly, along diagonals into convex pieces of positive
/// area with at most `maxVerts` vertices. The first piece keeps the polygon's place; the others
/// are appended.
void splitOversized(CutMesh& mesh, int maxVerts);

}  // namespace nav::dynamic::detail
