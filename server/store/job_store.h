#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "server/store/job_filter.h"
#include "server/store/job_records.h"
#include "server/store/job_state.h"
#include "server/store/sqlite_database.h"

namespace foid::store {

/// The durable job store of foidd: jobs and their units in one SQLite file (schema.cc).
///
/// One JobStore is one SQLite connection: use it from one thread at a time, and open one per
/// thread; several may open the same file, in one process or several (writers queue for up to
/// 5 s). Each mutating call is one IMMEDIATE transaction and is on disk when it returns. A
/// forked child must not use its parent's JobStore. Only one foidd may run on a file: hold a
/// DatabaseLock before opening (RequeueInterrupted would otherwise take units that another
/// daemon is running).
///
/// Caller mistakes (an unknown job id where one is required, a unit list that is empty) throw
/// std::invalid_argument; SQLite failures throw StoreError.
class JobStore {
 public:
  /// Opens (creating if needed) and migrates the database at `path`.
  static JobStore Open(const std::string& path);
  /// Opens an existing database of the current schema for reading only (foidd's HTTP
  /// dashboard, server/http): no migration, and every mutating call fails with StoreError.
  /// Throws StoreError for a file of another schema version or program.
  static JobStore OpenReadOnly(const std::string& path);

  JobStore(JobStore&&) noexcept = default;
  JobStore& operator=(JobStore&&) noexcept = default;
  ~JobStore() = default;

  /// Stores a queued job and its units (states queued), generating its id (16 lowercase hex
  /// characters from std::random_device). A known request_id returns the original job with
  /// duplicate = true and writes nothing, whatever the rest of `job` says.
  SubmitOutcome Submit(const NewJob& job);

  /// The daemon id kept in this database: the one stored by the first call, which stores
  /// `proposed` (a later call's `proposed` is ignored). One transaction.
  std::string AdoptDaemonId(const std::string& proposed);

  /// The job with every field, documents included; nullopt if there is none. The result is
  /// read whole: for state alone use FindStatus.
  std::optional<JobRecord> Find(const std::string& job_id);
  /// The job a submit with this request id created; nullopt if none. spec_json and
  /// result_json are filled only with `with_documents`.
  std::optional<JobRecord> FindByRequestId(const std::string& request_id,
                                           bool with_documents = true);

  /// The job without its spec and result (cheap whatever their size); nullopt if none.
  std::optional<JobRecord> FindStatus(const std::string& job_id);

  /// Length in bytes of the job's result document (0 while it has none).
  std::int64_t ResultBytes(const std::string& job_id);

  /// Bytes [offset, offset + max_bytes) of the result document (shorter at its end).
  std::string ReadResultRange(const std::string& job_id, std::int64_t offset,
                              std::size_t max_bytes);

  /// Jobs matching `filter`, newest first, paged by its limit and offset. spec_json and
  /// result_json are filled only with filter.include_documents.
  std::vector<JobRecord> Query(const JobFilter& filter);

  /// How many jobs match `filter`, ignoring limit and offset.
  int Count(const JobFilter& filter);

  StateCounts Counts();

  /// For start-up, after a crash: every running unit and every running job back to queued.
  /// Returns the number of jobs requeued. Attempt counters are kept, so they count crashes.
  /// With `refused`, a job whose row cannot be changed does not stop the others: each is then
  /// re-queued in a transaction of its own, and "<id>: <reason>" of each that fails is
  /// appended (that job is left as it is). Without it, any failure throws StoreError.
  int RequeueInterrupted(std::vector<std::string>* refused = nullptr);

  /// Ids of jobs that are not terminal although all their units are done (the daemon died
  /// between the last CompleteUnit and Finish), oldest first. For start-up: Finish them from
  /// Units(); no unit of theirs will ever be claimed again.
  std::vector<std::string> JobsAwaitingFinish();

  /// Takes the next unit to run: the lowest-index queued unit of the earliest-submitted job that
  /// has one (FIFO by submission, then unit index). The unit becomes running with attempts + 1;
  /// its job becomes running, and on that queued → running step gets attempts + 1 and, the first
  /// time, started_at. nullopt when nothing is queued.
  std::optional<UnitRecord> ClaimNextUnit();

  /// Records a running unit's output. Returns true when it was the job's last unfinished unit
  /// (the caller then assembles the result and calls Finish). A unit that is no longer running
  /// (its job was cancelled or finished meanwhile) is left as it is and false returned. Throws
  /// std::invalid_argument for an unknown unit.
  bool CompleteUnit(const std::string& job_id, int index, const std::string& result_json);

