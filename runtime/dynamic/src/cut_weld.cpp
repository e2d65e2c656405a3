/// @file cut_weld.cpp
/// Welding and T-junction repair. Welding is a hash grid (cells of 1 cm or twice the weld
/// tolerance, the 3 x 3 cells around a point searched). The repair walks each edge of a dirty
/// polygon over a uniform grid of the used vertices (the cells the edge's box covers) and splices
/// the vertices lying on it into the polygon, so that a neighbour's shorter edge along the same
/// line finds its two vertices as a consecutive pair.

#include "cut_weld.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace nav::dynamic::detail {

namespace {

constexpr double kWeldCellM = 0.01;
constexpr int kRepairGridCells = 128;  // per axis, at most (about one used vertex a cell)
constexpr double kEdgeEndT = 1e-7;     // parameters this close to an end are the end itself

/// A uniform XZ grid of the vertices some polygon uses.
struct UsedVertexGrid {
  double minX = 0, minZ = 0, cellM = 1;
  int cellsX = 1, cellsZ = 1;
  std::vector<std::vector<uint32_t>> cells;

  int cellOf(double v, double origin, int count) const {
    return std::clamp(static_cast<int>(std::floor((v - origin) / cellM)), 0, count - 1);
  }
};

UsedVertexGrid buildUsedGrid(const CutMesh& mesh) {
  std::vector<uint8_t> used(mesh.verts.size(), 0);
  for (const CutPoly& poly : mesh.polys) {
    for (uint32_t v : poly.verts) used[v] = 1;
  }
  UsedVertexGrid grid;
  double maxX = -1e300, maxZ = -1e300;
  grid.minX = grid.minZ = 1e300;
  size_t usedCount = 0;
  for (size_t v = 0; v < mesh.verts.size(); ++v) {
    if (!used[v]) continue;
    ++usedCount;
    grid.minX = std::min(grid.minX, double(mesh.verts[v].x));
    grid.minZ = std::min(grid.minZ, double(mesh.verts[v].z));
    maxX = std::max(maxX, double(mesh.verts[v].x));
    maxZ = std::max(maxZ, double(mesh.verts[v].z));
  }
  if (grid.minX > maxX) return grid;
  // About one vertex a cell: sqrt(used) cells an axis, at most kRepairGridCells.
  const double cellsPerAxis = std::clamp(std::ceil(std::sqrt(double(usedCount))), 1.0, double(kRepairGridCells));
  grid.cellM = std::max({(maxX - grid.minX) / cellsPerAxis, (maxZ - grid.minZ) / cellsPerAxis, 0.05});
  grid.cellsX = std::max(1, static_cast<int>(std::ceil((maxX - grid.minX) / grid.cellM)) + 1);
  grid.cellsZ = std::max(1, static_cast<int>(std::ceil((maxZ - grid.minZ) / grid.cellM)) + 1);
  grid.cells.resize(size_t(grid.cellsX) * size_t(grid.cellsZ));
  for (size_t v = 0; v < mesh.verts.size(); ++v) {
    if (!used[v]) continue;
    const int cx = grid.cellOf(mesh.verts[v].x, grid.minX, grid.cellsX);
    const int cz = grid.cellOf(mesh.verts[v].z, grid.minZ, grid.cellsZ);
    grid.cells[size_t(cz) * size_t(grid.cellsX) + size_t(cx)].push_back(static_cast<uint32_t>(v));
  }
  return grid;
}

struct OnEdge {
  double t;
  uint32_t vertex;
};

/// The used vertices lying on the interior of edge a -> b (not a or b, not in `poly`), by t.
std::vector<OnEdge> verticesOnEdge(const CutMesh& mesh, const UsedVertexGrid& grid, const CutPoly& poly, uint32_t a,
                                   uint32_t b, double onEdgeM, float heightToleranceM) {
  std::vector<OnEdge> found;
  if (grid.cells.empty()) return found;
  const Vec3& pa = mesh.verts[a];
  const Vec3& pb = mesh.verts[b];
  const int x0 = grid.cellOf(std::min(pa.x, pb.x) - onEdgeM, grid.minX, grid.cellsX);
  const int x1 = grid.cellOf(std::max(pa.x, pb.x) + onEdgeM, grid.minX, grid.cellsX);
  const int z0 = grid.cellOf(std::min(pa.z, pb.z) - onEdgeM, grid.minZ, grid.cellsZ);
  const int z1 = grid.cellOf(std::max(pa.z, pb.z) + onEdgeM, grid.minZ, grid.cellsZ);
  for (int cz = z0; cz <= z1; ++cz) {
    for (int cx = x0; cx <= x1; ++cx) {
      for (uint32_t v : grid.cells[size_t(cz) * size_t(grid.cellsX) + size_t(cx)]) {
        if (v == a || v == b || std::find(poly.verts.begin(), poly.verts.end(), v) != poly.verts.end()) continue;
        double t = 0;
        if (distToSegmentXZ(pa, pb, mesh.verts[v], t) > onEdgeM || t <= kEdgeEndT || t >= 1 - kEdgeEndT) continue;
        const double edgeY = double(pa.y) + (double(pb.y) - double(pa.y)) * t;
        if (std::fabs(double(mesh.verts[v].y) - edgeY) > heightToleranceM) continue;
        found.push_back(OnEdge{t, v});
      }
    }
  }
  std::sort(found.begin(), found.end(),
            [](const OnEdge& l, const OnEdge& r) { return l.t < r.t || (l.t == r.t && l.vertex < r.vertex); });
  return found;
}

/// Every directed edge of every polygon, as a << 32 | b.
std::unordered_set<uint64_t> directedEdges(const CutMesh& mesh) {
  std::unordered_set<uint64_t> edges;
  for (const CutPoly& poly : mesh.polys) {
    for (size_t i = 0; i < poly.verts.size(); ++i) {
      edges.insert(uint64_t{poly.verts[i]} << 32 | poly.verts[(i + 1) % poly.verts.size()]);
    }
  }
  return edges;
}

/// Splices the on-edge vertices into one polygon; true when it changed. An edge some polygon
/// already holds the other way round is shared whole: a vertex near it is a sliver's corner
/// beside it, not a T-junction, and is left out.
bool repairPoly(const CutMesh& mesh, const UsedVertexGrid& grid, const std::unordered_set<uint64_t>& edges,
                CutPoly& poly, double onEdgeM, float heightToleranceM) {
  std::vector<uint32_t> verts;
  std::vector<int8_t> slots;
  const size_t n = poly.verts.size();
  for (size_t i = 0; i < n; ++i) {
    verts.push_back(poly.verts[i]);
    slots.push_back(poly.sourceSlot[i]);
    const uint32_t a = poly.verts[i], b = poly.verts[(i + 1) % n];
    if (edges.count(uint64_t{b} << 32 | a) != 0) continue;
    for (const OnEdge& on : verticesOnEdge(mesh, grid, poly, a, b, onEdgeM, heightToleranceM)) {
      if (std::find(verts.begin(), verts.end(), on.vertex) != verts.end()) continue;
      verts.push_back(on.vertex);
      slots.push_back(-1);
    }
  }
  if (verts.size() == n) return false;
  poly.verts = std::move(verts);
  poly.sourceSlot = std::move(slots);
  return true;
}

}  // namespace

