/// @file solid_raster.cpp
/// Conservative capture of non-walkable geometry and span merging. Each non-walkable triangle
/// is clipped (Sutherland-Hodgman, closed half-planes) to every cell column its XZ box
/// overlaps, the same idea as Recast's rasterizeTri; the clipped piece's y-range becomes a
/// solid span. Closed half-planes keep a wall lying exactly on a cell edge in both cells, and a
/// vertical triangle (zero XZ area) still clips to a segment, so thin and one-sided walls block.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "cell_math.h"
#include "raster_stages.h"

namespace nav::bake {
namespace {

/// A triangle clipped by four axis planes has at most 7 vertices.
constexpr int kMaxClipVerts = 12;

/// A clipping vertex, field-local metres. Unlike Vec3 it is left uninitialised, so the clip
/// buffers cost nothing to set up.
struct ClipVertex {
  float x, y, z;
};

struct ClipPolygon {
  std::array<ClipVertex, kMaxClipVerts> verts;
  int count = 0;
};

/// Splits `in` at coordinate `limit` along kAxis (0 = x, 2 = z) in one pass: `below` keeps
/// coordinate <= limit, `above` keeps coordinate >= limit. Vertices exactly on the line go to
/// both sides (closed half-planes), which keeps boundary-lying walls in both cells.
template <int kAxis>
void splitPolygon(const ClipPolygon& in, float limit, ClipPolygon& below, ClipPolygon& above) {
  const auto offset = [limit](const ClipVertex& v) { return (kAxis == 0 ? v.x : v.z) - limit; };
  int belowCount = 0, aboveCount = 0;
  float da = in.count > 0 ? offset(in.verts[0]) : 0;
  for (int i = 0; i < in.count; ++i) {
    const ClipVertex& a = in.verts[i];
    const ClipVertex& b = in.verts[i + 1 == in.count ? 0 : i + 1];
    const float db = offset(b);
    if (da <= 0) below.verts[belowCount++] = a;
    if (da >= 0) above.verts[aboveCount++] = a;
    if ((da > 0 && db < 0) || (da < 0 && db > 0)) {
      const float t = da / (da - db);
      // Pieces cut along x are only cut along x again or measured in y: their z goes unread.
      const float cutZ = kAxis == 0 ? a.z : a.z + (b.z - a.z) * t;
      const ClipVertex cut{a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, cutZ};
      below.verts[belowCount++] = cut;
      above.verts[aboveCount++] = cut;
    }
    // Stay in bounds. Each vertex adds at most two to a side, so polygons of up to five
    // vertices (all but degenerate ones) never get near the limit and skip the test.
    if (in.count > kMaxClipVerts / 2 - 1 && (belowCount > kMaxClipVerts - 2 || aboveCount > kMaxClipVerts - 2)) break;
    da = db;
  }
  below.count = belowCount;
  above.count = aboveCount;
}

int32_t clampCell(float valueCells, int32_t count) {
  return std::clamp(static_cast<int32_t>(std::floor(valueCells)), 0, count - 1);
}

/// No piece kept yet in a column (PieceSink::lastInColumn).
constexpr uint32_t kNoPiece = UINT32_MAX;

/// Where the pieces go: `out`, with the index of each column's last kept piece, against which
/// a new piece is checked for redundancy.
struct PieceSink {
  std::vector<ColumnSpan>& out;
  std::vector<uint32_t> lastInColumn;  ///< per column: index into out, or kNoPiece
  CellBox reached;                     ///< the columns that got a piece
};

/// Appends the solid span of `piece` (the part of a triangle over one column), unless the
/// column's previous piece makes it redundant; replaces that piece when the new one makes it
/// redundant (pieceIsRedundant). Neighbouring wall triangles often give a column the same or a
/// nested y-range, so many pieces go.
void emitPiece(const ClipPolygon& piece, uint32_t column, float cellHeightM, PieceSink& sink) {
  float minY = piece.verts[0].y, maxY = minY;
  for (int i = 1; i < piece.count; ++i) {
    minY = std::min(minY, piece.verts[i].y);
    maxY = std::max(maxY, piece.verts[i].y);
  }
  SolidSpan span;
  span.minY = floorToInt(minY / cellHeightM);
  span.maxY = std::max(ceilToInt(maxY / cellHeightM), span.minY + 1);
  span.area = kAreaNull;
  uint32_t& last = sink.lastInColumn[column];
  if (last != kNoPiece) {
    SolidSpan& previous = sink.out[last].span;
    if (pieceIsRedundant(previous, span)) return;
    if (pieceIsRedundant(span, previous)) {
      previous = span;
      return;
    }
  }
  last = static_cast<uint32_t>(sink.out.size());
  sink.out.push_back(ColumnSpan{column, span});
}

/// Lowest and highest x (kAxis 0) or z (kAxis 2) of a polygon's vertices.
template <int kAxis>
std::pair<float, float> extent(const ClipPolygon& polygon) {
  float low = kAxis == 0 ? polygon.verts[0].x : polygon.verts[0].z, high = low;
  for (int i = 1; i < polygon.count; ++i) {
    const float value = kAxis == 0 ? polygon.verts[i].x : polygon.verts[i].z;
    low = std::min(low, value);
    high = std::max(high, value);
  }
  return {low, high};
}

/// The cells a triangle's XZ box covers (clamped to the field). `insideX` / `insideZ`: the box
/// lies within the field on that axis, so the last column / row needs no closing split.
struct CellRange {
  int32_t x0 = 0, x1 = 0, z0 = 0, z1 = 0;
  bool insideX = false, insideZ = false;
};

/// Peels a polygon into the slabs [k * cs, (k + 1) * cs] of one axis, first to last, the way
/// Recast's dividePoly walk does, reusing three buffers instead of copying polygons.
///
/// Only splits that can change something are made: a slab the polygon has not reached yet
/// (its lowest coordinate is past the slab's far edge) is skipped, and once the polygon ends
/// inside a slab (its highest coordinate is before the far edge) the rest is that slab's piece.
/// Both shortcuts give exactly what the split would: a polygon wholly on one side of a line
/// comes back vertex for vertex. A vertex exactly on a slab edge still reaches both slabs.
template <int kAxis>
class SlabWalk {
 public:
  /// Starts at slab `first` of [first, last]; `closedEnd`: the polygon ends inside slab `last`.
  SlabWalk(const ClipPolygon& polygon, int32_t first, int32_t last, bool closedEnd, float cellSizeM)
      : left_(&polygon), slab_(first), last_(last), closedEnd_(closedEnd), cellSizeM_(cellSizeM) {
    const auto [low, high] = extent<kAxis>(polygon);
    low_ = low;
    high_ = high;
    const float start = static_cast<float>(first) * cellSizeM;
    if (low < start && !(first == last && closedEnd)) {  // drop what lies before the first slab
      ClipPolygon& kept = spare();
      splitPolygon<kAxis>(polygon, start, piece_, kept);
      left_ = &kept;
      if (kept.count > 0) low_ = extent<kAxis>(kept).first;
    }
  }

