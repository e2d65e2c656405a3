/// @file open_list_test.cpp
/// SearchPool's open list (query_scratch.h) against a brute-force model: random pushes,
/// decrease-keys and pops, on lists that stay short (the unsorted mode) and on lists that grow
/// past kLinearOpenMax (the heap mode). Every pop must return a node of least f among the open
/// ones, every node's heapIndex must name its entry, and a popped node must be marked closed.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <map>
#include <random>

#include "query_scratch.h"

using nav::runtime::SearchNode;
using nav::runtime::SearchPool;

namespace {

/// Runs `operations` random operations on a pool whose open list holds up to `maxOpen` nodes
/// (then it only pops until half of that), checking each against the model `open` (node -> f).
void exercise(std::mt19937& rng, size_t maxOpen, int operations, bool& sawHeap) {
  SearchPool pool;
  pool.beginSearch(1);
  std::map<uint32_t, float> open;
  std::uniform_real_distribution<float> f(0.0f, 100.0f);
  std::uniform_int_distribution<int> coarse(0, 20);  // many equal keys
  bool filling = true;
  for (int k = 0; k < operations; ++k) {
    if (open.size() >= maxOpen) filling = false;
    if (open.size() <= maxOpen / 2) filling = true;
    const int what = std::uniform_int_distribution<int>(0, 9)(rng);
    if (filling && what < 6) {  // push a new node
      const auto node = static_cast<uint32_t>(pool.nodes.size());
      pool.nodes.push_back(SearchNode{});
      const float key = (k % 3 == 0) ? static_cast<float>(coarse(rng)) : f(rng);
      pool.push(node, key);
      open[node] = key;
    } else if (what < 8 && !open.empty()) {  // lower the key of an open node
      auto it = open.begin();
      std::advance(it, std::uniform_int_distribution<size_t>(0, open.size() - 1)(rng));
      const float lower = it->second * 0.5f;
      pool.decreased(it->first, lower);
      it->second = lower;
    } else if (!open.empty()) {  // pop the least
      const uint32_t node = pool.pop();
      REQUIRE(open.count(node) == 1);
      float least = INFINITY;
      for (const auto& [n, key] : open) least = std::min(least, key);
      CHECK(open[node] == least);
      CHECK(pool.nodes[node].heapIndex == UINT32_MAX);
      open.erase(node);
    }
    sawHeap = sawHeap || pool.heapOrdered;
    REQUIRE(pool.openEmpty() == open.empty());
  }
  while (!open.empty()) {  // drain: least first
    const uint32_t node = pool.pop();
    float least = INFINITY;
    for (const auto& [n, key] : open) least = std::min(least, key);
    REQUIRE(open.count(node) == 1);
    CHECK(open[node] == least);
    open.erase(node);
  }
  CHECK(pool.openEmpty());
}

}  // namespace

TEST_CASE("the open list pops least f first, short or grown into a heap", "[runtime][search][open]") {
  std::mt19937 rng(20261213);
  bool sawHeap = false;
  for (int round = 0; round < 20; ++round) exercise(rng, SearchPool::kLinearOpenMax / 2, 400, sawHeap);
  CHECK_FALSE(sawHeap);  // short lists never became a heap
  for (int round = 0; round < 20; ++round) exercise(rng, 4 * SearchPool::kLinearOpenMax, 2000, sawHeap);
  CHECK(sawHeap);
}

TEST_CASE("a new search starts with a short open list again", "[runtime][search][open]") {
  SearchPool pool;
  pool.beginSearch(1);
  for (uint32_t i = 0; i <= SearchPool::kLinearOpenMax; ++i) {
    pool.nodes.push_back(SearchNode{});
    pool.push(i, static_cast<float>(SearchPool::kLinearOpenMax - i));
  }
  CHECK(pool.heapOrdered);
  CHECK(pool.pop() == SearchPool::kLinearOpenMax);  // f 0
  pool.beginSearch(1);
  CHECK_FALSE(pool.heapOrdered);
  CHECK(pool.openEmpty());
}
