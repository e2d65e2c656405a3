#pragma once
/// @file query_service.h
/// QueryService: path requests run on a thread pool, with the seed paper's three graph-update
/// mechanisms (queue an update, flush updates between searches, flush pending work).
///
/// - The pool is sized from the cores and the free memory (QueryServiceConfig); with one thread
///   (one core, or threads = 1) there is no pool: every request runs on the calling thread
///   inside submit().
/// - submit() returns a future or calls a callback; submitBatch() submits many at once.
/// - A request with a non-zero agentId supersedes that agent's pending (not yet running) request,
///   whose future resolves with status Cancelled; cancel(ticket) does the same.
/// - queueUpdate(key, fn) queues a change of the mesh; queuing the same key again replaces the
///   queued function, so it runs once. flushUpdates() stops new searches from starting, waits for
///   the running ones, applies every queued update on the calling thread, and resumes.
/// - flushWork() runs every pending request now (the caller helps the workers) and returns when
///   all of them, and every running one, have finished.
///
/// Threading: every member function is safe to call from any thread, concurrently. Each worker
/// owns its NavQuery; the NavMesh must outlive the service. Callbacks run on the thread that ran
/// the request (a worker, or the caller of submit/flushWork/the destructor); they must not call
/// flushUpdates or flushWork (deadlock) but may submit. An update runs while no search runs, so
/// it may change the mesh freely. The destructor cancels pending requests and joins the workers.
/// Nothing throws: an allocation failure resolves the request with QueryStatus::OutOfMemory.

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <span>
#include <thread>
#include <unordered_map>
#include <vector>

#include "nav/runtime/nav_mesh.h"
#include "nav/runtime/nav_query.h"
#include "nav/runtime/path_request.h"

namespace nav::runtime {

/// How many worker threads a QueryService starts.
struct QueryServiceConfig {
  /// Worker threads; 0 = one a core, fewer when free memory cannot hold a query context each.
  /// 1 = synchronous: requests run on the caller.
  uint32_t threads = 0;
  /// Memory one worker's query context may grow to, bytes (used only when threads = 0).
  size_t bytesPerWorker = 16u << 20;
};

/// The thread count QueryServiceConfig asks for on this machine (>= 1).
uint32_t resolveThreadCount(const QueryServiceConfig& config) noexcept;

/// Names a submitted request, for cancel(). 0 is never issued.
struct PathTicket {
  uint64_t id = 0;  ///< increasing per service
  friend constexpr auto operator<=>(const PathTicket&, const PathTicket&) = default;
};

/// A submitted request: its ticket and the future of its response.
struct PendingPath {
  PathTicket ticket;                    ///< for cancel()
  std::future<PathResponse> response;   ///< resolves when the request ran or was cancelled
};

/// Called with the response of a request submitted with a callback.
using PathCallback = std::function<void(PathResponse)>;
/// A change of the mesh, applied by flushUpdates() while no search runs.
using MeshUpdate = std::function<void(NavMesh&)>;

/// Counters of the service's work, read with counters().
struct ServiceCounters {
  uint64_t searchesRun = 0;       ///< requests that ran to a response
  uint64_t cancelled = 0;         ///< requests cancelled or superseded before they ran
  uint64_t updatesApplied = 0;    ///< queued updates applied by flushUpdates
  uint32_t searchesRunning = 0;   ///< requests running right now
  uint32_t pending = 0;           ///< requests waiting right now
};

/// A pool of path-search workers over one NavMesh. See the file comment for the contract.
class QueryService {
 public:
  /// Starts resolveThreadCount(config) workers (none in synchronous mode) over `mesh`.
  explicit QueryService(NavMesh& mesh, const QueryServiceConfig& config = {}) noexcept;
  /// Cancels every pending request, waits for the running ones, joins the workers.
  ~QueryService();
  QueryService(const QueryService&) = delete;
  QueryService& operator=(const QueryService&) = delete;

  /// Worker threads (1 in synchronous mode, where the caller is the worker).
  uint32_t threadCount() const noexcept { return threadCount_; }
  /// True when requests run on the calling thread.
  bool synchronous() const noexcept { return workers_.empty(); }

  /// Queues `request`; its response arrives through the returned future.
  PendingPath submit(const PathRequest& request) noexcept;
  /// Queues `request`; `callback` receives its response (see the threading contract).
  PathTicket submit(const PathRequest& request, PathCallback callback) noexcept;
  /// submit() for each request, in order.
  std::vector<PendingPath> submitBatch(std::span<const PathRequest> requests) noexcept;
  /// Cancels a pending request (its response: cancelled). False when it already ran or runs.
  bool cancel(PathTicket ticket) noexcept;

  /// Queues a mesh update under `key`; a later update with the same key replaces it.
  void queueUpdate(uint64_t key, MeshUpdate update) noexcept;
  /// Pauses new searches, waits for running ones, applies every queued update, resumes.
  void flushUpdates() noexcept;
  /// Runs every pending request now and waits until no request is pending or running.
  void flushWork() noexcept;

  /// A consistent copy of the counters.
  ServiceCounters counters() const noexcept;

 private:
  struct Job {
    uint64_t agentId = 0;
    PathRequest request;
    std::promise<PathResponse> promise;  // used when callback is empty
    PathCallback callback;
  };

  PathTicket enqueue(Job job) noexcept;
  static void deliver(Job& job, PathResponse response) noexcept;
  bool takeJob(std::unique_lock<std::mutex>& lock, Job& job);
  void runJob(NavQuery& query, Job& job) noexcept;
  void workerLoop() noexcept;
  void drainOnCaller() noexcept;

  NavMesh& mesh_;
  uint32_t threadCount_ = 1;
  mutable std::mutex mutex_;                 // guards everything below except workers_
  std::condition_variable workReady_;        // a job was queued, a pause ended, or stop
  std::condition_variable stateChanged_;     // a job finished (running or pending count fell)
  std::map<uint64_t, Job> pending_;          // by ticket id: the queue, in submission order
  std::unordered_map<uint64_t, uint64_t> pendingByAgent_;  // agent id -> ticket id
  std::map<uint64_t, MeshUpdate> updates_;   // by key, applied in key order
  uint64_t nextTicket_ = 1;
  uint32_t running_ = 0;
  uint32_t pauses_ = 0;                      // flushUpdates calls in progress
  bool stopping_ = false;
  ServiceCounters counters_;
  std::mutex callerQueryMutex_;              // guards callerQuery_ (synchronous mode, flushWork)
  NavQuery callerQuery_;
  std::mutex flushMutex_;                    // one flushUpdates at a time
  std::vector<std::thread> workers_;
};

}  // namespace nav::runtime
