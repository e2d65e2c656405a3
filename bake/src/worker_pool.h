#pragma once
/// @file worker_pool.h
/// Internal to nav::bake: the threads of one bake, started once and reused by every parallel
/// step (the prepare's halves, the tiles), instead of a std::thread per step: on a virtual
/// machine a new thread, or one woken from sleep, can take long to start running, several times
/// per bake (docs/benchmarks.md, "Measurements behind the bake's constants"). Between steps the
/// workers spin for a short while (kSpinMicroseconds) before they sleep, so that a step following
/// within that time starts on all threads at once.
///
/// Threading: one thread, the owner, creates the pool and calls run(); run() is not reentrant
/// and must not be called from a job. The workers only run the jobs run() hands them.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace nav::bake {

/// A fixed set of threads for parallel loops; see the file comment.
class WorkerPool {
 public:
  /// How long an idle worker spins before it sleeps, microseconds.
  static constexpr int kSpinMicroseconds = 300;

  /// `threads` threads in all, the owner's included: threads - 1 workers start now (none for 1).
  explicit WorkerPool(int threads);
  /// Stops and joins the workers.
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Threads in all, the owner's included.
  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  /// Calls job(k) for every k in [0, count) on the workers and the calling owner, each taking
  /// the next k from a shared counter; returns once every call has returned. Hands out no more
  /// k once `stop` is set. It does not wait for a worker that has not woken up yet: the owner
  /// takes what is left. With no workers, the calls run in order on the caller.
  void run(size_t count, const std::function<void(size_t)>& job, const std::atomic<bool>& stop);
  /// The same, never stopped early.
  void run(size_t count, const std::function<void(size_t)>& job);

 private:
  /// One run() call. A worker that wakes late may still hold it after run() has returned: it
  /// then finds no k left and touches nothing but the counters, which the shared_ptr keeps.
  struct Loop {
    const std::function<void(size_t)>* job = nullptr;
    const std::atomic<bool>* stop = nullptr;
    size_t count = 0;
    std::atomic<size_t> next{0};  ///< the next k to hand out
    std::atomic<int> inside{0};   ///< threads between announcing a claim and finishing its job
  };

  /// Takes and runs `loop`'s k until none is left (or stop is set).
  static void takeJobs(Loop& loop);
  /// A worker's life: waits for a loop (generation_ moves), takes its jobs.
  void workerLoop();

  std::vector<std::thread> workers_;
  std::mutex mutex_;                     ///< guards current_
  std::shared_ptr<Loop> current_;        ///< the loop of the latest run()
  std::atomic<uint32_t> generation_{0};  ///< moves once per run() (and once to stop)
  std::atomic<bool> exiting_{false};     ///< set by the destructor
};

}  // namespace nav::bake
