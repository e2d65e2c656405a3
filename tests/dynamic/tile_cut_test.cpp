/// @file tile_cut_test.cpp
/// cutTile on a hand-made flat 10 m x 10 m tile of three polygons with known answers: every
/// footprint kind (inside one polygon, across a shared edge, across the tile border, a turned
/// box, a 12-gon) removes exactly its overlap area, leaves convex polygons of the tile's winding
/// with symmetric neighbours, portal edges on the border only (their length shortened by exactly
/// what the footprint covers), one connected surface, and detail meshes covering each polygon;
/// heights at new corners come from the detail surface; height ranges, layers, whole-tile
/// footprints, empty input, determinism, limits and bad input.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>
#include <vector>

#include "nav/dynamic/tile_cut.h"
#include "nav/runtime/nav_mesh.h"
#include "tile_cut_checks.h"

namespace {

using namespace nav;
using dynamic::CutParams;
using dynamic::Footprint;

constexpr float kTileSizeM = 10;

/// The flat tile (y = 0) of three polygons: A = [0,4] x [0,10] (with a collinear vertex at
/// (4, 6)), B = [4,10] x [0,6], C = [4,10] x [6,10]; border edges are portals. Each polygon's
/// detail mesh is a fan round a detail vertex at its centre, raised by `bumpM` in B.
TileData threePolyTile(float bumpM = 0) {
  TileData tile;
  tile.verts = {{0, 0, 0}, {4, 0, 0}, {4, 0, 6}, {4, 0, 10}, {0, 0, 10}, {10, 0, 0}, {10, 0, 6}, {10, 0, 10}};
  const uint16_t negZ = edgeToPortal(TileSide::NegZ), posZ = edgeToPortal(TileSide::PosZ);
  const uint16_t negX = edgeToPortal(TileSide::NegX), posX = edgeToPortal(TileSide::PosX);
  auto poly = [](std::vector<uint16_t> verts, std::vector<uint16_t> codes) {
    Poly p;
    p.vertCount = static_cast<uint8_t>(verts.size());
    for (size_t i = 0; i < verts.size(); ++i) {
      p.verts[i] = verts[i];
      p.neighbours[i] = codes[i];
    }
    return p;
  };
  tile.polys = {poly({0, 1, 2, 3, 4}, {negZ, edgeToPoly(1), edgeToPoly(2), posZ, negX}),
                poly({1, 5, 6, 2}, {negZ, posX, edgeToPoly(2), edgeToPoly(0)}),
                poly({2, 6, 7, 3}, {edgeToPoly(1), posX, posZ, edgeToPoly(0)})};
  const Vec3 centres[3] = {{2, 0, 5}, {7, bumpM, 3}, {7, 0, 8}};
  for (size_t p = 0; p < 3; ++p) {
    const Poly& q = tile.polys[p];
    tile.detailMeshes.push_back(DetailSubMesh{uint32_t(p), uint32_t(tile.detailTris.size()), 1, q.vertCount});
    tile.detailVerts.push_back(centres[p]);
    for (uint8_t i = 0; i < q.vertCount; ++i) {
      tile.detailTris.push_back(DetailTri{{i, uint8_t((i + 1) % q.vertCount), q.vertCount}, 1});
    }
  }
  for (const Vec3& v : tile.verts) tile.bounds.expand(v);
  for (const Vec3& v : tile.detailVerts) tile.bounds.expand(v);
  return tile;
}

CutParams tileParams(int maxVerts = 6) {
  CutParams params;
  params.maxVertsPerPoly = maxVerts;
  params.tileSizeM = kTileSizeM;
  return params;
}

/// Total length of the portal edges on `side`.
double portalLengthM(const TileData& tile, TileSide side) {
  double total = 0;
  for (const Poly& poly : tile.polys) {
    for (int e = 0; e < poly.vertCount; ++e) {
      if (poly.neighbours[e] != edgeToPortal(side)) continue;
      const Vec3& a = tile.verts[poly.verts[e]];
      const Vec3& b = tile.verts[poly.verts[(e + 1) % poly.vertCount]];
      total += std::hypot(double(b.x) - a.x, double(b.z) - a.z);
    }
  }
  return total;
}

/// Number of polygons reached from polygon 0 over internal links.
size_t reachable(const TileData& tile) {
  if (tile.polys.empty()) return 0;
  std::vector<bool> seen(tile.polys.size(), false);
  std::queue<size_t> open;
  open.push(0);
  seen[0] = true;
  size_t count = 0;
  while (!open.empty()) {
    const size_t p = open.front();
    open.pop();
    ++count;
    for (int e = 0; e < tile.polys[p].vertCount; ++e) {
      const uint16_t code = tile.polys[p].neighbours[e];
      if (isInternal(code) && !seen[code - 1u]) {
        seen[code - 1u] = true;
        open.push(code - 1u);
      }
    }
  }
  return count;
}

struct AnalyticCase {
  const char* name;
  Footprint footprint;
  double overlapM2;    ///< exact area of footprint and tile in common
  double posXPortalM;  ///< length of +x portal edges left
};

std::vector<AnalyticCase> analyticCases() {
  const Footprint turned = nav::test::boxFootprint(4, 6, 1, 0.75f, 0.5f, -1, 1);
  const Footprint cylinder = nav::test::ngonFootprint(2, 8, 1, 12, -1, 1);
  return {
      {"square inside one polygon", nav::test::boxFootprint(7, 3, 1, 1, 0, -1, 1), 4, 10},
      {"square across a shared edge", nav::test::boxFootprint(4, 3, 1, 1, 0, -1, 1), 4, 10},
      {"square across the tile border", nav::test::boxFootprint(10, 8, 1, 1, 0, -1, 1), 2, 8},
      {"turned box over a T vertex", turned, 3, 10},
      {"12-gon", cylinder, 3.0, 10},
  };
}

void checkCut(const TileData& tile, const std::vector<Footprint>& footprints, double overlapM2,
              const CutParams& params) {
  Result<TileData> cut = dynamic::cutTile(tile, footprints, params);
  REQUIRE(cut.ok());
  const TileData& out = cut.value();
  CHECK(walkableAreaXZ(out) == Approx(walkableAreaXZ(tile) - overlapM2).margin(1e-4));
  CHECK(nav::test::cutTileProblem(out, footprints, params, 1) == "");
  CHECK(reachable(out) == out.polys.size());
  for (const Poly& poly : out.polys) CHECK(poly.vertCount <= params.maxVertsPerPoly);
  CHECK(out.bvTree.size() == 2 * out.polys.size() - 1);
  CHECK(runtime::NavMesh::prepareTile(out).ok());
}

/// A tile of `columns` x `rows` separate 1 m quads (4 vertices each, no neighbours) on a 1.5 m
/// pitch, and footprints: a 0.2 m strip across every column, and with `rowStrips` one across
/// every row too.
TileData quadField(int columns, int rows) {
  TileData tile;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) {
      const float x = 1.5f * float(c), z = 1.5f * float(r);
      const auto base = static_cast<uint16_t>(tile.verts.size());
      tile.verts.insert(tile.verts.end(), {{x, 0, z}, {x + 1, 0, z}, {x + 1, 0, z + 1}, {x, 0, z + 1}});
      Poly poly;
      poly.vertCount = 4;
      for (uint16_t i = 0; i < 4; ++i) poly.verts[i] = uint16_t(base + i);
      tile.polys.push_back(poly);
    }
  }
  for (const Vec3& v : tile.verts) tile.bounds.expand(v);
  return tile;
}

