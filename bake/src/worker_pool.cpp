/// @file worker_pool.cpp
/// WorkerPool: a generation counter announces each loop; workers spin on it briefly, then sleep
/// on it (std::atomic wait, a futex on Linux). Each loop is a shared Loop record: a thread
/// announces itself (inside) before it claims a k, so the owner knows the loop is over when no
/// k is left and nobody is inside; a claim made after that finds no k.

#include "worker_pool.h"

#include <chrono>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace nav::bake {
namespace {

void cpuRelax() {
#if defined(__SSE2__)
  _mm_pause();
#endif
}

/// Returns once `value` no longer holds `old`: spins for up to kSpinMicroseconds, then sleeps.
template <class T>
T awaitChange(const std::atomic<T>& value, T old) {
  const auto spinUntil = std::chrono::steady_clock::now() + std::chrono::microseconds(WorkerPool::kSpinMicroseconds);
  for (int round = 1;; ++round) {
    const T now = value.load(std::memory_order_acquire);
    if (now != old) return now;
    // The clock is read every 64 rounds only: a pause takes tens of nanoseconds.
    if (round % 64 == 0 && std::chrono::steady_clock::now() > spinUntil) break;
    cpuRelax();
  }
  for (;;) {
    value.wait(old, std::memory_order_acquire);
    const T now = value.load(std::memory_order_acquire);
    if (now != old) return now;
  }
}

}  // namespace

WorkerPool::WorkerPool(int threads) {
  for (int t = 1; t < threads; ++t) workers_.emplace_back([this] { workerLoop(); });
}

WorkerPool::~WorkerPool() {
  exiting_.store(true, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  for (std::thread& worker : workers_) worker.join();
}

void WorkerPool::run(size_t count, const std::function<void(size_t)>& job) {
  const std::atomic<bool> never{false};
  run(count, job, never);
}

void WorkerPool::run(size_t count, const std::function<void(size_t)>& job, const std::atomic<bool>& stop) {
  auto loop = std::make_shared<Loop>();
  loop->job = &job;
  loop->stop = &stop;
  loop->count = count;
  if (!workers_.empty()) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      current_ = loop;
    }
    generation_.fetch_add(1, std::memory_order_release);
    generation_.notify_all();
  }
  takeJobs(*loop);
  // No k is left, or stop is set: close the loop, so that a later claim finds no k (and never
  // reads `stop` or `job`, which die with this call), then wait for the jobs still running.
  loop->next.store(count);
  for (int inside = loop->inside.load(); inside != 0;) inside = awaitChange(loop->inside, inside);
}

void WorkerPool::takeJobs(Loop& loop) {
  // Sequentially consistent throughout: the owner's "close, then read inside" and a thread's
  // "enter inside, then claim" must not pass each other.
  for (;;) {
    loop.inside.fetch_add(1);
    const size_t k = loop.next.fetch_add(1);
    const bool take = k < loop.count && !loop.stop->load();
    if (take) (*loop.job)(k);
    if (loop.inside.fetch_sub(1) == 1) loop.inside.notify_all();
    if (!take) return;
  }
}

void WorkerPool::workerLoop() {
  uint32_t seen = 0;
  for (;;) {
    seen = awaitChange(generation_, seen);
    if (exiting_.load(std::memory_order_relaxed)) return;
    std::shared_ptr<Loop> loop;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      loop = current_;
    }
    takeJobs(*loop);
  }
}

}  // namespace nav::bake
