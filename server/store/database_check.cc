#include "server/store/database_check.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string_view>

#include "server/store/schema.h"
#include "server/store/sqlite_database.h"
#include "server/store/sqlite_failure.h"
#include "server/store/sqlite_statement.h"
#include "server/store/store_error.h"

namespace foid::store {
namespace {

// The first 16 bytes of every SQLite 3 database file (https://sqlite.org/fileformat.html).
constexpr std::string_view kSqliteMagic{"SQLite format 3\0", 16};

// A file that does not begin with the magic string is some other file, not a damaged
// database: SQLite reports both as SQLITE_NOTADB, the advice differs.
void RequireSqliteFile(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::string head(kSqliteMagic.size(), '\0');
  file.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(file.gcount()));
  if (head.empty() || head == kSqliteMagic) return;  // empty: SQLite writes it at first use
  throw StoreError("database " + path +
                   " is not an SQLite database (it does not begin with \"SQLite format 3\"); "
                   "--db takes a foid job database, or the path of one to create");
}

// At most this many of quick_check's findings go into the message.
constexpr int kReportedFindings = 5;

void RequireQuickCheckOk(SqliteDatabase& database) {
  Statement check(database, "PRAGMA quick_check(" + std::to_string(kReportedFindings) + ")");
  std::string findings;
  while (check.Step()) {
    std::string finding = check.ColumnText(0);
    if (finding == "ok") return;
    // One finding may span lines ("*** in database main ***\nPage 2: ..."); foidd's refusal
    // is one line on stderr.
    std::replace(finding.begin(), finding.end(), '\n', ' ');
    findings += (findings.empty() ? "" : "; ") + finding;
  }
  throw StoreError(DamagedDatabaseMessage(database.path(), "PRAGMA quick_check: " + findings),
                   0, StoreFault::kDamaged);
}

}  // namespace

void CheckDatabaseAtStart(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) return;
  RequireSqliteFile(path);
  SqliteDatabase database = SqliteDatabase::OpenReadOnly(path);
  // quick_check first: reading the application id of a file whose first page is damaged
  // would fail with a less helpful message.
  RequireQuickCheckOk(database);
  RequireFoidDatabase(database);
}

}  // namespace foid::store
