/// @file voxelize.cpp
/// Voxelization of one tile with Embree rays. Each cell casts one vertical ray down through its
/// centre; an intersection filter records every surface crossing and rejects it, so a single
/// traversal yields the whole column. Hits are sorted by (distance, triangle) so the result never
/// depends on Embree's BVH or the thread count. Solid spans follow Recast's heightfield idea:
/// an up-facing hit is the top of a solid that extends down to the next down-facing hit (a
/// closed volume) or is one cell height thick (a one-sided surface). Vertical rays cannot see
/// walls, so non-walkable triangles are also rasterized conservatively (solid_raster.cpp) and
/// merged into the same columns. Rays go to Embree sixteen at a time, a 4 x 4 block of
/// neighbouring cells a packet, which share most of their way down the BVH.

#include "voxelize.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "cell_math.h"

namespace nav::bake {
namespace {

/// Rays traced together in one Embree packet (rtcIntersect16).
constexpr int kPacketSize = 16;

/// An Embree intersect context that carries the hit lists of the rays being traced.
struct HitCollectingContext {
  RTCIntersectContext embree;        ///< must come first: Embree passes a pointer to it
  std::array<std::vector<ColumnHit>, kPacketSize>* laneHits = nullptr;  ///< per ray id
  const uint32_t* rayTriangles = nullptr;  ///< Embree primID -> input triangle
};

/// The lanes of valid[0, count) (count <= 32) that hold a hit (-1), as bits; sets every lane to
/// 0 (rejected). Four lanes at a time with SSE2 where the compiler has it (every x86-64).
uint32_t takeValidLanes(int* valid, unsigned count) {
  uint32_t lanes = 0;
  unsigned k = 0;
#if defined(__SSE2__)
  const __m128i hit = _mm_set1_epi32(-1);
  for (; k + 4 <= count; k += 4) {
    const __m128i four = _mm_loadu_si128(reinterpret_cast<const __m128i*>(valid + k));
    const auto bits = static_cast<uint32_t>(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(four, hit))));
    lanes |= bits << k;
    _mm_storeu_si128(reinterpret_cast<__m128i*>(valid + k), _mm_setzero_si128());
  }
#endif
  for (; k < count; ++k) {
    lanes |= static_cast<uint32_t>(valid[k] == -1) << k;
    valid[k] = 0;
  }
  return lanes;
}

/// Embree intersection filter: records each hit under its ray's id and rejects it so that
/// traversal goes on to the next surface.
void recordAndRejectHit(const RTCFilterFunctionNArguments* args) {
  auto* context = reinterpret_cast<HitCollectingContext*>(args->context);
  int* const valid = args->valid;
  // The lanes with a hit, 32 at a time as bits: a loop over the set bits needs no per-lane
  // branch, where testing each lane's flag in turn is mispredicted whenever the set changes.
  // Every lane is rejected (valid = 0), so traversal goes on.
  for (unsigned base = 0; base < args->N; base += 32) {
    const unsigned count = std::min(args->N - base, 32u);
    uint32_t lanes = takeValidLanes(valid + base, count);
    for (; lanes != 0; lanes &= lanes - 1) {
      const unsigned i = base + static_cast<unsigned>(std::countr_zero(lanes));
      const unsigned lane = RTCRayN_id(args->ray, args->N, i);
      const float distanceM = RTCRayN_tfar(args->ray, args->N, i);
      const uint32_t triangle = context->rayTriangles[RTCHitN_primID(args->hit, args->N, i)];
      (*context->laneHits)[lane].push_back(ColumnHit{distanceM, triangle});
    }
  }
}

bool hitLess(const ColumnHit& a, const ColumnHit& b) {
  if (a.distanceM != b.distanceM) return a.distanceM < b.distanceM;
  return a.triangle < b.triangle;
}

