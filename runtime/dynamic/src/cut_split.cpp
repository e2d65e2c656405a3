/// @file cut_split.cpp
/// Splitting an oversized convex polygon: a diagonal between two vertices of a convex polygon
/// cuts it into two convex polygons. Each step cuts off a run of at most maxVerts consecutive
/// vertices, choosing of the runs of the longest usable length the one whose narrower side is the
/// widest (so neither side is a sliver or has zero or inside-out area, which a run of collinear
/// or all but collinear vertices would give), until what remains fits.

#include "cut_split.h"

#include <algorithm>
#include <cmath>

#include "nav/format/tile.h"

namespace nav::dynamic::detail {

namespace {

/// The width (area over longest edge, the closing diagonal included) of the run of `verts` from
/// i to j (inclusive, wrapping) closed by j -> i, its area taken with the polygon's `winding`;
/// -1 when that area is not positive (the run would be a zero-area or inside-out piece).
double runWidth(const CutMesh& mesh, const std::vector<uint32_t>& verts, size_t i, size_t j, double winding) {
  const size_t n = verts.size();
  double twiceArea = 0, longest = 0;
  for (size_t k = i;; k = (k + 1) % n) {
    const size_t next = k == j ? i : (k + 1) % n;
    const Vec3& a = mesh.verts[verts[k]];
    const Vec3& b = mesh.verts[verts[next]];
    twiceArea += double(a.x) * double(b.z) - double(b.x) * double(a.z);
    longest = std::max(longest, std::hypot(double(b.x) - a.x, double(b.z) - a.z));
    if (k == j) break;
  }
  const double area = 0.5 * twiceArea * winding;
  return area > kMinPieceAreaM2 ? area / longest : -1;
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

/// A diagonal: the run of `length` vertices from `start`, and the narrower side's width.
struct RunChoice {
  size_t start = 0, length = 0;
  double minWidthM = -1;
};

/// Cuts one run off `poly` (which keeps the rest) and returns it: the longest run whose two
/// sides are both wider than kMinPieceWidthM (the widest such), else the widest split with
/// positive area on both sides; false when there is none.
bool cutOneRun(const CutMesh& mesh, CutPoly& poly, int maxVerts, CutPoly& run) {
  const size_t n = poly.verts.size();
  std::vector<Vec3> points;
  for (uint32_t v : poly.verts) points.push_back(mesh.verts[v]);
  const double winding = twiceAreaXZ(points) >= 0 ? 1.0 : -1.0;
  RunChoice chosen, fallback;
  for (size_t length = size_t(maxVerts); length >= 3 && chosen.length == 0; --length) {
    RunChoice best;
    for (size_t i = 0; i < n; ++i) {
      const size_t j = (i + length - 1) % n;
      const double width =
          std::min(runWidth(mesh, poly.verts, i, j, winding), runWidth(mesh, poly.verts, j, i, winding));
      if (width > best.minWidthM) best = RunChoice{i, length, width};
    }
    if (best.minWidthM >= kMinPieceWidthM) chosen = best;
    if (best.minWidthM > fallback.minWidthM) fallback = best;
  }
  if (chosen.length == 0) chosen = fallback;
  if (chosen.minWidthM <= 0) return false;
  const size_t end = (chosen.start + chosen.length - 1) % n;
  run = takeRun(poly, chosen.start, end);
  CutPoly rest = takeRun(poly, end, chosen.start);
  poly = std::move(rest);
  return true;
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
