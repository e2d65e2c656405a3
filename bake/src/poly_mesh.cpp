/// @file poly_mesh.cpp
/// Pipeline stage "polygons", after Recast's rcBuildPolyMesh (Mononen): each contour is ear-clipped
/// (the ear with the shortest diagonal first, O'Rourke's diagonal and in-cone tests, with a looser
/// rule accepting touching diagonals as a fallback), triangles are merged greedily into convex
/// polygons (the pair sharing the longest edge first), vertices are welded across contours, shared
/// edges become neighbour links and wall edges on the tile boundary line become portals.

#include "poly_mesh.h"

#include <algorithm>
#include <unordered_map>

#include "mesh_geometry.h"

namespace nav::bake {
namespace {

using Triangle = std::array<uint16_t, 3>;

// --- ear clipping ---------------------------------------------------------------------------

/// The polygon's remaining vertices during ear clipping.
struct Ring {
  const std::vector<MeshVertex>& verts;
  std::vector<uint16_t> order;  ///< indices into verts, polygon order
  size_t size() const { return order.size(); }
  size_t next(size_t pos) const { return (pos + 1) % order.size(); }
  size_t prev(size_t pos) const { return (pos + order.size() - 1) % order.size(); }
  const MeshVertex& at(size_t pos) const { return verts[order[pos]]; }
};

/// True when point p lies inside the cone at ring position pos (strictly, unless loose).
bool inCone(const Ring& ring, size_t pos, const MeshVertex& p, bool loose) {
  const MeshVertex& prev = ring.at(ring.prev(pos));
  const MeshVertex& at = ring.at(pos);
  const MeshVertex& next = ring.at(ring.next(pos));
  if (leftOfOrOn(prev, at, next)) {
    if (loose) return leftOfOrOn(at, p, prev) && leftOfOrOn(p, at, next);
    return leftOf(at, p, prev) && leftOf(p, at, next);
  }
  return !(leftOfOrOn(at, p, next) && leftOfOrOn(p, at, prev));
}

bool properlyIntersect(const MeshVertex& a, const MeshVertex& b, const MeshVertex& c, const MeshVertex& d) {
  const int64_t abc = cross2(a, b, c), abd = cross2(a, b, d), cda = cross2(c, d, a), cdb = cross2(c, d, b);
  if (abc == 0 || abd == 0 || cda == 0 || cdb == 0) return false;
  return ((abc > 0) != (abd > 0)) && ((cda > 0) != (cdb > 0));
}

/// True when the segment between ring positions a and b crosses no polygon edge.
bool diagonalIsClear(const Ring& ring, size_t a, size_t b, bool loose) {
  const MeshVertex& d0 = ring.at(a);
  const MeshVertex& d1 = ring.at(b);
  for (size_t k = 0; k < ring.size(); ++k) {
    const size_t k1 = ring.next(k);
    if (k == a || k1 == a || k == b || k1 == b) continue;
    const MeshVertex& e0 = ring.at(k);
    const MeshVertex& e1 = ring.at(k1);
    if (sameXZ(d0, e0) || sameXZ(d1, e0) || sameXZ(d0, e1) || sameXZ(d1, e1)) continue;
    if (loose ? properlyIntersect(d0, d1, e0, e1) : segmentsIntersect(d0, d1, e0, e1)) return false;
  }
  return true;
}

/// True when ring position pos + 1 is an ear: the diagonal pos -> pos + 2 lies inside.
bool isEar(const Ring& ring, size_t pos, bool loose) {
  const size_t b = ring.next(ring.next(pos));
  return inCone(ring, pos, ring.at(b), loose) && diagonalIsClear(ring, pos, b, loose);
}

int64_t earDiagonalLengthSq(const Ring& ring, size_t pos) {
  const MeshVertex& a = ring.at(pos);
  const MeshVertex& b = ring.at(ring.next(ring.next(pos)));
  const int64_t dx = b.x - a.x, dz = b.z - a.z;
  return dx * dx + dz * dz;
}

/// Ring position of the ear with the shortest diagonal, or ring.size() when there is none.
size_t shortestEar(const Ring& ring, const std::vector<bool>& ears) {
  size_t best = ring.size();
  int64_t bestLength = 0;
  for (size_t pos = 0; pos < ring.size(); ++pos) {
    if (!ears[pos]) continue;
    const int64_t length = earDiagonalLengthSq(ring, pos);
    if (best == ring.size() || length < bestLength) { best = pos; bestLength = length; }
  }
  return best;
}

size_t shortestLooseEar(const Ring& ring) {
  std::vector<bool> loose(ring.size());
  for (size_t pos = 0; pos < ring.size(); ++pos) loose[pos] = isEar(ring, pos, true);
  return shortestEar(ring, loose);
}

// --- merging into convex polygons -----------------------------------------------------------

/// A polygon under construction: vertex indices into the welded mesh.
struct WorkPoly {
  std::array<uint16_t, kMaxVertsPerPoly> verts{};
  int count = 0;
};

/// Squared length of the edge pa and pb share when merging them gives a convex polygon of at most
/// maxVerts vertices, else -1. Sets the shared edge's index in each.
int64_t mergeValue(const WorkPoly& pa, const WorkPoly& pb, const std::vector<MeshVertex>& verts, int maxVerts,
                   int& edgeA, int& edgeB) {
  if (pa.count + pb.count - 2 > maxVerts) return -1;
  edgeA = edgeB = -1;
  for (int i = 0; i < pa.count && edgeA < 0; ++i) {
    const uint16_t a0 = pa.verts[i], a1 = pa.verts[(i + 1) % pa.count];
    for (int j = 0; j < pb.count; ++j) {
      if (pb.verts[j] == a1 && pb.verts[(j + 1) % pb.count] == a0) { edgeA = i; edgeB = j; break; }
    }
  }
  if (edgeA < 0) return -1;
  const MeshVertex& beforeA = verts[pa.verts[(edgeA + pa.count - 1) % pa.count]];
  const MeshVertex& joinA = verts[pa.verts[edgeA]];
  const MeshVertex& afterA = verts[pb.verts[(edgeB + 2) % pb.count]];
  if (!leftOf(beforeA, joinA, afterA)) return -1;
  const MeshVertex& beforeB = verts[pb.verts[(edgeB + pb.count - 1) % pb.count]];
  const MeshVertex& joinB = verts[pb.verts[edgeB]];
  const MeshVertex& afterB = verts[pa.verts[(edgeA + 2) % pa.count]];
  if (!leftOf(beforeB, joinB, afterB)) return -1;
  const int64_t dx = joinA.x - joinB.x, dz = joinA.z - joinB.z;
  return dx * dx + dz * dz;
}

WorkPoly mergePolys(const WorkPoly& pa, const WorkPoly& pb, int edgeA, int edgeB) {
  WorkPoly merged;
  for (int k = 0; k < pa.count - 1; ++k) merged.verts[merged.count++] = pa.verts[(edgeA + 1 + k) % pa.count];
  for (int k = 0; k < pb.count - 1; ++k) merged.verts[merged.count++] = pb.verts[(edgeB + 1 + k) % pb.count];
  return merged;
}

/// Merges the polygons of one contour greedily, longest shared edge first.
void mergeConvex(std::vector<WorkPoly>& polys, const std::vector<MeshVertex>& verts, int maxVerts) {
  while (polys.size() > 1) {
    int64_t best = 0;
    size_t bestA = 0, bestB = 0;
    int bestEdgeA = 0, bestEdgeB = 0;
    for (size_t a = 0; a + 1 < polys.size(); ++a) {
      for (size_t b = a + 1; b < polys.size(); ++b) {
        int edgeA = 0, edgeB = 0;
        const int64_t value = mergeValue(polys[a], polys[b], verts, maxVerts, edgeA, edgeB);
        if (value > best) { best = value; bestA = a; bestB = b; bestEdgeA = edgeA; bestEdgeB = edgeB; }
      }
    }
    if (best <= 0) return;
    polys[bestA] = mergePolys(polys[bestA], polys[bestB], bestEdgeA, bestEdgeB);
    polys[bestB] = polys.back();
    polys.pop_back();
  }
}

// --- welding, adjacency, portals -------------------------------------------------------------

/// Welds vertices with equal x, z and heights within two cell heights (Recast's rule).
class VertexWelder {
 public:
  explicit VertexWelder(std::vector<MeshVertex>& verts) : verts_(verts) {}
  uint16_t add(const MeshVertex& v) {
    const uint64_t key = (uint64_t(uint32_t(v.x)) << 32) | uint32_t(v.z);
    std::vector<uint16_t>& bucket = buckets_[key];
    for (uint16_t index : bucket) {
      if (std::abs(verts_[index].y - v.y) <= 2) return index;
    }
    const auto index = static_cast<uint16_t>(verts_.size());
    verts_.push_back(v);
    bucket.push_back(index);
    return index;
  }

