/// @file schedule_worker_pool_test.cpp
/// WorkerPool, the bake's threads: every k of a loop runs once, run() returns only after every
/// job has, stop hands out no more, a pool of one runs the jobs in order on the caller, and
/// loops in quick succession (workers that wake late for a loop already over) stay correct.

#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include "worker_pool.h"

using nav::bake::WorkerPool;

TEST_CASE("WorkerPool runs every k of a loop once, on several threads", "[bake][schedule][pool]") {
  for (const int threads : {1, 2, 4}) {
    WorkerPool pool(threads);
    REQUIRE(pool.threads() == threads);
    std::vector<std::atomic<int>> runs(1000);
    pool.run(runs.size(), [&](size_t k) { runs[k].fetch_add(1); });
    for (const std::atomic<int>& count : runs) REQUIRE(count.load() == 1);
  }
}

TEST_CASE("WorkerPool::run returns only after every job has returned", "[bake][schedule][pool]") {
  WorkerPool pool(3);
  std::atomic<int> finished{0};
  pool.run(6, [&](size_t k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(k % 2 == 0 ? 20 : 1));
    finished.fetch_add(1);
  });
  REQUIRE(finished.load() == 6);
}

TEST_CASE("WorkerPool shares a loop among its threads", "[bake][schedule][pool]") {
  WorkerPool pool(2);
  // Two jobs that each wait for the other to start can only finish on two threads. A working
  // pool passes as soon as its second thread wakes, however late; the wait's bound only turns a
  // pool that never shares into a failure (before ctest's 600 s time-out) instead of a hang.
  std::atomic<int> started{0};
  std::set<std::thread::id> ids;
  std::mutex idsMutex;
  pool.run(2, [&](size_t) {
    started.fetch_add(1);
    const auto giveUp = std::chrono::steady_clock::now() + std::chrono::seconds(300);
    while (started.load() < 2 && std::chrono::steady_clock::now() < giveUp) std::this_thread::yield();
    const std::lock_guard<std::mutex> lock(idsMutex);
    ids.insert(std::this_thread::get_id());
  });
  REQUIRE(started.load() == 2);
  REQUIRE(ids.size() == 2);
}

TEST_CASE("WorkerPool of one thread runs the jobs in order on the caller", "[bake][schedule][pool]") {
  WorkerPool pool(1);
  std::vector<size_t> order;
  const std::thread::id caller = std::this_thread::get_id();
  bool onCaller = true;
  pool.run(5, [&](size_t k) {
    order.push_back(k);
    onCaller = onCaller && std::this_thread::get_id() == caller;
  });
  REQUIRE(order == std::vector<size_t>{0, 1, 2, 3, 4});
  REQUIRE(onCaller);
}

TEST_CASE("WorkerPool hands out no more jobs once stop is set", "[bake][schedule][pool]") {
  WorkerPool pool(1);  // in order, so the count after the stop is exact
  std::atomic<bool> stop{false};
  int ran = 0;
  pool.run(
      100,
      [&](size_t k) {
        ++ran;
        if (k == 9) stop = true;
      },
      stop);
  REQUIRE(ran == 10);

  WorkerPool shared(3);
  std::atomic<bool> stopShared{false};
  std::atomic<int> ranShared{0};
  shared.run(
      100000,
      [&](size_t k) {
        ranShared.fetch_add(1);
        if (k == 50) stopShared = true;
      },
      stopShared);
  // Each thread may finish the job it had claimed before it saw the stop.
  REQUIRE(ranShared.load() >= 51);
  REQUIRE(ranShared.load() < 1000);
}

TEST_CASE("WorkerPool stays correct over many short loops in a row", "[bake][schedule][pool]") {
  // Loops of a few jobs, back to back: a worker often wakes for a loop the others have already
  // finished, and must then touch neither its jobs nor its stop flag (both gone by then; the
  // sanitizer builds catch a use after return).
  WorkerPool pool(3);
  for (int loop = 0; loop < 2000; ++loop) {
    std::vector<int> hits(static_cast<size_t>(1 + loop % 4), 0);
    const std::atomic<bool> stop{false};
    pool.run(hits.size(), [&hits](size_t k) { ++hits[k]; }, stop);
    for (const int h : hits) REQUIRE(h == 1);
  }
}
