#pragma once

#include <sys/types.h>

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace foid::server {

struct WorkerPoolOptions {
  int workers = 2;
  std::string worker_executable;     ///< Path of foid-worker.
  std::size_t memory_limit_mib = 0;  ///< RLIMIT_AS of each worker; 0: no limit.
};

struct WorkerTask {
  std::string job_id;
  int unit_index = 0;
  std::string payload_json;  ///< The task frame: {"spec": ..., "unit": ...} (worker_loop.h).
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

enum class TaskOutcomeKind { kCompleted, kTimedOut, kCrashed, kCancelled };

struct TaskOutcome {
  WorkerTask task;
  TaskOutcomeKind kind = TaskOutcomeKind::kCompleted;
  std::string result_json;  ///< The worker's result frame, when kCompleted.
  std::string detail;       ///< Otherwise, e.g. "worker killed by SIGSEGV".
  double seconds = 0;       ///< Wall time in the slot, from sending the task to its end.
};

/// A fixed set of slots, each a thread that owns one supervised WorkerProcess
/// (worker_process.h) and runs one task at a time. The pool keeps no backlog: the database
/// is the queue, and the scheduler claims a unit only once WaitForIdleSlot says a slot is
/// free, then Starts it. Start and WaitForIdleSlot are meant for one scheduler thread.
///
/// Each started task ends in exactly one on_outcome call, made from the slot's thread just
/// after the slot counts as idle again (a scheduler woken by the outcome finds the slot free;
/// a task Started meanwhile runs once the call returns) — except tasks that Shutdown
/// interrupts, which stay unreported (their units stay unfinished in the database and are
/// re-queued). A task that finishes while CancelJob kills it may still report kCompleted.
/// on_outcome must not throw and must not call Shutdown or the destructor.
class WorkerPool {
 public:
  /// Starts the slot threads; each starts its worker at once. Throws InvalidArgument if
  /// workers < 1 or worker_executable is not an executable file.
  WorkerPool(WorkerPoolOptions options, std::function<void(TaskOutcome)> on_outcome);
  ~WorkerPool();  ///< Shutdown().
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Blocks until a slot is idle or `timeout` passes; true if one is idle now. False at
  /// once after Shutdown.
  bool WaitForIdleSlot(std::chrono::milliseconds timeout);

  /// Hands `task` to an idle slot. Throws InvalidArgument if none is idle or the pool is
  /// shut down or the payload exceeds the message maximum.
  void Start(WorkerTask task);

  /// Kills the workers running (or about to run) units of `job_id`; those tasks end as
  /// kCancelled. The killed workers restart with their next task.
  void CancelJob(const std::string& job_id);

  int busy() const;
  int workers() const { return static_cast<int>(slots_.size()); }
  /// The pids of the live workers (a slot between a death and its next task has none).
  std::vector<pid_t> worker_pids() const;

  /// Kills running workers, stops idle ones and joins the slot threads. Idempotent.
  void Shutdown();

 private:
  struct Slot;
  void RunSlot(Slot& slot);
  Slot* FindIdleSlot();

  std::function<void(TaskOutcome)> on_outcome_;
  std::vector<std::unique_ptr<Slot>> slots_;
  mutable std::mutex mutex_;
  std::condition_variable task_assigned_;
  std::condition_variable slot_idle_;
  bool stopping_ = false;
  std::mutex shutdown_mutex_;  // serializes Shutdown calls
};

}  // namespace foid::server
