#include "server/store/sqlite_failure.h"

#include <sqlite3.h>
#include <sys/statvfs.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>

namespace foid::store {
namespace {

// "12.0 KiB", "3.4 MiB": the free space in the disk-full message, for a person to read.
std::string HumanBytes(double bytes) {
  constexpr const char* kUnits[] = {"bytes", "KiB", "MiB", "GiB", "TiB"};
  int unit = 0;
  while (bytes >= 1024 && unit < 4) {
    bytes /= 1024;
    ++unit;
  }
  char text[48];
  std::snprintf(text, sizeof text, unit == 0 ? "%.0f %s" : "%.1f %s", bytes, kUnits[unit]);
  return text;
}

// Free space for an unprivileged writer on the file system that holds the database: SQLite's
// files (the database, its -wal and -shm) all live in its folder.
std::string FreeSpaceOf(const std::string& database_path) {
  std::filesystem::path folder = std::filesystem::path(database_path).parent_path();
  if (folder.empty()) folder = ".";
  struct statvfs file_system {};
  if (statvfs(folder.c_str(), &file_system) != 0) return "unknown space";
  return HumanBytes(static_cast<double>(file_system.f_bavail) *
                    static_cast<double>(file_system.f_frsize));
}

}  // namespace

StoreFault ClassifySqliteResult(int extended_code, int system_errno) {
  switch (extended_code & 0xff) {
    case SQLITE_FULL:
      return StoreFault::kDiskFull;
    case SQLITE_IOERR:
      return system_errno == ENOSPC ? StoreFault::kDiskFull : StoreFault::kIoError;
    case SQLITE_CORRUPT:
    case SQLITE_NOTADB:
      return StoreFault::kDamaged;
    default:
      return StoreFault::kOther;
  }
}

StoreError SqliteFailure(sqlite3* connection, std::string_view operation,
                         std::string_view reason) {
  const int code = sqlite3_extended_errcode(connection);
  const StoreFault fault = ClassifySqliteResult(code, sqlite3_system_errno(connection));
  const char* file = sqlite3_db_filename(connection, "main");
  const std::string path = file != nullptr ? file : "";
  std::string detail = std::string(operation) + ": " +
                       std::string(reason.empty() ? sqlite3_errmsg(connection) : reason);
  if (fault == StoreFault::kDiskFull) detail = DiskFullMessage(path, detail);
  if (fault == StoreFault::kDamaged) detail = DamagedDatabaseMessage(path, detail);
  return StoreError(detail, code, fault);
}

std::string DiskFullMessage(const std::string& database_path, std::string_view detail) {
  return "the job database's disk is full (" + database_path + "): " +
         FreeSpaceOf(database_path) +
         " free on its file system; nothing is written until space is freed, and foidd carries "
         "on by itself once it is [" +
         std::string(detail) + "]";
}

std::string DamagedDatabaseMessage(const std::string& database_path, std::string_view detail) {
  return "the job database " + database_path + " is damaged (" + std::string(detail) +
         "); stop foidd and restore the last good copy (one made with sqlite3 " + database_path +
         " \".backup COPY\"), or salvage what can be read with sqlite3 " + database_path +
         " .recover | sqlite3 SALVAGED.sqlite, and start foidd with --db on that file";
}

}  // namespace foid::store