/// Sorts one ray's hits by (distance, triangle). A ray crosses a few surfaces, where insertion
/// sort costs less than std::sort's setup; long lists go to std::sort. Both give the same order
/// (equal keys are equal hits).
void sortHits(std::vector<ColumnHit>& hits) {
  constexpr size_t kInsertionSortMax = 16;
  if (hits.size() > kInsertionSortMax) {
    std::sort(hits.begin(), hits.end(), hitLess);
    return;
  }
  for (size_t i = 1; i < hits.size(); ++i) {
    const ColumnHit moving = hits[i];
    size_t j = i;
    for (; j > 0 && hitLess(moving, hits[j - 1]); --j) hits[j] = hits[j - 1];
    hits[j] = moving;
  }
}

/// Up to kPacketSize downward rays, one per column.
struct RayPacket {
  int count = 0;                              ///< rays in use
  std::array<uint32_t, kPacketSize> columns{};  ///< cell index of each ray
  std::array<float, kPacketSize> x{};         ///< world x of each ray
  std::array<float, kPacketSize> z{};         ///< world z of each ray
};

/// Traces the packet's rays from height originY straight down; each lane's hits end up in
/// (*context.laneHits)[lane], sorted by (distance, triangle).
void castPacket(RTCScene scene, const RayPacket& packet, float originY, HitCollectingContext& context) {
  alignas(64) int valid[kPacketSize];
  RTCRayHit16 rays{};
  for (int lane = 0; lane < kPacketSize; ++lane) {
    (*context.laneHits)[lane].clear();
    valid[lane] = lane < packet.count ? -1 : 0;
    rays.ray.org_x[lane] = packet.x[lane];
    rays.ray.org_y[lane] = originY;
    rays.ray.org_z[lane] = packet.z[lane];
    rays.ray.dir_y[lane] = -1;
    rays.ray.tnear[lane] = 0;
    rays.ray.tfar[lane] = std::numeric_limits<float>::infinity();
    rays.ray.mask[lane] = 0xffffffffu;
    rays.ray.id[lane] = static_cast<unsigned>(lane);
    rays.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
  }
  rtcIntersect16(valid, scene, &context.embree, &rays);
  for (int lane = 0; lane < packet.count; ++lane) {
    // A triangle split across BVH leaves (spatial splits) may report the same hit twice.
    std::vector<ColumnHit>& hits = (*context.laneHits)[lane];
    sortHits(hits);
    hits.erase(std::unique(hits.begin(), hits.end(),
                           [](const ColumnHit& a, const ColumnHit& b) {
                             return a.triangle == b.triangle && a.distanceM == b.distanceM;
                           }),
               hits.end());
  }
}

int32_t floorCells(float heightM, float cellHeightM) { return floorToInt(heightM / cellHeightM); }

int32_t ceilCells(float heightM, float cellHeightM) { return ceilToInt(heightM / cellHeightM); }

/// Lowest and highest sample position within a cell along x or z, fractions of a cell: each
/// floor-edge sub-sample (kEdgeSamples) sits at one of them across its side and at 0.5 along it,
/// the centre ray at 0.5 on both axes.
constexpr float kEdgeSampleMin = 0.05f;
constexpr float kEdgeSampleMax = 0.95f;
/// Extra reach of markRayCells beyond a triangle's XZ box, cells: far more than any rounding of
/// a ray-triangle test, far less than a cell.
constexpr float kRaySlackCells = 0.01f;

/// True when some k + fraction (k an integer) lies in [low, high], cell units (within int32).
bool holdsFraction(float low, float high, float fraction) {
  return ceilToInt(low - fraction) <= floorToInt(high - fraction);
}

}  // namespace

