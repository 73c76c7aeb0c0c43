#pragma once

#include <span>
#include <string_view>

#include "server/store/sqlite_database.h"

namespace foid::store {

/// PRAGMA application_id of a foid job database: "foid" in ASCII. A file with another non-zero
/// application id belongs to some other program and is refused.
inline constexpr int kApplicationId = 0x666F6964;

/// The schema's history: kMigrations[N] takes a database from version N to N + 1 (PRAGMA
/// user_version). Append to it; never edit a step that has shipped.
std::span<const std::string_view> Migrations();

/// The version this code creates and understands: Migrations().size().
int CurrentSchemaVersion();

/// PRAGMA user_version of the open database (0 for a new file).
int SchemaVersion(SqliteDatabase& database);

/// Refuses a file that some other program wrote: StoreError "database <path> is not a foid job
/// database (application_id N, user_version M)" unless its application_id is kApplicationId or
/// it is a new, empty database. Reads only.
void RequireFoidDatabase(SqliteDatabase& database);

/// Brings the database to CurrentSchemaVersion(). Throws StoreError
/// "database schema version N is newer than this foidd (M)" for a database written by a newer
/// foidd, and StoreError for a file that is not a foid job database. A file it migrated gives
/// its free pages back to the file system (PRAGMA incremental_vacuum).
void MigrateSchema(SqliteDatabase& database);

/// Puts the file in PRAGMA auto_vacuum = INCREMENTAL (the space that pruning frees can then be
/// handed back). A file created before schema v6 is rebuilt once for it with VACUUM, which
/// needs as much free disk as the file takes and runs outside any transaction. MigrateSchema
/// calls it after the migrations (a new file gets the mode before its first table instead).
void RequireIncrementalVacuum(SqliteDatabase& database);

/// MigrateSchema with an explicit history, so that tests can exercise several steps. Each step
/// runs in its own IMMEDIATE transaction together with the user_version bump: a step that fails
/// leaves the database at the version before it. The version is read again inside each
/// transaction, so two connections opening one new file concurrently migrate it once.
void ApplyMigrations(SqliteDatabase& database, std::span<const std::string_view> migrations);

}  // namespace foid::store
