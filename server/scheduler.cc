#include "server/scheduler.h"

#include <algorithm>
#include <exception>
#include <vector>

#include "core/invalid_argument.h"
#include "core/job/experiment_units.h"
#include "core/job/job_result.h"
#include "core/job/job_spec.h"
#include "core/job/json_archive.h"
#include "core/job/json_text.h"
#include "server/log/logger.h"
#include "server/store/job_state.h"
#include "server/store/store_error.h"
#include "server/time_format.h"

namespace foid::server {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

// How often the scheduler looks at the store without being notified (jobs re-queued by a
// crash recovery, a notification lost to a race): a backstop, not the normal path.
constexpr std::chrono::milliseconds kPollInterval(250);

std::string FormatSeconds(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", seconds);
  return text;
}

}  // namespace

JobError TimeLimitError(double time_limit_s, const std::string& detail) {
  return {"limits.time_s", "the job ran longer than its limit of " + FormatSeconds(time_limit_s) + " s" + detail};
}

Scheduler::Scheduler(const std::string& database_path, SchedulerOptions options,
                     JobEventSink events)
    : store_(store::JobStore::Open(database_path)),
      options_(std::move(options)),
      events_(std::move(events)),
      pool_(options_.pool, [this](TaskOutcome outcome) {
        if (options_.unit_ended) options_.unit_ended(outcome);
        {
          std::lock_guard lock(mutex_);
          outcomes_.push_back(std::move(outcome));
        }
        wake_.notify_one();
      }) {}

Scheduler::~Scheduler() { Stop(); }

void Scheduler::Start() {
  // The daemon died after the last unit of these jobs and before their result was written.
  // Finishing them is retried by the scheduler thread until it succeeds: one job whose row
  // cannot be written (a corrupt or locked file) must not keep the daemon from starting.
  try {
    for (const std::string& job_id : store_.jobs().AwaitingFinish()) awaiting_finish_.insert(job_id);
  } catch (const std::exception& error) {
    Complain("start", std::string("could not list the jobs awaiting their result: ") +
                          error.what() + " (they are finished at the next start)");
  }
  FinishAwaitingJobs();
  thread_ = std::thread([this] { Run(); });
}

void Scheduler::Complain(const std::string& what, const std::string& message) {
  // A failure that persists (a read-only or locked store) is retried at every wake-up; say so
  // once, and again only when the reason changes.
  std::string& last = complaints_[what];
  if (last == message) return;
  last = message;
  // The event names the step ("finish JOB" is the step finish).
  Log(LogLevel::kError, "scheduler_" + what.substr(0, what.find(' ')) + "_failed",
      "scheduler: " + message);
}

void Scheduler::ReportFailure(const std::exception& error, const std::string& what,
                              const std::string& message) {
  if (!store::IsStoreFault(error, store::StoreFault::kDiskFull)) {
    Complain(what, message);
    return;
  }
  // Every write fails alike until space is freed (the free space in the message changes from
  // one attempt to the next): one line for the spell, one when it ends.
  pass_hit_full_disk_ = true;
  if (disk_full_.Failed(Clock::now())) {
    Log(LogLevel::kError, "disk_full",
        "scheduler: " + message +
            "; results of units that end are kept in memory until they can be stored",
        {{"during", what}});
  }
}

void Scheduler::FinishAwaitingJobs() {
  for (auto job = awaiting_finish_.begin(); job != awaiting_finish_.end();) {
    try {
      FinishFromUnits(*job);
      job = awaiting_finish_.erase(job);
    } catch (const std::exception& error) {
      ReportFailure(error, "finish " + *job,
                    "could not finish job " + *job + ": " + error.what() + " (retried)");
      ++job;
    }
  }
}

void Scheduler::RecordOutcomes() {
  while (!unrecorded_.empty()) {
    const TaskOutcome& outcome = unrecorded_.front();
    try {
      Handle(outcome);
    } catch (const std::exception& error) {
      // The store refused (locked past its busy timeout, disk full, I/O error). The unit is
      // still running in the store while its worker is free: keep the outcome, in order, and
      // record it at the next wake-up, so that the unit is neither lost nor left running.
      ReportFailure(error, "record",
                    "could not record the end of unit " +
                        std::to_string(outcome.task.unit_index) + " of job " +
                        outcome.task.job_id + ": " + error.what() + " (retried)");
      return;
    }
    complaints_.erase("record");
    unrecorded_.pop_front();
  }
}

void Scheduler::RequeueStranded() {
  for (auto unit = stranded_.begin(); unit != stranded_.end();) {
    try {
      store_.units().Requeue(unit->first, unit->second);
      unit = stranded_.erase(unit);
    } catch (const std::exception& error) {
      ReportFailure(error, "requeue",
                    "could not re-queue unit " + std::to_string(unit->second) + " of job " +
                        unit->first + ": " + error.what() + " (retried)");
      ++unit;
    }
  }
}