std::vector<Footprint> strips(int columns, int rows, bool rowStrips) {
  std::vector<Footprint> out;
  const float spanM = 1.5f * float(std::max(columns, rows)) + 1;
  for (int c = 0; c < columns; ++c)
    out.push_back(nav::test::boxFootprint(1.5f * float(c) + 0.5f, spanM / 2, 0.1f, spanM, 0, -1, 1));
  for (int r = 0; rowStrips && r < rows; ++r)
    out.push_back(nav::test::boxFootprint(spanM / 2, 1.5f * float(r) + 0.5f, spanM, 0.1f, 0, -1, 1));
  return out;
}

}  // namespace

TEST_CASE("cutTile: each footprint kind removes exactly its overlap", "[dynamic][cut]") {
  const TileData tile = threePolyTile();
  for (const AnalyticCase& c : analyticCases()) {
    INFO(c.name);
    REQUIRE(nav::test::outlineArea(c.footprint) >= c.overlapM2 - 1e-6);
    checkCut(tile, {c.footprint}, c.overlapM2, tileParams());
    Result<TileData> cut = dynamic::cutTile(tile, std::vector<Footprint>{c.footprint}, tileParams());
    REQUIRE(cut.ok());
    CHECK(portalLengthM(cut.value(), TileSide::PosX) == Approx(c.posXPortalM).margin(1e-4));
    CHECK(portalLengthM(cut.value(), TileSide::NegX) == Approx(10).margin(1e-4));
    CHECK(portalLengthM(cut.value(), TileSide::NegZ) == Approx(10).margin(1e-4));
    CHECK(portalLengthM(cut.value(), TileSide::PosZ) == Approx(10).margin(1e-4));
  }
}