  /// A worker died running the unit: it goes back to queued (attempts kept). A unit that is not
  /// running is left alone. Throws std::invalid_argument for an unknown unit.
  void RequeueUnit(const std::string& job_id, int index);

  /// The job's units by index, with payloads and results (a finished job's units have none:
  /// Finish removes their outputs).
  std::vector<UnitRecord> Units(const std::string& job_id);

  /// Terminal transition to `final_state` (done, failed or cancelled; anything else throws
  /// std::invalid_argument): sets result/error (empty = none), finished_at, progress 1 if done,
  /// cancels the job's unfinished units and removes its units' outputs. Returns false and
  /// changes nothing if the job was already terminal. Throws std::invalid_argument for an unknown job.
  bool Finish(const std::string& job_id, JobState final_state, const std::string& result_json,
              const std::string& error_json);

  /// Queued or running → cancelled, with error {"field":"job","rule":"cancelled by request"}
  /// or, given, `error_json` (a superseded copy names the job that replaces it).
  /// Returns the state after the call (unchanged if already terminal); nullopt if no such job.
  std::optional<JobState> Cancel(const std::string& job_id, const std::string& error_json = "");

  /// The parts (job_parts) that are placed on a peer and not yet done, oldest job first.
  std::vector<PartRecord> PlacedParts();
  /// Parts taken back whose peer accepted a copy (peer_job set): to be cancelled there once
  /// the peer is alive again.
  std::vector<PartRecord> StaleParts();
  /// The job's parts, by index.
  std::vector<PartRecord> Parts(const std::string& job_id);
  /// Records the peer's job id for a placed part.
  void SetPartPeerJob(const std::string& job_id, int index, const std::string& peer_job);
  /// The part's peer is lost or refused it: the part is taken back (state 3) and its units that
  /// are not done go back to the local queue, in one transaction.
  void TakeBackPart(const std::string& job_id, int index);
  /// A placed part's outputs (one per unit, in order) become its units' results and the part
  /// is done, in one transaction (one commit, not one per unit). Units no longer running are
  /// left as they are. Returns true when the job has no unfinished unit left. A part that is
  /// not placed (taken back, cancelled) records nothing and returns false.
  bool CompletePart(const std::string& job_id, int index, const std::vector<std::string>& outputs);
  /// A placed part ends without taking back its units: 2 (its outputs were recorded with
  /// CompleteUnit) or 4 (cancelled with its parent). A part no longer placed is left alone.
  void ClosePart(const std::string& job_id, int index, int state);

  /// Removes up to filter.limit finished jobs (done, failed or cancelled) that match `filter`,
  /// oldest finished first, with their units, parts and documents, in one transaction, then
  /// gives the freed pages back to the file system (PRAGMA incremental_vacuum). A queued or
  /// running job is never removed. With `dry_run` nothing changes. Returns the jobs (to be)
  /// removed. Throws std::invalid_argument for a non-terminal filter.state or a limit < 1.
  std::vector<PrunedJob> Prune(const PruneFilter& filter, bool dry_run);

  /// A consistent copy of the whole database in the new file `destination` (database_backup.h:
  /// its checks, and the errors it throws).
  void Backup(const std::string& destination);

  /// Replaces the job's progress line. Throws std::invalid_argument for an unknown job.
  void SetMessage(const std::string& job_id, const std::string& message);

 private:
  explicit JobStore(SqliteDatabase database);

  int RequeueAllInterrupted();
  std::optional<JobState> ReadState(const std::string& job_id);
  void RequireUnit(const std::string& job_id, int index);
  std::string UnusedJobId();
  // Inside Submit's transaction: job.parts' rows, marking the units they cover in `remote`.
  void InsertParts(const std::string& job_id, const NewJob& job, std::vector<bool>& remote);
  // After a commit that freed pages: hands those beyond a reserve back to the file system.
  void ReleaseFreePages();
  void FinishInTransaction(const std::string& job_id, JobState final_state,
                           const std::string& result_json, const std::string& error_json);

  SqliteDatabase database_;
};

/// The SELECT with which ClaimNextUnit picks its unit, so that tests can EXPLAIN QUERY PLAN it.
std::string_view NextQueuedUnitSql();

}  // namespace foid::store
