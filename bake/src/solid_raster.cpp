/// @file solid_raster.cpp
/// Conservative capture of non-walkable geometry and span merging. Each non-walkable triangle
/// is clipped (Sutherland-Hodgman, closed half-planes) to every cell column its XZ box
/// overlaps, the same idea as Recast's rasterizeTri; the clipped piece's y-range becomes a
/// solid span. Closed half-planes keep a wall lying exactly on a cell edge in both cells, and a
/// vertical triangle (zero XZ area) still clips to a segment, so thin and one-sided walls block.

#include <algorithm>
#include <array>
#include <cmath>

#include "raster_stages.h"

namespace nav::bake {
namespace {

/// A triangle clipped by four axis planes has at most 7 vertices.
constexpr int kMaxClipVerts = 12;

struct ClipPolygon {
  std::array<Vec3, kMaxClipVerts> verts;
  int count = 0;
};

/// Splits `in` at coordinate `limit` along kAxis (0 = x, 2 = z) in one pass: `below` keeps
/// coordinate <= limit, `above` keeps coordinate >= limit. Vertices exactly on the line go to
/// both sides (closed half-planes), which keeps boundary-lying walls in both cells.
template <int kAxis>
void splitPolygon(const ClipPolygon& in, float limit, ClipPolygon& below, ClipPolygon& above) {
  below.count = 0;
  above.count = 0;
  for (int i = 0; i < in.count; ++i) {
    const Vec3& a = in.verts[i];
    const Vec3& b = in.verts[i + 1 == in.count ? 0 : i + 1];
    const float da = (kAxis == 0 ? a.x : a.z) - limit, db = (kAxis == 0 ? b.x : b.z) - limit;
    if (da <= 0) below.verts[below.count++] = a;
    if (da >= 0) above.verts[above.count++] = a;
    if ((da > 0 && db < 0) || (da < 0 && db > 0)) {
      const float t = da / (da - db);
      const Vec3 cut{a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t};
      below.verts[below.count++] = cut;
      above.verts[above.count++] = cut;
    }
    if (below.count > kMaxClipVerts - 2 || above.count > kMaxClipVerts - 2) break;  // stay in bounds
  }
}

int32_t clampCell(float valueCells, int32_t count) {
  return std::clamp(static_cast<int32_t>(std::floor(valueCells)), 0, count - 1);
}

/// Appends the solid span of `piece` (the part of a triangle over one column).
void emitPiece(const ClipPolygon& piece, uint32_t column, float cellHeightM, std::vector<ColumnSpan>& out) {
  float minY = piece.verts[0].y, maxY = minY;
  for (int i = 1; i < piece.count; ++i) {
    minY = std::min(minY, piece.verts[i].y);
    maxY = std::max(maxY, piece.verts[i].y);
  }
  ColumnSpan span;
  span.column = column;
  span.span.minY = static_cast<int32_t>(std::floor(minY / cellHeightM));
  span.span.maxY = std::max(static_cast<int32_t>(std::ceil(maxY / cellHeightM)), span.span.minY + 1);
  span.span.area = kAreaNull;
  out.push_back(span);
}

/// Lowest x of a polygon's vertices.
float rowMinX(const ClipPolygon& polygon) {
  float minX = polygon.verts[0].x;
  for (int i = 1; i < polygon.count; ++i) minX = std::min(minX, polygon.verts[i].x);
  return minX;
}

/// Rasterizes one triangle (field-local coordinates: x, z from the field origin, y above base).
void rasterizeTriangle(const ClipPolygon& triangle, const SolidHeightfield& field, std::vector<ColumnSpan>& out) {
  float minX = triangle.verts[0].x, maxX = minX, minZ = triangle.verts[0].z, maxZ = minZ;
  for (int i = 1; i < 3; ++i) {
    minX = std::min(minX, triangle.verts[i].x);
    maxX = std::max(maxX, triangle.verts[i].x);
    minZ = std::min(minZ, triangle.verts[i].z);
    maxZ = std::max(maxZ, triangle.verts[i].z);
  }
  const float cs = field.cellSizeM;
  const float fieldSizeX = cs * static_cast<float>(field.width), fieldSizeZ = cs * static_cast<float>(field.depth);
  if (maxX < 0 || maxZ < 0 || minX > fieldSizeX || minZ > fieldSizeZ) return;
  const int32_t x0 = clampCell(minX / cs, field.width), x1 = clampCell(maxX / cs, field.width);
  const int32_t z0 = clampCell(minZ / cs, field.depth), z1 = clampCell(maxZ / cs, field.depth);
  // The splits at the outer edges of the first/last row and column can only be skipped when the
  // triangle lies inside them (not clamped at the field's edge).
  const bool insideX = std::floor(minX / cs) >= 0 && std::floor(maxX / cs) <= static_cast<float>(field.width - 1);
  const bool insideZ = std::floor(minZ / cs) >= 0 && std::floor(maxZ / cs) <= static_cast<float>(field.depth - 1);
  // Peel one row (then one cell) off the remaining polygon at a time, as Recast does. A
  // triangle within one row or one column (axis-aligned walls) skips that axis's splits.
  ClipPolygon rowsLeft, rowsNext, row, cellsLeft, cellsNext, cell, discard;
  if (z0 == z1 && insideZ) {
    rowsLeft = triangle;
  } else {
    splitPolygon<2>(triangle, static_cast<float>(z0) * cs, discard, rowsLeft);
  }
  for (int32_t cz = z0; cz <= z1 && rowsLeft.count > 0; ++cz) {
    if (cz == z1 && insideZ) {
      row = rowsLeft;
      rowsLeft.count = 0;
    } else {
      splitPolygon<2>(rowsLeft, static_cast<float>(cz + 1) * cs, row, rowsNext);
      std::swap(rowsLeft, rowsNext);
    }
    if (row.count == 0) continue;
    if (x0 == x1 && insideX) {
      emitPiece(row, static_cast<uint32_t>(x0 + cz * field.width), field.cellHeightM, out);
      continue;
    }
    // A row of a slanted triangle covers only part of x0..x1. Cells more than one to the left
    // of the row's lowest x hold nothing of it (their splits would return the row unchanged),
    // so the walk starts there; the extra cell keeps pieces touching a cell edge exactly.
    const int32_t rowX0 = std::max(x0, static_cast<int32_t>(std::floor(rowMinX(row) / cs)) - 1);
    splitPolygon<0>(row, static_cast<float>(rowX0) * cs, discard, cellsLeft);
    for (int32_t cx = rowX0; cx <= x1 && cellsLeft.count > 0; ++cx) {
      if (cx == x1 && insideX) {
        emitPiece(cellsLeft, static_cast<uint32_t>(cx + cz * field.width), field.cellHeightM, out);
        break;
      }
      splitPolygon<0>(cellsLeft, static_cast<float>(cx + 1) * cs, cell, cellsNext);
      std::swap(cellsLeft, cellsNext);
      if (cell.count > 0) emitPiece(cell, static_cast<uint32_t>(cx + cz * field.width), field.cellHeightM, out);
    }
  }
}

}  // namespace

void rasterizeSteepTriangles(const InputMesh& mesh, std::span<const uint32_t> triangleIds,
                             std::span<const TriangleInfo> triangles, const SolidHeightfield& field,
                             std::vector<ColumnSpan>& out) {
  for (const uint32_t t : triangleIds) {
    if (!triangles[t].steep) continue;
    ClipPolygon local;
    local.count = 3;
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = mesh.verts[mesh.indices[3 * t + k]];
      local.verts[k] = {p.x - field.origin.x, p.y - field.origin.y, p.z - field.origin.z};
    }
    rasterizeTriangle(local, field, out);
  }
}

