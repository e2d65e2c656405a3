/// @file voxelize.cpp
/// Voxelization of one tile with Embree rays. Each cell casts one vertical ray down through its
/// centre; an intersection filter records every surface crossing and rejects it, so a single
/// traversal yields the whole column. Hits are sorted by (distance, triangle) so the result never
/// depends on Embree's BVH or the thread count. Solid spans follow Recast's heightfield idea:
/// an up-facing hit is the top of a solid that extends down to the next down-facing hit (a
/// closed volume) or is one cell height thick (a one-sided surface). Vertical rays cannot see
/// walls, so non-walkable triangles are also rasterized conservatively (solid_raster.cpp) and
/// merged into the same columns.

#include "voxelize.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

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

/// Embree intersection filter: records each hit under its ray's id and rejects it so that
/// traversal goes on to the next surface.
void recordAndRejectHit(const RTCFilterFunctionNArguments* args) {
  auto* context = reinterpret_cast<HitCollectingContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const unsigned lane = RTCRayN_id(args->ray, args->N, i);
    const float distanceM = RTCRayN_tfar(args->ray, args->N, i);
    const uint32_t triangle = context->rayTriangles[RTCHitN_primID(args->hit, args->N, i)];
    (*context->laneHits)[lane].push_back(ColumnHit{distanceM, triangle});
    args->valid[i] = 0;
  }
}

bool hitLess(const ColumnHit& a, const ColumnHit& b) {
  if (a.distanceM != b.distanceM) return a.distanceM < b.distanceM;
  return a.triangle < b.triangle;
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
    std::sort(hits.begin(), hits.end(), hitLess);
    hits.erase(std::unique(hits.begin(), hits.end(),
                           [](const ColumnHit& a, const ColumnHit& b) {
                             return a.triangle == b.triangle && a.distanceM == b.distanceM;
                           }),
               hits.end());
  }
}

int32_t floorCells(float heightM, float cellHeightM) {
  return static_cast<int32_t>(std::floor(heightM / cellHeightM));
}

int32_t ceilCells(float heightM, float cellHeightM) {
  return static_cast<int32_t>(std::ceil(heightM / cellHeightM));
}

/// Marks the cells whose centre may lie under a ray triangle (by XZ box): only they cast rays.
void markRayCells(const VoxelizeInput& input, const SolidHeightfield& field, std::vector<uint8_t>& mask) {
  mask.assign(static_cast<size_t>(field.width) * static_cast<size_t>(field.depth), 0);
  const float cs = field.cellSizeM;
  for (const uint32_t t : input.tileTriangles) {
    if (input.triangles[t].steep) continue;
    float minX = 1e30f, maxX = -1e30f, minZ = 1e30f, maxZ = -1e30f;
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = input.mesh->verts[input.mesh->indices[3 * t + k]];
      minX = std::min(minX, p.x - field.origin.x);
      maxX = std::max(maxX, p.x - field.origin.x);
      minZ = std::min(minZ, p.z - field.origin.z);
      maxZ = std::max(maxZ, p.z - field.origin.z);
    }
    // Cell centres (c + 0.5) * cs inside [min, max].
    const auto x0 = std::max(0, static_cast<int32_t>(std::ceil(minX / cs - 0.5f)) - 1);
    const auto x1 = std::min(field.width - 1, static_cast<int32_t>(std::floor(maxX / cs - 0.5f)) + 1);
    const auto z0 = std::max(0, static_cast<int32_t>(std::ceil(minZ / cs - 0.5f)) - 1);
    const auto z1 = std::min(field.depth - 1, static_cast<int32_t>(std::floor(maxZ / cs - 0.5f)) + 1);
    for (int32_t cz = z0; cz <= z1; ++cz) {
      std::fill(mask.begin() + cz * field.width + x0, mask.begin() + cz * field.width + std::max(x0, x1 + 1), uint8_t{1});
    }
  }
}

/// Scratch memory reused across tiles by one thread.
struct VoxelizeScratch {
  std::array<std::vector<ColumnHit>, kPacketSize> laneHits;
  std::vector<SolidSpan> columnSpans;
  std::vector<ColumnSpan> rasterSpans;
  std::vector<uint32_t> rasterColumnStart;
  std::vector<SolidSpan> rasterByColumn;
  std::vector<uint8_t> rayCells;
  std::vector<SolidSpan> centreSpans;        ///< spans of every cell's centre ray
  std::vector<uint32_t> centreColumnStart;   ///< cellCount+1 offsets into centreSpans
  std::vector<SolidSpan> edgeSpans;          ///< spans of the floor-edge sub-samples
  std::vector<uint32_t> edgeColumnStart;     ///< cellCount+1 offsets into edgeSpans
};

