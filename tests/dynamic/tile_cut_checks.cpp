/// @file tile_cut_checks.cpp
/// The checks every tile-cut test makes on a cut tile, and footprint builders.

#include "tile_cut_checks.h"

#include <algorithm>
#include <cmath>

namespace nav::test {

namespace {

double orient(const Vec3& a, const Vec3& b, const Vec3& c) {
  return (double(b.x) - a.x) * (double(c.z) - a.z) - (double(b.z) - a.z) * (double(c.x) - a.x);
}

/// +1 when the outline is counter-clockwise in the (x, z) frame.
double outlineSign(const std::vector<Vec3>& outline) {
  double sum = 0;
  for (size_t i = 0; i < outline.size(); ++i) {
    const Vec3& a = outline[i];
    const Vec3& b = outline[(i + 1) % outline.size()];
    sum += double(a.x) * b.z - double(b.x) * a.z;
  }
  return sum >= 0 ? 1.0 : -1.0;
}

/// How far float rounding may move a vertex of `tile` off a line through its neighbours, metres.
double roundingM(const TileData& tile) {
  const float largest = std::max({std::fabs(tile.bounds.min.x), std::fabs(tile.bounds.max.x),
                                  std::fabs(tile.bounds.min.z), std::fabs(tile.bounds.max.z)});
  return std::max(2e-5, 8 * (double(std::nextafter(largest, 2 * largest + 1)) - largest));
}

std::string convexProblem(const TileData& tile, size_t p, int winding) {
  const Poly& poly = tile.polys[p];
  if (twiceAreaXZ(tile, poly) * winding <= 0) return "polygon " + std::to_string(p) + " winds the wrong way";
  for (int i = 0; i < poly.vertCount; ++i) {
    const Vec3& a = tile.verts[poly.verts[i]];
    const Vec3& b = tile.verts[poly.verts[(i + 1) % poly.vertCount]];
    const Vec3& c = tile.verts[poly.verts[(i + 2) % poly.vertCount]];
    // b may lie inside the chord a-c by float rounding only (vertices are floats: ~4e-6 m at
    // 50 m, ~5e-4 m at 5 km).
    const double chord = std::hypot(double(c.x) - a.x, double(c.z) - a.z);
    if (orient(a, b, c) * winding < -roundingM(tile) * chord) return "polygon " + std::to_string(p) + " is not convex";
  }
  return "";
}

/// Internal codes name a polygon that names this one back over the same two vertices.
std::string neighbourProblem(const TileData& tile, size_t p) {
  const Poly& poly = tile.polys[p];
  for (int e = 0; e < poly.vertCount; ++e) {
    const uint16_t code = poly.neighbours[e];
    if (!isInternal(code)) continue;
    const Poly& other = tile.polys[code - 1u];
    const uint16_t a = poly.verts[e], b = poly.verts[(e + 1) % poly.vertCount];
    bool back = false;
    for (int f = 0; f < other.vertCount; ++f) {
      back = back || (other.verts[f] == b && other.verts[(f + 1) % other.vertCount] == a &&
                      other.neighbours[f] == edgeToPoly(static_cast<uint32_t>(p)));
    }
    if (!back)
      return "polygon " + std::to_string(p) + " edge " + std::to_string(e) +
             " names a polygon that does not name it back";
  }
  return "";
}

bool onSide(const Vec3& v, int side, const dynamic::CutParams& params) {
  const float maxX = params.tileMinX + params.tileSizeM, maxZ = params.tileMinZ + params.tileSizeM;
  constexpr float kTolM = 2e-3f;
  if (side == 0) return std::fabs(v.x - maxX) < kTolM;
  if (side == 1) return std::fabs(v.z - maxZ) < kTolM;
  if (side == 2) return std::fabs(v.x - params.tileMinX) < kTolM;
  return std::fabs(v.z - params.tileMinZ) < kTolM;
}

std::string portalProblem(const TileData& tile, size_t p, const dynamic::CutParams& params) {
  const Poly& poly = tile.polys[p];
  for (int e = 0; e < poly.vertCount; ++e) {
    if (!isPortal(poly.neighbours[e])) continue;
    const int side = poly.neighbours[e] & 0x3;
    if (!onSide(tile.verts[poly.verts[e]], side, params) ||
        !onSide(tile.verts[poly.verts[(e + 1) % poly.vertCount]], side, params)) {
      return "polygon " + std::to_string(p) + " edge " + std::to_string(e) + " is a portal off the tile border";
    }
  }
  return "";
}

const Vec3& detailPoint(const TileData& tile, const Poly& poly, const DetailSubMesh& sub, uint8_t k) {
  return k < poly.vertCount ? tile.verts[poly.verts[k]] : tile.detailVerts[sub.vertBase + k - poly.vertCount];
}

double distToSegment(const Vec3& a, const Vec3& b, double px, double pz) {
  const double dx = double(b.x) - a.x, dz = double(b.z) - a.z, lengthSq = dx * dx + dz * dz;
  const double t = lengthSq > 0 ? std::clamp(((px - a.x) * dx + (pz - a.z) * dz) / lengthSq, 0.0, 1.0) : 0.0;
  return std::hypot(a.x + dx * t - px, a.z + dz * t - pz);
}

/// True when the segment a-b runs along the polygon boundary (its quarter points lie within
/// `toleranceM` of edges).
bool onPolyBoundary(const TileData& tile, const Poly& poly, const Vec3& a, const Vec3& b, double toleranceM) {
  for (const double t : {0.25, 0.5, 0.75}) {
    const double px = a.x + (double(b.x) - a.x) * t, pz = a.z + (double(b.z) - a.z) * t;
    bool onEdge = false;
    for (int e = 0; e < poly.vertCount && !onEdge; ++e) {
      onEdge = distToSegment(tile.verts[poly.verts[e]], tile.verts[poly.verts[(e + 1) % poly.vertCount]], px, pz) <
               toleranceM;
    }
    if (!onEdge) return false;
  }
  return true;
}

/// The detail triangles cover the polygon (their areas add up to its area, each has its
/// winding) and their edge flags mark exactly the edges on the polygon boundary.
std::string detailProblem(const TileData& tile, size_t p) {
  if (tile.detailMeshes.empty()) return "";
  const Poly& poly = tile.polys[p];
  const DetailSubMesh& sub = tile.detailMeshes[p];
  const double polyArea = twiceAreaXZ(tile, poly);
  double sum = 0;
  for (uint32_t t = sub.triBase; t < sub.triBase + sub.triCount; ++t) {
    const DetailTri& tri = tile.detailTris[t];
    const Vec3* v[3] = {&detailPoint(tile, poly, sub, tri.v[0]), &detailPoint(tile, poly, sub, tri.v[1]),
                        &detailPoint(tile, poly, sub, tri.v[2])};
    const double area = orient(*v[0], *v[1], *v[2]);
    double longest = 0;
    for (int e = 0; e < 3; ++e)
      longest = std::max(longest, std::hypot(double(v[(e + 1) % 3]->x) - v[e]->x, double(v[(e + 1) % 3]->z) - v[e]->z));
    if (area * (polyArea > 0 ? 1 : -1) < -1e-4 * longest)
      return "detail mesh " + std::to_string(p) + " has a triangle of the wrong winding";
    sum += area;
    for (int e = 0; e < 3; ++e) {
      const bool flagged = (tri.edgeFlags >> e) & 1;
      // The baker's detail vertices on a boundary edge may lie a few cm off it (its height
      // samples are cells); the cut's own lie on it.
      const bool wrong = flagged ? !onPolyBoundary(tile, poly, *v[e], *v[(e + 1) % 3], 0.05)
                                 : onPolyBoundary(tile, poly, *v[e], *v[(e + 1) % 3], 1e-4);
      if (wrong) {
        return "detail mesh " + std::to_string(p) + " triangle " + std::to_string(t) + " has a wrong edge flag (" +
               (flagged ? "set" : "clear") + ")";
      }
    }
  }
  double perimeter = 0;
  for (int e = 0; e < poly.vertCount; ++e) {
    const Vec3& a = tile.verts[poly.verts[e]];
    const Vec3& b = tile.verts[poly.verts[(e + 1) % poly.vertCount]];
    perimeter += std::hypot(double(b.x) - a.x, double(b.z) - a.z);
  }
  // Baked triangles follow the polygon within a cell; far from the origin rounding adds a strip.
  if (std::fabs(sum - polyArea) > 1e-3 * std::max(1.0, std::fabs(polyArea)) + 4 * roundingM(tile) * perimeter) {
    return "detail mesh " + std::to_string(p) + " covers " + std::to_string(sum / 2) + " m2 of " +
           std::to_string(polyArea / 2);
  }
  return "";
}

}  // namespace

double twiceAreaXZ(const TileData& tile, const Poly& poly) {
  double sum = 0;
  for (int i = 0; i < poly.vertCount; ++i) {
    const Vec3& a = tile.verts[poly.verts[i]];
    const Vec3& b = tile.verts[poly.verts[(i + 1) % poly.vertCount]];
    sum += double(a.x) * b.z - double(b.x) * a.z;
  }
  return sum;
}

Vec3 centroidXZ(const TileData& tile, const Poly& poly) {
  double cx = 0, cz = 0, y = 0, area = 0;
  const Vec3& o = tile.verts[poly.verts[0]];
  for (int i = 1; i + 1 < poly.vertCount; ++i) {
    const Vec3& b = tile.verts[poly.verts[i]];
    const Vec3& c = tile.verts[poly.verts[i + 1]];
    const double a = orient(o, b, c);
    cx += a * (double(o.x) + b.x + c.x) / 3;
    cz += a * (double(o.z) + b.z + c.z) / 3;
    area += a;
  }
  for (int i = 0; i < poly.vertCount; ++i) y += tile.verts[poly.verts[i]].y;
  return Vec3{float(cx / area), float(y / poly.vertCount), float(cz / area)};
}

bool insideOutline(const std::vector<Vec3>& outline, const Vec3& p, double marginM) {
  const double sign = outlineSign(outline);
  for (size_t i = 0; i < outline.size(); ++i) {
    const Vec3& a = outline[i];
    const Vec3& b = outline[(i + 1) % outline.size()];
    if (sign * orient(a, b, p) / std::hypot(double(b.x) - a.x, double(b.z) - a.z) <= marginM) return false;
  }
  return true;
}

bool segmentCrossesOutline(const std::vector<Vec3>& outline, const Vec3& a, const Vec3& b, double marginM) {
  // Cyrus-Beck: clip the segment's parameter range by each shrunk edge's half-plane.
  const double sign = outlineSign(outline);
  double t0 = 0, t1 = 1;
  for (size_t i = 0; i < outline.size(); ++i) {
    const Vec3& p = outline[i];
    const Vec3& q = outline[(i + 1) % outline.size()];
    const double length = std::hypot(double(q.x) - p.x, double(q.z) - p.z);
    const double da = sign * orient(p, q, a) / length - marginM, db = sign * orient(p, q, b) / length - marginM;
    if (da <= 0 && db <= 0) return false;
    if (da < 0) t0 = std::max(t0, da / (da - db));
    if (db < 0) t1 = std::min(t1, da / (da - db));
    if (t0 >= t1) return false;
  }
  return true;
}

std::string cutTileProblem(const TileData& tile, std::span<const dynamic::Footprint> footprints,
                           const dynamic::CutParams& params, int winding) {
  if (Status s = validateTile(tile); !s.ok()) return "validation: " + s.error().message;
  for (size_t p = 0; p < tile.polys.size(); ++p) {
    for (const std::string& problem : {convexProblem(tile, p, winding), neighbourProblem(tile, p),
                                       portalProblem(tile, p, params), detailProblem(tile, p)}) {
      if (!problem.empty()) return problem;
    }
    const Vec3 centre = centroidXZ(tile, tile.polys[p]);
    for (size_t f = 0; f < footprints.size(); ++f) {
      const bool inHeight = centre.y >= footprints[f].minYM && centre.y <= footprints[f].maxYM;
      if (inHeight && insideOutline(footprints[f].outline, centre, 1e-3)) {
        return "polygon " + std::to_string(p) + "'s centroid lies inside footprint " + std::to_string(f);
      }
    }
  }
  return "";
}

dynamic::Footprint boxFootprint(float cx, float cz, float hx, float hz, float angleRad, float minYM, float maxYM) {
  dynamic::Footprint f;
  const float c = std::cos(angleRad), s = std::sin(angleRad);
  const float corners[4][2] = {{-hx, -hz}, {hx, -hz}, {hx, hz}, {-hx, hz}};
  for (const auto& k : corners) f.outline.push_back(Vec3{cx + c * k[0] - s * k[1], 0, cz + s * k[0] + c * k[1]});
  f.minYM = minYM;
  f.maxYM = maxYM;
  return f;
}

dynamic::Footprint ngonFootprint(float cx, float cz, float r, int n, float minYM, float maxYM) {
  dynamic::Footprint f;
  for (int i = 0; i < n; ++i) {
    const double angle = 2 * M_PI * i / n;
    f.outline.push_back(Vec3{cx + r * float(std::cos(angle)), 0, cz + r * float(std::sin(angle))});
  }
  f.minYM = minYM;
  f.maxYM = maxYM;
  return f;
}

double outlineArea(const dynamic::Footprint& footprint) {
  double sum = 0;
  for (size_t i = 0; i < footprint.outline.size(); ++i) {
    const Vec3& a = footprint.outline[i];
    const Vec3& b = footprint.outline[(i + 1) % footprint.outline.size()];
    sum += double(a.x) * b.z - double(b.x) * a.z;
  }
  return std::fabs(sum) * 0.5;
}

}  // namespace nav::test
