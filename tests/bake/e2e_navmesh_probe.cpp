/// @file e2e_navmesh_probe.cpp
/// Point location (point in convex polygon on XZ, height from the detail triangles) and
/// breadth-first reachability over neighbour codes and cross-tile portals.

#include "e2e_navmesh_probe.h"

#include <cmath>
#include <deque>
#include <map>
#include <set>
#include <utility>

namespace nav::test {

namespace {

constexpr float kOnLineToleranceM = 0.02f;   // portal edges on the same tile boundary line
constexpr float kMinOverlapM = 0.01f;        // portal edges must share more than this length
constexpr float kInsideToleranceM = 1e-4f;   // point-in-triangle slack, metres

/// Twice the signed XZ area of triangle (a, b, p).
float crossXZ(const Vec3& a, const Vec3& b, float px, float pz) {
  return (b.x - a.x) * (pz - a.z) - (b.z - a.z) * (px - a.x);
}

/// Height at (x, z) on triangle abc when (x, z) is inside it (either winding).
std::optional<float> heightOnTriangle(const Vec3& a, const Vec3& b, const Vec3& c, float x, float z) {
  const float area = crossXZ(a, b, c.x, c.z);
  if (std::fabs(area) < 1e-12f) return std::nullopt;
  const float wa = crossXZ(b, c, x, z) / area;
  const float wb = crossXZ(c, a, x, z) / area;
  const float wc = 1.0f - wa - wb;
  const float slack = kInsideToleranceM;
  if (wa < -slack || wb < -slack || wc < -slack) return std::nullopt;
  return wa * a.y + wb * b.y + wc * c.y;
}

const Vec3& polyVertex(const TileData& tile, const Poly& poly, int i) { return tile.verts[poly.verts[i]]; }

/// Vertex `index` of a detail triangle of polygon `polyIndex` (see DetailTri).
const Vec3& detailVertex(const TileData& tile, int polyIndex, uint8_t index) {
  const Poly& poly = tile.polys[polyIndex];
  if (index < poly.vertCount) return polyVertex(tile, poly, index);
  return tile.detailVerts[tile.detailMeshes[polyIndex].vertBase + index - poly.vertCount];
}

std::optional<float> heightFromDetail(const TileData& tile, int polyIndex, float x, float z) {
  const DetailSubMesh& sub = tile.detailMeshes[polyIndex];
  for (uint32_t t = sub.triBase; t < sub.triBase + sub.triCount; ++t) {
    const DetailTri& tri = tile.detailTris[t];
    if (auto h = heightOnTriangle(detailVertex(tile, polyIndex, tri.v[0]), detailVertex(tile, polyIndex, tri.v[1]),
                                  detailVertex(tile, polyIndex, tri.v[2]), x, z))
      return h;
  }
  return std::nullopt;
}

std::optional<float> heightFromPolygonFan(const TileData& tile, const Poly& poly, float x, float z) {
  for (int i = 1; i + 1 < poly.vertCount; ++i) {
    if (auto h = heightOnTriangle(polyVertex(tile, poly, 0), polyVertex(tile, poly, i), polyVertex(tile, poly, i + 1), x, z))
      return h;
  }
  return std::nullopt;
}

/// Grid step of a tile side: PosX, PosZ, NegX, NegZ.
std::pair<int, int> sideOffset(int side) {
  static constexpr int kDx[4] = {1, 0, -1, 0};
  static constexpr int kDz[4] = {0, 1, 0, -1};
  return {kDx[side & 3], kDz[side & 3]};
}

struct Segment {
  Vec3 a, b;
};

Segment edgeOf(const TileData& tile, const Poly& poly, int edge) {
  return {polyVertex(tile, poly, edge), polyVertex(tile, poly, (edge + 1) % poly.vertCount)};
}

/// Height of the segment at `along` (z for an x-side, x for a z-side).
float heightAlong(const Segment& s, bool xSide, float along) {
  const float s0 = xSide ? s.a.z : s.a.x;
  const float s1 = xSide ? s.b.z : s.b.x;
  if (std::fabs(s1 - s0) < 1e-6f) return 0.5f * (s.a.y + s.b.y);
  const float t = (along - s0) / (s1 - s0);
  return s.a.y + t * (s.b.y - s.a.y);
}

/// True when two portal segments on opposite sides of a shared boundary overlap and meet in height.
bool portalsMeet(const Segment& p, const Segment& q, bool xSide, float maxStepM) {
  const float lineP = xSide ? p.a.x : p.a.z;
  const float lineQ = xSide ? q.a.x : q.a.z;
  if (std::fabs(lineP - lineQ) > kOnLineToleranceM) return false;
  auto interval = [xSide](const Segment& s) {
    const float u = xSide ? s.a.z : s.a.x;
    const float v = xSide ? s.b.z : s.b.x;
    return std::pair(std::min(u, v), std::max(u, v));
  };
  const auto [pLo, pHi] = interval(p);
  const auto [qLo, qHi] = interval(q);
  const float lo = std::max(pLo, qLo);
  const float hi = std::min(pHi, qHi);
  if (hi - lo <= kMinOverlapM) return false;
  const float mid = 0.5f * (lo + hi);
  return std::fabs(heightAlong(p, xSide, mid) - heightAlong(q, xSide, mid)) <= maxStepM;
}

class Neighbours {
 public:
  explicit Neighbours(const ProbeMesh& mesh) : mesh_(mesh) {
    for (size_t t = 0; t < mesh.tiles.size(); ++t) byCoord_[{mesh.tiles[t].x, mesh.tiles[t].z}].push_back(int32_t(t));
    maxStepM_ = std::max(0.5f, mesh.header.config.agentClimbM + 2 * mesh.header.config.cellHeightM);
  }