VertexWelder::VertexWelder(std::vector<Vec3>& verts, double weldM, float heightToleranceM)
    : verts_(verts), weldM_(weldM), cellM_(std::max(kWeldCellM, 2 * weldM)), heightToleranceM_(heightToleranceM) {
  for (size_t i = 0; i < verts_.size(); ++i) registerVertex(static_cast<uint32_t>(i));
}

uint64_t VertexWelder::cellKey(int64_t cx, int64_t cz) const {
  return (static_cast<uint64_t>(cx) << 32) ^ (static_cast<uint64_t>(cz) & 0xffffffffull);
}

void VertexWelder::registerVertex(uint32_t index) {
  const Vec3& p = verts_[index];
  const auto cx = static_cast<int64_t>(std::floor(p.x / cellM_));
  const auto cz = static_cast<int64_t>(std::floor(p.z / cellM_));
  cells_[cellKey(cx, cz)].push_back(index);
}

uint32_t VertexWelder::add(const Vec3& p) {
  const auto cx = static_cast<int64_t>(std::floor(p.x / cellM_));
  const auto cz = static_cast<int64_t>(std::floor(p.z / cellM_));
  for (int64_t dz = -1; dz <= 1; ++dz) {
    for (int64_t dx = -1; dx <= 1; ++dx) {
      const auto found = cells_.find(cellKey(cx + dx, cz + dz));
      if (found == cells_.end()) continue;
      for (uint32_t index : found->second) {
        const Vec3& q = verts_[index];
        if (std::hypot(double(q.x) - p.x, double(q.z) - p.z) <= weldM_ && std::fabs(q.y - p.y) <= heightToleranceM_) {
          return index;
        }
      }
    }
  }
  verts_.push_back(p);
  registerVertex(static_cast<uint32_t>(verts_.size() - 1));
  return static_cast<uint32_t>(verts_.size() - 1);
}

void insertEdgeVertices(CutMesh& mesh, double onEdgeM, float heightToleranceM) {
  const UsedVertexGrid grid = buildUsedGrid(mesh);
  const std::unordered_set<uint64_t> edges = directedEdges(mesh);
  for (CutPoly& poly : mesh.polys) {
    if (!poly.dirty) continue;
    if (repairPoly(mesh, grid, edges, poly, onEdgeM, heightToleranceM) && poly.detail == DetailPlan::Copy)
      poly.detail = DetailPlan::Remap;
  }
}

}  // namespace nav::dynamic::detail
