/// @file nearest_layers_test.cpp
/// findNearestPoly over tiles that share a grid cell (layers) and tiles at negative grid
/// coordinates: the grid-cell lookup (Snapshot::slotsAt) must hand every layer of a cell to the
/// search, and the search's stop at an exact hit must keep the first polygon found on a tie.

#include <catch2/catch.hpp>

#include "core_fixtures.h"

using namespace nav;
using namespace nav::runtime;
using nav::test::GridSpec;

namespace {

/// 8 m tiles of 1 m cells at x = -1, 0 (z = -1), flat at `heightM`, on `layer`.
TileData gridTile(int32_t x, uint32_t layer, float heightM) {
  GridSpec spec;
  spec.tileX = x;
  spec.tileZ = -1;
  spec.height = [heightM](float, float) { return heightM; };
  TileData tile = nav::test::makeGridTile(spec);
  tile.layer = layer;
  return tile;
}

/// Tiles (-1, -1) layers 0 (y = 0) and 1 (y = 3), and (0, -1) layer 0 (y = 0).
std::unique_ptr<NavMesh> layeredMesh() {
  auto mesh = std::make_unique<NavMesh>(nav::test::gridParams(GridSpec{}));
  REQUIRE(mesh->addTile(gridTile(-1, 0, 0.0f)).ok());
  REQUIRE(mesh->addTile(gridTile(-1, 1, 3.0f)).ok());
  REQUIRE(mesh->addTile(gridTile(0, 0, 0.0f)).ok());
  return mesh;
}

/// The tile key of a found polygon's tile.
TileKey keyOf(const Snapshot& snapshot, PolyRef ref) {
  const TileData* tile = snapshot.polyOf(ref).first;
  REQUIRE(tile != nullptr);
  return TileKey{tile->x, tile->z, tile->layer};
}

}  // namespace

TEST_CASE("nearest polygon finds each layer of a grid cell at negative tile coordinates", "[runtime][layers][nearest]") {
  auto mesh = layeredMesh();
  NavQuery query(*mesh);
  const std::shared_ptr<const Snapshot> snapshot = mesh->snapshot();
  struct Case {
    Vec3 point;
    TileKey expected;
    float heightM;
  };
  const Case cases[] = {
      {{-4.5f, 0.2f, -3.5f}, {-1, -1, 0}, 0.0f},  // the lower floor of the layered cell
      {{-4.5f, 3.2f, -3.5f}, {-1, -1, 1}, 3.0f},  // the upper floor, right above it
      {{-4.5f, 2.0f, -3.5f}, {-1, -1, 1}, 3.0f},  // between the floors, nearer the upper one
      {{4.5f, 3.2f, -3.5f}, {0, -1, 0}, 0.0f},    // one layer only: the floor 3.2 m below
  };
  for (const Case& c : cases) {
    const NearestPoly nearest = query.findNearestPoly(c.point, {});
    REQUIRE(nearest.status == QueryStatus::Ok);
    CHECK(nearest.overPoly);
    CHECK(keyOf(*snapshot, nearest.ref) == c.expected);
    CHECK(nearest.point.y == Approx(c.heightM).margin(1e-5));
  }
}

TEST_CASE("a point on the edge between two tiles gets the first tile searched", "[runtime][layers][nearest]") {
  // Over both tiles' edge polygons at distance 0: the tie keeps the polygon found first, in the
  // lower grid column (the search stops there; a later exact hit must not replace it).
  auto mesh = layeredMesh();
  NavQuery query(*mesh);
  const NearestPoly nearest = query.findNearestPoly({0.0f, 0.1f, -3.5f}, {});
  REQUIRE(nearest.status == QueryStatus::Ok);
  CHECK(nearest.overPoly);
  CHECK(keyOf(*mesh->snapshot(), nearest.ref) == TileKey{-1, -1, 0});
  // Above the layered column's upper floor the edge point goes to the upper layer.
  const NearestPoly upper = query.findNearestPoly({0.0f, 3.1f, -3.5f}, {});
  REQUIRE(upper.status == QueryStatus::Ok);
  CHECK(keyOf(*mesh->snapshot(), upper.ref) == TileKey{-1, -1, 1});
}
