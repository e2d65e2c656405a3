/// @file core_mesh_test.cpp
/// NavMesh tile store: cross-tile links rebuilt on add/remove, generational refs (stale after
/// replace/remove), snapshots that outlive a swap, updateFrom a newer .nav, swaps under queries.

#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <functional>
#include <optional>
#include <thread>

#include "core_fixtures.h"
#include "nav/format/container.h"
#include "snapshot_data.h"

using namespace nav;
using namespace nav::runtime;
using nav::test::GridSpec;

namespace {

GridSpec tileSpec(int32_t x, int32_t z) { return nav::test::gridSpecAt(x, z); }

/// Three flat tiles in a row, (0, 0) .. (2, 0): the mesh the swap stress tests query across.
void addTileRow(NavMesh& mesh) {
  for (int x = 0; x < 3; ++x) REQUIRE(mesh.addTile(nav::test::makeGridTile(tileSpec(x, 0))).ok());
}

/// Nearest polygons at both ends of the tile row, then A* between them. Null when a nearest
/// query failed (never expected); a StaleRef path means a swap came between the calls.
std::optional<PathResult> pathAcrossRow(NavQuery& query, std::vector<PolyRef>& corridor) {
  const NearestPoly a = query.findNearestPoly({1.5f, 0, 3.5f}, {});
  const NearestPoly b = query.findNearestPoly({22.5f, 0, 3.5f}, {});
  if (a.status != QueryStatus::Ok || b.status != QueryStatus::Ok) return std::nullopt;
  return query.findPath(a.ref, b.ref, a.point, b.point, {}, corridor);
}

/// Runs `reader` on two threads while this thread swaps the row's middle tile between open and
/// holed, until both readers have returned and at least `minSwaps` swaps are done. The readers
/// end by their own counts, never by a clock or a flag, so how much the two overlap changes the
/// run's length but not its result.
void swapWhileReading(NavMesh& mesh, int minSwaps, const std::function<void()>& reader) {
  GridSpec holed = tileSpec(1, 0);
  holed.walkable = [](int i, int j) { return i != 4 || j > 5; };
  std::atomic<int> readersDone{0};
  auto counted = [&] {
    reader();
    ++readersDone;
  };
  // jthreads: a failed REQUIRE below still waits for the readers, which end by their counts.
  std::jthread reader1(counted), reader2(counted);
  for (int swap = 0; swap < minSwaps || readersDone.load() < 2; ++swap) {
    REQUIRE(mesh.replaceTile(nav::test::makeGridTile(swap % 2 ? holed : tileSpec(1, 0))).ok());
  }
}

/// Paths each reader of the swap tests must complete, and the attempts it may take for them (a
/// path whose tile was swapped between its nearest-polygon and path calls is retried).
constexpr int kReaderPaths = 1000;
constexpr int kReaderAttempts = 1000000;

/// A NavFile in memory holding `tiles` (through the real codec).
NavFile navFileOf(const std::vector<TileData>& tiles, const NavMeshParams& params) {
  NavHeader header;
  header.grid = params.grid;
  header.grid.tilesX = 4;
  header.grid.tilesZ = 4;
  header.config.agentClimbM = params.linkClimbM;
  std::vector<EncodedTile> encoded;
  for (const TileData& tile : tiles) encoded.push_back(compressTile(tile, 0, 1));
  Result<std::vector<uint8_t>> bytes = encodeNavFile(header, encoded);
  REQUIRE(bytes.ok());
  Result<NavFile> file = parseNavFile(std::move(bytes).value());
  REQUIRE(file.ok());
  return std::move(file).value();
}

}  // namespace

