#pragma once

#include <memory>
#include <string>

#include "server/store/sqlite_database.h"
#include "server/store/stored_campaigns.h"
#include "server/store/stored_daemon_id.h"
#include "server/store/stored_documents.h"
#include "server/store/stored_jobs.h"
#include "server/store/stored_parts.h"
#include "server/store/stored_units.h"

namespace foid::store {

/// The durable job store of foidd: jobs and their units in one SQLite file (schema.cc).
///
/// One JobStore is one SQLite connection, which it owns; what the file keeps is read and
/// written through its parts, each a view of that connection: jobs(), units(), documents(),
/// parts(), daemon_id() and campaigns(). Use a JobStore and its parts from one thread at a time, and open
/// one per thread; several may open the same file, in one process or several (writers queue
/// for up to 5 s). Each mutating call of a part is one IMMEDIATE transaction and is on disk
/// when it returns, but for StoredUnits::ClaimNext, whose claim a power cut may take back
/// (unsynced_commits.h: the next start re-queues a running unit anyway). A part stays valid while its JobStore lives, also after the JobStore was
/// moved (the connection stays where it is). A forked child must not use its parent's
/// JobStore. Only one foidd may run on a file: hold a DatabaseLock before opening
/// (StoredJobs::RequeueInterrupted would otherwise take units that another daemon is running).
///
/// Caller mistakes (an unknown job id where one is required, a unit list that is empty) throw
/// InvalidArgument (core/invalid_argument.h: the field and the rule apart, as the daemon
/// replies them); SQLite failures throw StoreError.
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

  StoredJobs jobs() { return StoredJobs(*database_); }
  StoredUnits units() { return StoredUnits(*database_); }
  StoredDocuments documents() { return StoredDocuments(*database_); }
  StoredParts parts() { return StoredParts(*database_); }
  StoredDaemonId daemon_id() { return StoredDaemonId(*database_); }
  StoredCampaigns campaigns() { return StoredCampaigns(*database_); }

  /// A consistent copy of the whole database in the new file `destination` (database_backup.h:
  /// its checks, and the errors it throws).
  void Backup(const std::string& destination);

 private:
  explicit JobStore(SqliteDatabase database);

  // On the heap, so that the parts handed out keep pointing at it when the JobStore moves.
  std::unique_ptr<SqliteDatabase> database_;
};

}  // namespace foid::store
