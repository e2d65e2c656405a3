/// @file cut_links.cpp
/// Neighbour codes by exact vertex pairs (the runtime links internal neighbours over identical
/// edges only; the T-junction repair has made shared boundaries identical), and portal codes
/// carried over from the original edge an output edge lies on.

#include "cut_links.h"

#include <cmath>
#include <unordered_map>

namespace nav::dynamic::detail {

namespace {

constexpr uint16_t kMatchNeighbour = 0xffff;  // not a code: "find the polygon across"

uint64_t edgeKey(uint32_t a, uint32_t b) { return (uint64_t{a} << 32) | b; }

/// True when a and b both lie on the border line of `side` of the params' tile square.
bool onTileSide(const Vec3& a, const Vec3& b, int side, const CutParams& params) {
  const double maxX = double(params.tileMinX) + params.tileSizeM, maxZ = double(params.tileMinZ) + params.tileSizeM;
  auto near = [](double v, double line) { return std::fabs(v - line) <= kOnOriginalEdgeM; };
  switch (static_cast<TileSide>(side)) {
    case TileSide::PosX:
      return near(a.x, maxX) && near(b.x, maxX);
    case TileSide::PosZ:
      return near(a.z, maxZ) && near(b.z, maxZ);
    case TileSide::NegX:
      return near(a.x, params.tileMinX) && near(b.x, params.tileMinX);
    case TileSide::NegZ:
      return near(a.z, params.tileMinZ) && near(b.z, params.tileMinZ);
  }
  return false;
}

/// The code an edge a -> b of a polygon cut from `source` gets from the source's edges, or
/// kMatchNeighbour when it is to be matched.
uint16_t codeFromSource(const Vec3& a, const Vec3& b, const TileData& original, const Poly& source,
                        const CutParams& params) {
  for (int e = 0; e < source.vertCount; ++e) {
    const Vec3& s0 = original.verts[source.verts[e]];
    const Vec3& s1 = original.verts[source.verts[(e + 1) % source.vertCount]];
    double t = 0;
    if (distToSegmentXZ(s0, s1, a, t) > kOnOriginalEdgeM || distToSegmentXZ(s0, s1, b, t) > kOnOriginalEdgeM) continue;
    const uint16_t code = source.neighbours[e];
    if (code == kEdgeWall) return kEdgeWall;
    if (isPortal(code)) {
      return params.tileSizeM <= 0 || onTileSide(a, b, code & 0x3, params) ? code : kEdgeWall;
    }
    return kMatchNeighbour;
  }
  return kMatchNeighbour;
}

/// The first holder of each directed edge: polygon index << 8 | edge index.
std::unordered_map<uint64_t, uint32_t> directedEdges(const CutMesh& mesh) {
  std::unordered_map<uint64_t, uint32_t> holders;
  for (size_t p = 0; p < mesh.polys.size(); ++p) {
    const std::vector<uint32_t>& verts = mesh.polys[p].verts;
    for (size_t e = 0; e < verts.size(); ++e) {
      holders.emplace(edgeKey(verts[e], verts[(e + 1) % verts.size()]), static_cast<uint32_t>(p << 8 | e));
    }
  }
  return holders;
}

uint16_t matchNeighbour(const std::unordered_map<uint64_t, uint32_t>& holders, uint32_t a, uint32_t b, size_t p,
                        size_t e) {
  const auto self = holders.find(edgeKey(a, b));
  if (self == holders.end() || self->second != static_cast<uint32_t>(p << 8 | e)) return kEdgeWall;
  const auto across = holders.find(edgeKey(b, a));
  if (across == holders.end() || (across->second >> 8) == p) return kEdgeWall;
  return edgeToPoly(across->second >> 8);
}

/// Clears every internal code whose polygon across does not name this polygon back.
void makeSymmetric(const CutMesh& mesh, std::vector<std::vector<uint16_t>>& codes) {
  for (size_t p = 0; p < mesh.polys.size(); ++p) {
    const std::vector<uint32_t>& verts = mesh.polys[p].verts;
    for (size_t e = 0; e < verts.size(); ++e) {
      if (!isInternal(codes[p][e])) continue;
      const size_t q = codes[p][e] - 1u;
      const std::vector<uint32_t>& other = mesh.polys[q].verts;
      bool named = false;
      for (size_t f = 0; f < other.size(); ++f) {
        const bool sameEdge = other[f] == verts[(e + 1) % verts.size()] && other[(f + 1) % other.size()] == verts[e];
        named = named || (sameEdge && codes[q][f] == edgeToPoly(static_cast<uint32_t>(p)));
      }
      if (!named) codes[p][e] = kEdgeWall;
    }
  }
}

}  // namespace

std::vector<std::vector<uint16_t>> deriveNeighbours(const CutMesh& mesh, const TileData& original,
                                                    const CutParams& params) {
  const std::unordered_map<uint64_t, uint32_t> holders = directedEdges(mesh);
  std::vector<std::vector<uint16_t>> codes(mesh.polys.size());
  for (size_t p = 0; p < mesh.polys.size(); ++p) {
    const CutPoly& poly = mesh.polys[p];
    const size_t n = poly.verts.size();
    codes[p].resize(n);
    for (size_t e = 0; e < n; ++e) {
      const uint32_t a = poly.verts[e], b = poly.verts[(e + 1) % n];
      uint16_t code = codeFromSource(mesh.verts[a], mesh.verts[b], original, original.polys[poly.source], params);
      if (code == kMatchNeighbour) code = matchNeighbour(holders, a, b, p, e);
      codes[p][e] = code;
    }
  }
  makeSymmetric(mesh, codes);
  return codes;
}

}  // namespace nav::dynamic::detail