TEST_CASE("cutTile: without a tile square, edges on a portal edge keep its code", "[dynamic][cut]") {
  const std::vector<Footprint> acrossBorder{nav::test::boxFootprint(10, 8, 1, 1, 0, -1, 1)};
  CutParams noSquare;  // tileSizeM 0
  Result<TileData> cut = dynamic::cutTile(threePolyTile(), acrossBorder, noSquare);
  REQUIRE(cut.ok());
  CHECK(portalLengthM(cut.value(), TileSide::PosX) == Approx(8).margin(1e-4));
  CHECK(portalLengthM(cut.value(), TileSide::PosZ) == Approx(10).margin(1e-4));
  // With a tile square elsewhere, the border edges are no longer on it: walls.
  CutParams elsewhere = tileParams();
  elsewhere.tileMinX = 100;
  Result<TileData> off = dynamic::cutTile(threePolyTile(), acrossBorder, elsewhere);
  REQUIRE(off.ok());
  CHECK(portalLengthM(off.value(), TileSide::PosX) == 0);
}

TEST_CASE("cutTile: every footprint kind at once, at every polygon size limit", "[dynamic][cut]") {
  std::vector<Footprint> all;
  double overlap = 0;
  for (const AnalyticCase& c : analyticCases()) {
    all.push_back(c.footprint);
    overlap += c.overlapM2;
  }
  for (int maxVerts = 3; maxVerts <= 8; ++maxVerts) {
    INFO("maxVertsPerPoly " << maxVerts);
    checkCut(threePolyTile(), all, overlap, tileParams(maxVerts));
  }
}

TEST_CASE("cutTile: polygons no footprint touches stay as they were, first", "[dynamic][cut]") {
  // Next to a cut polygon, an untouched one keeps its area and vertices, plus the vertices the
  // cut puts on their shared edges (at most 8 vertices here, so none is split).
  const TileData tile = threePolyTile();
  const std::vector<Footprint> inB{nav::test::boxFootprint(7, 3, 1, 1, 0, -1, 1)};
  Result<TileData> cut = dynamic::cutTile(tile, inB, tileParams(8));
  REQUIRE(cut.ok());
  const TileData& out = cut.value();
  REQUIRE(out.polys.size() >= 6);  // A, C and B's four pieces round the hole
  for (size_t k = 0; k < 2; ++k) {
    const Poly& before = tile.polys[k == 0 ? 0 : 2];
    const Poly& after = out.polys[k];
    CHECK(after.vertCount > before.vertCount);  // (4, 2) and (4, 4) on A, (8, 6) on C
    CHECK(nav::test::twiceAreaXZ(out, after) == Approx(nav::test::twiceAreaXZ(tile, before)));
    for (int i = 0; i < before.vertCount; ++i) {
      bool kept = false;
      for (int j = 0; j < after.vertCount; ++j) kept = kept || out.verts[after.verts[j]] == tile.verts[before.verts[i]];
      CHECK(kept);
    }
  }
  // Polygons that share nothing with a cut one come out identical.
  const TileData field = quadField(3, 1);
  const std::vector<Footprint> inMiddle{nav::test::boxFootprint(2, 0.5f, 0.2f, 0.2f, 0, -1, 1)};
  Result<TileData> fieldCut = dynamic::cutTile(field, inMiddle, CutParams{});
  REQUIRE(fieldCut.ok());
  REQUIRE(fieldCut.value().polys.size() == 6);
  for (size_t k = 0; k < 2; ++k) {
    const Poly& before = field.polys[k == 0 ? 0 : 2];
    const Poly& after = fieldCut.value().polys[k];
    CHECK(after.vertCount == before.vertCount);
    CHECK(after.flags == before.flags);
    CHECK(after.area == before.area);
    for (int i = 0; i < before.vertCount; ++i)
      CHECK(fieldCut.value().verts[after.verts[i]] == field.verts[before.verts[i]]);
  }
}