TEST_CASE("portal links appear when the neighbour tile is added and go when it is removed", "[runtime][core][links]") {
  NavMesh mesh(nav::test::gridParams(tileSpec(0, 0)));
  REQUIRE(mesh.addTile(nav::test::makeGridTile(tileSpec(0, 0))).ok());
  NavQuery query(mesh);
  const Vec3 a{1.5f, 0, 3.5f}, b{14.5f, 0, 3.5f};
  CHECK(query.findNearestPoly(b, {}).status == QueryStatus::NotFound);
  const PolyRef edgePoly = query.findNearestPoly({7.5f, 0, 3.5f}, {}).ref;
  CHECK(detail::dataOf(*mesh.snapshot()).crossLinksOf(edgePoly).empty());

  REQUIRE(mesh.addTile(nav::test::makeGridTile(tileSpec(1, 0))).ok());
  CHECK(detail::dataOf(*mesh.snapshot()).crossLinksOf(edgePoly).size() == 1);  // re-linked although unchanged
  const auto joined = nav::test::queryPath(query, a, b);
  REQUIRE(joined.path.status == QueryStatus::Ok);
  CHECK(joined.lengthM == Approx(13.0f).epsilon(1e-4));

  // A neighbour with a wall along the shared boundary except at row 7: the path goes round.
  REQUIRE(mesh.removeTile(1, 0, 0).ok());
  CHECK(detail::dataOf(*mesh.snapshot()).crossLinksOf(edgePoly).empty());
  CHECK(query.findNearestPoly(b, {}).status == QueryStatus::NotFound);
  GridSpec walled = tileSpec(1, 0);
  walled.walkable = [](int i, int j) { return i != 0 || j == 7; };
  REQUIRE(mesh.addTile(nav::test::makeGridTile(walled)).ok());
  CHECK(detail::dataOf(*mesh.snapshot()).crossLinksOf(edgePoly).empty());  // its neighbour cell is a wall now
  const auto around = nav::test::queryPath(query, a, b);
  REQUIRE(around.path.status == QueryStatus::Ok);
  CHECK(around.lengthM > 13.5f);
}

TEST_CASE("links respect height: a tile far above does not connect", "[runtime][core][links]") {
  NavMesh mesh(nav::test::gridParams(tileSpec(0, 0)));
  REQUIRE(mesh.addTile(nav::test::makeGridTile(tileSpec(0, 0))).ok());
  GridSpec high = tileSpec(1, 0);
  high.height = [](float, float) { return 3.0f; };  // a ledge 3 m up, climb is 0.5 m
  REQUIRE(mesh.addTile(nav::test::makeGridTile(high)).ok());
  NavQuery query(mesh);
  const auto result = nav::test::queryPath(query, {1.5f, 0, 3.5f}, {14.5f, 3.0f, 3.5f});
  CHECK(result.path.status == QueryStatus::Partial);
  GridSpec step = tileSpec(1, 0);
  step.height = [](float, float) { return 0.3f; };
  REQUIRE(mesh.replaceTile(nav::test::makeGridTile(step)).ok());
  CHECK(nav::test::queryPath(query, {1.5f, 0, 3.5f}, {14.5f, 0.3f, 3.5f}).path.status == QueryStatus::Ok);
}

