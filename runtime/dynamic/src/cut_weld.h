#pragma once
/// @file cut_weld.h
/// Internal to nav::dynamic: welding the cut's new vertices onto one vertex table, and the
/// T-junction repair that makes every shared boundary consist of identical edges.
///
/// Threading: a VertexWelder belongs to one cutTile call.

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "cut_mesh.h"

namespace nav::dynamic::detail {

/// Hands out vertex indices: a new point within `weldM` in XZ and `heightToleranceM` in y of a
/// vertex already in the table gets that vertex's index. Input vertices are never merged with
/// each other.
class VertexWelder {
 public:
  /// Welds onto `verts` (whose current vertices are registered as they are).
  VertexWelder(std::vector<Vec3>& verts, double weldM, float heightToleranceM);
  /// The index of a vertex at `p`: an existing one close enough, else a new one.
  uint32_t add(const Vec3& p);

 private:
  uint64_t cellKey(int64_t cx, int64_t cz) const;
  void registerVertex(uint32_t index);

  std::vector<Vec3>& verts_;
  double weldM_;
  double cellM_;
  float heightToleranceM_;
  std::unordered_map<uint64_t, std::vector<uint32_t>> cells_;
};

/// For every edge of a dirty polygon, inserts (in order along the edge) every vertex that some
/// polygon uses and that lies on the edge's interior: within `onEdgeM` of it in XZ and within
/// `heightToleranceM` of its height there. Marks the polygons that got vertices Remap (or keeps
/// them Fan).
void insertEdgeVertices(CutMesh& mesh, double onEdgeM, float heightToleranceM);

}  // namespace nav::dynamic::detail
