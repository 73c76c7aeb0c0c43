#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "server/store/statement_cache.h"

// The SQLite handle type, declared so that <sqlite3.h> stays out of this header.
struct sqlite3;

namespace foid::store {

/// One SQLite connection (RAII). A connection belongs to one thread at a time; open one per
/// thread. Every failure throws StoreError naming the operation and sqlite3_errmsg.
class SqliteDatabase {
 public:
  /// Opens (creating if needed) the file at `path` read-write and applies the store's pragmas:
  /// busy_timeout=5000 (waits instead of failing with SQLITE_BUSY), journal_mode=WAL,
  /// synchronous=FULL (a commit is on disk when it returns), foreign_keys=ON.
  static SqliteDatabase Open(const std::string& path);

  /// Opens an existing file read-only, with busy_timeout and nothing else: reads only, so that
  /// a file under inspection (database_check.h) is left exactly as it was (a read-only
  /// connection neither migrates nor checkpoints the WAL into the file when it closes).
  static SqliteDatabase OpenReadOnly(const std::string& path);

  SqliteDatabase(SqliteDatabase&&) noexcept = default;
  SqliteDatabase& operator=(SqliteDatabase&&) noexcept = default;
  ~SqliteDatabase() = default;

  /// Runs one or more SQL statements that take no parameters and return no rows of interest
  /// (schema steps, BEGIN/COMMIT). Never pass values in `sql`: bind them with Statement.
  void Execute(std::string_view sql);

  /// sqlite3_changes: rows touched by the last INSERT/UPDATE/DELETE on this connection.
  int Changes() const;

  /// True when no transaction is open (sqlite3_get_autocommit).
  bool InAutocommit() const;

  const std::string& path() const { return path_; }

  /// Throws StoreError "<operation>: <sqlite3_errmsg>" with this connection's last error.
  [[noreturn]] void ThrowLastError(std::string_view operation) const;

  /// The raw handle, for Statement.
  sqlite3* handle() const { return connection_.get(); }

  /// This connection's idle prepared statements, for Statement (statement_cache.h).
  StatementCache& statements() { return *statements_; }

 private:
  struct Closer {
    void operator()(sqlite3* connection) const;
  };

  SqliteDatabase(std::unique_ptr<sqlite3, Closer> connection, std::string path);
  // sqlite3_open_v2 with `flags`, extended result codes and the busy timeout.
  static SqliteDatabase Connect(const std::string& path, int flags);

  std::unique_ptr<sqlite3, Closer> connection_;
  // After the connection, so destroyed before it: every cached statement is finalized first.
  // On the heap, so that the Statements pointing at it survive a move of the database.
  std::unique_ptr<StatementCache> statements_;
  std::string path_;
};

}  // namespace foid::store
