#pragma once

#include <string>

#include "server/store/sqlite_database.h"

namespace foid::store {

/// The id a JobStore's daemon answers under (schema.cc, daemon_identity), kept with its jobs:
/// the same after a restart on another host or in another container.
///
/// A view of its JobStore's connection (JobStore::daemon_id()): cheap to copy, used from the
/// connection's thread while the JobStore lives. SQLite failures throw StoreError.
class StoredDaemonId {
 public:
  explicit StoredDaemonId(SqliteDatabase& database) : database_(&database) {}

  /// The daemon id kept in this database: the one stored by the first call, which stores
  /// `proposed` (a later call's `proposed` is ignored). One transaction.
  std::string Adopt(const std::string& proposed);

 private:
  SqliteDatabase* database_;
};

}  // namespace foid::store