TEST_CASE("cutTile: a new corner inside a polygon takes the detail surface's height", "[dynamic][cut]") {
  const TileData tile = threePolyTile(0.3f);  // B's centre (7, 3) raised 0.3 m: height 0.1 z in its -z fan
  const std::vector<Footprint> inB{nav::test::boxFootprint(7, 2, 0.5f, 0.5f, 0, -1, 1)};
  Result<TileData> cut = dynamic::cutTile(tile, inB, tileParams());
  REQUIRE(cut.ok());
  CHECK(nav::test::cutTileProblem(cut.value(), inB, tileParams(), 1) == "");
  int corners = 0;
  for (const Vec3& v : cut.value().verts) {
    if (std::fabs(v.z - 1.5f) < 1e-4f && (std::fabs(v.x - 6.5f) < 1e-4f || std::fabs(v.x - 7.5f) < 1e-4f)) {
      CHECK(v.y == Approx(0.15).margin(1e-5));
      ++corners;
    }
  }
  CHECK(corners == 2);
}

TEST_CASE("cutTile: a footprint above or below the surface changes nothing", "[dynamic][cut]") {
  const TileData tile = threePolyTile(0.3f);
  for (const auto& [minY, maxY] : {std::pair{0.5f, 2.5f}, std::pair{-3.0f, -0.01f}}) {
    const std::vector<Footprint> footprints{nav::test::boxFootprint(4, 3, 1, 1, 0, minY, maxY)};
    Result<TileData> cut = dynamic::cutTile(tile, footprints, tileParams());
    REQUIRE(cut.ok());
    CHECK(cut.value() == tile);
  }
  // Touching the raised detail surface of B only (0.25 .. 0.3 m) still cuts.
  const std::vector<Footprint> bump{nav::test::boxFootprint(7, 3, 1, 1, 0, 0.25f, 1)};
  Result<TileData> cut = dynamic::cutTile(tile, bump, tileParams());
  REQUIRE(cut.ok());
  CHECK(walkableAreaXZ(cut.value()) == Approx(96).margin(1e-4));
}

TEST_CASE("cutTile: a footprint over the whole tile leaves a valid tile without polygons", "[dynamic][cut]") {
  const TileData tile = threePolyTile();
  const std::vector<Footprint> all{nav::test::boxFootprint(5, 5, 6, 6, 0, -1, 1)};
  Result<TileData> cut = dynamic::cutTile(tile, all, tileParams());
  REQUIRE(cut.ok());
  CHECK(cut.value().polys.empty());
  CHECK(cut.value().verts.empty());
  CHECK(cut.value().detailMeshes.empty());
  CHECK(validateTile(cut.value()).ok());
  CHECK(runtime::NavMesh::prepareTile(cut.value()).ok());
}

