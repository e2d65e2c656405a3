/// @file tile_codec_test.cpp
/// Tile blob codec: round trip, determinism, validation of every index and code, huge counts.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>

#include "alloc_probe.h"
#include "nav/format/tile.h"
#include "test_tiles.h"

using namespace nav;

namespace {

void putU32(std::vector<uint8_t>& bytes, size_t offset, uint32_t v) { std::memcpy(bytes.data() + offset, &v, 4); }

// Offset of the six u32 counts in a tile blob: magic, version, x, z, layer, bounds.
constexpr size_t kCountsOffset = 4 + 4 + 12 + 24;

}  // namespace

TEST_CASE("tile round trip keeps every field of a rich tile", "[format][tile]") {
  test::GridTileSpec spec;
  spec.x = -3;
  spec.z = 7;
  spec.layer = 2;
  spec.cells = 4;
  spec.waterArea = 5;
  spec.floorY = 1.25f;
  TileData tile = test::makeGridTile(spec);
  REQUIRE(tile.detailVerts.size() > 0);
  REQUIRE(tile.bvTree.size() == tile.polys.size() + 1);
  bool hasPortal = false;
  for (const Poly& p : tile.polys)
    for (int e = 0; e < p.vertCount; ++e) hasPortal |= isPortal(p.neighbours[e]);
  REQUIRE(hasPortal);

  Result<TileData> decoded = decodeTile(encodeTile(tile));
  REQUIRE(decoded.ok());
  CHECK(decoded.value() == tile);
}

TEST_CASE("tile encoding is deterministic and starts with its magic and version", "[format][tile]") {
  TileData tile = test::makeGridTile({});
  std::vector<uint8_t> a = encodeTile(tile);
  std::vector<uint8_t> b = encodeTile(test::makeGridTile({}));
  CHECK(a == b);
  REQUIRE(a.size() > 8);
  CHECK(std::memcmp(a.data(), "NAVT", 4) == 0);
  CHECK(a[4] == 1);
  // Size is exactly the documented layout: header + counts + arrays.
  size_t expected = kCountsOffset + 24 + tile.verts.size() * 12 + tile.polys.size() * 36 + tile.detailMeshes.size() * 12 +
                    tile.detailVerts.size() * 12 + tile.detailTris.size() * 4 + tile.bvTree.size() * 28;
  CHECK(a.size() == expected);
}

TEST_CASE("an empty tile round trips", "[format][tile]") {
  TileData tile;
  tile.x = 4;
  Result<TileData> decoded = decodeTile(encodeTile(tile));
  REQUIRE(decoded.ok());
  CHECK(decoded.value() == tile);
}

TEST_CASE("validateTile and decodeTile reject each kind of bad index, code and float", "[format][tile]") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  struct Mutation {
    const char* what;
    std::function<void(TileData&)> apply;
  };
  std::vector<Mutation> mutations = {
      {"vertex index", [](TileData& t) { t.polys[1].verts[2] = static_cast<uint16_t>(t.verts.size()); }},
      {"neighbour polygon", [](TileData& t) { t.polys[0].neighbours[1] = edgeToPoly(static_cast<uint32_t>(t.polys.size())); }},
      {"own neighbour", [](TileData& t) { t.polys[4].neighbours[0] = edgeToPoly(4); }},
      {"portal side", [](TileData& t) { t.polys[0].neighbours[0] = kEdgePortalBit | 4; }},
      {"area 0", [](TileData& t) { t.polys[2].area = kAreaNull; }},
      {"area 64", [](TileData& t) { t.polys[2].area = kAreaCount; }},
      {"vertex count 2", [](TileData& t) { t.polys[3].vertCount = 2; }},
      {"vertex count 9", [](TileData& t) { t.polys[3].vertCount = 9; }},
      {"unused slot", [](TileData& t) { t.polys[3].verts[6] = 1; }},
      {"NaN vertex", [nan](TileData& t) { t.verts[5].y = nan; }},
      {"vertex outside bounds", [](TileData& t) { t.verts[5].y = t.bounds.max.y + 1; }},
      {"infinite bounds", [](TileData& t) { t.bounds.max.x = std::numeric_limits<float>::infinity(); }},
      {"detail tri index", [](TileData& t) { t.detailTris[t.detailMeshes[1].triBase].v[1] = 4; }},
      {"detail edge flags", [](TileData& t) { t.detailTris[0].edgeFlags = 8; }},
      {"detail tri range", [](TileData& t) { t.detailMeshes.back().triCount += 1; }},
      {"detail vert range", [](TileData& t) { t.detailMeshes[0].vertBase = static_cast<uint32_t>(t.detailVerts.size()); }},
      {"detail mesh count", [](TileData& t) { t.detailMeshes.pop_back(); }},
      {"NaN detail vertex", [nan](TileData& t) { t.detailVerts[0].x = nan; }},
      {"BV leaf index", [](TileData& t) { t.bvTree[1].index = static_cast<int32_t>(t.polys.size()); }},
      {"BV subtree size", [](TileData& t) { t.bvTree[0].index -= 1; }},
      {"BV int min", [](TileData& t) { t.bvTree[0].index = std::numeric_limits<int32_t>::min(); }},
      {"BV nested subtree past parent", [](TileData& t) {
         t.bvTree[0].index = -3;
         t.bvTree[1].index = -3;
       }},
      {"BV NaN bounds", [nan](TileData& t) { t.bvTree[2].bounds.min.z = nan; }},
  };
  const TileData good = test::makeGridTile({});
  REQUIRE(validateTile(good).ok());
  for (const Mutation& m : mutations) {
    INFO(m.what);
    TileData bad = good;
    m.apply(bad);
    Status s = validateTile(bad);
    CHECK_FALSE(s.ok());
    Result<TileData> decoded = decodeTile(encodeTile(bad));
    CHECK_FALSE(decoded.ok());
    if (!decoded.ok()) CHECK(decoded.error().message.rfind("tile blob: ", 0) == 0);
  }
}

