#include "server/store/sqlite_statement.h"

#include <sqlite3.h>

#include <string>

#include "server/store/sqlite_failure.h"
#include "server/store/store_error.h"

namespace foid::store {

void Statement::ReturnToCache::operator()(sqlite3_stmt* statement) const {
  if (cache == nullptr) {
    sqlite3_finalize(statement);
    return;
  }
  // sqlite3_reset repeats the last step's error, which Step has already reported; the reset
  // statement is usable again either way.
  sqlite3_reset(statement);
  sqlite3_clear_bindings(statement);
  cache->Give(sql, statement);
}

Statement::Statement(SqliteDatabase& database, std::string_view sql)
    : statement_(nullptr, ReturnToCache{nullptr, std::string(sql)}) {
  if (sqlite3_stmt* cached = database.statements().Take(sql)) {
    statement_.reset(cached);  // prepared from exactly this SQL, and checked then
    statement_.get_deleter().cache = &database.statements();
    return;
  }
  sqlite3_stmt* raw = nullptr;
  const char* tail = nullptr;
  const int result =
      sqlite3_prepare_v2(database.handle(), sql.data(), static_cast<int>(sql.size()), &raw, &tail);
  statement_.reset(raw);
  if (result != SQLITE_OK) database.ThrowLastError("prepare `" + std::string(sql) + "`");
  if (raw == nullptr) throw StoreError("prepare: empty SQL statement");
  // A second statement after the first would be silently ignored by sqlite3_step.
  const std::string_view rest(tail, static_cast<std::size_t>(sql.data() + sql.size() - tail));
  if (rest.find_first_not_of(" \t\r\n;") != std::string_view::npos) {
    throw StoreError("prepare `" + std::string(sql) + "`: more than one statement");
  }
  statement_.get_deleter().cache = &database.statements();  // only a statement that passed
}

void Statement::ThrowError(std::string_view operation) const {
  throw SqliteFailure(sqlite3_db_handle(statement_.get()),
                      std::string(operation) + " `" + sqlite3_sql(statement_.get()) + "`");
}

int Statement::ParameterIndex(std::string_view name) const {
  const std::string text(name);
  const int index = sqlite3_bind_parameter_index(statement_.get(), text.c_str());
  if (index == 0) {
    throw StoreError("bind `" + std::string(sqlite3_sql(statement_.get())) + "`: no parameter " +
                     text);
  }
  return index;
}

void Statement::CheckBind(int result, std::string_view name) const {
  if (result != SQLITE_OK) ThrowError("bind " + std::string(name) + " in");
}

Statement& Statement::Bind(std::string_view name, std::string_view value) {
  // SQLITE_TRANSIENT: SQLite copies the text, so `value` need not outlive the statement.
  CheckBind(sqlite3_bind_text64(statement_.get(), ParameterIndex(name), value.data(), value.size(),
                                SQLITE_TRANSIENT, SQLITE_UTF8),
            name);
  return *this;
}

Statement& Statement::BindBlob(std::string_view name, std::string_view bytes) {
  CheckBind(sqlite3_bind_blob64(statement_.get(), ParameterIndex(name), bytes.data(),
                                bytes.size(), SQLITE_TRANSIENT),
            name);
  return *this;
}

Statement& Statement::Bind(std::string_view name, double value) {
  CheckBind(sqlite3_bind_double(statement_.get(), ParameterIndex(name), value), name);
  return *this;
}

Statement& Statement::Bind(std::string_view name, std::int64_t value) {
  CheckBind(sqlite3_bind_int64(statement_.get(), ParameterIndex(name), value), name);
  return *this;
}

Statement& Statement::Bind(std::string_view name, const std::optional<double>& value) {
  if (value.has_value()) return Bind(name, *value);
  CheckBind(sqlite3_bind_null(statement_.get(), ParameterIndex(name)), name);
  return *this;
}

Statement& Statement::BindTextOrNull(std::string_view name, std::string_view value) {
  if (!value.empty()) return Bind(name, value);
  CheckBind(sqlite3_bind_null(statement_.get(), ParameterIndex(name)), name);
  return *this;
}

bool Statement::Step() {
  const int result = sqlite3_step(statement_.get());
  if (result == SQLITE_ROW) return true;
  if (result == SQLITE_DONE) return false;
  ThrowError("step");
}

void Statement::Run() {
  if (Step())
    throw StoreError("run `" + std::string(sqlite3_sql(statement_.get())) + "`: returned a row");
}

void Statement::Reset() {
  // sqlite3_reset repeats the last step's error, which Step has already reported.
  sqlite3_reset(statement_.get());
}

bool Statement::ColumnIsNull(int column) const {
  return sqlite3_column_type(statement_.get(), column) == SQLITE_NULL;
}

std::int64_t Statement::ColumnInt64(int column) const {
  return sqlite3_column_int64(statement_.get(), column);
}

int Statement::ColumnInt(int column) const { return sqlite3_column_int(statement_.get(), column); }

double Statement::ColumnDouble(int column) const {
  return sqlite3_column_double(statement_.get(), column);
}

bool Statement::ColumnIsBlob(int column) const {
  return sqlite3_column_type(statement_.get(), column) == SQLITE_BLOB;
}

std::string Statement::ColumnText(int column) const {
  const unsigned char* text = sqlite3_column_text(statement_.get(), column);
  if (text == nullptr) return {};
  return std::string(reinterpret_cast<const char*>(text),
                     static_cast<std::size_t>(sqlite3_column_bytes(statement_.get(), column)));
}

void Statement::AppendColumnBytes(int column, std::string& out) const {
  const void* bytes = sqlite3_column_blob(statement_.get(), column);
  if (bytes == nullptr) return;
  out.append(static_cast<const char*>(bytes),
             static_cast<std::size_t>(sqlite3_column_bytes(statement_.get(), column)));
}

std::optional<double> Statement::ColumnOptionalDouble(int column) const {
  if (ColumnIsNull(column)) return std::nullopt;
  return ColumnDouble(column);
}

}  // namespace foid::store