void mergeColumnSpans(std::vector<SolidSpan>& spans, int32_t mergeClimbCells) {
  if (spans.size() < 2) return;
  const auto less = [](const SolidSpan& a, const SolidSpan& b) {
    if (a.minY != b.minY) return a.minY < b.minY;
    if (a.maxY != b.maxY) return a.maxY < b.maxY;
    return a.area < b.area;
  };
  // Most columns hold a handful of spans, where insertion sort beats std::sort's setup; wall
  // columns collect one piece per wall triangle, where its quadratic cost shows. Equal keys are
  // equal spans, so either sort gives the same result.
  constexpr size_t kInsertionSortMax = 16;
  if (spans.size() > kInsertionSortMax) {
    std::sort(spans.begin(), spans.end(), less);
  } else {
    for (size_t i = 1; i < spans.size(); ++i) {
      const SolidSpan moving = spans[i];
      size_t j = i;
      for (; j > 0 && less(moving, spans[j - 1]); --j) spans[j] = spans[j - 1];
      spans[j] = moving;
    }
  }
  size_t kept = 0;
  for (size_t i = 1; i < spans.size(); ++i) {
    SolidSpan& current = spans[kept];
    const SolidSpan& next = spans[i];
    if (next.minY > current.maxY) {
      spans[++kept] = next;
      continue;
    }
    if (std::abs(next.maxY - current.maxY) <= mergeClimbCells) {
      current.area = std::max(current.area, next.area);
    } else if (next.maxY > current.maxY) {
      current.area = next.area;
    }
    current.maxY = std::max(current.maxY, next.maxY);
  }
  spans.resize(kept + 1);
}

}  // namespace nav::bake