/// Sub-sample positions (fractions of a cell) for cells at the edge of a floor: near the four
/// corners, inset so that a floor ending exactly on a cell edge does not leak into the cell.
constexpr float kEdgeSamples[4][2] = {{0.05f, 0.05f}, {0.95f, 0.05f}, {0.05f, 0.95f}, {0.95f, 0.95f}};

/// True when a 4-neighbour's centre ray found a walkable floor that this cell's centre ray has
/// no surface near (within climb): the floor's edge may cross this cell, so it is sub-sampled.
bool atFloorEdge(const VoxelizeScratch& scratch, const SolidHeightfield& field, int32_t cx, int32_t cz,
                 int32_t climbCells) {
  const auto spansOf = [&](int32_t x, int32_t z) {
    const size_t c = static_cast<size_t>(x + z * field.width);
    return std::span<const SolidSpan>(scratch.centreSpans.data() + scratch.centreColumnStart[c],
                                      scratch.centreSpans.data() + scratch.centreColumnStart[c + 1]);
  };
  const std::span<const SolidSpan> own = spansOf(cx, cz);
  for (int dir = 0; dir < 4; ++dir) {
    const int32_t nx = cx + kDirOffsetX[dir], nz = cz + kDirOffsetZ[dir];
    if (nx < 0 || nz < 0 || nx >= field.width || nz >= field.depth) continue;
    for (const SolidSpan& floor : spansOf(nx, nz)) {
      if (floor.area == kAreaNull) continue;
      const bool matched = std::any_of(own.begin(), own.end(), [&](const SolidSpan& mine) {
        return std::abs(mine.maxY - floor.maxY) <= climbCells;
      });
      if (!matched) return true;
    }
  }
  return false;
}

/// Counting sort of the rasterized pieces by column into `sorted`; `columnStart` gets
/// cellCount+1 offsets. Within a column, pieces keep their (deterministic) generation order.
void bucketByColumn(const std::vector<ColumnSpan>& pieces, size_t cellCount, std::vector<uint32_t>& columnStart,
                    std::vector<SolidSpan>& sorted) {
  columnStart.assign(cellCount + 1, 0);
  for (const ColumnSpan& piece : pieces) ++columnStart[piece.column + 1];
  for (size_t c = 0; c < cellCount; ++c) columnStart[c + 1] += columnStart[c];
  sorted.resize(pieces.size());
  std::vector<uint32_t>& cursor = columnStart;  // advanced while scattering, restored below
  for (const ColumnSpan& piece : pieces) sorted[cursor[piece.column]++] = piece.span;
  for (size_t c = cellCount; c > 0; --c) columnStart[c] = columnStart[c - 1];
  columnStart[0] = 0;
}

}  // namespace

