/// @file cut_split.cpp
/// Splitting an oversized convex polygon: a diagonal between two vertices of a convex polygon
/// cuts it into two convex polygons. Each step cuts off a run of at most maxVerts consecutive
/// vertices, choosing of the runs of the longest usable length the one whose smaller side is the
/// largest (so neither side has zero area, which a run of collinear vertices would give), until
/// what remains fits.

#include "cut_split.h"

#include <algorithm>
#include <cmath>

#include "nav/format/tile.h"

namespace nav::dynamic::detail {

namespace {

/// |area| of the run of `poly`'s vertices from i to j (inclusive, wrapping), closed by j -> i.
double runArea(const CutMesh& mesh, const std::vector<uint32_t>& verts, size_t i, size_t j) {
  const size_t n = verts.size();
  double sum = 0;
  for (size_t k = i;; k = (k + 1) % n) {
    const size_t next = k == j ? i : (k + 1) % n;
    const Vec3& a = mesh.verts[verts[k]];
    const Vec3& b = mesh.verts[verts[next]];
    sum += double(a.x) * double(b.z) - double(b.x) * double(a.z);
    if (k == j) break;
  }
  return std::fabs(sum) * 0.5;
}

CutPoly takeRun(const CutPoly& poly, size_t i, size_t j) {
  CutPoly piece;
  piece.source = poly.source;
  piece.detail = DetailPlan::Fan;
  piece.dirty = poly.dirty;
  for (size_t k = i;; k = (k + 1) % poly.verts.size()) {
    piece.verts.push_back(poly.verts[k]);
    piece.sourceSlot.push_back(poly.sourceSlot[k]);
    if (k == j) break;
  }
  return piece;
}

/// Cuts one run off `poly` (which keeps the rest) and returns it; false when no diagonal has
/// positive area on both sides.
bool cutOneRun(const CutMesh& mesh, CutPoly& poly, int maxVerts, CutPoly& run) {
  const size_t n = poly.verts.size();
  for (size_t length = size_t(maxVerts); length >= 3; --length) {
    double bestMin = kMinPieceAreaM2;
    size_t bestStart = n;
    for (size_t i = 0; i < n; ++i) {
      const size_t j = (i + length - 1) % n;
      const double smaller = std::min(runArea(mesh, poly.verts, i, j), runArea(mesh, poly.verts, j, i));
      if (smaller > bestMin) {
        bestMin = smaller;
        bestStart = i;
      }
    }
    if (bestStart == n) continue;
    const size_t end = (bestStart + length - 1) % n;
    run = takeRun(poly, bestStart, end);
    CutPoly rest = takeRun(poly, end, bestStart);
    poly = std::move(rest);
    return true;
  }
  return false;
}

}  // namespace

void splitOversized(CutMesh& mesh, int maxVerts) {
  const size_t inputCount = mesh.polys.size();
  for (size_t p = 0; p < inputCount; ++p) {
    const bool changed = mesh.polys[p].detail != DetailPlan::Copy;
    const size_t limit = changed ? size_t(maxVerts) : size_t(kMaxVertsPerPoly);
    if (mesh.polys[p].verts.size() <= limit) continue;
    CutPoly rest = mesh.polys[p];
    std::vector<CutPoly> runs;
    while (rest.verts.size() > limit) {
      CutPoly run;
      if (!cutOneRun(mesh, rest, int(limit), run)) break;
      runs.push_back(std::move(run));
    }
    if (rest.verts.size() > limit) {  // no diagonal has area on both sides: nothing left to keep
      rest.verts.clear();
      rest.sourceSlot.clear();
    }
    rest.detail = DetailPlan::Fan;
    mesh.polys[p] = std::move(runs.empty() ? rest : runs.front());
    for (size_t r = 1; r < runs.size(); ++r) mesh.polys.push_back(std::move(runs[r]));
    if (!runs.empty()) mesh.polys.push_back(std::move(rest));
  }
  std::erase_if(mesh.polys, [](const CutPoly& poly) { return poly.verts.size() < 3; });
}

}  // namespace nav::dynamic::detail
