#include "server/store/sqlite_database.h"

#include <sqlite3.h>

#include <string>

#include "server/store/sqlite_failure.h"
#include "server/store/store_error.h"

namespace foid::store {
namespace {

// How long a connection waits for another connection's write lock before SQLITE_BUSY.
constexpr int kBusyTimeoutMs = 5000;

}  // namespace

void SqliteDatabase::Closer::operator()(sqlite3* connection) const {
  // sqlite3_close_v2 defers the close until any forgotten statement is finalized; there is no
  // one to report a failure to in a destructor.
  sqlite3_close_v2(connection);
}

SqliteDatabase::SqliteDatabase(std::unique_ptr<sqlite3, Closer> connection, std::string path)
    : connection_(std::move(connection)),
      statements_(std::make_unique<StatementCache>()),
      path_(std::move(path)) {}

SqliteDatabase SqliteDatabase::Connect(const std::string& path, int flags) {
  sqlite3* raw = nullptr;
  // NOMUTEX: a connection is used by one thread at a time, so SQLite's per-connection mutex is
  // not needed. Even on failure sqlite3_open_v2 returns a handle that must be closed.
  const int result = sqlite3_open_v2(path.c_str(), &raw, flags | SQLITE_OPEN_NOMUTEX, nullptr);
  std::unique_ptr<sqlite3, Closer> connection(raw);
  if (result != SQLITE_OK) {
    const std::string reason = raw != nullptr ? sqlite3_errmsg(raw) : sqlite3_errstr(result);
    throw StoreError("open " + path + ": " + reason, result, ClassifySqliteResult(result, 0));
  }
  sqlite3_extended_result_codes(raw, 1);
  SqliteDatabase database(std::move(connection), path);
  if (sqlite3_busy_timeout(raw, kBusyTimeoutMs) != SQLITE_OK)
    database.ThrowLastError("busy_timeout");
  return database;
}

SqliteDatabase SqliteDatabase::OpenReadOnly(const std::string& path) {
  return Connect(path, SQLITE_OPEN_READONLY);
}

SqliteDatabase SqliteDatabase::Open(const std::string& path) {
  // busy_timeout first (Connect): switching to WAL needs a lock that another connection may
  // hold.
  SqliteDatabase database = Connect(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  sqlite3* raw = database.handle();
  // journal_mode answers with the mode now in force; a file system without shared memory
  // support would silently stay in "delete" mode, which the store's concurrency relies on.
  {
    sqlite3_stmt* statement = nullptr;
    if (sqlite3_prepare_v2(raw, "PRAGMA journal_mode = WAL", -1, &statement, nullptr) !=
        SQLITE_OK) {
      database.ThrowLastError("PRAGMA journal_mode = WAL");
    }
    // Two connections opening a new file at once can each hold a shared lock and want the
    // exclusive one; SQLite then answers SQLITE_BUSY at once, without the busy handler, to
    // avoid a deadlock (JobStoreConcurrency.TwoConnectionsSubmitConcurrently failed so about
    // one run in three on an idle machine). Retry for as long as the busy timeout would wait.
    int step = sqlite3_step(statement);
    for (int waited_ms = 0; (step & 0xff) == SQLITE_BUSY && waited_ms < kBusyTimeoutMs;
         ++waited_ms) {
      sqlite3_reset(statement);
      sqlite3_sleep(1);
      step = sqlite3_step(statement);
    }
    const unsigned char* mode = step == SQLITE_ROW ? sqlite3_column_text(statement, 0) : nullptr;
    const std::string mode_text = mode != nullptr ? reinterpret_cast<const char*>(mode) : "";
    sqlite3_finalize(statement);
    if (step != SQLITE_ROW) database.ThrowLastError("PRAGMA journal_mode = WAL");
    if (mode_text != "wal") {
      throw StoreError("PRAGMA journal_mode = WAL on " + path + ": SQLite kept journal mode \"" +
                       mode_text + "\"");
    }
  }
  database.Execute("PRAGMA synchronous = FULL; PRAGMA foreign_keys = ON;");
  return database;
}

void SqliteDatabase::Execute(std::string_view sql) {
  const std::string text(sql);
  char* message = nullptr;
  const int result = sqlite3_exec(handle(), text.c_str(), nullptr, nullptr, &message);
  if (result != SQLITE_OK) {
    const std::string reason = message != nullptr ? message : sqlite3_errstr(result);
    sqlite3_free(message);
    throw SqliteFailure(handle(), "execute `" + text + "`", reason);
  }
}

int SqliteDatabase::Changes() const { return sqlite3_changes(handle()); }

bool SqliteDatabase::InAutocommit() const { return sqlite3_get_autocommit(handle()) != 0; }

void SqliteDatabase::ThrowLastError(std::string_view operation) const {
  throw SqliteFailure(handle(), std::string(operation) + " on " + path_);
}

}  // namespace foid::store