  std::vector<ProbePoly> of(ProbePoly ref) const {
    std::vector<ProbePoly> out;
    const TileData& tile = mesh_.tiles[ref.tile];
    const Poly& poly = tile.polys[ref.poly];
    for (int e = 0; e < poly.vertCount; ++e) {
      const uint16_t code = poly.neighbours[e];
      if (isInternal(code)) out.push_back({ref.tile, int32_t(code - 1)});
      if (isPortal(code)) addPortalNeighbours(tile, edgeOf(tile, poly, e), code & 0x7fff, out);
    }
    return out;
  }

 private:
  void addPortalNeighbours(const TileData& tile, const Segment& edge, int side, std::vector<ProbePoly>& out) const {
    const auto [dx, dz] = sideOffset(side);
    const auto it = byCoord_.find({tile.x + dx, tile.z + dz});
    if (it == byCoord_.end()) return;
    const int opposite = (side + 2) & 3;
    const bool xSide = (side == int(TileSide::PosX) || side == int(TileSide::NegX));
    for (int32_t other : it->second) {
      const TileData& neighbour = mesh_.tiles[other];
      for (size_t q = 0; q < neighbour.polys.size(); ++q) {
        const Poly& poly = neighbour.polys[q];
        for (int e = 0; e < poly.vertCount; ++e) {
          const uint16_t code = poly.neighbours[e];
          if (!isPortal(code) || (code & 0x7fff) != opposite) continue;
          if (portalsMeet(edge, edgeOf(neighbour, poly, e), xSide, maxStepM_)) {
            out.push_back({other, int32_t(q)});
            break;
          }
        }
      }
    }
  }

  const ProbeMesh& mesh_;
  std::map<std::pair<int32_t, int32_t>, std::vector<int32_t>> byCoord_;
  float maxStepM_ = 0.5f;
};

}  // namespace

Result<ProbeMesh> loadProbeMesh(std::vector<uint8_t> navBytes) {
  Result<NavFile> file = parseNavFile(std::move(navBytes));
  if (!file.ok()) return file.error();
  ProbeMesh mesh;
  mesh.header = file.value().header;
  for (size_t i = 0; i < file.value().tiles.size(); ++i) {
    Result<TileData> tile = file.value().loadTile(i);
    if (!tile.ok()) return tile.error();
    mesh.tiles.push_back(std::move(tile).value());
  }
  return mesh;
}

Result<ProbeMesh> loadProbeMesh(const std::filesystem::path& navPath) {
  Result<std::vector<uint8_t>> bytes = readFileBytes(navPath);
  if (!bytes.ok()) return bytes.error();
  return loadProbeMesh(std::move(bytes).value());
}

std::optional<float> surfaceHeightAt(const ProbeMesh& mesh, ProbePoly ref, float x, float z) {
  const TileData& tile = mesh.tiles[ref.tile];
  const Poly& poly = tile.polys[ref.poly];
  const std::optional<float> flat = heightFromPolygonFan(tile, poly, x, z);
  if (!flat) return std::nullopt;  // outside the polygon's outline
  if (size_t(ref.poly) < tile.detailMeshes.size() && tile.detailMeshes[ref.poly].triCount > 0) {
    if (auto detailed = heightFromDetail(tile, ref.poly, x, z)) return detailed;
  }
  return flat;
}

std::optional<ProbePoly> polygonAt(const ProbeMesh& mesh, const Vec3& p, float maxHeightDiffM) {
  std::optional<ProbePoly> best;
  float bestDiff = maxHeightDiffM;
  for (size_t t = 0; t < mesh.tiles.size(); ++t) {
    for (size_t i = 0; i < mesh.tiles[t].polys.size(); ++i) {
      const ProbePoly ref{int32_t(t), int32_t(i)};
      const std::optional<float> h = surfaceHeightAt(mesh, ref, p.x, p.z);
      if (h && std::fabs(*h - p.y) <= bestDiff) {
        bestDiff = std::fabs(*h - p.y);
        best = ref;
      }
    }
  }
  return best;
}

std::vector<ProbePoly> reachableFrom(const ProbeMesh& mesh, ProbePoly start) {
  const Neighbours neighbours(mesh);
  std::set<std::pair<int32_t, int32_t>> seen{{start.tile, start.poly}};
  std::deque<ProbePoly> open{start};
  std::vector<ProbePoly> reached;
  while (!open.empty()) {
    const ProbePoly current = open.front();
    open.pop_front();
    reached.push_back(current);
    for (const ProbePoly& next : neighbours.of(current)) {
      if (seen.insert({next.tile, next.poly}).second) open.push_back(next);
    }
  }
  return reached;
}

bool connected(const ProbeMesh& mesh, const Vec3& a, const Vec3& b) {
  const std::optional<ProbePoly> from = polygonAt(mesh, a);
  const std::optional<ProbePoly> to = polygonAt(mesh, b);
  if (!from || !to) return false;
  for (const ProbePoly& reached : reachableFrom(mesh, *from)) {
    if (reached == *to) return true;
  }
  return false;
}

uint8_t areaOf(const ProbeMesh& mesh, ProbePoly ref) { return mesh.tiles[ref.tile].polys[ref.poly].area; }

std::optional<uint8_t> areaIdNamed(const ProbeMesh& mesh, const std::string& name) {
  for (const AreaName& area : mesh.header.areas) {
    if (area.name == name) return area.id;
  }
  return std::nullopt;
}

}  // namespace nav::test