TEST_CASE("decodeTile rejects wrong magic, newer version, truncation and trailing bytes", "[format][tile]") {
  std::vector<uint8_t> bytes = encodeTile(test::makeGridTile({}));
  std::vector<uint8_t> badMagic = bytes;
  badMagic[0] = 'X';
  CHECK_FALSE(decodeTile(badMagic).ok());
  std::vector<uint8_t> newer = bytes;
  putU32(newer, 4, 2);
  Result<TileData> r = decodeTile(newer);
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.error().message, Catch::Contains("version 2"));
  for (size_t length = 0; length < bytes.size(); ++length) {
    INFO("prefix " << length);
    CHECK_FALSE(decodeTile(std::span(bytes).first(length)).ok());
  }
  std::vector<uint8_t> longer = bytes;
  longer.push_back(0);
  CHECK_FALSE(decodeTile(longer).ok());
}

TEST_CASE("decodeTile rejects huge claimed counts before allocating", "[format][tile][limits]") {
  std::vector<uint8_t> bytes = encodeTile(test::makeGridTile({}));
  for (int field = 0; field < 6; ++field) {
    for (uint32_t claim : {0xFFFFFFFFu, 65535u, 1u << 24}) {
      INFO("count field " << field << " claims " << claim);
      std::vector<uint8_t> forged = bytes;
      putU32(forged, kCountsOffset + 4 * static_cast<size_t>(field), claim);
      test::AllocationProbe probe;
      Result<TileData> r = decodeTile(forged);
      CHECK_FALSE(r.ok());
      // Nothing near the claimed size was requested: at most a few kilobytes for messages.
      CHECK(probe.largestBytes() < 64 * 1024);
    }
  }
}

TEST_CASE("walkableAreaXZ sums polygon areas projected on XZ", "[format][tile]") {
  test::GridTileSpec spec;
  spec.cells = 3;
  spec.tileSizeM = 6.0f;
  spec.floorY = 4.0f;
  CHECK(walkableAreaXZ(test::makeGridTile(spec)) == Approx(36.0));
  spec.dropLastPoly = true;
  CHECK(walkableAreaXZ(test::makeGridTile(spec)) == Approx(32.0));

  TileData slanted;  // a right triangle with legs 2 and 3 on a slope: XZ area is 3 m2
  slanted.verts = {{0, 0, 0}, {0, 5, 3}, {2, 1, 0}};
  Poly tri;
  tri.vertCount = 3;
  tri.verts[0] = 0;
  tri.verts[1] = 1;
  tri.verts[2] = 2;
  slanted.polys.push_back(tri);
  CHECK(walkableAreaXZ(slanted) == Approx(3.0));
}