bool boxHoldsRaySample(float minX, float maxX, float minZ, float maxZ, float cellSizeM) {
  const float x0 = minX / cellSizeM - kRaySlackCells, x1 = maxX / cellSizeM + kRaySlackCells;
  const float z0 = minZ / cellSizeM - kRaySlackCells, z1 = maxZ / cellSizeM + kRaySlackCells;
  const auto anyOf = [](float low, float high) {
    return holdsFraction(low, high, kEdgeSampleMin) || holdsFraction(low, high, 0.5f) ||
           holdsFraction(low, high, kEdgeSampleMax);
  };
  // The samples are (0.5, 0.5), (min, 0.5), (max, 0.5), (0.5, min) and (0.5, max) in a cell:
  // a row of three across x at the middle of z, and a column of three across z at the middle of x.
  return (anyOf(x0, x1) && holdsFraction(z0, z1, 0.5f)) || (holdsFraction(x0, x1, 0.5f) && anyOf(z0, z1));
}

namespace {

/// The cells [first, second] of a row of `count` (clamped) with a sample position between
/// `lowFraction` and `highFraction` of a cell that lies in [low, high], cell units.
std::pair<int32_t, int32_t> cellsWithSample(float low, float high, float lowFraction, float highFraction,
                                            int32_t count) {
  return {std::max(0, ceilToInt(low - highFraction)), std::min(count - 1, floorToInt(high - lowFraction))};
}

/// Boxes narrower than this on both axes (cells) mark exactly the cells with a sample point in
/// them; wider ones mark every cell with a sample position across each axis.
constexpr float kExactMarkMaxCells = 2.0f;

/// Marks the cells where a ray (centre or edge sample) may hit a ray triangle: those with one
/// of their five sample points in some ray-reachable triangle's XZ box (widened by
/// kRaySlackCells against rounding). Only they cast rays; a cell whose samples all miss every
/// box would trace rays that hit nothing. Returns the box of the marked cells.
CellBox markRayCells(const VoxelizeInput& input, const SolidHeightfield& field, std::vector<uint8_t>& mask) {
  CellBox marked;
  mask.assign(static_cast<size_t>(field.width) * static_cast<size_t>(field.depth), 0);
  const auto fill = [&](std::pair<int32_t, int32_t> xs, std::pair<int32_t, int32_t> zs) {
    for (int32_t cz = zs.first; cz <= zs.second && xs.first <= xs.second; ++cz) {
      std::fill(mask.begin() + cz * field.width + xs.first, mask.begin() + cz * field.width + xs.second + 1, uint8_t{1});
    }
    marked.add(xs.first, zs.first, xs.second, zs.second);
  };
  const float cs = field.cellSizeM;
  for (const uint32_t t : input.tileTriangles) {
    if (!input.triangles[t].rayReachable) continue;
    // Relative to the field's corner. Rounding is monotonic, so this is the box of the
    // vertices taken relative to the corner, too.
    const XZBox& box = input.triangleBoxes[t];
    const float x0 = (box.minX - field.origin.x) / cs - kRaySlackCells, x1 = (box.maxX - field.origin.x) / cs + kRaySlackCells;
    const float z0 = (box.minZ - field.origin.z) / cs - kRaySlackCells, z1 = (box.maxZ - field.origin.z) / cs + kRaySlackCells;
    const auto anyXs = cellsWithSample(x0, x1, kEdgeSampleMin, kEdgeSampleMax, field.width);
    const auto anyZs = cellsWithSample(z0, z1, kEdgeSampleMin, kEdgeSampleMax, field.depth);
    if (x1 - x0 >= kExactMarkMaxCells || z1 - z0 >= kExactMarkMaxCells) {
      // A large box: every cell with a sample position in it across x and across z, which
      // adds only cells at the box's corners to the exact set below.
      fill(anyXs, anyZs);
      continue;
    }
    const auto middleXs = cellsWithSample(x0, x1, 0.5f, 0.5f, field.width);
    const auto middleZs = cellsWithSample(z0, z1, 0.5f, 0.5f, field.depth);
    // The centre and the sub-samples on the -x and +x sides lie on the cell's middle row,
    // those on the -z and +z sides on its middle column.
    fill(anyXs, middleZs);
    fill(middleXs, anyZs);
  }
  return marked;
}

/// Spans of every cell of a tile: each column's spans lie together in `spans`, the columns in
/// any order (a ray pass stores them in tracing order, the raster bucketing in column order).
struct ColumnLists {
  std::vector<SolidSpan> spans;
  std::vector<uint32_t> first;  ///< per column: the index of its first span in spans
  std::vector<uint32_t> count;  ///< per column: how many spans it has