void Scheduler::Notify() {
  {
    std::lock_guard lock(mutex_);
    notified_ = true;
  }
  wake_.notify_one();
}

void Scheduler::FinishJob(const std::string& job_id) {
  {
    std::lock_guard lock(mutex_);
    finish_requests_.push_back(job_id);
    notified_ = true;
  }
  wake_.notify_one();
}

void Scheduler::CancelJob(const std::string& job_id) { pool_.CancelJob(job_id); }

void Scheduler::FailJob(const std::string& job_id, JobError error) {
  {
    std::lock_guard lock(mutex_);
    fail_requests_.emplace_back(job_id, std::move(error));
    notified_ = true;
  }
  wake_.notify_one();
}

void Scheduler::Stop() {
  {
    std::lock_guard lock(mutex_);
    if (stopping_ && !thread_.joinable()) return;
    stopping_ = true;
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
  pool_.Shutdown();
  // The killed units go back to the queue now rather than at the next start, so that the
  // database tells the truth while no daemon runs.
  try {
    store_.jobs().RequeueInterrupted();
  } catch (const std::exception& error) {
    Log(LogLevel::kError, "requeue_failed",
        std::string("could not re-queue running jobs at shutdown: ") + error.what() +
            " (they are re-queued at the next start)",
        {{"error", error.what()}});
  }
}

void Scheduler::Run() {
  while (true) {
    std::deque<TaskOutcome> outcomes;
    std::vector<std::string> finish;
    std::vector<std::pair<std::string, JobError>> failures;
    bool retry_due = true;
    {
      std::unique_lock lock(mutex_);
      // During a full-disk spell, wake for its next retry if that comes before the poll.
      const Clock::time_point poll = Clock::now() + kPollInterval;
      const Clock::time_point until =
          disk_full_.active() ? std::min(poll, disk_full_.next_retry()) : poll;
      wake_.wait_until(lock, until,
                       [this] { return stopping_ || notified_ || !outcomes_.empty(); });
      if (stopping_) return;
      outcomes.swap(outcomes_);
      finish.swap(finish_requests_);
      notified_ = false;
      // Fail requests stay queued until a pass can write them.
      retry_due = disk_full_.RetryDue(Clock::now());
      if (retry_due) failures.swap(fail_requests_);
    }
    // Kept in memory until the store takes them (RecordOutcomes, FinishAwaitingJobs).
    awaiting_finish_.insert(finish.begin(), finish.end());
    for (TaskOutcome& outcome : outcomes) unrecorded_.push_back(std::move(outcome));
    if (!retry_due) continue;
    pass_hit_full_disk_ = false;
    WritePass(failures);
    if (pass_hit_full_disk_) continue;
    if (const std::optional<Clock::duration> lasted = disk_full_.Ended(Clock::now())) {
      const double seconds = std::chrono::duration<double>(*lasted).count();
      Log(LogLevel::kInfo, "disk_full_ended",
          "scheduler: the job database takes writes again, after " + FormatSeconds(seconds) +
              " s of a full disk",
          {{"lasted_s", seconds}});
    }
  }
}

void Scheduler::WritePass(const std::vector<std::pair<std::string, JobError>>& failures) {
  for (const auto& [job_id, error] : failures) {
    try {
      const std::optional<store::JobRecord> job = store_.jobs().FindStatus(job_id);
      if (job && !store::IsTerminal(job->state)) Fail(job_id, error);
    } catch (const std::exception& failure) {
      // Its asker (the spread coordinator) asks again while the job has not ended.
      ReportFailure(failure, "fail", "could not fail job " + job_id + ": " + failure.what());
    }
  }
  // Idle workers get their next unit before the outcomes that freed them are recorded: a
  // worker then computes while this thread assembles and commits results, instead of waiting
  // for them (bench/results.md "Workers"). Units that recording re-queues (a worker that
  // died, a claim the store refused) are claimed by a second pass, only then.
  DispatchPass();
  const bool may_requeue = !unrecorded_.empty() || !stranded_.empty();
  RecordOutcomes();
  RequeueStranded();
  FinishAwaitingJobs();
  if (may_requeue) DispatchPass();
}

void Scheduler::DispatchPass() {
  try {
    DispatchQueuedUnits();
    complaints_.erase("dispatch");
  } catch (const std::exception& error) {
    // A store failure (disk full, I/O error) must not end the daemon: the work stays in the
    // database and is retried at the next wake-up.
    ReportFailure(error, "dispatch", error.what());
  }
}

void Scheduler::DispatchQueuedUnits() {
  while (pool_.WaitForIdleSlot(std::chrono::milliseconds(0))) {
    const std::optional<store::UnitRecord> unit = store_.units().ClaimNext();
    if (!unit) return;
    try {
      Dispatch(*unit);
    } catch (const store::StoreError& error) {
      // The store hiccupped between the claim and the start: the unit goes back to the queue
      // (now, or by RequeueStranded once the store takes writes again), never left running.
      ReportFailure(error, "dispatch",
                    "could not start unit " + std::to_string(unit->index) + " of job " +
                        unit->job_id + ": " + error.what() + " (re-queued)");
      stranded_.emplace_back(unit->job_id, unit->index);
      RequeueStranded();
    } catch (const std::exception& error) {
      // Anything else (a task the pool refuses) would fail again: the job fails, saying why.
      try {
        Fail(unit->job_id, JobError("daemon", "could not start unit " + std::to_string(unit->index) +
                                               ": " + error.what()));
      } catch (const std::exception&) {
        stranded_.emplace_back(unit->job_id, unit->index);
      }
    }
  }
}

Clock::time_point Scheduler::DeadlineOf(const store::JobRecord& job) {
  const auto [first, inserted] = first_dispatch_.try_emplace(job.id, Clock::now());
  if (job.time_limit_s <= 0) return Clock::time_point::max();
  return first->second + std::chrono::duration_cast<Clock::duration>(
                             std::chrono::duration<double>(job.time_limit_s));
}

void Scheduler::Dispatch(const store::UnitRecord& unit) {
  const std::optional<store::JobRecord> job = store_.jobs().Find(unit.job_id);
  if (!job) return;  // cannot happen: units reference their job
  WorkerTask task;
  task.job_id = unit.job_id;
  task.unit_index = unit.index;
  // Both parts are JSON text the store holds as written: joined, not parsed and re-encoded
  // (an identify spec carries its data, so this runs once per unit on possibly large text).
  task.payload_json = R"({"spec":)" + job->spec_json + R"(,"unit":)" + unit.payload_json + "}";
  task.deadline = DeadlineOf(*job);
  if (task.deadline <= Clock::now()) {
    Fail(job->id, TimeLimitError(job->time_limit_s));
    return;
  }
  pool_.Start(std::move(task));
  Publish(job->id);
}

void Scheduler::Handle(const TaskOutcome& outcome) {
  const std::string& job_id = outcome.task.job_id;
  switch (outcome.kind) {
    case TaskOutcomeKind::kCompleted:
      HandleWorkerResult(outcome);
      break;
    case TaskOutcomeKind::kTimedOut: {
      const std::optional<store::JobRecord> job = store_.jobs().FindStatus(job_id);
      Fail(job_id, TimeLimitError(job ? job->time_limit_s : 0));
      break;
    }
    case TaskOutcomeKind::kCrashed:
      HandleCrash(outcome);
      break;
    case TaskOutcomeKind::kCancelled:
      break;  // the front already recorded the cancellation and published it
  }
}

void Scheduler::HandleWorkerResult(const TaskOutcome& outcome) {
  const std::string& job_id = outcome.task.job_id;
  json frame = json::parse(outcome.result_json, nullptr, /*allow_exceptions=*/false);
  if (frame.is_discarded() || !frame.is_object()) {
    Fail(job_id, JobError("worker", "sent a malformed result frame"));
    return;
  }
  if (frame.contains("error")) {
    JobError error{"worker", "sent a malformed error"};
    try {
      error = FromJson<JobError>(frame["error"], "error");
    } catch (const InvalidArgument&) {
      // A worker that cannot say why it failed still fails the job, saying so.
    }
    Fail(job_id, error);
    return;
  }
  json& output = frame.at("output");
  if (FinishWithLastOutput(outcome, output)) return;
  store_.units().Complete(job_id, outcome.task.unit_index, output.dump());
  // Asked of the store rather than taken from units().Complete's answer: if the result could not
  // be assembled or written last time, this outcome is being recorded again, and the unit is
  // done already.
  const std::optional<store::JobRecord> job = store_.jobs().FindStatus(job_id);
  if (job && !store::IsTerminal(job->state) && job->units_done == job->units_total) {
    FinishFromUnits(job_id);
  } else {
    Publish(job_id);
  }
}

bool Scheduler::FinishWithLastOutput(const TaskOutcome& outcome, json& output) {
  // Most jobs are one unit: its output becomes the result directly, and the unit's end and the
  // job's result are one commit (StoredJobs::FinishWithLastUnit) instead of two, with no unit
  // output written, read back and parsed again between them (bench/results.md "Workers").
  const std::string& job_id = outcome.task.job_id;
  const std::optional<store::JobRecord> status = store_.jobs().FindStatus(job_id);
  if (!status || store::IsTerminal(status->state) || status->units_done + 1 != status->units_total)
    return false;
  const std::optional<store::JobRecord> job = store_.jobs().Find(job_id);
  if (!job) return false;
  const std::optional<AssembledResult> assembled = AssembleOrFail(*job, [&] {
    std::vector<json> outputs;
    for (const store::UnitRecord& unit : store_.units().OfJob(job_id)) {
      outputs.push_back(unit.index == outcome.task.unit_index ? std::move(output)
                                                              : json::parse(unit.result_json));
    }
    return outputs;
  });
  if (!assembled) return true;  // failed, saying why
  if (!store_.jobs().FinishWithLastUnit(job_id, outcome.task.unit_index, assembled->state,
                                        assembled->result_text, assembled->error_text)) {
    // The store saw it otherwise (another connection recorded a part meanwhile): the output,
    // moved into the result, is read again for the caller's StoredUnits::Complete.
    output = json::parse(outcome.result_json).at("output");
    return false;
  }
  first_dispatch_.erase(job_id);
  Publish(job_id);
  return true;
}

void Scheduler::HandleCrash(const TaskOutcome& outcome) {
  const std::string& job_id = outcome.task.job_id;
  int attempts = 0;
  for (const store::UnitRecord& unit : store_.units().OfJob(job_id))
    if (unit.index == outcome.task.unit_index) attempts = unit.attempts;
  if (attempts >= options_.max_unit_attempts) {
    Fail(job_id, JobError("worker", "the worker died " + std::to_string(attempts) +
                                     " times running unit " +
                                     std::to_string(outcome.task.unit_index) + " of this job (" +
                                     outcome.detail + ")"));
    return;
  }
  store_.units().Requeue(job_id, outcome.task.unit_index);
  store_.jobs().SetMessage(job_id, "a worker died (" + outcome.detail + "); the unit is retried");
  Publish(job_id);
}

Scheduler::AssembledResult Scheduler::AssembleResult(const store::JobRecord& job,
                                                     const std::vector<json>& outputs) {
  const double finished_at = UnixNow();
  const double started_at = job.started_at.value_or(finished_at);
  AssembledResult assembled;
  const JobSpec spec = ParseJobSpec(json::parse(job.spec_json));
  if (spec.placement.part) {
    assembled.result_text = MergePartUnits(spec, outputs).dump();  // its coordinator merges it
    return assembled;
  }
  JobResult merged = MergeJobUnits(spec, outputs);
  merged.job = job.id;
  merged.timing = JobTiming{finished_at - started_at, started_at - job.created_at, job.units_total};
  if (!merged.Done()) assembled.state = store::JobState::kFailed;
  assembled.result_text = ToJson(merged).dump();
  if (merged.error) assembled.error_text = ToJson(*merged.error).dump();
  return assembled;
}

std::optional<Scheduler::AssembledResult> Scheduler::AssembleOrFail(
    const store::JobRecord& job, const std::function<std::vector<json>()>& read_outputs) {
  try {
    return AssembleResult(job, read_outputs());
  } catch (const InvalidArgument& error) {
    Fail(job.id, JobError(error.field(), error.rule()));
  } catch (const std::exception& error) {
    Fail(job.id, JobError("daemon", std::string("could not assemble the result: ") + error.what()));
  }
  return std::nullopt;
}

void Scheduler::FinishFromUnits(const std::string& job_id) {
  const std::optional<store::JobRecord> job = store_.jobs().Find(job_id);
  if (!job || store::IsTerminal(job->state) || job->units_done < job->units_total) return;
  const std::optional<AssembledResult> assembled = AssembleOrFail(*job, [&] {
    std::vector<json> outputs;
    for (const store::UnitRecord& unit : store_.units().OfJob(job_id))
      outputs.push_back(json::parse(unit.result_json));
    return outputs;
  });
  if (!assembled) return;
  store_.jobs().Finish(job_id, assembled->state, assembled->result_text, assembled->error_text);
  first_dispatch_.erase(job_id);
  Publish(job_id);
}

void Scheduler::Fail(const std::string& job_id, const JobError& error) {
  pool_.CancelJob(job_id);  // its other units, if any are running
  const std::optional<store::JobRecord> job = store_.jobs().FindStatus(job_id);
  if (!job) return;
  JobResult result;
  result.job = job_id;
  result.kind = job->kind;
  result.status = JobStatus::kFailed;
  result.error = error;
  store_.jobs().Finish(job_id, store::JobState::kFailed, ToJson(result).dump(), ToJson(error).dump());
  first_dispatch_.erase(job_id);
  Publish(job_id);
}

void Scheduler::Publish(const std::string& job_id) {
  const std::optional<store::JobRecord> job = store_.jobs().FindStatus(job_id);
  if (!job || !events_) return;
  std::string message = job->message;
  if (message.empty() && job->state == store::JobState::kRunning) {
    message = std::to_string(job->units_done) + " of " + std::to_string(job->units_total) +
              " units done";
  }
  events_({job->id, store::ToString(job->state), job->progress, message});
}

}  // namespace foid::server