TEST_CASE("refs into a replaced or removed tile are stale; held snapshots stay valid", "[runtime][core][stale]") {
  NavMesh mesh(nav::test::gridParams(tileSpec(0, 0)));
  REQUIRE(mesh.addTile(nav::test::makeGridTile(tileSpec(0, 0))).ok());
  REQUIRE(mesh.addTile(nav::test::makeGridTile(tileSpec(1, 0))).ok());
  NavQuery query(mesh);
  const NearestPoly a = query.findNearestPoly({1.5f, 0, 1.5f}, {});
  const NearestPoly b = query.findNearestPoly({12.5f, 0, 1.5f}, {});
  std::vector<PolyRef> corridor;
  REQUIRE(query.findPath(a.ref, b.ref, a.point, b.point, {}, corridor).status == QueryStatus::Ok);
  const std::shared_ptr<const Snapshot> before = mesh.snapshot();

  REQUIRE(mesh.replaceTile(nav::test::makeGridTile(tileSpec(1, 0))).ok());
  CHECK(mesh.snapshot()->check(b.ref) == QueryStatus::StaleRef);
  CHECK(mesh.snapshot()->check(a.ref) == QueryStatus::Ok);  // the untouched tile keeps its refs
  CHECK(query.findPath(a.ref, b.ref, a.point, b.point, {}, corridor).status == QueryStatus::StaleRef);
  CHECK(query.closestPointOnPoly(b.ref, b.point).status == QueryStatus::StaleRef);
  CHECK(query.raycast(b.ref, b.point, a.point, {}).status == QueryStatus::StaleRef);
  std::vector<PathCorner> corners;
  const std::vector<PolyRef> oldCorridor{a.ref, b.ref};
  CHECK(query.findStraightPath(a.point, b.point, oldCorridor, corners).status == QueryStatus::StaleRef);
  // The old snapshot still holds the old tile: its refs work there.
  CHECK(before->check(b.ref) == QueryStatus::Ok);
  CHECK(before->polyOf(b.ref).second != nullptr);
  // The new ref for the same place differs only by generation.
  const NearestPoly b2 = query.findNearestPoly({12.5f, 0, 1.5f}, {});
  CHECK(b2.ref != b.ref);
  CHECK(polyIndexOf(b2.ref) == polyIndexOf(b.ref));
  CHECK(slotOf(b2.ref) == slotOf(b.ref));

  REQUIRE(mesh.removeTile(1, 0, 0).ok());
  CHECK(mesh.snapshot()->check(b2.ref) == QueryStatus::StaleRef);
  CHECK(detail::dataOf(*mesh.snapshot()).crossLinksOf(b2.ref).empty());
  CHECK(mesh.snapshot()->polyOf(b2.ref).second == nullptr);
  CHECK(mesh.snapshot()->check(PolyRef{~0ull}) == QueryStatus::InvalidInput);
  CHECK_FALSE(mesh.removeTile(1, 0, 0).ok());
  // A new tile in the reused slot does not revive old refs.
  REQUIRE(mesh.addTile(nav::test::makeGridTile(tileSpec(2, 0))).ok());
  CHECK(mesh.snapshot()->check(b.ref) == QueryStatus::StaleRef);
  CHECK(mesh.snapshot()->check(b2.ref) == QueryStatus::StaleRef);
}

TEST_CASE("a swapped-out tile is freed once no snapshot holder is left, by the writer side", "[runtime][core][stale]") {
  NavMesh mesh(nav::test::gridParams(tileSpec(0, 0)));
  REQUIRE(mesh.addTile(nav::test::makeGridTile(tileSpec(0, 0))).ok());
  std::weak_ptr<const Snapshot> firstWeak = mesh.snapshot();
  std::shared_ptr<const Snapshot> held = mesh.snapshot();
  REQUIRE(mesh.replaceTile(nav::test::makeGridTile(tileSpec(0, 0))).ok());
  CHECK_FALSE(firstWeak.expired());  // a reader still holds it
  held.reset();
  CHECK_FALSE(firstWeak.expired());  // retired: readers never free, the writer side does
  CHECK(mesh.reclaim() == 0);
  CHECK(firstWeak.expired());
  NavQuery query(mesh);
  CHECK(query.findNearestPoly({1, 0, 1}, {}).status == QueryStatus::Ok);
  std::weak_ptr<const Snapshot> pinned = mesh.snapshot();
  REQUIRE(pinned.lock().get() == query.snapshot());  // the query's last call read the current one
  REQUIRE(mesh.replaceTile(nav::test::makeGridTile(tileSpec(0, 0))).ok());
  CHECK_FALSE(pinned.expired());  // the query pins the snapshot of its last call (no shared_ptr)
  CHECK(mesh.reclaim() == 1);     // ... so reclaim keeps it
  CHECK_FALSE(pinned.expired());
  query.release();
  REQUIRE(mesh.replaceTile(nav::test::makeGridTile(tileSpec(0, 0))).ok());  // a write reclaims too
  CHECK(pinned.expired());

  // A destroyed query pins nothing; a held query keeps its snapshot across swaps.
  {
    NavQuery other(mesh);
    const SnapshotHold hold(other);
    std::weak_ptr<const Snapshot> heldWeak = mesh.snapshot();
    REQUIRE(heldWeak.lock().get() == other.snapshot());
    REQUIRE(mesh.replaceTile(nav::test::makeGridTile(tileSpec(0, 0))).ok());
    CHECK(other.findNearestPoly({1, 0, 1}, {}).status == QueryStatus::Ok);
    CHECK(heldWeak.lock().get() == other.snapshot());  // still on the held one
    CHECK(mesh.reclaim() == 1);
    pinned = heldWeak;
  }
  CHECK(mesh.reclaim() == 0);
  CHECK(pinned.expired());
}

