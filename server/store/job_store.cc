#include "server/store/job_store.h"

#include <cstdint>
#include <cstdio>
#include <random>

#include "server/store/document_pieces.h"
#include "server/store/job_rows.h"
#include "server/store/schema.h"
#include "server/store/sqlite_statement.h"
#include "server/store/store_error.h"
#include "server/store/transaction.h"
#include "server/store/unix_time.h"

namespace foid::store {
namespace {

constexpr std::string_view kCancelledByRequest = R"({"field":"job","rule":"cancelled by request"})";

// The job_units_queued partial index is written with the literal 0; see schema.cc.
static_assert(static_cast<int>(JobState::kQueued) == 0);
constexpr std::string_view kNextQueuedUnit =
    "SELECT job_id, unit_index, payload, attempts FROM job_units"
    " WHERE state = 0 ORDER BY job_seq, unit_index LIMIT 1";

int State(JobState state) { return static_cast<int>(state); }

// A running unit that a placed part covers runs on a peer, not in a worker of this daemon: a
// restart or shutdown leaves it running, so that the coordinator waits for the peer's result.
constexpr std::string_view kNotOnAPeer =
    "NOT EXISTS (SELECT 1 FROM job_parts p WHERE p.job_id = job_units.job_id AND p.state = 0"
    " AND job_units.unit_index >= p.first_unit"
    " AND job_units.unit_index < p.first_unit + p.unit_count)";

std::string RandomJobId() {
  std::random_device device;
  const std::uint64_t value = (std::uint64_t{device()} << 32) | std::uint64_t{device()};
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
  return text;
}

}  // namespace

std::string_view NextQueuedUnitSql() { return kNextQueuedUnit; }

JobStore::JobStore(SqliteDatabase database) : database_(std::move(database)) {}

JobStore JobStore::Open(const std::string& path) {
  SqliteDatabase database = SqliteDatabase::Open(path);
  MigrateSchema(database);
  return JobStore(std::move(database));
}

JobStore JobStore::OpenReadOnly(const std::string& path) {
  SqliteDatabase database = SqliteDatabase::OpenReadOnly(path);
  RequireFoidDatabase(database);
  const int version = SchemaVersion(database);
  if (version != CurrentSchemaVersion())
    throw StoreError("database " + path + " has schema version " + std::to_string(version) +
                     ", not this foidd's " + std::to_string(CurrentSchemaVersion()));
  return JobStore(std::move(database));
}

std::string JobStore::UnusedJobId() {
  // 64 random bits: a collision is not expected in the life of the database, but costs nothing
  // to rule out inside the transaction.
  Statement exists(database_, "SELECT 1 FROM jobs WHERE id = :id");
  while (true) {
    std::string id = RandomJobId();
    exists.Reset();
    exists.Bind(":id", id);
    if (!exists.Step()) return id;
  }
}

SubmitOutcome JobStore::Submit(const NewJob& job) {
  const auto [power_low, power_high] = CheckNewJob(job);
  Transaction transaction(database_);
  if (std::optional<JobRecord> original = FindByRequestId(job.request_id)) {
    return {std::move(*original), true};
  }
  const std::string id = UnusedJobId();
  Statement next_seq(database_, "SELECT coalesce(max(seq), 0) + 1 FROM jobs");
  next_seq.Step();
  const std::int64_t seq = next_seq.ColumnInt64(0);

  Statement insert_job(database_, R"sql(
      INSERT INTO jobs (id, seq, request_id, client_id, kind, state, created_at, alpha, objective,
                        power_bound_min, power_bound_max, time_limit_s, units_total, spec)
      VALUES (:id, :seq, :request_id, :client_id, :kind, :queued, :created_at, :alpha, :objective,
              :power_bound_min, :power_bound_max, :time_limit_s, :units_total, :spec))sql");
  insert_job.Bind(":id", id)
      .Bind(":seq", seq)
      .Bind(":request_id", job.request_id)
      .Bind(":client_id", job.client_id)
      .Bind(":kind", job.kind)
      .Bind(":queued", State(JobState::kQueued))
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
  InsertParts(id, job, remote);
  Statement insert_unit(database_, R"sql(
      INSERT INTO job_units (job_id, unit_index, job_seq, state, payload)
      VALUES (:job_id, :unit_index, :job_seq, :state, :payload))sql");
  insert_unit.Bind(":job_id", id).Bind(":job_seq", seq);
  for (std::size_t index = 0; index < job.units.size(); ++index) {
    insert_unit.Reset();
    insert_unit.Bind(":unit_index", static_cast<std::int64_t>(index))
        .Bind(":state", State(remote[index] ? JobState::kRunning : JobState::kQueued))
        .Bind(":payload", job.units[index]);
    insert_unit.Run();
  }
  std::optional<JobRecord> stored = Find(id);
  transaction.Commit();
  return {std::move(*stored), false};
}

std::optional<JobRecord> JobStore::Find(const std::string& job_id) {
  Statement select(database_, "SELECT " + JobColumns(true) + " FROM jobs WHERE id = :id");
  select.Bind(":id", job_id);
  if (!select.Step()) return std::nullopt;
  JobRecord job = RecordFromRow(select, /*with_documents=*/true);
  job.result_json = ReadDocument(database_, job_id, kJobResultDocument);
  return job;
}

std::optional<JobRecord> JobStore::FindStatus(const std::string& job_id) {
  Statement select(database_, "SELECT " + JobColumns(false) + " FROM jobs WHERE id = :id");
  select.Bind(":id", job_id);
  if (!select.Step()) return std::nullopt;
  return RecordFromRow(select, /*with_documents=*/false);
}

std::int64_t JobStore::ResultBytes(const std::string& job_id) {
  return DocumentBytes(database_, job_id, kJobResultDocument);
}

std::string JobStore::ReadResultRange(const std::string& job_id, std::int64_t offset,
                                      std::size_t max_bytes) {
  return ReadDocumentRange(database_, job_id, kJobResultDocument, offset, max_bytes);
}

std::optional<JobRecord> JobStore::FindByRequestId(const std::string& request_id,
                                                   bool with_documents) {
  Statement select(database_, "SELECT " + JobColumns(with_documents) +
                                  " FROM jobs WHERE request_id = :request_id");
  select.Bind(":request_id", request_id);
  if (!select.Step()) return std::nullopt;
  return RecordFromRow(select, with_documents);
}

std::vector<JobRecord> JobStore::Query(const JobFilter& filter) {
  Statement select(database_, JobListSql(filter, JobColumns(filter.include_documents)));
  BindJobFilter(select, filter, /*with_paging=*/true);
  std::vector<JobRecord> jobs;
  while (select.Step()) jobs.push_back(RecordFromRow(select, filter.include_documents));
  if (filter.include_documents) {
    for (JobRecord& job : jobs) job.result_json = ReadDocument(database_, job.id, kJobResultDocument);
  }
  return jobs;
}

int JobStore::Count(const JobFilter& filter) {
  Statement count(database_, JobCountSql(filter));
  BindJobFilter(count, filter, /*with_paging=*/false);
  count.Step();
  return count.ColumnInt(0);
}

StateCounts JobStore::Counts() {
  // Kept by triggers (schema version 5): five rows, whatever the number of jobs.
  Statement count(database_, "SELECT state, jobs FROM job_state_counts");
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

int JobStore::RequeueInterrupted(std::vector<std::string>* refused) {
  try {
    return RequeueAllInterrupted();
  } catch (const StoreError&) {
    if (refused == nullptr) throw;
  }
  // Some job's row refused the bulk update (a trigger, a corrupt page): one transaction per
  // job, so that every other job still goes back to the queue.
  std::vector<std::string> running;
  Statement select(database_, "SELECT id FROM jobs WHERE state = :running ORDER BY seq");
  select.Bind(":running", State(JobState::kRunning));
  while (select.Step()) running.push_back(select.ColumnText(0));
  int requeued = 0;
  for (const std::string& job_id : running) {
    try {
      Transaction transaction(database_);
      Statement units(database_, "UPDATE job_units SET state = :queued"
                                 " WHERE job_id = :job_id AND state = :running AND " +
                                     std::string(kNotOnAPeer));
      units.Bind(":queued", State(JobState::kQueued))
          .Bind(":running", State(JobState::kRunning))
          .Bind(":job_id", job_id)
          .Run();
      Statement job(database_, "UPDATE jobs SET state = :queued WHERE id = :job_id");
      job.Bind(":queued", State(JobState::kQueued)).Bind(":job_id", job_id).Run();
      transaction.Commit();
      ++requeued;
    } catch (const StoreError& error) {
      refused->push_back(job_id + ": " + error.what());
    }
  }
  return requeued;
}

int JobStore::RequeueAllInterrupted() {
  Transaction transaction(database_);
  Statement units(database_, "UPDATE job_units SET state = :queued WHERE state = :running AND " +
                                 std::string(kNotOnAPeer));
  units.Bind(":queued", State(JobState::kQueued)).Bind(":running", State(JobState::kRunning)).Run();
  Statement jobs(database_, "UPDATE jobs SET state = :queued WHERE state = :running");
  jobs.Bind(":queued", State(JobState::kQueued)).Bind(":running", State(JobState::kRunning)).Run();
  const int requeued = database_.Changes();
  transaction.Commit();
  return requeued;
}

std::vector<std::string> JobStore::JobsAwaitingFinish() {
  Statement select(
      database_,
      "SELECT id FROM jobs WHERE state IN (:queued, :running) AND units_done = units_total"
      " ORDER BY seq");
  select.Bind(":queued", State(JobState::kQueued)).Bind(":running", State(JobState::kRunning));
  std::vector<std::string> ids;
  while (select.Step()) ids.push_back(select.ColumnText(0));
  return ids;
}

std::optional<UnitRecord> JobStore::ClaimNextUnit() {
  Transaction transaction(database_);
  Statement next(database_, kNextQueuedUnit);
  if (!next.Step()) return std::nullopt;
  UnitRecord unit;
  unit.job_id = next.ColumnText(0);
  unit.index = next.ColumnInt(1);
  unit.payload_json = next.ColumnText(2);
  unit.state = JobState::kRunning;
  unit.attempts = next.ColumnInt(3) + 1;

  Statement claim(database_,
                  "UPDATE job_units SET state = :running, attempts = attempts + 1"
                  " WHERE job_id = :job_id AND unit_index = :unit_index");
  claim.Bind(":running", State(JobState::kRunning))
      .Bind(":job_id", unit.job_id)
      .Bind(":unit_index", unit.index);
  claim.Run();
  // SET expressions read the row as it was, so `state = :queued` is the state before this claim.
  Statement start(database_, R"sql(
      UPDATE jobs SET state = :running,
                      started_at = coalesce(started_at, :now),
                      attempts = attempts + (state = :queued)
      WHERE id = :job_id)sql");
  start.Bind(":running", State(JobState::kRunning))
      .Bind(":queued", State(JobState::kQueued))
      .Bind(":now", UnixNow())
      .Bind(":job_id", unit.job_id);
  start.Run();
  transaction.Commit();
  return unit;
}

void JobStore::RequireUnit(const std::string& job_id, int index) {
  Statement select(database_,
                   "SELECT 1 FROM job_units WHERE job_id = :job_id AND unit_index = :unit_index");
  select.Bind(":job_id", job_id).Bind(":unit_index", index);
  RequireJobArgument(select.Step(), "job_id",
                     "no unit " + std::to_string(index) + " of job \"" + job_id + "\"");
}

bool JobStore::CompleteUnit(const std::string& job_id, int index, const std::string& result_json) {
  Transaction transaction(database_);
  Statement complete(database_, R"sql(
      UPDATE job_units SET state = :done
      WHERE job_id = :job_id AND unit_index = :unit_index AND state = :running)sql");
  complete.Bind(":done", State(JobState::kDone))
      .Bind(":job_id", job_id)
      .Bind(":unit_index", index)
      .Bind(":running", State(JobState::kRunning));
  complete.Run();
  if (database_.Changes() == 0) {
    RequireUnit(job_id, index);
    return false;
  }
  WriteDocument(database_, job_id, index, result_json);
  Statement count(database_, R"sql(
      UPDATE jobs SET units_done = units_done + 1,
                      progress = CAST(units_done + 1 AS REAL) / units_total
      WHERE id = :job_id
      RETURNING units_done = units_total)sql");
  count.Bind(":job_id", job_id);
  if (!count.Step()) throw StoreError("complete unit: job " + job_id + " has units but no row");
  const bool last = count.ColumnInt(0) != 0;
  count.Step();  // runs the statement to its end
  transaction.Commit();
  return last;
}

void JobStore::RequeueUnit(const std::string& job_id, int index) {
  Statement requeue(database_, R"sql(
      UPDATE job_units SET state = :queued
      WHERE job_id = :job_id AND unit_index = :unit_index AND state = :running)sql");
  requeue.Bind(":queued", State(JobState::kQueued))
      .Bind(":job_id", job_id)
      .Bind(":unit_index", index)
      .Bind(":running", State(JobState::kRunning));
  requeue.Run();
  if (database_.Changes() == 0) RequireUnit(job_id, index);
}

std::vector<UnitRecord> JobStore::Units(const std::string& job_id) {
  Statement select(database_, R"sql(
      SELECT unit_index, payload, state, attempts FROM job_units
      WHERE job_id = :job_id ORDER BY unit_index)sql");
  select.Bind(":job_id", job_id);
  std::vector<UnitRecord> units;
  while (select.Step()) {
    units.push_back({.job_id = job_id,
                     .index = select.ColumnInt(0),
                     .payload_json = select.ColumnText(1),
                     .state = StoredState(select, 2),
                     .result_json = {},
                     .attempts = select.ColumnInt(3)});
  }
  for (UnitRecord& unit : units) unit.result_json = ReadDocument(database_, job_id, unit.index);
  return units;
}

std::optional<JobState> JobStore::ReadState(const std::string& job_id) {
  Statement select(database_, "SELECT state FROM jobs WHERE id = :id");
  select.Bind(":id", job_id);
  if (!select.Step()) return std::nullopt;
  return StoredState(select, 0);
}

void JobStore::FinishInTransaction(const std::string& job_id, JobState final_state,
                                   const std::string& result_json, const std::string& error_json) {
  Statement finish(database_, R"sql(
      UPDATE jobs SET state = :state, error = :error, finished_at = :now,
                      progress = CASE WHEN :state = :done THEN 1.0 ELSE progress END
      WHERE id = :job_id)sql");
  finish.Bind(":state", State(final_state))
      .BindTextOrNull(":error", error_json)
      .Bind(":now", UnixNow())
      .Bind(":done", State(JobState::kDone))
      .Bind(":job_id", job_id);
  finish.Run();
  // The units' outputs were assembled into the result (or are moot for a failed or cancelled
  // job) and nothing reads them again: they would double what a finished job stores. Removed
  // before the result is written, so that the result takes the space they leave on the last
  // page of document_pieces (written after, it left a hole there at every page split: 1027
  // bytes of pages per 745-byte result, foid_store_size_bench).
  Statement drop_outputs(database_, R"sql(
      DELETE FROM document_pieces WHERE job_id = :job_id AND document <> :result)sql");
  drop_outputs.Bind(":job_id", job_id).Bind(":result", kJobResultDocument).Run();
  WriteDocument(database_, job_id, kJobResultDocument, result_json);
  Statement cancel_units(database_, R"sql(
      UPDATE job_units SET state = :cancelled
      WHERE job_id = :job_id AND state IN (:queued, :running))sql");
  cancel_units.Bind(":cancelled", State(JobState::kCancelled))
      .Bind(":job_id", job_id)
      .Bind(":queued", State(JobState::kQueued))
      .Bind(":running", State(JobState::kRunning));
  cancel_units.Run();
}

bool JobStore::Finish(const std::string& job_id, JobState final_state,
                      const std::string& result_json, const std::string& error_json) {
  RequireJobArgument(
      IsTerminal(final_state), "final_state",
      std::string("must be done, failed or cancelled (got ") + ToString(final_state) + ")");
  Transaction transaction(database_);
  const std::optional<JobState> state = ReadState(job_id);
  RequireJobArgument(state.has_value(), "job_id", "no job \"" + job_id + "\"");
  if (IsTerminal(*state)) return false;
  FinishInTransaction(job_id, final_state, result_json, error_json);
  transaction.Commit();
  ReleaseFreePages();
  return true;
}

void JobStore::ReleaseFreePages() {
  // The outputs Finish removed leave their pages free. A few are kept for the next jobs'
  // documents (the freelist is reused before the file grows); beyond that, a large job's
  // outputs (a 10^7-sample simulation's run to ~130 MB of frames) go back to the file system.
  constexpr int kFreePagesKept = 2048;  // 8 MiB of 4 KiB pages
  Statement free_pages(database_, "PRAGMA freelist_count");
  free_pages.Step();
  const int excess = free_pages.ColumnInt(0) - kFreePagesKept;
  free_pages.Step();  // runs the pragma to its end
  if (excess > 0) database_.Execute("PRAGMA incremental_vacuum(" + std::to_string(excess) + ")");
}

std::optional<JobState> JobStore::Cancel(const std::string& job_id, const std::string& error_json) {
  Transaction transaction(database_);
  const std::optional<JobState> state = ReadState(job_id);
  if (!state || IsTerminal(*state)) return state;
  FinishInTransaction(job_id, JobState::kCancelled, "",
                      error_json.empty() ? std::string(kCancelledByRequest) : error_json);
  transaction.Commit();
  ReleaseFreePages();
  return JobState::kCancelled;
}

void JobStore::SetMessage(const std::string& job_id, const std::string& message) {
  Statement update(database_, "UPDATE jobs SET message = :message WHERE id = :id");
  update.Bind(":message", message).Bind(":id", job_id);
  update.Run();
  RequireJobArgument(database_.Changes() > 0, "job_id", "no job \"" + job_id + "\"");
}

}  // namespace foid::store
