/// @file query_service.cpp
/// The path-request thread pool and the seed paper's graph-update mechanisms (queue update,
/// flush updates between searches, flush work items). See query_service.h for the contract.
///
/// One mutex guards the queue, the update table and the counters; it is never held while a
/// search, a callback or an update runs. Searches start only while no flushUpdates is in
/// progress (pauses_ == 0), and flushUpdates applies its updates only once running_ is 0.

#include "nav/runtime/query_service.h"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <utility>

#if defined(__unix__)
#include <unistd.h>
#endif

namespace nav::runtime {
namespace {

/// The service whose requests this thread is running inside drainOnCaller: a callback that
/// submits to it then only queues (the running drain loop picks the request up) instead of
/// draining recursively.
thread_local const QueryService* tlsDraining = nullptr;

size_t freeMemoryBytes() noexcept {
#if defined(__unix__) && defined(_SC_AVPHYS_PAGES)
  const long pages = sysconf(_SC_AVPHYS_PAGES), pageBytes = sysconf(_SC_PAGESIZE);
  if (pages > 0 && pageBytes > 0) return static_cast<size_t>(pages) * static_cast<size_t>(pageBytes);
#endif
  return SIZE_MAX;
}

PathResponse cancelledResponse() {
  PathResponse response;
  response.status = QueryStatus::Cancelled;
  return response;
}

}  // namespace

uint32_t resolveThreadCount(const QueryServiceConfig& config) noexcept {
  if (config.threads > 0) return config.threads;
  const uint32_t cores = std::max(1u, std::thread::hardware_concurrency());
  const size_t byMemory = freeMemoryBytes() / std::max<size_t>(config.bytesPerWorker, 1);
  return static_cast<uint32_t>(std::clamp<size_t>(byMemory, 1, cores));
}

QueryService::QueryService(NavMesh& mesh, const QueryServiceConfig& config) noexcept
    : mesh_(mesh), threadCount_(resolveThreadCount(config)), callerQuery_(mesh) {
  if (threadCount_ == 1) return;  // synchronous: the caller runs every request
  try {
    workers_.reserve(threadCount_);
    for (uint32_t i = 0; i < threadCount_; ++i) workers_.emplace_back([this] { workerLoop(); });
  } catch (...) {  // could not start every thread: run with the ones that did start
    threadCount_ = std::max<uint32_t>(1, static_cast<uint32_t>(workers_.size()));
  }
}

QueryService::~QueryService() {
  std::map<uint64_t, Job> abandoned;
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    abandoned.swap(pending_);
    pendingByAgent_.clear();
    counters_.cancelled += abandoned.size();
  }
  workReady_.notify_all();
  for (auto& [ticket, job] : abandoned) deliver(job, cancelledResponse());
  for (std::thread& worker : workers_) worker.join();
}

PendingPath QueryService::submit(const PathRequest& request) noexcept {
  try {
    Job job;
    job.agentId = request.agentId;
    job.request = request;
    std::future<PathResponse> response = job.promise.get_future();
    const PathTicket ticket = enqueue(std::move(job));
    return {ticket, std::move(response)};
  } catch (...) {  // std::bad_alloc before the request was queued: an invalid future
    return {};
  }
}

PathTicket QueryService::submit(const PathRequest& request, PathCallback callback) noexcept {
  try {
    Job job;
    job.agentId = request.agentId;
    job.request = request;
    job.callback = std::move(callback);
    return enqueue(std::move(job));
  } catch (...) {
    return {};
  }
}

std::vector<PendingPath> QueryService::submitBatch(std::span<const PathRequest> requests) noexcept {
  std::vector<PendingPath> submitted;
  try {
    submitted.reserve(requests.size());
    for (const PathRequest& request : requests) submitted.push_back(submit(request));
  } catch (...) {  // std::bad_alloc of the vector: the requests submitted so far still run
  }
  return submitted;
}

PathTicket QueryService::enqueue(Job job) noexcept {
  std::optional<Job> superseded;
  PathTicket ticket;
  try {
    std::lock_guard lock(mutex_);
    if (stopping_) {
      superseded = std::move(job);  // delivered as cancelled below
    } else {
      ticket.id = nextTicket_++;
      if (job.agentId != 0) {
        auto [slot, fresh] = pendingByAgent_.try_emplace(job.agentId, ticket.id);
        if (!fresh) {
          auto old = pending_.find(slot->second);
          superseded = std::move(old->second);
          pending_.erase(old);
          slot->second = ticket.id;
        }
      }
      pending_.emplace(ticket.id, std::move(job));
    }
    if (superseded) ++counters_.cancelled;
  } catch (...) {  // std::bad_alloc in the tables
    PathResponse response;
    response.status = QueryStatus::OutOfMemory;
    deliver(job, std::move(response));
    if (superseded) deliver(*superseded, cancelledResponse());
    return {};
  }
  if (superseded) deliver(*superseded, cancelledResponse());
  workReady_.notify_all();
  if (synchronous() && tlsDraining != this) drainOnCaller();
  return ticket;
}