TEST_CASE("addTile rejects duplicates and invalid tiles; version counts publishes", "[runtime][core][links]") {
  NavMesh mesh(nav::test::gridParams(tileSpec(0, 0)));
  const uint64_t v0 = mesh.version();
  REQUIRE(mesh.addTile(nav::test::makeGridTile(tileSpec(0, 0))).ok());
  CHECK(mesh.version() == v0 + 1);
  const Status duplicate = mesh.addTile(nav::test::makeGridTile(tileSpec(0, 0)));
  REQUIRE_FALSE(duplicate.ok());
  CHECK(duplicate.error().message.find("already resident") != std::string::npos);
  TileData broken = nav::test::makeGridTile(tileSpec(1, 0));
  broken.polys[0].verts[0] = 60000;
  const Status invalid = mesh.addTile(broken);
  REQUIRE_FALSE(invalid.ok());
  CHECK(invalid.error().message.find("tile (1, 0") != std::string::npos);
  CHECK(mesh.version() == v0 + 1);  // failed writes publish nothing
  CHECK(mesh.snapshot()->tileCount() == 1);
}

TEST_CASE("fromNavFile loads every tile; updateFrom swaps exactly the changed ones", "[runtime][core][update]") {
  const NavMeshParams params = nav::test::gridParams(tileSpec(0, 0));
  const TileData t00 = nav::test::makeGridTile(tileSpec(0, 0));
  const TileData t10 = nav::test::makeGridTile(tileSpec(1, 0));
  const TileData t01 = nav::test::makeGridTile(tileSpec(0, 1));
  GridSpec holed = tileSpec(1, 0);
  holed.walkable = [](int i, int j) { return i != 3 || j != 3; };
  const TileData t10b = nav::test::makeGridTile(holed);
  const TileData t11 = nav::test::makeGridTile(tileSpec(1, 1));

  const NavFile first = navFileOf({t00, t10, t01}, params);
  Result<std::unique_ptr<NavMesh>> loaded = NavMesh::fromNavFile(first);
  REQUIRE(loaded.ok());
  NavMesh& mesh = *loaded.value();
  REQUIRE(mesh.snapshot()->tileCount() == 3);
  NavQuery query(mesh);
  const PolyRef keep = query.findNearestPoly({1.5f, 0, 1.5f}, {}).ref;
  const PolyRef gone = query.findNearestPoly({1.5f, 0, 9.5f}, {}).ref;
  const PolyRef changed = query.findNearestPoly({9.5f, 0, 1.5f}, {}).ref;
  CHECK(nav::test::queryPath(query, {1.5f, 0, 9.5f}, {9.5f, 0, 1.5f}).path.status == QueryStatus::Ok);

  const NavFile second = navFileOf({t00, t10b, t11}, params);
  Result<UpdateReport> report = mesh.updateFrom(second);
  REQUIRE(report.ok());
  CHECK(report.value().added == std::vector<TileKey>{{1, 1, 0}});
  CHECK(report.value().replaced == std::vector<TileKey>{{1, 0, 0}});
  CHECK(report.value().removed == std::vector<TileKey>{{0, 1, 0}});
  CHECK(report.value().unchanged == 1);
  CHECK(query.isValid(keep));
  CHECK(mesh.snapshot()->check(changed) == QueryStatus::StaleRef);
  CHECK(mesh.snapshot()->check(gone) == QueryStatus::StaleRef);
  CHECK(mesh.snapshot()->contentHashAt({1, 0, 0}) == second.tiles[second.findTile(1, 0, 0)].contentHash);
  // The hole at cell (3, 3) of tile (1, 0) is now there, and tile (1, 1) is linked.
  CHECK(query.findNearestPoly({11.5f, 0, 3.5f}, {0.4f, 1, 0.4f}, {}).status == QueryStatus::NotFound);
  CHECK(nav::test::queryPath(query, {1.5f, 0, 1.5f}, {12.5f, 0, 12.5f}).path.status == QueryStatus::Ok);

  // The same file again changes nothing and keeps every ref.
  const PolyRef stable = query.findNearestPoly({9.5f, 0, 1.5f}, {}).ref;
  Result<UpdateReport> again = mesh.updateFrom(second);
  REQUIRE(again.ok());
  CHECK(again.value().unchanged == 3);
  CHECK(again.value().replaced.empty());
  CHECK(query.isValid(stable));
}

