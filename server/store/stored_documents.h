#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "server/store/sqlite_database.h"

namespace foid::store {

/// The result documents of a JobStore's jobs (document_pieces.h), read by range so that a
/// result larger than one reply is sent as pages (server/result_pages.h). The whole result
/// comes with StoredJobs::Find; units' outputs with StoredUnits::OfJob.
///
/// A view of its JobStore's connection (JobStore::documents()): cheap to copy, used from the
/// connection's thread while the JobStore lives. SQLite failures throw StoreError.
class StoredDocuments {
 public:
  explicit StoredDocuments(SqliteDatabase& database) : database_(&database) {}

  /// Length in bytes of the job's result document (0 while it has none).
  std::int64_t ResultBytes(const std::string& job_id);

  /// Bytes [offset, offset + max_bytes) of the result document (shorter at its end).
  std::string ReadResultRange(const std::string& job_id, std::int64_t offset,
                              std::size_t max_bytes);

 private:
  SqliteDatabase* database_;
};

}  // namespace foid::store
