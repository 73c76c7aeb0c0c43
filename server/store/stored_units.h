#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "server/store/job_records.h"
#include "server/store/sqlite_database.h"

namespace foid::store {

/// The units of a JobStore's jobs (schema.cc, job_units): the work queue. A unit and its output
/// (a document in document_pieces) are kept until its job is finished, then removed with it
/// (StoredJobs::Finish).
///
/// A view of its JobStore's connection (JobStore::units()): cheap to copy, used from the
/// connection's thread while the JobStore lives. Caller mistakes throw InvalidArgument;
/// SQLite failures throw StoreError.
class StoredUnits {
 public:
  explicit StoredUnits(SqliteDatabase& database) : database_(&database) {}

  /// Takes the next unit to run: the lowest-index queued unit of the earliest-submitted job that
  /// has one (FIFO by submission, then unit index). The unit becomes running with attempts + 1;
  /// its job becomes running, and on that queued → running step gets attempts + 1 and, the first
  /// time, started_at. nullopt when nothing is queued. Committed without an fsync
  /// (unsynced_commits.h): after a power cut the unit may be queued again, as it would be by
  /// the start's StoredJobs::RequeueInterrupted anyway.
  std::optional<UnitRecord> ClaimNext();

  /// Records a running unit's output. Returns true when it was the job's last unfinished unit
  /// (the caller then assembles the result and calls StoredJobs::Finish). A unit that is no
  /// longer running (its job was cancelled or finished meanwhile) is left as it is and false
  /// returned. Throws InvalidArgument for an unknown unit (one of a finished job is known:
  /// an index below its units_total).
  bool Complete(const std::string& job_id, int index, const std::string& result_json);

  /// A worker died running the unit: it goes back to queued (attempts kept). A unit that is not
  /// running is left alone. Throws InvalidArgument for an unknown unit.
  void Requeue(const std::string& job_id, int index);

  /// The units of a job that has not finished, by index, with payloads and results; none for a
  /// finished job (StoredJobs::Finish removes them).
  std::vector<UnitRecord> OfJob(const std::string& job_id);

 private:
  void RequireUnit(const std::string& job_id, int index);

  SqliteDatabase* database_;
};

/// The SELECT with which StoredUnits::ClaimNext picks its unit, so that tests can EXPLAIN QUERY
/// PLAN it.
std::string_view NextQueuedUnitSql();

}  // namespace foid::store
