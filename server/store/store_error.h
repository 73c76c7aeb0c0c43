#pragma once

#include <stdexcept>
#include <string>

namespace foid::store {

/// Thrown when the job store cannot do what it was asked: SQLite failed (the message names the
/// operation and carries sqlite3_errmsg), the database file belongs to a newer foidd, or another
/// foidd holds it. Caller mistakes (an unknown job id, an empty unit list) throw
/// std::invalid_argument instead.
class StoreError : public std::runtime_error {
 public:
  /// `sqlite_code` is the extended SQLite result code when SQLite reported the failure, else 0.
  explicit StoreError(const std::string& message, int sqlite_code = 0)
      : std::runtime_error(message), sqlite_code_(sqlite_code) {}

  int sqlite_code() const { return sqlite_code_; }

 private:
  int sqlite_code_;
};

}  // namespace foid::store