 private:
  std::vector<MeshVertex>& verts_;
  std::unordered_map<uint64_t, std::vector<uint16_t>> buckets_;
};

void linkNeighbours(PolyMesh& mesh) {
  struct EdgeUse { uint32_t poly; int edge; bool used; };
  std::unordered_map<uint64_t, std::vector<EdgeUse>> open;
  for (uint32_t p = 0; p < mesh.polys.size(); ++p) {
    const MeshPoly& poly = mesh.polys[p];
    for (int e = 0; e < poly.vertCount; ++e) {
      const uint16_t v0 = poly.verts[e], v1 = poly.verts[(e + 1) % poly.vertCount];
      // Look for the same edge running the other way in an earlier polygon.
      const uint64_t reverseKey = (uint64_t(v1) << 16) | v0;
      auto it = open.find(reverseKey);
      bool linked = false;
      if (it != open.end()) {
        for (EdgeUse& use : it->second) {
          if (use.used) continue;
          use.used = true;
          mesh.polys[use.poly].neighbours[use.edge] = edgeToPoly(p);
          mesh.polys[p].neighbours[e] = edgeToPoly(use.poly);
          linked = true;
          break;
        }
      }
      if (!linked) open[(uint64_t(v0) << 16) | v1].push_back({p, e, false});
    }
  }
}

void markPortals(PolyMesh& mesh, const CompactHeightfield& chf) {
  const int32_t minX = chf.borderCells, maxX = chf.width - chf.borderCells;
  const int32_t minZ = chf.borderCells, maxZ = chf.depth - chf.borderCells;
  for (MeshPoly& poly : mesh.polys) {
    for (int e = 0; e < poly.vertCount; ++e) {
      if (poly.neighbours[e] != kEdgeWall) continue;
      const MeshVertex& a = mesh.verts[poly.verts[e]];
      const MeshVertex& b = mesh.verts[poly.verts[(e + 1) % poly.vertCount]];
      if (a.x == minX && b.x == minX) poly.neighbours[e] = edgeToPortal(TileSide::NegX);
      else if (a.x == maxX && b.x == maxX) poly.neighbours[e] = edgeToPortal(TileSide::PosX);
      else if (a.z == minZ && b.z == minZ) poly.neighbours[e] = edgeToPortal(TileSide::NegZ);
      else if (a.z == maxZ && b.z == maxZ) poly.neighbours[e] = edgeToPortal(TileSide::PosZ);
    }
  }
}

/// Drops polygons with a vertex outside the tile proper and vertices no polygon uses.
void removeOutsideTile(PolyMesh& mesh, const CompactHeightfield& chf, std::vector<std::string>& warnings) {
  auto outside = [&](const MeshVertex& v) {
    return v.x < chf.borderCells || v.x > chf.width - chf.borderCells || v.z < chf.borderCells ||
           v.z > chf.depth - chf.borderCells;
  };
  const size_t before = mesh.polys.size();
  std::erase_if(mesh.polys, [&](const MeshPoly& poly) {
    for (int i = 0; i < poly.vertCount; ++i) {
      if (outside(mesh.verts[poly.verts[i]])) return true;
    }
    return false;
  });
  if (mesh.polys.size() != before) {
    warnings.push_back(std::to_string(before - mesh.polys.size()) + " polygons reached into the tile border, removed");
  }
  std::vector<int32_t> remap(mesh.verts.size(), -1);
  std::vector<MeshVertex> kept;
  for (MeshPoly& poly : mesh.polys) {
    for (int i = 0; i < poly.vertCount; ++i) {
      int32_t& to = remap[poly.verts[i]];
      if (to < 0) { to = int32_t(kept.size()); kept.push_back(mesh.verts[poly.verts[i]]); }
      poly.verts[i] = uint16_t(to);
    }
  }
  mesh.verts = std::move(kept);
}

}  // namespace

bool triangulatePolygon(const std::vector<MeshVertex>& polygon, std::vector<Triangle>& triangles) {
  if (polygon.size() < 3) return false;
  Ring ring{polygon, {}};
  for (size_t i = 0; i < polygon.size(); ++i) ring.order.push_back(uint16_t(i));
  std::vector<bool> ears(ring.size());
  for (size_t pos = 0; pos < ring.size(); ++pos) ears[pos] = isEar(ring, pos, false);
  while (ring.size() > 3) {
    size_t pos = shortestEar(ring, ears);
    if (pos == ring.size()) pos = shortestLooseEar(ring);
    if (pos == ring.size()) return false;
    const size_t removed = ring.next(pos);
    triangles.push_back({ring.order[pos], ring.order[removed], ring.order[ring.next(removed)]});
    ring.order.erase(ring.order.begin() + long(removed));
    ears.erase(ears.begin() + long(removed));
    if (removed < pos) --pos;  // the removed ear wrapped around position 0
    ears[ring.prev(pos)] = isEar(ring, ring.prev(pos), false);
    ears[pos] = isEar(ring, pos, false);
  }
  triangles.push_back({ring.order[0], ring.order[1], ring.order[2]});
  return true;
}

PolyMesh buildPolyMesh(const ContourSet& contours, const CompactHeightfield& chf, int32_t maxVertsPerPoly,
                       std::vector<std::string>& warnings) {
  PolyMesh mesh;
  VertexWelder welder(mesh.verts);
  const int maxVerts = std::clamp(int(maxVertsPerPoly), 3, kMaxVertsPerPoly);
  for (const Contour& contour : contours.contours) {
    std::vector<MeshVertex> polygon;
    for (const ContourVertex& v : contour.verts) polygon.push_back({v.x, v.y, v.z});
    std::vector<Triangle> triangles;
    if (!triangulatePolygon(polygon, triangles)) {
      ++mesh.triangulationFailures;
      warnings.push_back("region " + std::to_string(contour.region) + ": triangulation gave up with " +
                         std::to_string(triangles.size()) + " of " + std::to_string(polygon.size() - 2) +
                         " triangles");
    }
    if (mesh.verts.size() + polygon.size() > kMaxTileVerts) {
      warnings.push_back("region " + std::to_string(contour.region) + ": the tile's vertex limit (" +
                         std::to_string(kMaxTileVerts) + ") is reached, contour dropped; lower the tile size");
      continue;
    }
    std::vector<uint16_t> welded;
    for (const MeshVertex& v : polygon) welded.push_back(welder.add(v));
    std::vector<WorkPoly> polys;
    for (const Triangle& t : triangles) {
      WorkPoly p;
      p.verts = {welded[t[0]], welded[t[1]], welded[t[2]]};
      p.count = 3;
      if (p.verts[0] == p.verts[1] || p.verts[1] == p.verts[2] || p.verts[0] == p.verts[2]) continue;
      polys.push_back(p);
    }
    mergeConvex(polys, mesh.verts, maxVerts);
    for (const WorkPoly& p : polys) {
      MeshPoly out;
      for (int i = 0; i < p.count; ++i) out.verts[i] = p.verts[i];
      out.vertCount = uint8_t(p.count);
      out.area = contour.area;
      out.region = contour.region;
      mesh.polys.push_back(out);
    }
  }
  if (mesh.polys.size() > kMaxTilePolys) {
    warnings.push_back(std::to_string(mesh.polys.size() - kMaxTilePolys) + " polygons beyond the tile's limit (" +
                       std::to_string(kMaxTilePolys) + ") dropped; lower the tile size");
    mesh.polys.resize(kMaxTilePolys);
  }
  removeOutsideTile(mesh, chf, warnings);
  linkNeighbours(mesh);
  markPortals(mesh, chf);
  return mesh;
}

}  // namespace nav::bake
