#include "server/store/database_backup.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include <sqlite3.h>

#include "core/invalid_argument.h"
#include "server/store/store_error.h"

namespace foid::store {
namespace {

// foid::InvalidArgument (a std::invalid_argument): the request handler replies with its field.
void RequireFile(bool condition, const std::string& rule, const std::string& path) {
  if (!condition) throw InvalidArgument("file", rule + " (got \"" + path + "\")");
}

// Creates the file, refusing one that exists (O_EXCL: also against a file that appears
// between the check and the open).
void CreateExclusively(const std::string& path) {
  const int descriptor = open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (descriptor < 0) {
    const int error = errno;
    RequireFile(error != EEXIST, "must not exist", path);
    throw InvalidArgument("file", "cannot be created: " + std::string(std::strerror(error)) +
                                      " (got \"" + path + "\")");
  }
  close(descriptor);
}

}  // namespace

void BackupDatabase(SqliteDatabase& source, const std::string& destination) {
  namespace fs = std::filesystem;
  const fs::path path(destination);
  RequireFile(!destination.empty() && path.is_absolute(),
              "must be an absolute path on the daemon's machine", destination);
  RequireFile(path.has_filename(), "must name a file, not a directory", destination);
  std::error_code error;
  RequireFile(fs::is_directory(path.parent_path(), error), "must be in an existing directory",
              destination);
  CreateExclusively(destination);
  try {
    SqliteDatabase copy = SqliteDatabase::Open(destination);
    sqlite3_backup* backup = sqlite3_backup_init(copy.handle(), "main", source.handle(), "main");
    if (backup == nullptr) copy.ThrowLastError("sqlite3_backup_init");
    const int stepped = sqlite3_backup_step(backup, -1);
    const int finished = sqlite3_backup_finish(backup);
    if (stepped != SQLITE_DONE) {
      throw StoreError(std::string("sqlite3_backup_step: ") + sqlite3_errstr(stepped));
    }
    if (finished != SQLITE_OK) copy.ThrowLastError("sqlite3_backup_finish");
  } catch (...) {
    fs::remove(destination, error);
    fs::remove(destination + "-wal", error);
    fs::remove(destination + "-shm", error);
    throw;
  }
}

}  // namespace foid::store
