#pragma once

#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/job/job_error.h"
#include "proto/wire_messages.h"
#include "server/disk_full_spell.h"
#include "server/store/job_store.h"
#include "server/worker/worker_pool.h"

namespace foid::server {

struct SchedulerOptions {
  WorkerPoolOptions pool;
  /// A unit whose worker died this many times fails its job (a crash is retried, since it
  /// may have been the machine; a spec that kills every worker is not).
  int max_unit_attempts = 3;
  /// Given, told of every unit's end from the worker slot's thread (foidd's metrics); must
  /// be quick and must not throw.
  std::function<void(const TaskOutcome&)> unit_ended{};
};

/// Called with every state or progress change of a job (from the scheduler's thread).
using JobEventSink = std::function<void(const transport::JobEventMessage&)>;

/// The error of a job that ran past its limit: {"field": "limits.time_s", "rule": "the job
/// ran longer than its limit of N s" + detail}.
JobError TimeLimitError(double time_limit_s, const std::string& detail = "");

/// Runs queued units on the worker pool and turns their outcomes into job results.
///
/// The database is the queue: the scheduler thread claims a unit only when a worker is idle,
/// so an accepted job is never held only in memory. It owns its own JobStore connection and is
/// the only writer of unit results; the request front writes submissions and cancellations
/// through its connection and calls Notify / CancelJob.
class Scheduler {
 public:
  Scheduler(const std::string& database_path, SchedulerOptions options, JobEventSink events);
  ~Scheduler();  ///< Stop().
  Scheduler(const Scheduler&) = delete;
  Scheduler& operator=(const Scheduler&) = delete;

  /// Finishes jobs whose units all completed before a crash, then starts the thread.
  void Start();
  /// New work was committed: claim it now rather than at the next poll.
  void Notify();
  /// Every unit of the job is done in the store (a spread job's last part arrived through
  /// another connection): assemble and store its result on the scheduler's thread.
  void FinishJob(const std::string& job_id);
  /// The job was cancelled in the store: kill the workers running its units.
  void CancelJob(const std::string& job_id);
  /// Fails the job with `error` ({"field", "rule"}) on the scheduler's thread, its running
  /// units killed, unless it has ended by then (a spread job past its time limit while a part
  /// is still out, server/spread_coordinator.h).
  void FailJob(const std::string& job_id, JobError error);
  /// Kills running workers (their units are re-queued in the store) and joins the thread.
  void Stop();

  int workers() const { return pool_.workers(); }
  int busy_workers() const { return pool_.busy(); }

 private:
  void Run();
  // The passes that write to the store: fail requests, then each retry of what the store
  // refused earlier, then new claims. Skipped while a full disk's retry is not yet due.
  void WritePass(const std::vector<std::pair<std::string, JobError>>& failures);
  // Each retries what the store refused earlier; failures are logged once (ReportFailure) and
  // tried again at the next wake-up.
  void RecordOutcomes();
  void RequeueStranded();
  void FinishAwaitingJobs();
  void Complain(const std::string& what, const std::string& message);
  // Complain, or for a full disk the start of a DiskFullSpell (logged once for the spell).
  void ReportFailure(const std::exception& error, const std::string& what,
                     const std::string& message);
  void DispatchPass();  // DispatchQueuedUnits, a store failure reported
  void DispatchQueuedUnits();
  void Dispatch(const store::UnitRecord& unit);
  void Handle(const TaskOutcome& outcome);
  void HandleWorkerResult(const TaskOutcome& outcome);
  void HandleCrash(const TaskOutcome& outcome);
  // The outcome's job finished with `output` (its last unfinished unit's) in one commit; false
  // if the store saw it otherwise (not the last unit, or no longer running), nothing written
  // and `output` as it was. True also when the job failed instead (its result unassembled).
  bool FinishWithLastOutput(const TaskOutcome& outcome, nlohmann::json& output);
  void FinishFromUnits(const std::string& job_id);
  // The job's result from the outputs `read_outputs` returns, or nullopt with the job failed,
  // saying why (a spec or output that makes no result, or unreadable outputs).
  struct AssembledResult {
    store::JobState state = store::JobState::kDone;
    std::string result_text, error_text;
  };
  // Throws InvalidArgument for a spec or output that makes no result (anything else thrown is
  // a fault of the outputs' text).
  static AssembledResult AssembleResult(const store::JobRecord& job,
                                        const std::vector<nlohmann::json>& outputs);
  std::optional<AssembledResult> AssembleOrFail(
      const store::JobRecord& job, const std::function<std::vector<nlohmann::json>()>& read_outputs);
  void Fail(const std::string& job_id, const JobError& error);
  void Publish(const std::string& job_id);
  std::chrono::steady_clock::time_point DeadlineOf(const store::JobRecord& job);

  store::JobStore store_;
  SchedulerOptions options_;
  JobEventSink events_;

  // Outcomes arrive from the pool's slot threads; only the scheduler thread handles them.
  // Declared before pool_ so that they outlive its slot threads.
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<TaskOutcome> outcomes_;
  std::vector<std::string> finish_requests_;
  std::vector<std::pair<std::string, JobError>> fail_requests_;
  bool notified_ = false;
  bool stopping_ = false;

  // When this daemon first ran a unit of each job: time limits count from there (a restart
  // after a crash gives the job its full time again; documented).
  std::map<std::string, std::chrono::steady_clock::time_point> first_dispatch_;
  // Scheduler thread only: outcomes not yet recorded in the store (oldest first), units
  // claimed but neither started nor re-queued, jobs whose units are all done but whose result
  // is not written yet, and the last message logged per kind of failure.
  std::deque<TaskOutcome> unrecorded_;
  std::vector<std::pair<std::string, int>> stranded_;
  std::set<std::string> awaiting_finish_;
  std::map<std::string, std::string> complaints_;
  // A full disk: results of units that ended meanwhile wait in unrecorded_, and every write is
  // retried on the spell's backoff until one pass gets through without a full-disk failure.
  DiskFullSpell disk_full_;
  bool pass_hit_full_disk_ = false;
  WorkerPool pool_;
  std::thread thread_;
};

}  // namespace foid::server
