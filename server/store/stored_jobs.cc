#include "server/store/stored_jobs.h"

#include <cstdint>
#include <cstdio>
#include <random>

#include "core/invalid_argument.h"
#include "server/store/document_pieces.h"
#include "server/store/job_rows.h"
#include "server/store/part_rows.h"
#include "server/store/sqlite_statement.h"
#include "server/store/store_error.h"
#include "server/store/transaction.h"
#include "server/store/unix_time.h"

namespace foid::store {
namespace {

constexpr std::string_view kCancelledByRequest = R"({"field":"job","rule":"cancelled by request"})";

// The running state as a literal: the queries that look jobs up by an unfinished state use the
// partial index jobs_not_done (schema.cc), which SQLite takes only for a literal.
std::string Running() { return JobStateSql(JobState::kRunning); }

std::string RandomJobId() {
  std::random_device device;
  const std::uint64_t value = (std::uint64_t{device()} << 32) | std::uint64_t{device()};
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
  return text;
}

}  // namespace

std::string StoredJobs::UnusedJobId() {
  // 64 random bits: a collision is not expected in the life of the database, but costs nothing
  // to rule out inside the transaction.
  Statement exists(*database_, "SELECT 1 FROM jobs WHERE id = :id");
  while (true) {
    std::string id = RandomJobId();
    exists.Reset();
    exists.Bind(":id", id);
    if (!exists.Step()) return id;
  }
}

SubmitOutcome StoredJobs::Submit(const NewJob& job) {
  const auto [power_low, power_high] = CheckNewJob(job);
  Transaction transaction(*database_);
  if (std::optional<JobRecord> original = FindByRequestId(job.request_id)) {
    return {std::move(*original), true};
  }
  const std::string id = UnusedJobId();
  Statement next_seq(*database_, "SELECT coalesce(max(seq), 0) + 1 FROM jobs");
  next_seq.Step();
  const std::int64_t seq = next_seq.ColumnInt64(0);

  Statement insert_job(*database_, R"sql(
      INSERT INTO jobs (id, seq, request_id, client_id, kind, state, created_at, alpha, objective,
                        power_bound_min, power_bound_max, time_limit_s, units_total, spec)
      VALUES (:id, :seq, :request_id, :client_id, :kind, :queued, :created_at, :alpha, :objective,
              :power_bound_min, :power_bound_max, :time_limit_s, :units_total, :spec))sql");
  insert_job.Bind(":id", id)
      .Bind(":seq", seq)
      .Bind(":request_id", job.request_id)
      .Bind(":client_id", job.client_id)
      .Bind(":kind", ToString(job.kind))
      .Bind(":queued", StoredValue(JobState::kQueued))
      .Bind(":created_at", UnixNow())
      .Bind(":alpha", job.alpha)
      .Bind(":objective", job.objective)
      .Bind(":power_bound_min", power_low)
      .Bind(":power_bound_max", power_high)
      .Bind(":time_limit_s", job.time_limit_s)
      .Bind(":units_total", static_cast<std::int64_t>(job.units.size()));
  BindSpec(insert_job, ":spec", job.spec_json);
  insert_job.Run();

  // A unit a peer runs is running here from the start: never claimed by this daemon's workers.
  std::vector<bool> remote(job.units.size(), false);
  InsertParts(*database_, id, job.parts, remote);
  Statement insert_unit(*database_, R"sql(
      INSERT INTO job_units (job_id, unit_index, job_seq, state, payload)
      VALUES (:job_id, :unit_index, :job_seq, :state, :payload))sql");
  insert_unit.Bind(":job_id", id).Bind(":job_seq", seq);
  for (std::size_t index = 0; index < job.units.size(); ++index) {
    insert_unit.Reset();
    insert_unit.Bind(":unit_index", static_cast<std::int64_t>(index))
        .Bind(":state", StoredValue(remote[index] ? JobState::kRunning : JobState::kQueued))
        .Bind(":payload", job.units[index]);
    insert_unit.Run();
  }
  std::optional<JobRecord> stored = Find(id);
  transaction.Commit();
  return {std::move(*stored), false};
}

std::optional<JobRecord> StoredJobs::Find(const std::string& job_id) {
  Statement select(*database_, "SELECT " + JobColumns(true) + " FROM jobs WHERE id = :id");
  select.Bind(":id", job_id);
  if (!select.Step()) return std::nullopt;
  JobRecord job = RecordFromRow(select, /*with_documents=*/true);
  job.result_json = ReadDocument(*database_, job_id, kJobResultDocument);
  return job;
}

std::optional<JobRecord> StoredJobs::FindStatus(const std::string& job_id) {
  Statement select(*database_, "SELECT " + JobColumns(false) + " FROM jobs WHERE id = :id");
  select.Bind(":id", job_id);
  if (!select.Step()) return std::nullopt;
  return RecordFromRow(select, /*with_documents=*/false);
}

std::optional<JobRecord> StoredJobs::FindByRequestId(const std::string& request_id,
                                                     bool with_documents) {
  Statement select(*database_, "SELECT " + JobColumns(with_documents) +
                                   " FROM jobs WHERE request_id = :request_id");
  select.Bind(":request_id", request_id);
  if (!select.Step()) return std::nullopt;
  return RecordFromRow(select, with_documents);
}

std::vector<JobRecord> StoredJobs::Query(const JobFilter& filter) {
  Statement select(*database_, JobListSql(filter, JobColumns(filter.include_documents)));
  BindJobFilter(select, filter, /*with_paging=*/true);
  std::vector<JobRecord> jobs;
  while (select.Step()) jobs.push_back(RecordFromRow(select, filter.include_documents));
  if (filter.include_documents) {
    for (JobRecord& job : jobs) {
      job.result_json = ReadDocument(*database_, job.id, kJobResultDocument);
    }
  }
  return jobs;
}

int StoredJobs::Count(const JobFilter& filter) {
  Statement count(*database_, JobCountSql(filter));
  BindJobFilter(count, filter, /*with_paging=*/false);
  count.Step();
  return count.ColumnInt(0);
}

StateCounts StoredJobs::Counts() {
  // Kept by triggers (schema version 5): five rows, whatever the number of jobs.
  Statement count(*database_, "SELECT state, jobs FROM job_state_counts");
  StateCounts counts;
  while (count.Step()) {
    const int number = count.ColumnInt(1);
    switch (StoredState(count, 0)) {
      case JobState::kQueued:
        counts.queued = number;
        break;
      case JobState::kRunning:
        counts.running = number;
        break;
      case JobState::kDone:
        counts.done = number;
        break;
      case JobState::kFailed:
        counts.failed = number;
        break;
      case JobState::kCancelled:
        counts.cancelled = number;
        break;
    }
  }
  return counts;
}

int StoredJobs::RequeueInterrupted(std::vector<std::string>* refused) {
  try {
    return RequeueAllInterrupted();
  } catch (const StoreError&) {
    if (refused == nullptr) throw;
  }
  // Some job's row refused the bulk update (a trigger, a corrupt page): one transaction per
  // job, so that every other job still goes back to the queue.
  std::vector<std::string> running;
  Statement select(*database_, "SELECT id FROM jobs WHERE state = " + Running() + " ORDER BY seq");
  while (select.Step()) running.push_back(select.ColumnText(0));
  int requeued = 0;
  for (const std::string& job_id : running) {
    try {
      Transaction transaction(*database_);
      Statement units(*database_, "UPDATE job_units SET state = :queued"
                                  " WHERE job_id = :job_id AND state = :running AND " +
                                     NotOnAPeerSql());
      units.Bind(":queued", StoredValue(JobState::kQueued))
          .Bind(":running", StoredValue(JobState::kRunning))
          .Bind(":job_id", job_id)
          .Run();
      Statement job(*database_, "UPDATE jobs SET state = :queued WHERE id = :job_id");
      job.Bind(":queued", StoredValue(JobState::kQueued)).Bind(":job_id", job_id).Run();
      transaction.Commit();
      ++requeued;
    } catch (const StoreError& error) {
      refused->push_back(job_id + ": " + error.what());
    }
  }
  return requeued;
}

int StoredJobs::RequeueAllInterrupted() {
  Transaction transaction(*database_);
  Statement units(*database_, "UPDATE job_units SET state = :queued WHERE state = :running AND " +
                                 NotOnAPeerSql());
  units.Bind(":queued", StoredValue(JobState::kQueued)).Bind(":running", StoredValue(JobState::kRunning)).Run();
  Statement jobs(*database_, "UPDATE jobs SET state = :queued WHERE state = " + Running());
  jobs.Bind(":queued", StoredValue(JobState::kQueued)).Run();
  const int requeued = database_->Changes();
  transaction.Commit();
  return requeued;
}

std::vector<std::string> StoredJobs::AwaitingFinish() {
  Statement select(*database_, "SELECT id FROM jobs WHERE (state = " +
                                   JobStateSql(JobState::kQueued) + " OR state = " + Running() +
                                   ") AND units_done = units_total ORDER BY seq");
  std::vector<std::string> ids;
  while (select.Step()) ids.push_back(select.ColumnText(0));
  return ids;
}

std::optional<JobState> StoredJobs::ReadState(const std::string& job_id) {
  Statement select(*database_, "SELECT state FROM jobs WHERE id = :id");
  select.Bind(":id", job_id);
  if (!select.Step()) return std::nullopt;
  return StoredState(select, 0);
}

void StoredJobs::FinishInTransaction(const std::string& job_id, JobState final_state,
                                     const std::string& result_json,
                                     const std::string& error_json) {
  Statement finish(*database_, R"sql(
      UPDATE jobs SET state = :state, error = :error, finished_at = :now,
                      progress = CASE WHEN :state = :done THEN 1.0 ELSE progress END
      WHERE id = :job_id)sql");
  finish.Bind(":state", StoredValue(final_state))
      .BindTextOrNull(":error", error_json)
      .Bind(":now", UnixNow())
      .Bind(":done", StoredValue(JobState::kDone))
      .Bind(":job_id", job_id);
  finish.Run();
  // The units' outputs were assembled into the result (or are moot for a failed or cancelled
  // job) and nothing reads them again: they would double what a finished job stores. Removed
  // before the result is written, so that the result takes the space they leave on the last
  // page of document_pieces (written after, it left a hole there at every page split: 1027
  // bytes of pages per 745-byte result, foid_store_size_bench).
  Statement drop_outputs(*database_, R"sql(
      DELETE FROM document_pieces WHERE job_id = :job_id AND document <> :result)sql");
  drop_outputs.Bind(":job_id", job_id).Bind(":result", kJobResultDocument).Run();
  WriteDocument(*database_, job_id, kJobResultDocument, result_json);
  // Nor is any of its units read again (merge, status, progress and `foid result` read the job's
  // row and its result; a late outcome of a worker finds the job final, StoredUnits): their rows
  // go too, and a running unit's worker is stopped by the scheduler. 79 bytes of row and 29 of
  // key a small job (foid_store_size_bench, dbstat).
  Statement remove_units(*database_, "DELETE FROM job_units WHERE job_id = :job_id");
  remove_units.Bind(":job_id", job_id).Run();
}

bool StoredJobs::Finish(const std::string& job_id, JobState final_state,
                        const std::string& result_json, const std::string& error_json) {
  Require(IsTerminal(final_state), "final_state",
          std::string("must be done, failed or cancelled (got ") + ToString(final_state) + ")");
  Transaction transaction(*database_);
  const std::optional<JobState> state = ReadState(job_id);
  Require(state.has_value(), "job_id", "no job \"" + job_id + "\"");
  if (IsTerminal(*state)) return false;
  FinishInTransaction(job_id, final_state, result_json, error_json);
  transaction.Commit();
  ReleaseFreePages();
  return true;
}

void StoredJobs::ReleaseFreePages() {
  // The outputs Finish removed leave their pages free. A few are kept for the next jobs'
  // documents (the freelist is reused before the file grows); beyond that, a large job's
  // outputs (a 10^7-sample simulation's run to ~130 MB of frames) go back to the file system.
  constexpr int kFreePagesKept = 2048;  // 8 MiB of 4 KiB pages
  Statement free_pages(*database_, "PRAGMA freelist_count");
  free_pages.Step();
  const int excess = free_pages.ColumnInt(0) - kFreePagesKept;
  free_pages.Step();  // runs the pragma to its end
  if (excess > 0) database_->Execute("PRAGMA incremental_vacuum(" + std::to_string(excess) + ")");
}

bool StoredJobs::FinishWithLastUnit(const std::string& job_id, int unit_index,
                                    JobState final_state, const std::string& result_json,
                                    const std::string& error_json) {
  Require(IsTerminal(final_state), "final_state",
          std::string("must be done, failed or cancelled (got ") + ToString(final_state) + ")");
  Transaction transaction(*database_);
  Statement last(*database_, "SELECT 1 FROM jobs j JOIN job_units u ON u.job_id = j.id"
                             " WHERE j.id = :job_id AND u.unit_index = :unit_index"
                             " AND u.state = " + Running() +
                             " AND j.units_done + 1 = j.units_total"
                             " AND (j.state = " + JobStateSql(JobState::kQueued) +
                             " OR j.state = " + Running() + ")");
  last.Bind(":job_id", job_id).Bind(":unit_index", unit_index);
  if (!last.Step()) return false;
  last.Step();  // runs the statement to its end
  Statement count(*database_, "UPDATE jobs SET units_done = units_total WHERE id = :job_id");
  count.Bind(":job_id", job_id).Run();
  FinishInTransaction(job_id, final_state, result_json, error_json);
  transaction.Commit();
  ReleaseFreePages();
  return true;
}

std::optional<JobState> StoredJobs::Cancel(const std::string& job_id,
                                           const std::string& error_json) {
  Transaction transaction(*database_);
  const std::optional<JobState> state = ReadState(job_id);
  if (!state || IsTerminal(*state)) return state;
  FinishInTransaction(job_id, JobState::kCancelled, "",
                      error_json.empty() ? std::string(kCancelledByRequest) : error_json);
  transaction.Commit();
  ReleaseFreePages();
  return JobState::kCancelled;
}

void StoredJobs::SetMessage(const std::string& job_id, const std::string& message) {
  Statement update(*database_, "UPDATE jobs SET message = :message WHERE id = :id");
  update.Bind(":message", message).Bind(":id", job_id);
  update.Run();
  Require(database_->Changes() > 0, "job_id", "no job \"" + job_id + "\"");
}

}  // namespace foid::store