TEST_CASE("cutTile: no footprints give the tile back byte for byte; cuts are deterministic", "[dynamic][cut]") {
  const TileData tile = threePolyTile(0.3f);
  Result<TileData> same = dynamic::cutTile(tile, {}, tileParams());
  REQUIRE(same.ok());
  CHECK(encodeTile(same.value()) == encodeTile(tile));
  std::vector<Footprint> all;
  for (const AnalyticCase& c : analyticCases()) all.push_back(c.footprint);
  Result<TileData> first = dynamic::cutTile(tile, all, tileParams());
  Result<TileData> second = dynamic::cutTile(tile, all, tileParams());
  REQUIRE(first.ok());
  REQUIRE(second.ok());
  CHECK(encodeTile(first.value()) == encodeTile(second.value()));
}

TEST_CASE("cutTile: footprints given clockwise cut the same", "[dynamic][cut]") {
  const TileData tile = threePolyTile();
  Footprint forward = nav::test::ngonFootprint(2, 8, 1, 12, -1, 1);
  Footprint backward = forward;
  std::reverse(backward.outline.begin(), backward.outline.end());
  Result<TileData> a = dynamic::cutTile(tile, std::vector<Footprint>{forward}, tileParams());
  Result<TileData> b = dynamic::cutTile(tile, std::vector<Footprint>{backward}, tileParams());
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK(walkableAreaXZ(a.value()) == Approx(walkableAreaXZ(b.value())).margin(1e-6));
}

