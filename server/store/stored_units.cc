#include "server/store/stored_units.h"

#include "core/invalid_argument.h"
#include "server/store/document_pieces.h"
#include "server/store/job_rows.h"
#include "server/store/sqlite_statement.h"
#include "server/store/store_error.h"
#include "server/store/transaction.h"
#include "server/store/unix_time.h"
#include "server/store/unsynced_commits.h"

namespace foid::store {
namespace {

// The state is written into the text, not bound: SQLite uses the job_units_queued partial
// index (WHERE state = 0, schema.cc) only when the query's WHERE visibly implies it.
const std::string& NextQueuedUnit() {
  static const std::string sql = "SELECT job_id, unit_index, payload, attempts FROM job_units"
                                 " WHERE state = " + JobStateSql(JobState::kQueued) +
                                 " ORDER BY job_seq, unit_index LIMIT 1";
  return sql;
}

// Moves a running unit to `state`; false, changing nothing, when the unit is not running.
bool LeaveRunning(SqliteDatabase& database, const std::string& job_id, int index, JobState state) {
  Statement update(database, R"sql(
      UPDATE job_units SET state = :state
      WHERE job_id = :job_id AND unit_index = :unit_index AND state = :running)sql");
  update.Bind(":state", StoredValue(state))
      .Bind(":job_id", job_id)
      .Bind(":unit_index", index)
      .Bind(":running", StoredValue(JobState::kRunning))
      .Run();
  return database.Changes() > 0;
}

}  // namespace

std::string_view NextQueuedUnitSql() { return NextQueuedUnit(); }

std::optional<UnitRecord> StoredUnits::ClaimNext() {
  // No fsync for a claim: one lost to a power cut is re-queued at the next start like every
  // running unit, and a small job's commits are its claim and its result (bench/results.md
  // "Workers": an fsync cost 0.3-4 ms there, with 2-5 ms of CPU a job).
  const UnsyncedCommits unsynced(*database_);
  Transaction transaction(*database_);
  Statement next(*database_, NextQueuedUnit());
  if (!next.Step()) return std::nullopt;
  UnitRecord unit;
  unit.job_id = next.ColumnText(0);
  unit.index = next.ColumnInt(1);
  unit.payload_json = next.ColumnText(2);
  unit.state = JobState::kRunning;
  unit.attempts = next.ColumnInt(3) + 1;

  Statement claim(*database_,
                  "UPDATE job_units SET state = :running, attempts = attempts + 1"
                  " WHERE job_id = :job_id AND unit_index = :unit_index");
  claim.Bind(":running", StoredValue(JobState::kRunning))
      .Bind(":job_id", unit.job_id)
      .Bind(":unit_index", unit.index);
  claim.Run();
  // SET expressions read the row as it was, so `state = :queued` is the state before this claim.
  Statement start(*database_, R"sql(
      UPDATE jobs SET state = :running,
                      started_at = coalesce(started_at, :now),
                      attempts = attempts + (state = :queued)
      WHERE id = :job_id)sql");
  start.Bind(":running", StoredValue(JobState::kRunning))
      .Bind(":queued", StoredValue(JobState::kQueued))
      .Bind(":now", UnixNow())
      .Bind(":job_id", unit.job_id);
  start.Run();
  transaction.Commit();
  return unit;
}

void StoredUnits::RequireUnit(const std::string& job_id, int index) {
  // A finished job's units are removed with it (StoredJobs::Finish): one of them is still known
  // by its job's row, and what a worker reports for it late is ignored like any unit's that is
  // no longer running.
  Statement select(*database_, R"sql(
      SELECT 1 FROM job_units WHERE job_id = :job_id AND unit_index = :unit_index
      UNION ALL
      SELECT 1 FROM jobs WHERE id = :job_id AND state IN (:done, :failed, :cancelled)
                           AND :unit_index BETWEEN 0 AND units_total - 1)sql");
  select.Bind(":job_id", job_id)
      .Bind(":unit_index", index)
      .Bind(":done", StoredValue(JobState::kDone))
      .Bind(":failed", StoredValue(JobState::kFailed))
      .Bind(":cancelled", StoredValue(JobState::kCancelled));
  Require(select.Step(), "job_id",
          "no unit " + std::to_string(index) + " of job \"" + job_id + "\"");
}

bool StoredUnits::Complete(const std::string& job_id, int index, const std::string& result_json) {
  Transaction transaction(*database_);
  if (!LeaveRunning(*database_, job_id, index, JobState::kDone)) {
    RequireUnit(job_id, index);
    return false;
  }
  WriteDocument(*database_, job_id, index, result_json);
  Statement count(*database_, R"sql(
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

void StoredUnits::Requeue(const std::string& job_id, int index) {
  if (!LeaveRunning(*database_, job_id, index, JobState::kQueued)) RequireUnit(job_id, index);
}

std::vector<UnitRecord> StoredUnits::OfJob(const std::string& job_id) {
  Statement select(*database_, R"sql(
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
  for (UnitRecord& unit : units) unit.result_json = ReadDocument(*database_, job_id, unit.index);
  return units;
}

}  // namespace foid::store
