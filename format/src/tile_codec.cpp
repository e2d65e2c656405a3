/// @file tile_codec.cpp
/// The tile blob codec: TileData <-> little-endian bytes, field by field (no memory images),
/// and the validation every decoded tile passes. docs/format.md ("Tile blob") specifies the
/// layout. The decoder treats its input as untrusted: each count is checked against the bytes
/// that remain before anything is allocated, and every index, code and float is validated.

#include <cmath>
#include <string>

#include "byte_io.h"
#include "nav/format/tile.h"

namespace nav {

namespace {

using detail::ByteReader;
using detail::ByteWriter;

constexpr uint8_t kTileMagic[4] = {'N', 'A', 'V', 'T'};
constexpr uint32_t kTileFormatVersion = 1;

// Encoded sizes of one element of each array, bytes (docs/format.md).
constexpr uint64_t kVertBytes = 12;
constexpr uint64_t kPolyBytes = 2 * kMaxVertsPerPoly + 2 * kMaxVertsPerPoly + 4;
constexpr uint64_t kDetailMeshBytes = 12;
constexpr uint64_t kDetailTriBytes = 4;
constexpr uint64_t kBvNodeBytes = 28;

Error tileError(const std::string& message) { return makeError(ErrorKind::InvalidInput, "tile blob: " + message); }

// Element counts of a tile, in blob order.
struct TileCounts {
  uint32_t verts = 0;
  uint32_t polys = 0;
  uint32_t detailMeshes = 0;
  uint32_t detailVerts = 0;
  uint32_t detailTris = 0;
  uint32_t bvNodes = 0;
};

void writePoly(ByteWriter& out, const Poly& poly) {
  for (uint16_t v : poly.verts) out.u16(v);
  for (uint16_t n : poly.neighbours) out.u16(n);
  out.u8(poly.vertCount);
  out.u8(poly.area);
  out.u16(poly.flags);
}

Poly readPoly(ByteReader& in) {
  Poly poly;
  for (uint16_t& v : poly.verts) v = in.u16();
  for (uint16_t& n : poly.neighbours) n = in.u16();
  poly.vertCount = in.u8();
  poly.area = in.u8();
  poly.flags = in.u16();
  return poly;
}

// Checks that `count` elements of `elementBytes` fit in what is left, before allocating.
Status checkCount(const ByteReader& in, uint64_t count, uint64_t elementBytes, const char* what) {
  if (!in.canRead(count, elementBytes)) {
    return tileError(std::string("truncated or bad ") + what + " count " + std::to_string(count) + " (needs " +
                     std::to_string(count * elementBytes) + " bytes, " + std::to_string(in.remaining()) +
                     " remain)");
  }
  return {};
}

Status readCounts(ByteReader& in, TileCounts& counts) {
  counts.verts = in.u32();
  counts.polys = in.u32();
  counts.detailMeshes = in.u32();
  counts.detailVerts = in.u32();
  counts.detailTris = in.u32();
  counts.bvNodes = in.u32();
  if (in.failed()) return tileError("truncated header");
  if (counts.verts > kMaxTileVerts) return tileError("vertex count " + std::to_string(counts.verts) + " above limit");
  if (counts.polys > kMaxTilePolys) return tileError("polygon count " + std::to_string(counts.polys) + " above limit");
  // Every array must fit in the remaining bytes together; checked one by one in read order too.
  uint64_t neededBytes = counts.verts * kVertBytes + counts.polys * kPolyBytes +
                         counts.detailMeshes * kDetailMeshBytes + counts.detailVerts * kVertBytes +
                         counts.detailTris * kDetailTriBytes + counts.bvNodes * kBvNodeBytes;
  if (neededBytes != in.remaining()) {
    return tileError("counts need " + std::to_string(neededBytes) + " bytes of arrays, blob has " +
                     std::to_string(in.remaining()));
  }
  return {};
}

Status readArrays(ByteReader& in, const TileCounts& counts, TileData& tile) {
  if (Status s = checkCount(in, counts.verts, kVertBytes, "vertex"); !s.ok()) return s;
  tile.verts.resize(counts.verts);
  for (Vec3& v : tile.verts) v = in.vec3();
  if (Status s = checkCount(in, counts.polys, kPolyBytes, "polygon"); !s.ok()) return s;
  tile.polys.resize(counts.polys);
  for (Poly& p : tile.polys) p = readPoly(in);
  if (Status s = checkCount(in, counts.detailMeshes, kDetailMeshBytes, "detail mesh"); !s.ok()) return s;
  tile.detailMeshes.resize(counts.detailMeshes);
  for (DetailSubMesh& m : tile.detailMeshes) {
    m.vertBase = in.u32();
    m.triBase = in.u32();
    m.vertCount = in.u16();
    m.triCount = in.u16();
  }
  if (Status s = checkCount(in, counts.detailVerts, kVertBytes, "detail vertex"); !s.ok()) return s;
  tile.detailVerts.resize(counts.detailVerts);
  for (Vec3& v : tile.detailVerts) v = in.vec3();
  if (Status s = checkCount(in, counts.detailTris, kDetailTriBytes, "detail triangle"); !s.ok()) return s;
  tile.detailTris.resize(counts.detailTris);
  for (DetailTri& t : tile.detailTris) {
    for (uint8_t& v : t.v) v = in.u8();
    t.edgeFlags = in.u8();
  }
  if (Status s = checkCount(in, counts.bvNodes, kBvNodeBytes, "BV node"); !s.ok()) return s;
  tile.bvTree.resize(counts.bvNodes);
  for (BvNode& node : tile.bvTree) {
    node.bounds = in.aabb();
    node.index = in.i32();
  }
  if (in.failed()) return tileError("truncated arrays");
  return {};
}

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const Aabb& box) { return finite(box.min) && finite(box.max); }
bool inside(const Vec3& v, const Aabb& box) {
  return v.x >= box.min.x && v.y >= box.min.y && v.z >= box.min.z && v.x <= box.max.x && v.y <= box.max.y &&
         v.z <= box.max.z;
}

Status validateVertices(const std::vector<Vec3>& verts, const Aabb& bounds, const char* what) {
  for (size_t i = 0; i < verts.size(); ++i) {
    if (!finite(verts[i])) return tileError(std::string(what) + " " + std::to_string(i) + " is not finite");
    if (!inside(verts[i], bounds)) return tileError(std::string(what) + " " + std::to_string(i) + " lies outside the tile bounds");
  }
  return {};
}

Status validateNeighbour(uint16_t code, size_t polyIndex, size_t polyCount, int edge) {
  std::string where = "polygon " + std::to_string(polyIndex) + " edge " + std::to_string(edge);
  if (isPortal(code)) {
    if ((code & ~kEdgePortalBit) > static_cast<uint16_t>(TileSide::NegZ)) return tileError(where + ": bad portal side");
  } else if (isInternal(code)) {
    size_t other = code - 1u;
    if (other >= polyCount) return tileError(where + ": neighbour polygon " + std::to_string(other) + " out of range");
    if (other == polyIndex) return tileError(where + ": polygon is its own neighbour");
  }
  return {};
}

Status validatePoly(const Poly& poly, size_t index, size_t vertCount, size_t polyCount) {
  std::string where = "polygon " + std::to_string(index);
  if (poly.vertCount < 3 || poly.vertCount > kMaxVertsPerPoly) {
    return tileError(where + ": vertex count " + std::to_string(poly.vertCount) + " not in 3..8");
  }
  if (poly.area == kAreaNull || poly.area >= kAreaCount) return tileError(where + ": area id " + std::to_string(poly.area) + " not in 1..63");
  for (int i = 0; i < kMaxVertsPerPoly; ++i) {
    if (i >= poly.vertCount) {
      if (poly.verts[i] != 0 || poly.neighbours[i] != 0) return tileError(where + ": unused vertex slot not zero");
      continue;
    }
    if (poly.verts[i] >= vertCount) return tileError(where + ": vertex index " + std::to_string(poly.verts[i]) + " out of range");
    if (Status s = validateNeighbour(poly.neighbours[i], index, polyCount, i); !s.ok()) return s;
  }
  return {};
}

Status validateDetail(const TileData& tile) {
  if (tile.detailMeshes.empty()) {
    if (!tile.detailVerts.empty() || !tile.detailTris.empty()) return tileError("detail vertices or triangles without detail meshes");
    return {};
  }
  if (tile.detailMeshes.size() != tile.polys.size()) return tileError("detail mesh count differs from polygon count");
  for (size_t i = 0; i < tile.detailMeshes.size(); ++i) {
    const DetailSubMesh& m = tile.detailMeshes[i];
    std::string where = "detail mesh " + std::to_string(i);
    if (uint64_t{m.vertBase} + m.vertCount > tile.detailVerts.size()) return tileError(where + ": vertices out of range");
    if (uint64_t{m.triBase} + m.triCount > tile.detailTris.size()) return tileError(where + ": triangles out of range");
    uint32_t indexLimit = uint32_t{tile.polys[i].vertCount} + m.vertCount;
    for (uint32_t t = m.triBase; t < m.triBase + m.triCount; ++t) {
      const DetailTri& tri = tile.detailTris[t];
      if (tri.v[0] >= indexLimit || tri.v[1] >= indexLimit || tri.v[2] >= indexLimit) {
        return tileError(where + ": triangle " + std::to_string(t) + " index out of range");
      }
      if (tri.edgeFlags > 7) return tileError(where + ": triangle " + std::to_string(t) + " has bad edge flags");
    }
  }
  return validateVertices(tile.detailVerts, tile.bounds, "detail vertex");
}

// The BV tree is depth first: an internal node's subtree (-index nodes, itself included) must end
// inside its parent's subtree and inside the array; leaves name existing polygons.
Status validateBvTree(const TileData& tile) {
  std::vector<size_t> subtreeEnds;
  const size_t nodeCount = tile.bvTree.size();
  for (size_t i = 0; i < nodeCount; ++i) {
    const BvNode& node = tile.bvTree[i];
    std::string where = "BV node " + std::to_string(i);
    if (!finite(node.bounds)) return tileError(where + ": bounds not finite");
    while (!subtreeEnds.empty() && subtreeEnds.back() <= i) subtreeEnds.pop_back();
    if (node.index >= 0) {
      if (static_cast<size_t>(node.index) >= tile.polys.size()) return tileError(where + ": polygon index out of range");
      continue;
    }
    uint64_t end = i + static_cast<uint64_t>(-static_cast<int64_t>(node.index));
    uint64_t limit = subtreeEnds.empty() ? nodeCount : subtreeEnds.back();
    if (end > limit) return tileError(where + ": subtree size runs past its parent or the array");
    subtreeEnds.push_back(static_cast<size_t>(end));
  }
  return {};
}

}  // namespace

