#pragma once

#include <string>
#include <string_view>

#include "server/store/store_error.h"

// The SQLite handle type, declared so that <sqlite3.h> stays out of this header.
struct sqlite3;

namespace foid::store {

/// The fault an SQLite result code reports. `system_errno` is sqlite3_system_errno's: an
/// SQLITE_IOERR_* whose errno is ENOSPC (a WAL or shared-memory file that cannot grow) is a
/// full disk like SQLITE_FULL.
StoreFault ClassifySqliteResult(int extended_code, int system_errno);

/// The StoreError of a failed call on `connection`: "<operation>: <reason>" with the
/// connection's extended code and its fault, wrapped for a full disk in DiskFullMessage and for
/// a damaged file in DamagedDatabaseMessage (both name the file). `reason` defaults to
/// sqlite3_errmsg.
StoreError SqliteFailure(sqlite3* connection, std::string_view operation,
                         std::string_view reason = {});

/// "the job database's disk is full (<path>): <N> free on its file system; ..." followed by
/// `detail` in brackets: the cause first, then what happens next (writes wait for space, and
/// foidd carries on by itself once there is some).
std::string DiskFullMessage(const std::string& database_path, std::string_view detail);

/// "the job database <path> is damaged (<detail>): ..." and how to get a good file back
/// (restore a copy made with sqlite3's .backup, or salvage with .recover).
std::string DamagedDatabaseMessage(const std::string& database_path, std::string_view detail);

}  // namespace foid::store
