#pragma once

#include "server/store/sqlite_database.h"

namespace foid::store {

/// While it lives, the connection's commits are consistent but not synced to disk: in WAL mode
/// synchronous = NORMAL appends a commit to the WAL without an fsync, so a power cut (not a
/// crash of the process: the WAL is then in the kernel's page cache) may roll back the commits
/// made meanwhile. The connection's next FULL commit, or any other connection's, syncs the WAL
/// with them in it, so no later commit can be on disk while one of these is lost.
///
/// For writes whose loss the store repairs by itself: a claimed unit is running only until the
/// next start re-queues it (StoredJobs::RequeueInterrupted), so losing its claim loses nothing
/// (StoredUnits::ClaimNext). Declare it before the Transaction it covers: PRAGMA synchronous
/// cannot change inside a transaction, so it is set before BEGIN and restored after COMMIT.
class UnsyncedCommits {
 public:
  explicit UnsyncedCommits(SqliteDatabase& database);
  /// Back to synchronous = FULL (SqliteDatabase::Open's setting).
  ~UnsyncedCommits();
  UnsyncedCommits(const UnsyncedCommits&) = delete;
  UnsyncedCommits& operator=(const UnsyncedCommits&) = delete;

 private:
  SqliteDatabase& database_;
};

}  // namespace foid::store
