/// @file task_pool.cpp
/// The Crowd's fork-join pool (see task_pool.h). Chunks are handed out under one mutex: a tick
/// runs a few passes of a few dozen chunks each, so the lock is taken a few hundred times a tick.

#include "task_pool.h"

namespace nav::crowd::detail {

TaskPool::TaskPool(uint32_t threads) {
  for (uint32_t worker = 1; worker < threads; ++worker) threads_.emplace_back([this, worker] { workerLoop(worker); });
}

TaskPool::~TaskPool() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  start_.notify_all();
  for (std::thread& thread : threads_) thread.join();
}

void TaskPool::run(uint32_t count, uint32_t chunkSize, const ChunkFn& fn) {
  if (count == 0) return;
  chunkSize = chunkSize == 0 ? 1 : chunkSize;
  if (threads_.empty() || count <= chunkSize) {
    fn(0, count, 0);
    return;
  }
  {
    std::lock_guard lock(mutex_);
    fn_ = &fn;
    count_ = count;
    chunkSize_ = chunkSize;
    nextChunk_ = 0;
    workersBusy_ = static_cast<uint32_t>(threads_.size());
    ++jobSerial_;
  }
  start_.notify_all();
  runChunks(0);
  std::unique_lock lock(mutex_);
  done_.wait(lock, [this] { return workersBusy_ == 0; });
  fn_ = nullptr;
}

void TaskPool::runChunks(uint32_t worker) {
  for (;;) {
    uint32_t begin = 0, end = 0;
    const ChunkFn* fn = nullptr;
    {
      std::lock_guard lock(mutex_);
      begin = nextChunk_;
      if (begin >= count_) return;
      end = count_ - begin > chunkSize_ ? begin + chunkSize_ : count_;
      nextChunk_ = end;
      fn = fn_;
    }
    (*fn)(begin, end, worker);
  }
}

void TaskPool::workerLoop(uint32_t worker) {
  uint64_t seenSerial = 0;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      start_.wait(lock, [&] { return stopping_ || jobSerial_ != seenSerial; });
      if (stopping_) return;
      seenSerial = jobSerial_;
    }
    runChunks(worker);
    {
      std::lock_guard lock(mutex_);
      --workersBusy_;
    }
    done_.notify_one();
  }
}

}  // namespace nav::crowd::detail