  /// The next non-empty piece and its slab index; false when the polygon is used up.
  bool next(const ClipPolygon*& piece, int32_t& slab) {
    while (left_ != nullptr && left_->count > 0 && slab_ <= last_) {
      slab = slab_++;
      const float farEdge = static_cast<float>(slab + 1) * cellSizeM_;
      if ((slab == last_ && closedEnd_) || high_ < farEdge) {
        piece = left_;  // the rest lies in this slab
        left_ = nullptr;
        return true;
      }
      if (low_ > farEdge) continue;  // not reached yet: the split would return it unchanged
      ClipPolygon& rest = spare();
      splitPolygon<kAxis>(*left_, farEdge, piece_, rest);
      left_ = &rest;
      low_ = -std::numeric_limits<float>::infinity();  // unknown after a cut: always split
      if (piece_.count > 0) {
        piece = &piece_;
        return true;
      }
    }
    return false;
  }

 private:
  /// The one of the two rest buffers that `left_` does not point at.
  ClipPolygon& spare() { return left_ == &rest_[0] ? rest_[1] : rest_[0]; }

  const ClipPolygon* left_;  ///< what is left of the polygon past the previous slabs
  int32_t slab_;             ///< the next slab to cut
  int32_t last_;             ///< the last slab
  bool closedEnd_;           ///< the last slab takes the rest without a split
  float cellSizeM_;
  float low_ = 0;            ///< lowest coordinate of *left_ while nothing has been cut off
  float high_ = 0;           ///< highest coordinate of the polygon (kept by every split)
  ClipPolygon piece_;        ///< the piece handed out by next()
  std::array<ClipPolygon, 2> rest_;
};

/// Rasterizes one row of a triangle (the part within cell row cz) into its columns.
void rasterizeRow(const ClipPolygon& row, int32_t cz, const CellRange& cells, const SolidHeightfield& field,
                  PieceSink& out) {
  const auto rowStart = static_cast<uint32_t>(cz * field.width);
  if (cells.x0 == cells.x1 && cells.insideX) {
    emitPiece(row, rowStart + static_cast<uint32_t>(cells.x0), field.cellHeightM, out);
    out.reached.add(cells.x0, cz, cells.x0, cz);
    return;
  }
  // Cells more than one to the left of the row's lowest x hold nothing of it; the extra cell
  // keeps pieces touching a cell edge exactly.
  const float cs = field.cellSizeM;
  const int32_t rowX0 = std::max(cells.x0, static_cast<int32_t>(std::floor(extent<0>(row).first / cs)) - 1);
  SlabWalk<0> walk(row, rowX0, cells.x1, cells.insideX, cs);
  const ClipPolygon* cell = nullptr;
  int32_t cx = 0;
  int32_t firstX = -1, lastX = -1;
  while (walk.next(cell, cx)) {
    emitPiece(*cell, rowStart + static_cast<uint32_t>(cx), field.cellHeightM, out);
    if (firstX < 0) firstX = cx;
    lastX = cx;
  }
  if (firstX >= 0) out.reached.add(firstX, cz, lastX, cz);
}

/// Rasterizes one triangle (field-local coordinates: x, z from the field origin, y above base).
void rasterizeTriangle(const ClipPolygon& triangle, const SolidHeightfield& field, PieceSink& out) {
  const auto [minX, maxX] = extent<0>(triangle);
  const auto [minZ, maxZ] = extent<2>(triangle);
  const float cs = field.cellSizeM;
  const float fieldSizeX = cs * static_cast<float>(field.width), fieldSizeZ = cs * static_cast<float>(field.depth);
  if (maxX < 0 || maxZ < 0 || minX > fieldSizeX || minZ > fieldSizeZ) return;
  CellRange cells;
  cells.x0 = clampCell(minX / cs, field.width);
  cells.x1 = clampCell(maxX / cs, field.width);
  cells.z0 = clampCell(minZ / cs, field.depth);
  cells.z1 = clampCell(maxZ / cs, field.depth);
  cells.insideX = std::floor(minX / cs) >= 0 && std::floor(maxX / cs) <= static_cast<float>(field.width - 1);
  cells.insideZ = std::floor(minZ / cs) >= 0 && std::floor(maxZ / cs) <= static_cast<float>(field.depth - 1);
  // Peel one row off at a time, then one cell off each row, as Recast does.
  SlabWalk<2> rows(triangle, cells.z0, cells.z1, cells.insideZ, cs);
  const ClipPolygon* row = nullptr;
  int32_t cz = 0;
  while (rows.next(row, cz)) rasterizeRow(*row, cz, cells, field, out);
}

}  // namespace

CellBox rasterizeSteepTriangles(const InputMesh& mesh, std::span<const uint32_t> triangleIds,
                                std::span<const TriangleInfo> triangles, const SolidHeightfield& field,
                                std::vector<ColumnSpan>& out) {
  PieceSink sink{out, std::vector<uint32_t>(static_cast<size_t>(field.width) * static_cast<size_t>(field.depth), kNoPiece), {}};
  for (const uint32_t t : triangleIds) {
    if (!triangles[t].steep) continue;
    ClipPolygon local;
    local.count = 3;
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = mesh.verts[mesh.indices[3 * t + k]];
      local.verts[k] = {p.x - field.origin.x, p.y - field.origin.y, p.z - field.origin.z};
    }
    rasterizeTriangle(local, field, sink);
  }
  return sink.reached;
}

void mergeColumnSpans(std::vector<SolidSpan>& spans, int32_t mergeClimbCells) {
  spans.resize(mergeColumnSpans(std::span<SolidSpan>(spans), mergeClimbCells));
}

size_t mergeColumnSpans(std::span<SolidSpan> spans, int32_t mergeClimbCells) {
  if (spans.size() < 2) return spans.size();
  // Sorted by (minY, maxY), one 64-bit key compare (the sign bits flipped so that unsigned order
  // is signed order). Spans equal in both may come in any order: the sweep below merges them
  // into one whose area is the max of theirs, whatever their order.
  const auto key = [](const SolidSpan& span) {
    return (uint64_t{static_cast<uint32_t>(span.minY) ^ 0x80000000u} << 32) | (static_cast<uint32_t>(span.maxY) ^ 0x80000000u);
  };
  const auto less = [key](const SolidSpan& a, const SolidSpan& b) { return key(a) < key(b); };
  // Most columns hold a handful of spans, where insertion sort beats std::sort's setup; wall
  // columns collect one piece per wall triangle, where its quadratic cost shows. Both give the
  // same merged column.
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
  return kept + 1;
}

}  // namespace nav::bake