std::vector<uint8_t> encodeTile(const TileData& tile) {
  ByteWriter out;
  for (uint8_t b : kTileMagic) out.u8(b);
  out.u32(kTileFormatVersion);
  out.i32(tile.x);
  out.i32(tile.z);
  out.u32(tile.layer);
  out.aabb(tile.bounds);
  out.u32(static_cast<uint32_t>(tile.verts.size()));
  out.u32(static_cast<uint32_t>(tile.polys.size()));
  out.u32(static_cast<uint32_t>(tile.detailMeshes.size()));
  out.u32(static_cast<uint32_t>(tile.detailVerts.size()));
  out.u32(static_cast<uint32_t>(tile.detailTris.size()));
  out.u32(static_cast<uint32_t>(tile.bvTree.size()));
  for (const Vec3& v : tile.verts) out.vec3(v);
  for (const Poly& p : tile.polys) writePoly(out, p);
  for (const DetailSubMesh& m : tile.detailMeshes) {
    out.u32(m.vertBase);
    out.u32(m.triBase);
    out.u16(m.vertCount);
    out.u16(m.triCount);
  }
  for (const Vec3& v : tile.detailVerts) out.vec3(v);
  for (const DetailTri& t : tile.detailTris) {
    for (uint8_t v : t.v) out.u8(v);
    out.u8(t.edgeFlags);
  }
  for (const BvNode& node : tile.bvTree) {
    out.aabb(node.bounds);
    out.i32(node.index);
  }
  return out.take();
}

