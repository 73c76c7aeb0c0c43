#pragma once

#include <string>

#include "server/store/sqlite_database.h"

namespace foid::store {

/// Writes a consistent copy of the open database to the new file `destination` with SQLite's
/// online backup API (sqlite3_backup_init/step/finish, all pages in one step: one read
/// transaction, so the copy is the database as of one commit while other connections go on
/// writing). The file is created exclusively (mode 0600; an existing file is never
/// overwritten) and removed again if the copy fails.
///
/// Throws InvalidArgument (field "file", a std::invalid_argument) unless `destination` is an absolute path to a
/// file that does not exist in an existing directory, and StoreError if the copy fails.
void BackupDatabase(SqliteDatabase& source, const std::string& destination);

}  // namespace foid::store
