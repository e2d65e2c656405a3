#pragma once
/// @file tile.h
/// TileData: the cooked navmesh of one tile (polygons, vertices, neighbour and portal edges,
/// detail triangles, BV tree), and its byte codec. docs/format.md specifies the bytes.
///
/// Threading: plain data. encodeTile/decodeTile are pure functions, safe from any thread.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "nav/format/geometry.h"
#include "nav/format/result.h"

namespace nav {

/// Hard upper limit of vertices in one polygon (BakeConfig::maxVertsPerPoly may be lower).
inline constexpr int kMaxVertsPerPoly = 8;
/// Area id 0: not walkable; never stored on a polygon.
inline constexpr uint8_t kAreaNull = 0;
/// Area id 1: ordinary walkable ground, the default for untagged geometry.
inline constexpr uint8_t kAreaGround = 1;
/// Number of area ids (0 .. kAreaCount-1); ids 2.. are named by the .nav's area table.
inline constexpr int kAreaCount = 64;
/// Default polygon flags: bit 0 set means "walkable".
inline constexpr uint16_t kPolyFlagWalk = 1;

/// Neighbour code of a polygon edge with nothing beyond it (a wall or a drop).
inline constexpr uint16_t kEdgeWall = 0;
/// Bit set in a neighbour code when the edge is a portal to the adjacent tile.
inline constexpr uint16_t kEdgePortalBit = 0x8000;

/// The side of a tile a portal edge lies on.
enum class TileSide : uint8_t {
  PosX = 0,  ///< the edge lies on the tile's max-x boundary
  PosZ = 1,  ///< the edge lies on the tile's max-z boundary
  NegX = 2,  ///< the edge lies on the tile's min-x boundary
  NegZ = 3,  ///< the edge lies on the tile's min-z boundary
};

/// Neighbour code for an edge shared with polygon `polyIndex` of the same tile.
constexpr uint16_t edgeToPoly(uint32_t polyIndex) { return static_cast<uint16_t>(polyIndex + 1); }
/// Neighbour code for a portal edge on `side` of the tile.
constexpr uint16_t edgeToPortal(TileSide side) {
  return static_cast<uint16_t>(kEdgePortalBit | static_cast<uint16_t>(side));
}
/// True when `code` is a portal to an adjacent tile.
constexpr bool isPortal(uint16_t code) { return (code & kEdgePortalBit) != 0; }
/// True when `code` links to a polygon of the same tile.
constexpr bool isInternal(uint16_t code) { return code != kEdgeWall && !isPortal(code); }

/// One convex polygon, vertices counter-clockwise seen from above (+Y).
struct Poly {
  uint16_t verts[kMaxVertsPerPoly] = {};       ///< indices into TileData::verts
  uint16_t neighbours[kMaxVertsPerPoly] = {};  ///< edge i runs verts[i] -> verts[i+1]; see edgeTo*
  uint8_t vertCount = 0;                       ///< 3 .. kMaxVertsPerPoly
  uint8_t area = kAreaGround;                  ///< area id, 1 .. kAreaCount-1
  uint16_t flags = kPolyFlagWalk;              ///< user flags for query filters
  friend bool operator==(const Poly&, const Poly&) = default;
};

/// Where one polygon's detail triangles and extra detail vertices live.
struct DetailSubMesh {
  uint32_t vertBase = 0;   ///< first index into TileData::detailVerts
  uint32_t triBase = 0;    ///< first index into TileData::detailTris
  uint16_t vertCount = 0;  ///< detail vertices beyond the polygon's own
  uint16_t triCount = 0;   ///< detail triangles covering the polygon
  friend bool operator==(const DetailSubMesh&, const DetailSubMesh&) = default;
};

/// A detail triangle. Index i < poly.vertCount names the polygon's vertex i; otherwise
/// detailVerts[subMesh.vertBase + i - poly.vertCount]. Counter-clockwise seen from above.
struct DetailTri {
  uint8_t v[3] = {};  ///< vertex indices, see above
  uint8_t edgeFlags = 0;  ///< bit i set: edge v[i] -> v[(i+1)%3] lies on the polygon boundary
  friend bool operator==(const DetailTri&, const DetailTri&) = default;
};

/// A node of the tile's bounding-volume tree over polygons, in depth-first order.
struct BvNode {
  Aabb bounds;         ///< box of every polygon below this node, metres
  int32_t index = 0;   ///< >= 0: leaf, the polygon index; < 0: internal, -index = subtree size in nodes
  friend bool operator==(const BvNode&, const BvNode&) = default;
};

/// The cooked navmesh of one tile. Vertices are in world space.
struct TileData {
  int32_t x = 0;       ///< tile grid column
  int32_t z = 0;       ///< tile grid row
  uint32_t layer = 0;  ///< layer at (x, z); 0 for the single-layer bake
  Aabb bounds;         ///< box of every vertex and detail vertex, metres
  std::vector<Vec3> verts;                ///< polygon vertices
  std::vector<Poly> polys;                ///< polygons
  std::vector<DetailSubMesh> detailMeshes;  ///< one per polygon (same order), may be empty
  std::vector<Vec3> detailVerts;          ///< extra detail vertices
  std::vector<DetailTri> detailTris;      ///< detail triangles
  std::vector<BvNode> bvTree;             ///< BV tree, may be empty (runtime then scans)
  friend bool operator==(const TileData&, const TileData&) = default;
};

/// Limits the decoder enforces before allocating (an attacker's counts never reach malloc).
inline constexpr uint32_t kMaxTileVerts = 65535;
/// Most polygons a tile may hold (neighbour codes are 15 bits).
inline constexpr uint32_t kMaxTilePolys = 32767;

/// Serialises a tile to its raw (uncompressed) blob bytes. Deterministic.
std::vector<uint8_t> encodeTile(const TileData& tile);
/// Parses and validates raw blob bytes; every index, count and float is checked.
Result<TileData> decodeTile(std::span<const uint8_t> bytes);
/// Checks a TileData's internal consistency (indices in range, codes valid, polygons convex-sized).
Status validateTile(const TileData& tile);
/// Sum of the polygons' areas projected on the XZ plane, square metres.
double walkableAreaXZ(const TileData& tile);

}  // namespace nav