TEST_CASE("tile by tile loading from a file", "[runtime][core][update]") {
  const NavMeshParams params = nav::test::gridParams(tileSpec(0, 0));
  const NavFile file = navFileOf({nav::test::makeGridTile(tileSpec(0, 0)), nav::test::makeGridTile(tileSpec(1, 0))}, params);
  NavMesh mesh(NavMesh::paramsFor(file.header));
  REQUIRE(mesh.addTileFromFile(file, 0).ok());
  CHECK(mesh.snapshot()->tileCount() == 1);
  REQUIRE(mesh.addTileFromFile(file, 1).ok());
  CHECK(mesh.snapshot()->tileCount() == 2);
  CHECK_FALSE(mesh.addTileFromFile(file, 2).ok());
  NavQuery query(mesh);
  CHECK(nav::test::queryPath(query, {1.5f, 0, 1.5f}, {14.5f, 0, 1.5f}).path.status == QueryStatus::Ok);
}

TEST_CASE("queries on other threads stay valid while tiles are swapped", "[runtime][core][concurrency]") {
  NavMesh mesh(nav::test::gridParams(tileSpec(0, 0)));
  addTileRow(mesh);
  std::atomic<int> invalid{0}, readersShort{0};
  auto reader = [&] {
    NavQuery query(mesh);
    std::vector<PolyRef> corridor;
    int complete = 0;
    for (int attempt = 0; attempt < kReaderAttempts && complete < kReaderPaths; ++attempt) {
      const std::optional<PathResult> path = pathAcrossRow(query, corridor);
      if (!path) {
        ++invalid;
        continue;
      }
      if (path->status == QueryStatus::StaleRef) continue;  // a swap between nearest and path
      const Snapshot* ran = query.snapshot();
      const bool refsValid = std::all_of(corridor.begin(), corridor.end(), [&](PolyRef r) { return ran->isValid(r); });
      if (path->status != QueryStatus::Ok || !refsValid) ++invalid;
      if (path->status == QueryStatus::Ok) ++complete;
    }
    if (complete < kReaderPaths) ++readersShort;
  };
  swapWhileReading(mesh, 400, reader);
  CHECK(invalid.load() == 0);
  CHECK(readersShort.load() == 0);  // every reader completed its paths
}

