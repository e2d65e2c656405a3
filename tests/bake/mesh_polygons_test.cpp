/// @file mesh_polygons_test.cpp
/// Polygon stage and tile assembly: convex CCW polygons, neighbour links, portals, BV tree.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include "mesh_geometry.h"
#include "mesh_support.h"
#include "nav/format/bake_config.h"
#include "poly_mesh.h"
#include "tile_assembly.h"
#include "tile_pipeline.h"

namespace {

using nav::test::FieldSpec;

nav::BakeConfig testConfig(const FieldSpec& spec) {
  nav::BakeConfig config = nav::test::configFor(spec);
  config.maxEdgeLengthM = 3.0f;
  return config;
}

nav::bake::BakedTile bake(const FieldSpec& spec, const nav::BakeConfig& config) {
  return nav::bake::bakeTileMesh(nav::test::makeHeightfield(spec), nav::test::rectOf(spec), config);
}

nav::bake::BakedTile bake(const FieldSpec& spec) { return bake(spec, testConfig(spec)); }

double tileArea(const nav::TileData& tile) {
  double area = 0;
  for (const auto& p : tile.polys) area += nav::test::polygonAreaCcw(tile, p);
  return area;
}

/// Walkable cells of spec's tile proper, times the cell area.
double walkableCellArea(const FieldSpec& spec) {
  int64_t cells = 0;
  for (int32_t z = 0; z < spec.tileSizeCells; ++z) {
    for (int32_t x = 0; x < spec.tileSizeCells; ++x) {
      cells += spec.walkable(spec.tileX * spec.tileSizeCells + x, spec.tileZ * spec.tileSizeCells + z) ? 1 : 0;
    }
  }
  return double(cells) * spec.cellSizeM * spec.cellSizeM;
}

/// A plane with round holes, two of them across tile lines.
FieldSpec holedPlane() {
  FieldSpec spec;
  spec.walkable = [](int32_t gx, int32_t gz) {
    auto outside = [&](double cx, double cz, double r) { return (gx + 0.5 - cx) * (gx + 0.5 - cx) + (gz + 0.5 - cz) * (gz + 0.5 - cz) > r * r; };
    return outside(16, 16, 5) && outside(32, 20, 4) && outside(48, 32, 6) && outside(20, 44, 3);
  };
  return spec;
}

void checkPolygonShape(const nav::TileData& tile, const FieldSpec& spec, int maxVerts) {
  const float lo = float(spec.tileX * spec.tileSizeCells) * spec.cellSizeM;
  const float hiX = lo + float(spec.tileSizeCells) * spec.cellSizeM;
  const float loZ = float(spec.tileZ * spec.tileSizeCells) * spec.cellSizeM;
  const float hiZ = loZ + float(spec.tileSizeCells) * spec.cellSizeM;
  for (const auto& p : tile.polys) {
    REQUIRE(p.vertCount >= 3);
    REQUIRE(p.vertCount <= maxVerts);
    for (int i = 0; i < p.vertCount; ++i) {
      const nav::Vec3& a = tile.verts[p.verts[i]];
      const nav::Vec3& b = tile.verts[p.verts[(i + 1) % p.vertCount]];
      const nav::Vec3& c = tile.verts[p.verts[(i + 2) % p.vertCount]];
      CHECK(nav::bake::cross2(a, b, c) > 0);  // strictly convex, counter-clockwise seen from above
      CHECK((a.x >= lo && a.x <= hiX && a.z >= loZ && a.z <= hiZ));
    }
  }
}

TEST_CASE("polygons are convex, CCW from above, within the vertex limit and inside the tile", "[bake][mesh][polygons]") {
  for (int maxVerts : {3, 6, 8}) {
    FieldSpec spec = holedPlane();
    nav::BakeConfig config = testConfig(spec);
    config.maxVertsPerPoly = maxVerts;
    const auto baked = bake(spec, config);
    REQUIRE(!baked.tile.polys.empty());
    checkPolygonShape(baked.tile, spec, maxVerts);
    CHECK(nav::validateTile(baked.tile).ok());
    CHECK(baked.warnings.empty());
  }
}

TEST_CASE("neighbour codes are symmetric and link polygons sharing an edge", "[bake][mesh][polygons]") {
  const auto baked = bake(holedPlane());
  const nav::TileData& tile = baked.tile;
  size_t internalEdges = 0;
  for (size_t p = 0; p < tile.polys.size(); ++p) {
    const auto& poly = tile.polys[p];
    for (int e = 0; e < poly.vertCount; ++e) {
      if (!nav::isInternal(poly.neighbours[e])) continue;
      ++internalEdges;
      const size_t q = poly.neighbours[e] - 1u;
      const auto& other = tile.polys[q];
      const uint16_t v0 = poly.verts[e], v1 = poly.verts[(e + 1) % poly.vertCount];
      bool found = false;
      for (int f = 0; f < other.vertCount; ++f) {
        if (other.verts[f] == v1 && other.verts[(f + 1) % other.vertCount] == v0) {
          found = other.neighbours[f] == nav::edgeToPoly(uint32_t(p));
        }
      }
      CHECK(found);
    }
  }
  CHECK(internalEdges > 0);
}

TEST_CASE("polygons cover the walkable cells' area, and none covers a hole", "[bake][mesh][polygons]") {
  SECTION("a square region") {
    FieldSpec spec;
    spec.walkable = [](int32_t gx, int32_t gz) { return gx >= 3 && gx < 29 && gz >= 5 && gz < 27; };
    const auto baked = bake(spec);
    CHECK(tileArea(baked.tile) == Approx(walkableCellArea(spec)).epsilon(1e-6));
  }
  SECTION("a region with a square hole") {
    FieldSpec spec;
    spec.walkable = [](int32_t gx, int32_t gz) { return !(gx >= 12 && gx < 20 && gz >= 12 && gz < 20); };
    const auto baked = bake(spec);
    CHECK(tileArea(baked.tile) == Approx(walkableCellArea(spec)).epsilon(1e-6));
    for (const auto& p : baked.tile.polys) {
      CHECK_FALSE(nav::test::polygonContains(baked.tile, p, 16 * spec.cellSizeM, 16 * spec.cellSizeM));
    }
  }
  SECTION("round holes") {
    const FieldSpec spec = holedPlane();
    const auto baked = bake(spec);
    CHECK(tileArea(baked.tile) == Approx(walkableCellArea(spec)).epsilon(0.03));
    for (const auto& p : baked.tile.polys) {
      CHECK_FALSE(nav::test::polygonContains(baked.tile, p, 16 * spec.cellSizeM, 16 * spec.cellSizeM));
    }
  }
}

/// Portal segments of a tile side, as (along-line min, along-line max) with the line coordinate.
struct SideSegments {
  std::vector<std::pair<float, float>> spans;
  std::vector<float> lines;
};

SideSegments portalSegments(const nav::TileData& tile, nav::TileSide side) {
  SideSegments out;
  for (const auto& p : tile.polys) {
    for (int e = 0; e < p.vertCount; ++e) {
      if (p.neighbours[e] != nav::edgeToPortal(side)) continue;
      const nav::Vec3& a = tile.verts[p.verts[e]];
      const nav::Vec3& b = tile.verts[p.verts[(e + 1) % p.vertCount]];
      const bool alongZ = side == nav::TileSide::PosX || side == nav::TileSide::NegX;
      CHECK((alongZ ? a.x == b.x : a.z == b.z));
      out.lines.push_back(alongZ ? a.x : a.z);
      const float s0 = alongZ ? a.z : a.x, s1 = alongZ ? b.z : b.x;
      out.spans.push_back({std::min(s0, s1), std::max(s0, s1)});
    }
  }
  std::sort(out.spans.begin(), out.spans.end());
  return out;
}

/// The union of intervals, merged where they touch.
std::vector<std::pair<float, float>> unionOf(std::vector<std::pair<float, float>> spans) {
  std::vector<std::pair<float, float>> merged;
  for (const auto& s : spans) {
    if (!merged.empty() && s.first <= merged.back().second) merged.back().second = std::max(merged.back().second, s.second);
    else merged.push_back(s);
  }
  return merged;
}

TEST_CASE("an interior tile of a plane has portal edges on all four sides", "[bake][mesh][portals]") {
  FieldSpec spec;
  spec.tileX = 1;
  spec.tileZ = 1;
  const auto baked = bake(spec);
  const float sideM = float(spec.tileSizeCells) * spec.cellSizeM;
  for (auto side : {nav::TileSide::PosX, nav::TileSide::PosZ, nav::TileSide::NegX, nav::TileSide::NegZ}) {
    const SideSegments segments = portalSegments(baked.tile, side);
    REQUIRE(!segments.spans.empty());
    const auto merged = unionOf(segments.spans);
    REQUIRE(merged.size() == 1);
    CHECK(merged[0].second - merged[0].first == Approx(sideM));
    const float expectedLine = (side == nav::TileSide::PosX || side == nav::TileSide::PosZ) ? 2 * sideM : sideM;
    for (float line : segments.lines) CHECK(line == expectedLine);
  }
}

TEST_CASE("adjacent tiles' portal edges coincide exactly", "[bake][mesh][portals]") {
  FieldSpec left = holedPlane();
  FieldSpec right = left;
  right.tileX = 1;
  FieldSpec up = left;
  up.tileZ = 1;
  const auto a = bake(left), b = bake(right), c = bake(up);
  auto checkPair = [](const nav::TileData& lo, nav::TileSide loSide, const nav::TileData& hi, nav::TileSide hiSide) {
    const SideSegments s0 = portalSegments(lo, loSide), s1 = portalSegments(hi, hiSide);
    REQUIRE(!s0.spans.empty());
    REQUIRE(!s1.spans.empty());
    for (float line : s1.lines) CHECK(line == s0.lines.front());
    for (float line : s0.lines) CHECK(line == s0.lines.front());
    CHECK(unionOf(s0.spans) == unionOf(s1.spans));
    // Every segment overlaps a segment of the other side (identical or exactly overlapping).
    for (const auto& s : s0.spans) {
      CHECK(std::any_of(s1.spans.begin(), s1.spans.end(),
                        [&](const auto& t) { return std::min(s.second, t.second) > std::max(s.first, t.first); }));
    }
  };
  checkPair(a.tile, nav::TileSide::PosX, b.tile, nav::TileSide::NegX);
  checkPair(a.tile, nav::TileSide::PosZ, c.tile, nav::TileSide::NegZ);
  // The hole at (32, 20) cuts the x tile line: the portal there is interrupted.
  CHECK(unionOf(portalSegments(a.tile, nav::TileSide::PosX).spans).size() == 2);
}

TEST_CASE("polygons of neighbouring regions meet without gaps", "[bake][mesh][polygons]") {
  // Four quadrant regions with staircase borders, plus round holes: every wall edge must face a
  // non-walkable cell, so no crack opens between regions, and every shared edge is linked.
  FieldSpec spec = holedPlane();
  spec.region = [](int32_t gx, int32_t gz) {
    const int32_t split = 14 + (gz / 3) % 4;
    return uint16_t(1 + (gx >= split ? 1 : 0) + (gz >= 18 - (gx / 4) % 3 ? 2 : 0));
  };
  const auto baked = bake(spec);
  const nav::TileData& tile = baked.tile;
  REQUIRE(nav::validateTile(tile).ok());
  CHECK(tileArea(tile) == Approx(walkableCellArea(spec)).epsilon(0.03));
  size_t wallEdges = 0;
  for (const auto& p : tile.polys) {
    for (int e = 0; e < p.vertCount; ++e) {
      if (p.neighbours[e] != nav::kEdgeWall) continue;
      ++wallEdges;
      const nav::Vec3& a = tile.verts[p.verts[e]];
      const nav::Vec3& b = tile.verts[p.verts[(e + 1) % p.vertCount]];
      // Just outside the middle of the edge (to its right, seen from above).
      const double mx = 0.5 * (a.x + b.x), mz = 0.5 * (a.z + b.z);
      const double length = std::hypot(b.x - a.x, b.z - a.z);
      const double ox = mx - 0.01 * (b.z - a.z) / length, oz = mz + 0.01 * (b.x - a.x) / length;
      bool insideOther = false;
      for (const auto& q : tile.polys) insideOther = insideOther || nav::test::polygonContains(tile, q, ox, oz);
      CHECK_FALSE(insideOther);
    }
  }
  CHECK(wallEdges > 0);
}

TEST_CASE("polygons carry their area and never straddle an area border", "[bake][mesh][polygons]") {
  FieldSpec spec;
  auto water = [](int32_t gx, int32_t gz) { return gx >= 12 + gz / 4; };
  spec.area = [&](int32_t gx, int32_t gz) { return uint8_t(water(gx, gz) ? 2 : nav::kAreaGround); };
  const auto baked = bake(spec);
  REQUIRE(nav::validateTile(baked.tile).ok());
  double waterArea = 0;
  for (const auto& p : baked.tile.polys) {
    // Every vertex of a polygon lies in cells of its own area or on their boundary: test the
    // centroid's cell, which lies inside the polygon.
    double cx = 0, cz = 0;
    for (int i = 0; i < p.vertCount; ++i) {
      cx += baked.tile.verts[p.verts[i]].x / p.vertCount;
      cz += baked.tile.verts[p.verts[i]].z / p.vertCount;
    }
    const auto gx = int32_t(std::floor(cx / spec.cellSizeM)), gz = int32_t(std::floor(cz / spec.cellSizeM));
    CHECK(p.area == (water(gx, gz) ? 2 : nav::kAreaGround));
    if (p.area == 2) waterArea += nav::test::polygonAreaCcw(baked.tile, p);
  }
  int64_t waterCells = 0;
  for (int32_t gz = 0; gz < spec.tileSizeCells; ++gz) {
    for (int32_t gx = 0; gx < spec.tileSizeCells; ++gx) waterCells += water(gx, gz) ? 1 : 0;
  }
  CHECK(waterArea == Approx(double(waterCells) * spec.cellSizeM * spec.cellSizeM).epsilon(0.05));
}

TEST_CASE("the BV tree holds every polygon once and each node bounds its subtree", "[bake][mesh][bvtree]") {
  const auto baked = bake(holedPlane());
  const nav::TileData& tile = baked.tile;
  REQUIRE(tile.polys.size() >= 6);
  std::vector<int> seen(tile.polys.size(), 0);
  auto contains = [](const nav::Aabb& outer, const nav::Aabb& inner) {
    return outer.min.x <= inner.min.x && outer.min.y <= inner.min.y && outer.min.z <= inner.min.z &&
           outer.max.x >= inner.max.x && outer.max.y >= inner.max.y && outer.max.z >= inner.max.z;
  };
  for (size_t i = 0; i < tile.bvTree.size(); ++i) {
    const nav::BvNode& node = tile.bvTree[i];
    if (node.index >= 0) {
      ++seen[size_t(node.index)];
      const nav::Poly& p = tile.polys[size_t(node.index)];
      for (int v = 0; v < p.vertCount; ++v) {
        nav::Aabb point;
        point.expand(tile.verts[p.verts[v]]);
        CHECK(contains(node.bounds, point));
      }
      continue;
    }
    const size_t end = i + size_t(-node.index);
    REQUIRE(end <= tile.bvTree.size());
    for (size_t k = i + 1; k < end; ++k) CHECK(contains(node.bounds, tile.bvTree[k].bounds));
  }
  CHECK(std::all_of(seen.begin(), seen.end(), [](int n) { return n == 1; }));
  CHECK(-tile.bvTree[0].index == int32_t(tile.bvTree.size()));
}

TEST_CASE("ear clipping handles collinear vertices and reports failure instead of dropping", "[bake][mesh][polygons]") {
  using nav::bake::MeshVertex;
  // An L shape, counter-clockwise seen from above, with collinear points on its edges.
  std::vector<MeshVertex> l = {{0, 0, 0}, {0, 0, 2}, {0, 0, 4}, {2, 0, 4}, {2, 0, 2}, {4, 0, 2}, {6, 0, 2}, {6, 0, 0}, {3, 0, 0}};
  std::vector<std::array<uint16_t, 3>> tris;
  REQUIRE(nav::bake::triangulatePolygon(l, tris));
  CHECK(tris.size() == l.size() - 2);
  int64_t area = 0;
  for (const auto& t : tris) {
    const int64_t a = nav::bake::cross2(l[t[0]], l[t[1]], l[t[2]]);
    CHECK(a > 0);
    area += a;
  }
  CHECK(area == 2 * (6 * 2 + 2 * 2));
  // A self-overlapping "polygon" has no strict ear: the loose rule still covers it, or the
  // failure is reported; it is never silently cut short.
  std::vector<MeshVertex> bowtie = {{0, 0, 0}, {4, 0, 4}, {4, 0, 0}, {0, 0, 4}};
  tris.clear();
  const bool complete = nav::bake::triangulatePolygon(bowtie, tris);
  CHECK((!complete || tris.size() == 2));
}

}  // namespace

namespace {

TEST_CASE("a tile past the vertex limit drops contours with a warning, never wraps indices", "[bake][mesh][polygons]") {
  // 2 x 2 walkable islands on a 3-cell pitch over a 510-cell tile: 170^2 regions of 4 vertices.
  FieldSpec spec;
  spec.tileSizeCells = 510;
  spec.walkable = [](int32_t gx, int32_t gz) { return gx % 3 != 2 && gz % 3 != 2; };
  nav::BakeConfig config = testConfig(spec);
  config.detailSampleDistCells = 0;
  const auto baked = bake(spec, config);
  REQUIRE(nav::validateTile(baked.tile).ok());
  CHECK(baked.tile.verts.size() <= nav::kMaxTileVerts);
  CHECK(baked.tile.verts.size() > 60000);
  const size_t dropped = std::count_if(baked.warnings.begin(), baked.warnings.end(), [](const std::string& w) {
    return w.find("vertex limit") != std::string::npos;
  });
  CHECK(dropped == 170 * 170 - baked.tile.polys.size());
}

}  // namespace