TEST_CASE("cutTile: bad footprints and params are errors naming the problem", "[dynamic][cut]") {
  const TileData tile = threePolyTile();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  struct Bad {
    Footprint footprint;
    const char* words;
  };
  const std::vector<Bad> bad = {
      {Footprint{{{0, 0, 0}, {1, 0, 0}}, -1, 1}, "outline points"},
      {Footprint{{{0, 0, 0}, {1, 0, 0}, {nan, 0, 1}}, -1, 1}, "non-finite"},
      {Footprint{{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, -1, 1}, "zero area"},
      {Footprint{{{0, 0, 0}, {1, 0, 0}, {1, 0, 1}}, 1, -1}, "height range"},
      {Footprint{{{0, 0, 0}, {4, 0, 0}, {4, 0, 4}, {2, 0, 1}, {0, 0, 4}}, -1, 1}, "not convex"},
      {nav::test::ngonFootprint(3, 3, 1, 40, -1, 1), "outline points"},
  };
  Footprint star;  // a pentagram: every turn the same way, but it loops twice
  for (int i = 0; i < 5; ++i) {
    const double angle = 2 * std::numbers::pi * (2 * i) / 5;
    star.outline.push_back(Vec3{5 + float(std::cos(angle)), 0, 5 + float(std::sin(angle))});
  }
  star.minYM = -1;
  star.maxYM = 1;
  std::vector<Bad> all = bad;
  all.push_back({star, "not convex"});
  for (const Bad& b : all) {
    INFO(b.words);
    const std::vector<Footprint> footprints{nav::test::boxFootprint(7, 3, 1, 1, 0, -1, 1), b.footprint};
    Result<TileData> cut = dynamic::cutTile(tile, footprints, tileParams());
    REQUIRE_FALSE(cut.ok());
    CHECK(cut.error().kind == ErrorKind::InvalidInput);
    CHECK_THAT(cut.error().message, Catch::Contains("footprint 1") && Catch::Contains(b.words));
  }
  const std::vector<Footprint> good{nav::test::boxFootprint(7, 3, 1, 1, 0, -1, 1)};
  for (int maxVerts : {2, 9}) {
    Result<TileData> cut = dynamic::cutTile(tile, good, tileParams(maxVerts));
    REQUIRE_FALSE(cut.ok());
    CHECK_THAT(cut.error().message, Catch::Contains("maxVertsPerPoly"));
  }
  TileData broken = tile;
  broken.polys[0].verts[0] = 99;
  Result<TileData> cut = dynamic::cutTile(broken, good, tileParams());
  REQUIRE_FALSE(cut.ok());
  CHECK_THAT(cut.error().message, Catch::Contains("vertex index"));
}

TEST_CASE("cutTile: a cut beyond the vertex or polygon limits is a Limit error", "[dynamic][cut][limits]") {
  CutParams params;  // no tile square: no portals
  {
    const TileData tile = quadField(100, 100);  // 10 000 quads -> 20 000 pieces, 80 000 vertices
    Result<TileData> cut = dynamic::cutTile(tile, strips(100, 100, false), params);
    REQUIRE_FALSE(cut.ok());
    CHECK(cut.error().kind == ErrorKind::Limit);
    CHECK_THAT(cut.error().message, Catch::Contains("vertices"));
  }
  {
    const TileData tile = quadField(100, 100);  // 10 000 quads -> 40 000 pieces
    Result<TileData> cut = dynamic::cutTile(tile, strips(100, 100, true), params);
    REQUIRE_FALSE(cut.ok());
    CHECK(cut.error().kind == ErrorKind::Limit);
    CHECK_THAT(cut.error().message, Catch::Contains("polygons"));
  }
  {
    const TileData tile = quadField(60, 60);  // 3 600 quads -> 7 200 pieces, 28 800 vertices: fits
    Result<TileData> cut = dynamic::cutTile(tile, strips(60, 60, false), params);
    REQUIRE(cut.ok());
    CHECK(cut.value().polys.size() == 7200);
    CHECK(walkableAreaXZ(cut.value()) == Approx(3600 * 0.8).margin(1e-2));
  }
}

TEST_CASE("cutTile: a footprint cuts only the layer its height range holds", "[dynamic][cut][layers]") {
  // A 10 m floor at y = 0 and a 2 m wide bridge over it at y = 3 (z 4 .. 6), not linked.
  TileData tile;
  tile.verts = {{0, 0, 0}, {10, 0, 0}, {10, 0, 10}, {0, 0, 10}, {0, 3, 4}, {10, 3, 4}, {10, 3, 6}, {0, 3, 6}};
  for (uint16_t p = 0; p < 2; ++p) {
    Poly poly;
    poly.vertCount = 4;
    for (uint16_t i = 0; i < 4; ++i) poly.verts[i] = uint16_t(4 * p + i);
    tile.polys.push_back(poly);
  }
  for (const Vec3& v : tile.verts) tile.bounds.expand(v);
  const Footprint onFloor = nav::test::boxFootprint(5, 5, 1, 1, 0, -0.5f, 1);  // its edges cross the bridge's in XZ
  const Footprint onBridge = nav::test::boxFootprint(3, 5, 0.5f, 0.5f, 0, 2.5f, 4);
  for (const auto& footprints :
       {std::vector<Footprint>{onFloor}, std::vector<Footprint>{onBridge}, std::vector<Footprint>{onFloor, onBridge}}) {
    Result<TileData> cut = dynamic::cutTile(tile, footprints, CutParams{});
    REQUIRE(cut.ok());
    const TileData& out = cut.value();
    double floorM2 = 0, bridgeM2 = 0;
    for (const Poly& poly : out.polys) {
      const double area = 0.5 * nav::test::twiceAreaXZ(out, poly);
      for (int i = 0; i < poly.vertCount; ++i) {
        CHECK(out.verts[poly.verts[i]].y == out.verts[poly.verts[0]].y);  // no vertex from the other layer
      }
      (out.verts[poly.verts[0]].y > 1 ? bridgeM2 : floorM2) += area;
    }
    const bool floorCut = footprints.front().minYM<0, bridgeCut = footprints.back().minYM> 2;
    CHECK(floorM2 == Approx(floorCut ? 96 : 100).margin(1e-4));
    CHECK(bridgeM2 == Approx(bridgeCut ? 19 : 20).margin(1e-4));
    CHECK(nav::test::cutTileProblem(out, footprints, CutParams{}, 1) == "");
  }
}

TEST_CASE("cutTile: pieces whose union is convex are merged", "[dynamic][cut][merge]") {
  // Every footprint kind at once leaves 30 polygons at 8 vertices a polygon before pieces of one
  // source are merged back where their union is convex, 27 after.
  std::vector<Footprint> all;
  for (const AnalyticCase& c : analyticCases()) all.push_back(c.footprint);
  Result<TileData> cut = dynamic::cutTile(threePolyTile(), all, tileParams(8));
  REQUIRE(cut.ok());
  CHECK(cut.value().polys.size() == 27);
}
