#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "server/store/sqlite_database.h"

struct sqlite3_stmt;

namespace foid::store {

/// One prepared statement (RAII). Values go in through named parameters (":name") only, so
/// no value is ever spliced into SQL text. A Statement takes an idle statement of the same SQL
/// from its connection's cache when there is one and gives it back, reset and unbound, when
/// it goes (statement_cache.h); so it must not outlive its SqliteDatabase. Usage:
///   Statement select(db, "SELECT state FROM jobs WHERE id = :id");
///   select.Bind(":id", job_id);
///   while (select.Step()) use(select.ColumnInt(0));
class Statement {
 public:
  Statement(SqliteDatabase& database, std::string_view sql);

  Statement(Statement&&) noexcept = default;
  Statement& operator=(Statement&&) noexcept = default;
  ~Statement() = default;

  // Binds `value` to the named parameter; throws StoreError when `sql` has no such parameter.
  Statement& Bind(std::string_view name, std::string_view value);
  Statement& Bind(std::string_view name, const char* value) {
    return Bind(name, std::string_view(value));
  }
  Statement& Bind(std::string_view name, double value);
  Statement& Bind(std::string_view name, std::int64_t value);
  Statement& Bind(std::string_view name, int value) { return Bind(name, std::int64_t{value}); }
  /// std::nullopt binds SQL NULL.
  Statement& Bind(std::string_view name, const std::optional<double>& value);
  /// An empty string binds SQL NULL (documents that are "not set yet").
  Statement& BindTextOrNull(std::string_view name, std::string_view value);
  /// Binds the bytes as a BLOB (no text encoding is assumed: a piece may end inside a UTF-8
  /// sequence).
  Statement& BindBlob(std::string_view name, std::string_view bytes);

  /// Advances: true when a row is available, false when the statement has finished.
  bool Step();
  /// Steps a statement that returns no rows (INSERT/UPDATE/DELETE) to completion.
  void Run();
  /// Rewinds so that the statement can run again; bindings are kept.
  void Reset();

  // Columns of the current row, numbered from 0.
  bool ColumnIsNull(int column) const;
  /// True when the value is stored as a BLOB (whatever the column's declared type).
  bool ColumnIsBlob(int column) const;
  std::int64_t ColumnInt64(int column) const;
  int ColumnInt(int column) const;
  double ColumnDouble(int column) const;
  /// NULL reads as "".
  std::string ColumnText(int column) const;
  std::optional<double> ColumnOptionalDouble(int column) const;
  /// Appends the column's bytes (a BLOB, or text as stored) to `out`.
  void AppendColumnBytes(int column, std::string& out) const;

 private:
  // Returns the statement to the cache under the SQL it was asked for (after reset and
  // clearing its bindings), or finalizes it when there is no cache (a statement refused).
  struct ReturnToCache {
    StatementCache* cache = nullptr;
    std::string sql;
    void operator()(sqlite3_stmt* statement) const;
  };

  int ParameterIndex(std::string_view name) const;
  void CheckBind(int result, std::string_view name) const;
  [[noreturn]] void ThrowError(std::string_view operation) const;

  std::unique_ptr<sqlite3_stmt, ReturnToCache> statement_;
};

}  // namespace foid::store