TEST_CASE("query contexts made and dropped while tiles are swapped pin and unpin safely", "[runtime][core][concurrency]") {
  // Readers keep making a NavQuery (taking a hazard slot), reading through its pinned snapshot
  // and dropping it (giving the slot back) while a writer swaps and reclaims. A pin that failed
  // to protect its snapshot would read freed tiles (ASan, TSan); a slot left pinning would keep
  // a retired snapshot alive after everyone is gone.
  NavMesh mesh(nav::test::gridParams(tileSpec(0, 0)));
  addTileRow(mesh);
  std::atomic<int> invalid{0}, readersShort{0};
  auto reader = [&] {
    std::vector<PolyRef> corridor;
    int paths = 0;
    for (int k = 0; k < kReaderAttempts && paths < kReaderPaths; ++k) {
      NavQuery query(mesh);
      std::optional<SnapshotHold> hold;
      if (k % 3 == 0) hold.emplace(query);  // some contexts stay on one snapshot for all their calls
      const std::optional<PathResult> path = pathAcrossRow(query, corridor);
      if (!path) {
        ++invalid;
        continue;
      }
      if (path->status == QueryStatus::StaleRef) continue;
      const Snapshot* ran = query.snapshot();
      for (const PolyRef ref : corridor) {
        const auto [tile, poly] = ran->polyOf(ref);  // reads the pinned snapshot's tiles
        if (tile == nullptr || poly == nullptr || poly->vertCount < 3) ++invalid;
      }
      if (path->status != QueryStatus::Ok) ++invalid;
      ++paths;
    }
    if (paths < kReaderPaths) ++readersShort;
  };
  swapWhileReading(mesh, 600, reader);
  CHECK(invalid.load() == 0);
  CHECK(readersShort.load() == 0);
  CHECK(mesh.reclaim() == 0);  // every context is gone: no slot pins a retired snapshot
}

TEST_CASE("a SnapshotHold keeps one snapshot across calls until the last hold ends", "[runtime][core][stale]") {
  NavMesh mesh(nav::test::gridParams(tileSpec(0, 0)));
  REQUIRE(mesh.addTile(nav::test::makeGridTile(tileSpec(0, 0))).ok());
  NavQuery query(mesh);
  std::optional<SnapshotHold> outer(std::in_place, query);
  const PolyRef ref = query.findNearestPoly({1.5f, 0, 1.5f}, {}).ref;
  REQUIRE(mesh.replaceTile(nav::test::makeGridTile(tileSpec(0, 0))).ok());
  CHECK(query.closestPointOnPoly(ref, {1.5f, 0, 1.5f}).status == QueryStatus::Ok);  // still the held mesh
  {
    SnapshotHold inner(query);
    SnapshotHold movedTo(std::move(inner));  // the hold moves; the moved-from one ends nothing
  }
  CHECK(query.closestPointOnPoly(ref, {1.5f, 0, 1.5f}).status == QueryStatus::Ok);  // the outer hold lives on
  SnapshotHold last = std::move(*outer);
  outer.reset();
  CHECK(query.closestPointOnPoly(ref, {1.5f, 0, 1.5f}).status == QueryStatus::Ok);
  last = SnapshotHold(query);  // ends the old hold, takes the new one (nested on it): still held
  CHECK(query.closestPointOnPoly(ref, {1.5f, 0, 1.5f}).status == QueryStatus::Ok);
  { SnapshotHold ending = std::move(last); }
  CHECK(query.closestPointOnPoly(ref, {1.5f, 0, 1.5f}).status == QueryStatus::StaleRef);
}

