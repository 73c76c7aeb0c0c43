#pragma once

#include <stdexcept>
#include <string>

namespace foid::store {

/// What kind of failure a StoreError reports, for callers that act differently on each: a full
/// disk passes once space is freed (retry), a damaged file never does (refuse it, say how to
/// restore it). Persisted nowhere; the values are for logs and tests.
enum class StoreFault {
  kOther = 0,     ///< anything else (a lock held too long, a constraint, a newer schema)
  kDiskFull = 1,  ///< SQLITE_FULL, or an I/O error whose errno is ENOSPC (the WAL cannot grow)
  kIoError = 2,   ///< SQLITE_IOERR for another reason (a failing device)
  kDamaged = 3,   ///< SQLITE_CORRUPT, SQLITE_NOTADB, or a failed PRAGMA quick_check
};

/// Thrown when the job store cannot do what it was asked: SQLite failed (the message names the
/// operation and carries sqlite3_errmsg; for a full disk or a damaged file it begins with the
/// cause and what to do, sqlite_failure.h), the database file belongs to a newer foidd, or
/// another foidd holds it. Caller mistakes (an unknown job id, an empty unit list) throw
/// InvalidArgument (core/invalid_argument.h) instead.
class StoreError : public std::runtime_error {
 public:
  /// `sqlite_code` is the extended SQLite result code when SQLite reported the failure, else 0.
  explicit StoreError(const std::string& message, int sqlite_code = 0,
                      StoreFault fault = StoreFault::kOther)
      : std::runtime_error(message), sqlite_code_(sqlite_code), fault_(fault) {}

  int sqlite_code() const { return sqlite_code_; }
  StoreFault fault() const { return fault_; }

 private:
  int sqlite_code_;
  StoreFault fault_;
};

/// True when `error` is a StoreError of `fault` (any other exception: false).
inline bool IsStoreFault(const std::exception& error, StoreFault fault) {
  const auto* store_error = dynamic_cast<const StoreError*>(&error);
  return store_error != nullptr && store_error->fault() == fault;
}

}  // namespace foid::store