  /// Empties the lists for a tile of `cellCount` columns.
  void start(size_t cellCount) {
    spans.clear();
    first.assign(cellCount, 0);
    count.assign(cellCount, 0);
  }
  /// The spans of one column.
  std::span<const SolidSpan> of(size_t column) const { return {spans.data() + first[column], count[column]}; }
};

/// Scratch memory reused across tiles by one thread.
struct VoxelizeScratch {
  std::array<std::vector<ColumnHit>, kPacketSize> laneHits;
  std::vector<ColumnSpan> rasterPieces;  ///< rasterized steep pieces in generation order
  std::vector<uint8_t> rayCells;
  std::vector<uint8_t> edgeSides;        ///< per cell: the sides to sub-sample (floorEdgeSides)
  ColumnLists raster;                    ///< the rasterized pieces by column
  ColumnLists centre;                    ///< spans of every cell's centre ray
  ColumnLists edge;                      ///< spans of the floor-edge sub-samples
};

/// Sub-sample positions (fractions of a cell) for cells at the edge of a floor, one per side
/// (by direction -x, +z, +x, -z): the middle of the side, inset so that a floor ending exactly
/// on a cell edge does not leak into the cell. One sample a side, not one near each of its two
/// corners: a floor that covers only a corner of the cell, short of the side's middle (a
/// diagonal edge), is missed, which moves that outline by less than half a cell (an agent
/// radius of a cell or more erodes such cells away anyway), while a bake casts a third fewer edge
/// rays (docs/benchmarks.md, "Measurements behind the bake's constants").
constexpr float kEdgeSamples[4][2] = {
    {kEdgeSampleMin, 0.5f}, {0.5f, kEdgeSampleMax}, {kEdgeSampleMax, 0.5f}, {0.5f, kEdgeSampleMin}};

/// True when no span of `own` lies within climb of `top`.
bool noSurfaceNear(std::span<const SolidSpan> own, int32_t top, int32_t climbCells) {
  for (const SolidSpan& mine : own) {
    if (std::abs(mine.maxY - top) <= climbCells) return false;
  }
  return true;
}

/// True when two columns hold as many spans and each pair of k-th spans has its tops within
/// climb: then no span of `theirs` lacks one of `own` near it. The common case inside a floor,
/// tested in one pass instead of every span against every span.
bool spanBySpanWithinClimb(std::span<const SolidSpan> own, std::span<const SolidSpan> theirs, int32_t climbCells) {
  if (own.size() != theirs.size()) return false;
  for (size_t k = 0; k < own.size(); ++k) {
    if (std::abs(own[k].maxY - theirs[k].maxY) > climbCells) return false;
  }
  return true;
}

/// True when `theirs` holds a walkable floor that no span of `own` is near (within climb).
bool hasUnmatchedFloor(std::span<const SolidSpan> own, std::span<const SolidSpan> theirs, int32_t climbCells) {
  for (const SolidSpan& floor : theirs) {
    if (floor.area != kAreaNull && noSurfaceNear(own, floor.maxY, climbCells)) return true;
  }
  return false;
}

/// Fills sides[c] for every ray cell c of `box` with the sides to sub-sample, as bits of
/// kEdgeSamples indices: the sides whose 4-neighbour's centre ray found a walkable floor that
/// this cell's centre ray has no surface near (within climb). That floor's edge crosses the cell
/// between the two centres, so the part of the cell it may cover lies towards that side; 0 means
/// no floor edge crosses the cell. Cells outside `box` hold no spans, so their sides are 0 and
/// they give their neighbours none. Each pair of neighbours is looked at once, row by row: the
/// common case, columns whose spans match one for one within climb (spanBySpanWithinClimb, which
/// is symmetric), then rules out both directions at once.
void floorEdgeSides(const ColumnLists& centre, const std::vector<uint8_t>& rayCells, const SolidHeightfield& field,
                    const CellBox& box, int32_t climbCells, std::vector<uint8_t>& sides) {
  sides.assign(rayCells.size(), 0);
  const auto width = static_cast<size_t>(field.width);
  // Bits by direction, as kEdgeSamples: -x 0, +z 1, +x 2, -z 3.
  const auto visitPair = [&](size_t cell, size_t neighbour, uint8_t towardsNeighbour, uint8_t towardsCell) {
    const std::span<const SolidSpan> own = centre.of(cell), theirs = centre.of(neighbour);
    if (spanBySpanWithinClimb(own, theirs, climbCells)) return;
    if (rayCells[cell] != 0 && hasUnmatchedFloor(own, theirs, climbCells)) sides[cell] |= towardsNeighbour;
    if (rayCells[neighbour] != 0 && hasUnmatchedFloor(theirs, own, climbCells)) sides[neighbour] |= towardsCell;
  };
  for (int32_t cz = box.minZ; cz <= box.maxZ; ++cz) {
    for (int32_t cx = box.minX; cx <= box.maxX; ++cx) {
      const size_t cell = static_cast<size_t>(cx) + static_cast<size_t>(cz) * width;
      if (cx + 1 < field.width) visitPair(cell, cell + 1, 1u << 2, 1u << 0);
      if (cz + 1 < field.depth) visitPair(cell, cell + width, 1u << 1, 1u << 3);
    }
  }
}

/// Side of the square blocks of cells the ray passes walk, cells (4 x 4 = kPacketSize).
constexpr int32_t kBlockCells = 4;

/// Calls fn(cx, cz, column, blockEnd) for every cell of the blocks of `field` that overlap
/// `box`, block by block (kBlockCells square, row-major within a block, blocks row-major);
/// blockEnd is true on a block's last cell. The blocks are aligned to the field, not to the box.
template <class Fn>
void forEachCellByBlock(const SolidHeightfield& field, const CellBox& box, Fn&& fn) {
  if (box.empty()) return;
  const int32_t firstBlockX = box.minX / kBlockCells * kBlockCells, firstBlockZ = box.minZ / kBlockCells * kBlockCells;
  for (int32_t bz = firstBlockZ; bz <= box.maxZ; bz += kBlockCells) {
    for (int32_t bx = firstBlockX; bx <= box.maxX; bx += kBlockCells) {
      const int32_t zEnd = std::min(bz + kBlockCells, field.depth), xEnd = std::min(bx + kBlockCells, field.width);
      for (int32_t cz = bz; cz < zEnd; ++cz) {
        for (int32_t cx = bx; cx < xEnd; ++cx) {
          fn(cx, cz, static_cast<uint32_t>(cx + cz * field.width), cz + 1 == zEnd && cx + 1 == xEnd);
        }
      }
    }
  }
}

/// Counting sort of the rasterized pieces by column into `sorted`. Within a column, pieces keep
/// their (deterministic) generation order: each column's first entry is set to its list's end,
/// then the pieces are placed back to front, which leaves it at the list's start.
void bucketByColumn(const std::vector<ColumnSpan>& pieces, size_t cellCount, ColumnLists& sorted) {
  sorted.start(cellCount);
  for (const ColumnSpan& piece : pieces) ++sorted.count[piece.column];
  uint32_t end = 0;
  for (size_t c = 0; c < cellCount; ++c) sorted.first[c] = end += sorted.count[c];
  sorted.spans.resize(pieces.size());
  for (auto piece = pieces.rbegin(); piece != pieces.rend(); ++piece) sorted.spans[--sorted.first[piece->column]] = piece->span;
}

/// Appends `from` at `to`; returns the end of the copy. Columns hold a few spans, where a plain
/// loop beats a library copy call.
SolidSpan* appendSpans(std::span<const SolidSpan> from, SolidSpan* to) {
  for (const SolidSpan& span : from) *to++ = span;
  return to;
}

/// Pass 3: each column's centre-ray, edge-ray and rasterized spans, sorted and merged, become
/// the column of `field`. Only the columns in field.occupied hold any; the others stay empty.
void mergeColumns(const VoxelizeScratch& scratch, size_t cellCount, int32_t mergeClimbCells, SolidHeightfield& field) {
  field.columnStart.resize(cellCount + 1);
  field.spans.resize(scratch.centre.spans.size() + scratch.edge.spans.size() + scratch.raster.spans.size());
  SolidSpan* const base = field.spans.data();
  const CellBox box = field.columnsToVisit();
  const auto width = static_cast<size_t>(field.width);
  uint32_t written = 0;
  size_t column = 0;  // the columns before `column` have their start
  const auto skipTo = [&](size_t end) {
    std::fill(field.columnStart.begin() + static_cast<std::ptrdiff_t>(column),
              field.columnStart.begin() + static_cast<std::ptrdiff_t>(end), written);
    column = end;
  };
  for (int32_t cz = box.minZ; cz <= box.maxZ; ++cz) {
    skipTo(static_cast<size_t>(cz) * width + static_cast<size_t>(box.minX));
    for (; column <= static_cast<size_t>(cz) * width + static_cast<size_t>(box.maxX); ++column) {
      field.columnStart[column] = written;
      SolidSpan* const first = base + written;
      SolidSpan* last = appendSpans(scratch.centre.of(column), first);
      last = appendSpans(scratch.edge.of(column), last);
      last = appendSpans(scratch.raster.of(column), last);
      written += static_cast<uint32_t>(
          mergeColumnSpans(std::span<SolidSpan>(first, static_cast<size_t>(last - first)), mergeClimbCells));
    }
  }
  skipTo(cellCount + 1);
  field.spans.resize(written);
}

}  // namespace

