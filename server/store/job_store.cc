#include "server/store/job_store.h"

#include "server/store/database_backup.h"
#include "server/store/schema.h"
#include "server/store/store_error.h"

namespace foid::store {

JobStore::JobStore(SqliteDatabase database)
    : database_(std::make_unique<SqliteDatabase>(std::move(database))) {}

JobStore JobStore::Open(const std::string& path) {
  SqliteDatabase database = SqliteDatabase::Open(path);
  MigrateSchema(database);
  return JobStore(std::move(database));
}

JobStore JobStore::OpenReadOnly(const std::string& path) {
  SqliteDatabase database = SqliteDatabase::OpenReadOnly(path);
  RequireFoidDatabase(database);
  const int version = SchemaVersion(database);
  if (version != CurrentSchemaVersion())
    throw StoreError("database " + path + " has schema version " + std::to_string(version) +
                     ", not this foidd's " + std::to_string(CurrentSchemaVersion()));
  return JobStore(std::move(database));
}

void JobStore::Backup(const std::string& destination) { BackupDatabase(*database_, destination); }

}  // namespace foid::store
