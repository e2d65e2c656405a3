/// @file cut_merge.cpp
/// Merging cut pieces: half-plane clipping leaves one piece per footprint edge, often thin
/// wedges. As in Recast's polygon merge (and the Hertel-Mehlhorn idea of removing inessential
/// diagonals), two convex polygons sharing an edge merge when the union is still convex and
/// small enough; the pair with the longest shared edge goes first.

#include "cut_merge.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace nav::dynamic::detail {

namespace {

/// A merge candidate: polygon p's edge e is polygon q's edge f, the other way round.
struct SharedEdge {
  size_t p = 0, e = 0, q = 0, f = 0;
  double lengthM = -1;
};

/// The union of p and q over p's edge e (= q's edge f): p from the edge's end round to its
/// start, then q's vertices between.
CutPoly united(const CutPoly& p, size_t e, const CutPoly& q, size_t f) {
  CutPoly out;
  out.source = p.source;
  out.detail = DetailPlan::Fan;
  out.dirty = p.dirty || q.dirty;
  const size_t n = p.verts.size(), m = q.verts.size();
  for (size_t k = 0; k < n; ++k) {
    const size_t i = (e + 1 + k) % n;
    out.verts.push_back(p.verts[i]);
    out.sourceSlot.push_back(p.sourceSlot[i]);
  }
  for (size_t k = 2; k < m; ++k) {
    const size_t j = (f + k) % m;
    out.verts.push_back(q.verts[j]);
    out.sourceSlot.push_back(q.sourceSlot[j]);
  }
  return out;
}

/// `merged` (the union over the edge a -> b) without a or b where it has become a straight
/// vertex that no other polygon uses (`uses` counts the polygons using each vertex before the
/// merge: 2 means only the pair).
CutPoly withoutStraightJunctions(const CutMesh& mesh, CutPoly merged, uint32_t a, uint32_t b,
                                 const std::vector<uint16_t>& uses) {
  for (const uint32_t junction : {a, b}) {
    const size_t n = merged.verts.size();
    if (uses[junction] != 2 || n <= 3) continue;
    const size_t i = size_t(std::find(merged.verts.begin(), merged.verts.end(), junction) - merged.verts.begin());
    const Vec3& prev = mesh.verts[merged.verts[(i + n - 1) % n]];
    const Vec3& next = mesh.verts[merged.verts[(i + 1) % n]];
    const double chord = std::hypot(double(next.x) - prev.x, double(next.z) - prev.z);
    if (std::fabs(orientXZ(prev, mesh.verts[junction], next)) > kOnEdgeXZM * chord) continue;
    merged.verts.erase(merged.verts.begin() + long(i));
    merged.sourceSlot.erase(merged.sourceSlot.begin() + long(i));
  }
  return merged;
}

/// True when every vertex of the polygon turns the polygon's way (collinear allowed) and none
/// repeats (two polygons sharing a run of edges do not merge over one of them).
bool convexPoly(const CutMesh& mesh, const CutPoly& poly, double winding) {
  const size_t n = poly.verts.size();
  for (size_t i = 0; i < n; ++i) {
    if (std::find(poly.verts.begin() + long(i) + 1, poly.verts.end(), poly.verts[i]) != poly.verts.end()) return false;
  }
  for (size_t i = 0; i < n; ++i) {
    const Vec3& a = mesh.verts[poly.verts[(i + n - 1) % n]];
    const Vec3& b = mesh.verts[poly.verts[i]];
    const Vec3& c = mesh.verts[poly.verts[(i + 1) % n]];
    const double chord = std::hypot(double(c.x) - a.x, double(c.z) - a.z);
    if (winding * orientXZ(a, b, c) < -kOnEdgeXZM * chord) return false;
  }
  return true;
}

double polyWinding(const CutMesh& mesh, const CutPoly& poly) {
  std::vector<Vec3> points;
  for (uint32_t v : poly.verts) points.push_back(mesh.verts[v]);
  return twiceAreaXZ(points) >= 0 ? 1.0 : -1.0;
}

/// Of the polygons `group` (one source's Fan polygons), the mergeable pair with the longest
/// shared edge (ties: the first found), or lengthM < 0; `merged` is their union.
SharedEdge bestMerge(const CutMesh& mesh, const std::vector<size_t>& group, const std::vector<uint16_t>& uses,
                     int maxVerts, CutPoly& merged) {
  std::map<std::pair<uint32_t, uint32_t>, std::pair<size_t, size_t>> edges;  // (a, b) -> (poly, edge)
  SharedEdge best;
  for (const size_t p : group) {
    const CutPoly& poly = mesh.polys[p];
    const size_t n = poly.verts.size();
    for (size_t e = 0; e < n; ++e) {
      const uint32_t a = poly.verts[e], b = poly.verts[(e + 1) % n];
      const auto across = edges.find({b, a});
      if (across == edges.end()) {
        edges.emplace(std::pair{a, b}, std::pair{p, e});
        continue;
      }
      const auto [q, f] = across->second;
      const double lengthM =
          std::hypot(double(mesh.verts[b].x) - mesh.verts[a].x, double(mesh.verts[b].z) - mesh.verts[a].z);
      if (lengthM <= best.lengthM) continue;
      CutPoly candidate = withoutStraightJunctions(mesh, united(poly, e, mesh.polys[q], f), a, b, uses);
      if (candidate.verts.size() > size_t(maxVerts) || !convexPoly(mesh, candidate, polyWinding(mesh, poly))) continue;
      best = SharedEdge{p, e, q, f, lengthM};
      merged = std::move(candidate);
    }
  }
  return best;
}

/// Merges within one group until no pair merges; merged-away polygons are marked in `removed`.
void mergeGroup(CutMesh& mesh, std::vector<size_t> group, int maxVerts, std::vector<uint16_t>& uses,
                std::vector<uint8_t>& removed) {
  CutPoly merged;
  for (SharedEdge pair = bestMerge(mesh, group, uses, maxVerts, merged); pair.lengthM >= 0;
       pair = bestMerge(mesh, group, uses, maxVerts, merged)) {
    for (uint32_t v : mesh.polys[pair.p].verts) --uses[v];
    for (uint32_t v : mesh.polys[pair.q].verts) --uses[v];
    for (uint32_t v : merged.verts) ++uses[v];
    mesh.polys[pair.q] = std::move(merged);
    removed[pair.p] = 1;
    std::erase(group, pair.p);
  }
}

}  // namespace

void mergePieces(CutMesh& mesh, int maxVerts) {
  std::map<uint32_t, std::vector<size_t>> groups;  // source -> its Fan polygons, in order
  for (size_t p = 0; p < mesh.polys.size(); ++p) {
    if (mesh.polys[p].detail == DetailPlan::Fan) groups[mesh.polys[p].source].push_back(p);
  }
  std::vector<uint16_t> uses(mesh.verts.size(), 0);
  for (const CutPoly& poly : mesh.polys) {
    for (uint32_t v : poly.verts) ++uses[v];
  }
  std::vector<uint8_t> removed(mesh.polys.size(), 0);
  for (auto& [source, group] : groups) {
    if (group.size() > 1) mergeGroup(mesh, std::move(group), maxVerts, uses, removed);
  }
  size_t kept = 0;
  for (size_t p = 0; p < mesh.polys.size(); ++p) {
    if (removed[p]) continue;
    if (kept != p) mesh.polys[kept] = std::move(mesh.polys[p]);
    ++kept;
  }
  mesh.polys.resize(kept);
}

}  // namespace nav::dynamic::detail