void spansFromColumnHits(std::span<const ColumnHit> hits, float originY, const InputMesh& mesh,
                         std::span<const TriangleInfo> triangles, float cellHeightM,
                         std::vector<SolidSpan>& out) {
  // Bottom up, so that the spans come out lowest first. An up-facing hit directly above a
  // down-facing one is the top of a closed volume whose solid reaches down to where the ray
  // leaves it; each such pair is two neighbouring hits, and no hit belongs to two pairs (one
  // faces up, the other down), so walking the hits from either end finds the same pairs.
  for (size_t end = hits.size(); end > 0;) {
    size_t top = end - 1;
    const float lowestY = originY - hits[top].distanceM;
    if (top > 0 && triangles[hits[top].triangle].normalY < 0 && triangles[hits[top - 1].triangle].normalY > 0) --top;
    end = top;
    const TriangleInfo& info = triangles[hits[top].triangle];
    const float surfaceY = originY - hits[top].distanceM;
    const float bottomY = info.normalY > 0 ? lowestY : surfaceY;
    SolidSpan span;
    span.minY = floorCells(bottomY, cellHeightM);
    span.maxY = std::max(ceilCells(surfaceY, cellHeightM), span.minY + 1);
    span.area = info.normalY > 0 && info.walkable ? mesh.triAreas[hits[top].triangle] : kAreaNull;
    out.push_back(span);
  }
}

