#pragma once

#include <optional>
#include <string>
#include <vector>

#include "server/store/job_filter.h"
#include "server/store/job_records.h"
#include "server/store/job_state.h"
#include "server/store/sqlite_database.h"

namespace foid::store {

/// The jobs of a JobStore (schema.cc, jobs): submit, look up, list, count, finish, cancel and
/// prune them. A job's writes take its units, parts and documents with it in the same
/// transaction (a submit stores its units and parts, a finish replaces its units and their
/// outputs by the result, a prune removes all of them).
///
/// A view of its JobStore's connection (JobStore::jobs()): cheap to copy, used from the
/// connection's thread while the JobStore lives. Caller mistakes throw InvalidArgument;
/// SQLite failures throw StoreError.
class StoredJobs {
 public:
  explicit StoredJobs(SqliteDatabase& database) : database_(&database) {}

  /// Stores a queued job and its units (states queued), generating its id (16 lowercase hex
  /// characters from std::random_device). A known request_id returns the original job with
  /// duplicate = true and writes nothing, whatever the rest of `job` says.
  SubmitOutcome Submit(const NewJob& job);

  /// The job with every field, documents included; nullopt if there is none. The result is
  /// read whole: for state alone use FindStatus.
  std::optional<JobRecord> Find(const std::string& job_id);
  /// The job a submit with this request id created; nullopt if none. spec_json and
  /// result_json are filled only with `with_documents`.
  std::optional<JobRecord> FindByRequestId(const std::string& request_id,
                                           bool with_documents = true);

  /// The job without its spec and result (cheap whatever their size); nullopt if none.
  std::optional<JobRecord> FindStatus(const std::string& job_id);

  /// Jobs matching `filter`, newest first, paged by its limit and offset. spec_json and
  /// result_json are filled only with filter.include_documents.
  std::vector<JobRecord> Query(const JobFilter& filter);

  /// How many jobs match `filter`, ignoring limit and offset.
  int Count(const JobFilter& filter);

  StateCounts Counts();

  /// For start-up, after a crash: every running unit and every running job back to queued.
  /// Returns the number of jobs requeued. Attempt counters are kept, so they count crashes.
  /// A unit that a placed part covers stays running: its peer runs it (StoredParts).
  /// With `refused`, a job whose row cannot be changed does not stop the others: each is then
  /// re-queued in a transaction of its own, and "<id>: <reason>" of each that fails is
  /// appended (that job is left as it is). Without it, any failure throws StoreError.
  int RequeueInterrupted(std::vector<std::string>* refused = nullptr);

  /// Ids of jobs that are not terminal although all their units are done (the daemon died
  /// between the last StoredUnits::Complete and Finish), oldest first. For start-up: Finish them from
  /// StoredUnits::OfJob; no unit of theirs will ever be claimed again.
  std::vector<std::string> AwaitingFinish();

  /// Terminal transition to `final_state` (done, failed or cancelled; anything else throws
  /// InvalidArgument): sets result/error (empty = none), finished_at, progress 1 if done,
  /// and removes the job's units with their outputs (a finished job is its row and its
  /// result; StoredUnits::OfJob then returns none, and a late outcome of one of them is
  /// ignored). Returns false and changes nothing if the job was already terminal. Throws
  /// InvalidArgument for an unknown job.
  bool Finish(const std::string& job_id, JobState final_state, const std::string& result_json,
              const std::string& error_json);

  /// The job's last unfinished unit, `unit_index`, has ended and `result_json` was assembled
  /// with its output: the unit done and the job finished as Finish does, in one transaction.
  /// One commit where StoredUnits::Complete then Finish took two, and the unit's output is
  /// never stored as a unit document that Finish would remove again. Returns false and
  /// changes nothing unless the unit is running, every other unit of the job is done, and the
  /// job is queued or running (the caller then records the outcome by StoredUnits::Complete,
  /// which knows the other cases). Throws InvalidArgument for a state that is not terminal.
  bool FinishWithLastUnit(const std::string& job_id, int unit_index, JobState final_state,
                          const std::string& result_json, const std::string& error_json);

  /// Queued or running → cancelled, with error {"field":"job","rule":"cancelled by request"}
  /// or, given, `error_json` (a superseded copy names the job that replaces it).
  /// Returns the state after the call (unchanged if already terminal); nullopt if no such job.
  std::optional<JobState> Cancel(const std::string& job_id, const std::string& error_json = "");

  /// Replaces the job's progress line. Throws InvalidArgument for an unknown job.
  void SetMessage(const std::string& job_id, const std::string& message);

  /// Removes up to filter.limit finished jobs (done, failed or cancelled) that match `filter`,
  /// oldest finished first, with their units, parts and documents, in one transaction, then
  /// gives the freed pages back to the file system (PRAGMA incremental_vacuum). A queued or
  /// running job is never removed. With `dry_run` nothing changes. Returns the jobs (to be)
  /// removed. Throws InvalidArgument for a non-terminal filter.state or a limit < 1.
  std::vector<PrunedJob> Prune(const PruneFilter& filter, bool dry_run);

 private:
  int RequeueAllInterrupted();
  std::optional<JobState> ReadState(const std::string& job_id);
  std::string UnusedJobId();
  // After a commit that freed pages: hands those beyond a reserve back to the file system.
  void ReleaseFreePages();
  void FinishInTransaction(const std::string& job_id, JobState final_state,
                           const std::string& result_json, const std::string& error_json);

  SqliteDatabase* database_;
};

}  // namespace foid::store