void spansFromColumnHits(std::span<const ColumnHit> hits, float originY, const InputMesh& mesh,
                         std::span<const TriangleInfo> triangles, float cellHeightM,
                         std::vector<SolidSpan>& out) {
  for (size_t i = 0; i < hits.size(); ++i) {
    const TriangleInfo& info = triangles[hits[i].triangle];
    const float surfaceY = originY - hits[i].distanceM;
    float bottomY = surfaceY;
    uint8_t area = kAreaNull;
    if (info.normalY > 0) {
      if (info.walkable) area = mesh.triAreas[hits[i].triangle];
      // A closed volume: the solid reaches down to where the ray leaves it.
      if (i + 1 < hits.size() && triangles[hits[i + 1].triangle].normalY < 0) {
        ++i;
        bottomY = originY - hits[i].distanceM;
      }
    }
    SolidSpan span;
    span.minY = floorCells(bottomY, cellHeightM);
    span.maxY = std::max(ceilCells(surfaceY, cellHeightM), span.minY + 1);
    span.area = area;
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
  scratch.rasterSpans.clear();
  rasterizeSteepTriangles(*input.mesh, input.tileTriangles, input.triangles, field, scratch.rasterSpans);
  bucketByColumn(scratch.rasterSpans, cellCount, scratch.rasterColumnStart, scratch.rasterByColumn);
  markRayCells(input, field, scratch.rayCells);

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

  // Traces the packet and appends each lane's spans to `spans`, counting them per column in
  // columnStart[column + 1]. Packets are filled in column order, so spans stay grouped.
  const auto flushInto = [&](std::vector<SolidSpan>& spans, std::vector<uint32_t>& columnStart) {
    castPacket(input.scene, packet, input.rayOriginY, context);
    for (int lane = 0; lane < packet.count; ++lane) {
      const size_t before = spans.size();
      spansFromColumnHits(scratch.laneHits[lane], originAboveBase, *input.mesh, input.triangles, field.cellHeightM,
                          spans);
      columnStart[packet.columns[lane] + 1] += static_cast<uint32_t>(spans.size() - before);
    }
    packet.count = 0;
  };
  const auto prefixSum = [&](std::vector<uint32_t>& columnStart) {
    for (size_t c = 0; c < cellCount; ++c) columnStart[c + 1] += columnStart[c];
  };

  // Pass 1: one ray through every cell centre, sixteen cells per packet.
  scratch.centreSpans.clear();
  scratch.centreColumnStart.assign(cellCount + 1, 0);
  for (int32_t cz = 0; cz < field.depth; ++cz) {
    for (int32_t cx = 0; cx < field.width; ++cx) {
      const auto column = static_cast<uint32_t>(cx + cz * field.width);
      if (scratch.rayCells[column] == 0) continue;
      addRay(column, worldX(cx, 0.5f), worldZ(cz, 0.5f));
      if (packet.count == kPacketSize) flushInto(scratch.centreSpans, scratch.centreColumnStart);
    }
  }
  if (packet.count > 0) flushInto(scratch.centreSpans, scratch.centreColumnStart);
  prefixSum(scratch.centreColumnStart);

  // Pass 2: sub-sample the cells at floor edges (so partly covered cells count, as in a
  // conservative raster), four cells per packet.
  scratch.edgeSpans.clear();
  scratch.edgeColumnStart.assign(cellCount + 1, 0);
  for (int32_t cz = 0; cz < field.depth; ++cz) {
    for (int32_t cx = 0; cx < field.width; ++cx) {
      const auto column = static_cast<uint32_t>(cx + cz * field.width);
      if (scratch.rayCells[column] == 0 || !atFloorEdge(scratch, field, cx, cz, input.mergeClimbCells)) continue;
      for (const auto& sample : kEdgeSamples) addRay(column, worldX(cx, sample[0]), worldZ(cz, sample[1]));
      if (packet.count == kPacketSize) flushInto(scratch.edgeSpans, scratch.edgeColumnStart);
    }
  }
  if (packet.count > 0) flushInto(scratch.edgeSpans, scratch.edgeColumnStart);
  prefixSum(scratch.edgeColumnStart);

  // Pass 3: each column's ray spans plus its rasterized steep pieces, merged.
  field.columnStart.assign(cellCount + 1, 0);
  field.spans.clear();
  for (uint32_t column = 0; column < cellCount; ++column) {
    const uint32_t centreBegin = scratch.centreColumnStart[column], centreEnd = scratch.centreColumnStart[column + 1];
    field.columnStart[column] = static_cast<uint32_t>(field.spans.size());
    if (centreEnd - centreBegin <= 1 && scratch.edgeColumnStart[column] == scratch.edgeColumnStart[column + 1] &&
        scratch.rasterColumnStart[column] == scratch.rasterColumnStart[column + 1]) {
      if (centreEnd > centreBegin) field.spans.push_back(scratch.centreSpans[centreBegin]);  // nothing to merge
      continue;
    }
    scratch.columnSpans.assign(scratch.centreSpans.begin() + centreBegin, scratch.centreSpans.begin() + centreEnd);
    scratch.columnSpans.insert(scratch.columnSpans.end(), scratch.edgeSpans.begin() + scratch.edgeColumnStart[column],
                               scratch.edgeSpans.begin() + scratch.edgeColumnStart[column + 1]);
    scratch.columnSpans.insert(scratch.columnSpans.end(),
                               scratch.rasterByColumn.begin() + scratch.rasterColumnStart[column],
                               scratch.rasterByColumn.begin() + scratch.rasterColumnStart[column + 1]);
    mergeColumnSpans(scratch.columnSpans, input.mergeClimbCells);
    field.spans.insert(field.spans.end(), scratch.columnSpans.begin(), scratch.columnSpans.end());
  }
  field.columnStart[cellCount] = static_cast<uint32_t>(field.spans.size());
}

}  // namespace nav::bake
