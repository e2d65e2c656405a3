/// @file core_batch_swap_test.cpp
/// NavMesh::replaceTiles: a batch of prepared tiles published as one snapshot. A reader thread
/// checks that the two tiles' content hashes always belong to the same batch (it would see one
/// tile of batch i beside one of batch i - 1 if the batch were published tile by tile); bad
/// batches change nothing.

#include <catch2/catch.hpp>

#include <atomic>
#include <thread>
#include <vector>

#include "core_fixtures.h"

using namespace nav;
using namespace nav::runtime;

namespace {

constexpr int kBatches = 400;
constexpr int kReads = 20'000;              ///< reads the reader makes while batches are published
constexpr uint64_t kHashBaseA = 1'000'000;  ///< tile (0, 0) of batch i has hash kHashBaseA + i
constexpr uint64_t kHashBaseB = 2'000'000;  ///< tile (1, 0) of batch i has hash kHashBaseB + i

PreparedTile preparedAt(int32_t x, uint64_t hash) {
  Result<PreparedTile> prepared = NavMesh::prepareTile(nav::test::makeGridTile(nav::test::gridSpecAt(x, 0)), hash);
  REQUIRE(prepared.ok());
  return prepared.value();
}

/// The two tiles of every batch, prepared before the swapping starts.
std::vector<std::vector<PreparedTile>> makeBatches() {
  std::vector<std::vector<PreparedTile>> batches;
  for (int i = 0; i < kBatches; ++i) batches.push_back({preparedAt(0, kHashBaseA + i), preparedAt(1, kHashBaseB + i)});
  return batches;
}

}  // namespace

TEST_CASE("replaceTiles publishes a batch as one snapshot: a reader never sees half of it",
          "[runtime][core][batch][concurrency]") {
  NavMesh mesh(nav::test::gridParams(nav::test::gridSpecAt(0, 0)));
  const std::vector<std::vector<PreparedTile>> batches = makeBatches();
  REQUIRE(mesh.replaceTiles(batches[0]).ok());
  const uint64_t versionBefore = mesh.version();
  std::atomic<bool> done{false};
  std::atomic<int> mixed{0}, reads{0};
  std::thread reader([&] {
    while (!done.load()) {
      const std::shared_ptr<const Snapshot> snapshot = mesh.snapshot();
      const uint64_t a = snapshot->contentHashAt({0, 0, 0}) - kHashBaseA;
      const uint64_t b = snapshot->contentHashAt({1, 0, 0}) - kHashBaseB;
      if (a != b) ++mixed;
      ++reads;
    }
  });
  // Batches go in round after round until the reader has read this often while they did (a
  // count, not a time): with the tiles published one by one it sees a mixed pair within a few.
  uint64_t published = 0;
  for (int i = 1; i < kBatches || reads.load() < kReads; ++i, ++published) {
    REQUIRE(mesh.replaceTiles(batches[static_cast<size_t>(i % kBatches)]).ok());
  }
  done = true;
  reader.join();
  CHECK(mixed.load() == 0);
  CHECK(mesh.version() == versionBefore + published);  // one publish a batch
  const std::shared_ptr<const Snapshot> last = mesh.snapshot();
  CHECK(last->tileCount() == 2);
  CHECK(last->contentHashAt({0, 0, 0}) - kHashBaseA == last->contentHashAt({1, 0, 0}) - kHashBaseB);
}

TEST_CASE("replaceTiles adds missing tiles and links them in the same snapshot", "[runtime][core][batch]") {
  NavMesh mesh(nav::test::gridParams(nav::test::gridSpecAt(0, 0)));
  const std::vector<PreparedTile> batch = {preparedAt(0, 1), preparedAt(1, 2), preparedAt(2, 3)};
  REQUIRE(mesh.replaceTiles(batch).ok());
  CHECK(mesh.version() == 2);
  CHECK(mesh.snapshot()->tileCount() == 3);
  NavQuery query(mesh);
  const NearestPoly start = query.findNearestPoly({0.5f, 0, 4}, QueryFilter{});
  const NearestPoly end = query.findNearestPoly({23.5f, 0, 4}, QueryFilter{});
  REQUIRE(start.status == QueryStatus::Ok);
  REQUIRE(end.status == QueryStatus::Ok);
  std::vector<PolyRef> corridor;
  CHECK(query.findPath(start.ref, end.ref, start.point, end.point, QueryFilter{}, corridor).complete());
}

TEST_CASE("replaceTiles rejects an empty handle or a key given twice and changes nothing", "[runtime][core][batch]") {
  NavMesh mesh(nav::test::gridParams(nav::test::gridSpecAt(0, 0)));
  REQUIRE(mesh.replaceTiles(std::vector<PreparedTile>{preparedAt(0, 7)}).ok());
  const uint64_t version = mesh.version();
  const Status empty = mesh.replaceTiles(std::vector<PreparedTile>{preparedAt(1, 8), PreparedTile{}});
  REQUIRE_FALSE(empty.ok());
  CHECK(empty.error().message.find("empty") != std::string::npos);
  const Status twice = mesh.replaceTiles(std::vector<PreparedTile>{preparedAt(1, 8), preparedAt(1, 9)});
  REQUIRE_FALSE(twice.ok());
  CHECK(twice.error().message.find("tile (1, 0, layer 0) given twice") != std::string::npos);
  CHECK(mesh.replaceTiles(std::span<const PreparedTile>{}).ok());
  CHECK(mesh.version() == version);
  CHECK(mesh.snapshot()->tileCount() == 1);
  CHECK(mesh.snapshot()->contentHashAt({0, 0, 0}) == 7);
}