Result<TileData> decodeTile(std::span<const uint8_t> bytes) {
  ByteReader in(bytes);
  uint8_t magic[4] = {in.u8(), in.u8(), in.u8(), in.u8()};
  uint32_t version = in.u32();
  if (in.failed()) return tileError("truncated header (" + std::to_string(bytes.size()) + " bytes)");
  if (!std::equal(magic, magic + 4, kTileMagic)) return tileError("wrong magic (not a navbake tile)");
  if (version == 0 || version > kTileFormatVersion) {
    return tileError("unsupported tile version " + std::to_string(version) + " (this build reads up to " +
                     std::to_string(kTileFormatVersion) + ")");
  }
  TileData tile;
  tile.x = in.i32();
  tile.z = in.i32();
  tile.layer = in.u32();
  tile.bounds = in.aabb();
  TileCounts counts;
  if (Status s = readCounts(in, counts); !s.ok()) return s.error();
  if (Status s = readArrays(in, counts, tile); !s.ok()) return s.error();
  if (Status s = validateTile(tile); !s.ok()) return s.error();
  return tile;
}

Status validateTile(const TileData& tile) {
  if (tile.verts.size() > kMaxTileVerts) return tileError("too many vertices");
  if (tile.polys.size() > kMaxTilePolys) return tileError("too many polygons");
  if (!finite(tile.bounds)) return tileError("bounds not finite");
  if (Status s = validateVertices(tile.verts, tile.bounds, "vertex"); !s.ok()) return s;
  for (size_t i = 0; i < tile.polys.size(); ++i) {
    if (Status s = validatePoly(tile.polys[i], i, tile.verts.size(), tile.polys.size()); !s.ok()) return s;
  }
  if (Status s = validateDetail(tile); !s.ok()) return s;
  return validateBvTree(tile);
}

double walkableAreaXZ(const TileData& tile) {
  double totalM2 = 0;
  for (const Poly& poly : tile.polys) {
    if (poly.vertCount > kMaxVertsPerPoly) continue;  // invalid polygon: validateTile reports it
    double twiceArea = 0;  // shoelace formula on (x, z)
    for (int i = 0; i < poly.vertCount; ++i) {
      if (poly.verts[i] >= tile.verts.size() || poly.verts[(i + 1) % poly.vertCount] >= tile.verts.size()) break;
      const Vec3& a = tile.verts[poly.verts[i]];
      const Vec3& b = tile.verts[poly.verts[(i + 1) % poly.vertCount]];
      twiceArea += double{a.x} * b.z - double{b.x} * a.z;
    }
    totalM2 += std::abs(twiceArea) * 0.5;
  }
  return totalM2;
}

}  // namespace nav
