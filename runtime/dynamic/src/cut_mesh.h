#pragma once
/// @file cut_mesh.h
/// Internal to nav::dynamic: the working mesh of a tile cut (docs/dynamic.md, "Cutting a tile")
/// and the tolerances every stage of the cut shares. Rings are polygons being clipped, in double
/// precision; a CutMesh is the output polygons over one welded vertex table.
///
/// Threading: plain data, owned by one cutTile call.

#include <cmath>
#include <cstdint>
#include <vector>

#include "nav/format/geometry.h"

namespace nav::dynamic::detail {

/// Points this close in XZ are one vertex (welding), metres, at least (see CutTolerances): the
/// same crossing computed from both sides of an edge differs by float rounding only; a larger
/// tolerance merges distinct crossings near a corner and dents a polygon.
inline constexpr double kWeldXZM = 1e-5;
/// A vertex this close to an edge in XZ lies on it (T-junction repair), metres, at least. Points
/// the cut computes on an edge lie within float rounding of it; a larger tolerance would splice
/// in vertices that lie beside an edge (a sliver's corner) and dent the polygon.
inline constexpr double kOnEdgeXZM = 2e-5;
/// A detail triangle edge this close to the polygon boundary lies on it (edge flags), metres.
inline constexpr double kOnBoundaryM = 1e-4;
/// An output edge this close to an original edge lies on it (portal and wall codes), metres.
inline constexpr double kOnOriginalEdgeM = 1e-3;
/// Pieces smaller than this are dropped, square metres.
inline constexpr double kMinPieceAreaM2 = 1e-6;
/// Pieces thinner than this (area over longest edge) are dropped, metres.
inline constexpr double kMinPieceWidthM = 2e-4;
/// Signed distances this small count as on the clipping line, metres.
inline constexpr double kClipOnLineM = 1e-9;
/// Most detail vertices of the source polygon kept inside one cut piece.
inline constexpr int kMaxPieceDetailVerts = 48;

/// The XZ tolerances of one cut: the floors above, or a few float steps of the tile's largest
/// coordinate where floats are coarser than that (far from the origin).
struct CutTolerances {
  double weldM = kWeldXZM;      ///< see kWeldXZM
  double onEdgeM = kOnEdgeXZM;  ///< see kOnEdgeXZM
};

/// The tolerances for a tile inside `bounds` (4 float steps of its largest |x| or |z| each).
inline CutTolerances tolerancesFor(const Aabb& bounds) {
  const float largest = std::fmax(std::fmax(std::fabs(bounds.min.x), std::fabs(bounds.max.x)),
                                  std::fmax(std::fabs(bounds.min.z), std::fabs(bounds.max.z)));
  const double step = double(std::nextafter(largest, 2 * largest + 1)) - double(largest);
  return CutTolerances{std::fmax(kWeldXZM, 4 * step), std::fmax(kOnEdgeXZM, 4 * step)};
}

/// A point of a ring being clipped; `original` is the tile vertex it copies, or -1.
struct CutPoint {
  double x = 0, y = 0, z = 0;  ///< position, metres
  int32_t original = -1;       ///< index into the input TileData::verts, -1 for a new point
};

/// A convex polygon being clipped, counter-clockwise in the (x, z) frame (positive area).
using Ring = std::vector<CutPoint>;

/// How an output polygon's detail mesh is made.
enum class DetailPlan : uint8_t {
  Copy,   ///< the source polygon's, unchanged (same vertex list)
  Remap,  ///< the source polygon's, with vertex slots renumbered (vertices were inserted)
  Fan,    ///< a new fan from a strict corner plus the source's detail vertices inside it
};

/// One output polygon over CutMesh::verts.
struct CutPoly {
  std::vector<uint32_t> verts;           ///< indices into CutMesh::verts, the source polygon's winding
  std::vector<int8_t> sourceSlot;        ///< per vertex: its slot in the source polygon, or -1
  uint32_t source = 0;                   ///< the input polygon it comes from
  DetailPlan detail = DetailPlan::Copy;  ///< how its detail mesh is made
  bool dirty = false;                    ///< its edges may hold new vertices (T-junction repair looks)
};

/// The output polygons of a cut over one vertex table (the input vertices first, same indices).
struct CutMesh {
  std::vector<Vec3> verts;     ///< input vertices, then new ones
  std::vector<CutPoly> polys;  ///< untouched polygons first, in input order, then pieces
};

/// Twice the signed XZ area of abc (> 0: c left of a->b with x right and z up).
template <class A, class B, class C>
double orientXZ(const A& a, const B& b, const C& c) {
  return (double(b.x) - double(a.x)) * (double(c.z) - double(a.z)) -
         (double(b.z) - double(a.z)) * (double(c.x) - double(a.x));
}

/// Twice the signed XZ area of a polygon given as points (shoelace).
template <class P>
double twiceAreaXZ(const std::vector<P>& ring) {
  double sum = 0;
  for (size_t i = 0, n = ring.size(); i < n; ++i) {
    const P& a = ring[i];
    const P& b = ring[(i + 1) % n];
    sum += double(a.x) * double(b.z) - double(b.x) * double(a.z);
  }
  return sum;
}

/// Distance in XZ from p to segment ab, and the parameter t of the closest point (0 at a).
template <class P, class Q>
double distToSegmentXZ(const P& a, const P& b, const Q& p, double& t) {
  const double dx = double(b.x) - double(a.x), dz = double(b.z) - double(a.z);
  const double lengthSq = dx * dx + dz * dz;
  t = lengthSq > 0 ? ((double(p.x) - double(a.x)) * dx + (double(p.z) - double(a.z)) * dz) / lengthSq : 0;
  t = std::fmax(0.0, std::fmin(1.0, t));
  const double ex = double(a.x) + dx * t - double(p.x), ez = double(a.z) + dz * t - double(p.z);
  return std::sqrt(ex * ex + ez * ez);
}

}  // namespace nav::dynamic::detail