TEST_CASE("portal heights come from the detail surfaces, not the edge chords", "[runtime][core][links]") {
  // Tile (0, 0): one 8 m cell at y = 0 whose detail mesh rises to 3 m at the middle of its +x edge.
  GridSpec low = tileSpec(0, 0);
  low.cells = 1;
  low.cellM = 8.0f;
  TileData rising = nav::test::makeGridTile(low);
  TileData flat = rising;
  rising.detailVerts.push_back({8.0f, 3.0f, 4.0f});
  rising.bounds.expand(rising.detailVerts.back());
  rising.detailMeshes.push_back({0, 0, 1, 3});
  rising.detailTris = {{{0, 1, 4}, 1}, {{4, 2, 3}, 1}, {{0, 4, 3}, 0}};
  // Tile (1, 0): one 8 m cell at y = 3. Its -x chord is 3 m above the neighbour's chord everywhere.
  GridSpec high = low;
  high.tileX = 1;
  high.height = [](float, float) { return 3.0f; };
  const TileData plateau = nav::test::makeGridTile(high);
  NavMeshParams params = nav::test::gridParams(low);

  NavMesh chordsOnly(params);
  REQUIRE(chordsOnly.addTile(flat).ok());
  REQUIRE(chordsOnly.addTile(plateau).ok());
  const PolyRef flatPoly = chordsOnly.snapshot()->polyRef({0, 0, 0}, 0);
  CHECK(detail::dataOf(*chordsOnly.snapshot()).crossLinksOf(flatPoly).empty());

  NavMesh withDetail(params);
  REQUIRE(withDetail.addTile(rising).ok());
  REQUIRE(withDetail.addTile(plateau).ok());
  const PolyRef risingPoly = withDetail.snapshot()->polyRef({0, 0, 0}, 0);
  REQUIRE(detail::dataOf(*withDetail.snapshot()).crossLinksOf(risingPoly).size() == 1);
  NavQuery query(withDetail);
  CHECK(query.getPolyHeight(risingPoly, {8.0f, 0, 4.0f}).heightM == Approx(3.0f));
  CHECK(nav::test::queryPath(query, {2.0f, 0, 4.0f}, {12.0f, 3.0f, 4.0f}).path.status == QueryStatus::Ok);
}

TEST_CASE("prepared tiles: validated once, swapped in and out any number of times", "[runtime][core][update]") {
  NavMesh mesh(nav::test::gridParams(tileSpec(0, 0)));
  Result<PreparedTile> open = NavMesh::prepareTile(nav::test::makeGridTile(tileSpec(0, 0)), 11);
  GridSpec walled = tileSpec(0, 0);
  walled.walkable = [](int i, int) { return i != 3; };
  Result<PreparedTile> closed = NavMesh::prepareTile(nav::test::makeGridTile(walled), 22);
  REQUIRE(open.ok());
  REQUIRE(closed.ok());
  CHECK(open.value().contentHash() == 11);
  CHECK(open.value().data().x == 0);
  REQUIRE(mesh.addTile(open.value()).ok());
  CHECK_FALSE(mesh.addTile(closed.value()).ok());  // already resident
  const uint32_t openPolys = mesh.snapshot()->polygonCount();
  for (int i = 0; i < 3; ++i) {
    REQUIRE(mesh.replaceTile(closed.value()).ok());
    CHECK(mesh.snapshot()->contentHashAt({0, 0, 0}) == 22);
    CHECK(mesh.snapshot()->polygonCount() < openPolys);
    REQUIRE(mesh.replaceTile(open.value()).ok());
    CHECK(mesh.snapshot()->contentHashAt({0, 0, 0}) == 11);
    CHECK(mesh.snapshot()->polygonCount() == openPolys);
  }
  // The same prepared tile is shared, not copied: the resident tile is the prepared one.
  CHECK(mesh.snapshot()->tileAt({0, 0, 0}) == &open.value().data());

  TileData broken = nav::test::makeGridTile(tileSpec(1, 0));
  broken.polys[0].verts[0] = 60000;
  const Result<PreparedTile> bad = NavMesh::prepareTile(broken);
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().message.find("tile (1, 0") != std::string::npos);
  CHECK_FALSE(mesh.replaceTile(PreparedTile{}).ok());  // an empty handle is an error, not a crash
  CHECK_FALSE(mesh.addTile(PreparedTile{}).ok());
}