bool QueryService::cancel(PathTicket ticket) noexcept {
  std::optional<Job> job;
  {
    std::lock_guard lock(mutex_);
    auto found = pending_.find(ticket.id);
    if (found == pending_.end()) return false;
    job = std::move(found->second);
    pending_.erase(found);
    auto agent = pendingByAgent_.find(job->agentId);
    if (agent != pendingByAgent_.end() && agent->second == ticket.id) pendingByAgent_.erase(agent);
    ++counters_.cancelled;
  }
  deliver(*job, cancelledResponse());
  stateChanged_.notify_all();
  return true;
}

void QueryService::deliver(Job& job, PathResponse response) noexcept {
  try {
    if (job.callback) {
      job.callback(std::move(response));
    } else {
      job.promise.set_value(std::move(response));
    }
  } catch (...) {  // a throwing callback, or a promise already satisfied: nothing to report to
  }
}

bool QueryService::takeJob(std::unique_lock<std::mutex>& lock, Job& job) {
  (void)lock;  // held by the caller
  if (pauses_ > 0 || pending_.empty()) return false;
  auto first = pending_.begin();
  auto agent = pendingByAgent_.find(first->second.agentId);
  if (agent != pendingByAgent_.end() && agent->second == first->first) pendingByAgent_.erase(agent);
  job = std::move(first->second);
  pending_.erase(first);
  ++running_;
  return true;
}

void QueryService::runJob(NavQuery& query, Job& job) noexcept {
  PathResponse response = runPathRequest(query, job.request);
  query.release();  // let tiles swapped out meanwhile be freed while this thread idles
  deliver(job, std::move(response));
  {
    std::lock_guard lock(mutex_);
    --running_;
    ++counters_.searchesRun;
  }
  stateChanged_.notify_all();
}

void QueryService::workerLoop() noexcept {
  NavQuery query(mesh_);
  std::unique_lock lock(mutex_);
  for (;;) {
    workReady_.wait(lock, [this] { return stopping_ || (pauses_ == 0 && !pending_.empty()); });
    if (stopping_) return;
    Job job;
    if (!takeJob(lock, job)) continue;
    lock.unlock();
    runJob(query, job);
    lock.lock();
  }
}

void QueryService::drainOnCaller() noexcept {
  std::lock_guard queryLock(callerQueryMutex_);
  tlsDraining = this;
  std::unique_lock lock(mutex_);
  while (!pending_.empty() && !stopping_) {
    Job job;
    if (!takeJob(lock, job)) {  // paused by flushUpdates: wait until it resumes
      workReady_.wait(lock, [this] { return pauses_ == 0 || stopping_ || pending_.empty(); });
      continue;
    }
    lock.unlock();
    runJob(callerQuery_, job);
    lock.lock();
  }
  tlsDraining = nullptr;
}

void QueryService::queueUpdate(uint64_t key, MeshUpdate update) noexcept {
  try {
    std::lock_guard lock(mutex_);
    updates_.insert_or_assign(key, std::move(update));
  } catch (...) {  // std::bad_alloc: the update is dropped (documented as a no-throw queue)
  }
}

void QueryService::flushUpdates() noexcept {
  std::lock_guard flushLock(flushMutex_);
  std::map<uint64_t, MeshUpdate> batch;
  {
    std::unique_lock lock(mutex_);
    ++pauses_;
    stateChanged_.wait(lock, [this] { return running_ == 0; });
    batch.swap(updates_);
  }
  for (auto& [key, update] : batch) {
    try {
      if (update) update(mesh_);
    } catch (...) {  // an update that throws is skipped; the others still apply
    }
  }
  {
    std::lock_guard lock(mutex_);
    counters_.updatesApplied += batch.size();
    --pauses_;
  }
  workReady_.notify_all();
}

void QueryService::flushWork() noexcept {
  drainOnCaller();
  std::unique_lock lock(mutex_);
  stateChanged_.wait(lock, [this] { return running_ == 0 && (pending_.empty() || stopping_); });
}

ServiceCounters QueryService::counters() const noexcept {
  std::lock_guard lock(mutex_);
  ServiceCounters copy = counters_;
  copy.searchesRunning = running_;
  copy.pending = static_cast<uint32_t>(pending_.size());
  return copy;
}

}  // namespace nav::runtime
