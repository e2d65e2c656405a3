#pragma once
/// @file task_pool.h
/// A small fork-join pool for the Crowd's passes: run(count, fn) splits [0, count) into chunks,
/// runs them on the pool's workers and the calling thread, and returns when all are done.
/// Which thread runs a chunk varies from run to run; fn must write only what its own items own,
/// so the result does not depend on it (the worker index selects per-thread scratch).
///
/// Threading: run() is called from one thread at a time (the Crowd's); fn runs on up to
/// threadCount() threads at once. The destructor joins the workers.

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace nav::crowd::detail {

/// Runs chunks of a range on a fixed set of threads (the caller is worker 0).
class TaskPool {
 public:
  /// The function run() calls for each chunk [begin, end), with the index of the worker running it.
  using ChunkFn = std::function<void(uint32_t begin, uint32_t end, uint32_t worker)>;

  /// A pool of `threads` threads in all (>= 1): threads - 1 are started, the caller is the last.
  explicit TaskPool(uint32_t threads);
  ~TaskPool();
  TaskPool(const TaskPool&) = delete;
  TaskPool& operator=(const TaskPool&) = delete;

  /// Threads that run chunks, the caller included.
  uint32_t threadCount() const noexcept { return static_cast<uint32_t>(threads_.size()) + 1; }
  /// Runs fn over [0, count) in chunks of about `chunkSize` items; returns when every chunk ran.
  void run(uint32_t count, uint32_t chunkSize, const ChunkFn& fn);

 private:
  void workerLoop(uint32_t worker);
  void runChunks(uint32_t worker);

  std::mutex mutex_;
  std::condition_variable start_;  // a new job, or stop
  std::condition_variable done_;   // a worker finished its part of the job
  const ChunkFn* fn_ = nullptr;    // the job (guarded by mutex_ for the hand-over)
  uint32_t count_ = 0;
  uint32_t chunkSize_ = 1;
  uint32_t nextChunk_ = 0;    // next chunk to take (guarded by mutex_)
  uint64_t jobSerial_ = 0;    // bumped by each run()
  uint32_t workersBusy_ = 0;  // workers still in the current job
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace nav::crowd::detail