void voxelizeTile(const VoxelizeInput& input, SolidHeightfield& field) {
  thread_local VoxelizeScratch scratch;
  HitCollectingContext context;
  rtcInitIntersectContext(&context.embree);
  context.embree.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  context.embree.filter = recordAndRejectHit;  // needs RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION
  context.laneHits = &scratch.laneHits;
  context.rayTriangles = input.rayTriangles.data();

  const size_t cellCount = static_cast<size_t>(field.width) * static_cast<size_t>(field.depth);
  scratch.rasterPieces.clear();
  CellBox occupied = rasterizeSteepTriangles(*input.mesh, input.tileTriangles, input.triangles, field, scratch.rasterPieces);
  bucketByColumn(scratch.rasterPieces, cellCount, scratch.raster);
  CellBox rayBox = markRayCells(input, field, scratch.rayCells);
  // No column outside the wall pieces' and the rays' cells gets a span: the passes below and
  // the stages after voxelization visit only this box.
  occupied.add(rayBox.minX, rayBox.minZ, rayBox.maxX, rayBox.maxZ);
  field.occupied = occupied;
  if (input.visitWholeField) {
    field.occupied.reset();
    rayBox = field.columnsToVisit();
    std::fill(scratch.rayCells.begin(), scratch.rayCells.end(), uint8_t{1});
  }

  const float originAboveBase = input.rayOriginY - field.origin.y;
  RayPacket packet;
  const auto addRay = [&](uint32_t column, float x, float z) {
    packet.columns[packet.count] = column;
    packet.x[packet.count] = x;
    packet.z[packet.count] = z;
    ++packet.count;
  };
  const auto worldX = [&](int32_t cx, float fraction) { return field.origin.x + (static_cast<float>(cx) + fraction) * field.cellSizeM; };
  const auto worldZ = [&](int32_t cz, float fraction) { return field.origin.z + (static_cast<float>(cz) + fraction) * field.cellSizeM; };

  // Traces the packet and appends each lane's spans, lowest first, to `lists` under the lane's
  // column. A column's rays are traced one after the other, so its spans lie together.
  const auto flushInto = [&](ColumnLists& lists) {
    castPacket(input.scene, packet, input.rayOriginY, context);
    for (int lane = 0; lane < packet.count; ++lane) {
      const auto before = static_cast<uint32_t>(lists.spans.size());
      // Lowest first, which leaves the column merge's insertion sort less to do.
      spansFromColumnHits(scratch.laneHits[lane], originAboveBase, *input.mesh, input.triangles, field.cellHeightM,
                          lists.spans);
      const uint32_t column = packet.columns[lane];
      if (lists.count[column] == 0) lists.first[column] = before;
      lists.count[column] += static_cast<uint32_t>(lists.spans.size()) - before;
    }
    packet.count = 0;
  };

  // Pass 1: one ray through every cell centre. A packet takes the cells of one 4 x 4 block
  // (kBlockCells): sixteen neighbouring vertical rays share most of their way down the BVH,
  // where a row of sixteen cells strays across more of it.
  scratch.centre.start(cellCount);
  forEachCellByBlock(field, rayBox, [&](int32_t cx, int32_t cz, uint32_t column, bool blockEnd) {
    if (scratch.rayCells[column] != 0) addRay(column, worldX(cx, 0.5f), worldZ(cz, 0.5f));
    if (packet.count == kPacketSize || (blockEnd && packet.count > 0)) flushInto(scratch.centre);
  });

  // Pass 2: sub-sample the cells at floor edges (so partly covered cells count) at the middle
  // of each side a floor comes from, block by block, sixteen rays per packet (a cell's rays may
  // straddle two packets; they stay in side order).
  scratch.edge.start(cellCount);
  floorEdgeSides(scratch.centre, scratch.rayCells, field, rayBox, input.mergeClimbCells, scratch.edgeSides);
  forEachCellByBlock(field, rayBox, [&](int32_t cx, int32_t cz, uint32_t column, bool) {
    const uint8_t sides = scratch.edgeSides[column];
    for (int k = 0; k < 4 && sides != 0; ++k) {
      if ((sides & (1u << k)) == 0) continue;
      addRay(column, worldX(cx, kEdgeSamples[k][0]), worldZ(cz, kEdgeSamples[k][1]));
      if (packet.count == kPacketSize) flushInto(scratch.edge);
    }
  });
  if (packet.count > 0) flushInto(scratch.edge);

  // Pass 3: each column's ray spans plus its rasterized steep pieces, merged.
  mergeColumns(scratch, cellCount, input.mergeClimbCells, field);
}

}  // namespace nav::bake
