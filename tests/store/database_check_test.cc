// foidd's start-up check of its database file (database_check.h) on real files: a good store,
// a missing file, a text file, another program's SQLite file, and a store whose page was
// overwritten. A refused file is left byte for byte as it was.

#include "server/store/database_check.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "server/store/job_store.h"
#include "server/store/sqlite_database.h"
#include "server/store/store_error.h"
#include "tests/store/store_test_support.h"

namespace foid::store {
namespace {

using testing::DamagePage;
using testing::DesignJob;
using testing::ReadBytes;
using testing::RootPageOf;
using testing::TempDirectory;

// A closed store with a few jobs: its WAL checkpointed into the file and removed.
void WriteStore(const std::string& path, int jobs) {
  JobStore store = JobStore::Open(path);
  for (int job = 0; job < jobs; ++job) store.jobs().Submit(DesignJob("job-" + std::to_string(job), 2));
}

StoreError CheckError(const std::string& path) {
  try {
    CheckDatabaseAtStart(path);
  } catch (const StoreError& error) {
    return error;
  }
  throw std::runtime_error("CheckDatabaseAtStart accepted " + path);
}

TEST(DatabaseCheck, AcceptsAGoodStoreAndAMissingFile) {
  TempDirectory folder("foid-database-check");
  EXPECT_NO_THROW(CheckDatabaseAtStart(folder.File("missing.sqlite")));
  EXPECT_FALSE(std::filesystem::exists(folder.File("missing.sqlite")));
  const std::string path = folder.File("jobs.sqlite");
  WriteStore(path, 3);
  EXPECT_NO_THROW(CheckDatabaseAtStart(path));
}

TEST(DatabaseCheck, RefusesATextFileAsNotAnSqliteDatabase) {
  TempDirectory folder("foid-database-check");
  const std::string path = folder.File("notes.txt");
  std::ofstream(path) << "not a database, just text that is long enough to look like a header";
  const StoreError error = CheckError(path);
  EXPECT_EQ(error.fault(), StoreFault::kOther);
  EXPECT_NE(std::string(error.what()).find("is not an SQLite database"), std::string::npos)
      << error.what();
}

TEST(DatabaseCheck, RefusesAnotherProgramsSqliteFile) {
  TempDirectory folder("foid-database-check");
  const std::string path = folder.File("other.sqlite");
  SqliteDatabase::Open(path).Execute("PRAGMA application_id = 42; CREATE TABLE t (x);");
  const StoreError error = CheckError(path);
  EXPECT_EQ(error.fault(), StoreFault::kOther);
  EXPECT_NE(std::string(error.what()).find("is not a foid job database (application_id 42"),
            std::string::npos)
      << error.what();
}

TEST(DatabaseCheck, RefusesADamagedPageSayingHowToRestoreAndLeavesTheFileAsItWas) {
  TempDirectory folder("foid-database-check");
  const std::string path = folder.File("jobs.sqlite");
  WriteStore(path, 40);  // the jobs table spans several pages
  DamagePage(path, RootPageOf(path, "jobs"));
  const std::string before = ReadBytes(path);

  const StoreError error = CheckError(path);
  EXPECT_EQ(error.fault(), StoreFault::kDamaged) << error.what();
  const std::string message = error.what();
  EXPECT_EQ(message.rfind("the job database " + path + " is damaged (", 0), 0u) << message;
  EXPECT_NE(message.find("restore the last good copy"), std::string::npos) << message;
  EXPECT_NE(message.find(".backup"), std::string::npos) << message;
  EXPECT_NE(message.find(".recover"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;  // one line in foidd's log
  EXPECT_EQ(ReadBytes(path), before);
  EXPECT_FALSE(std::filesystem::exists(path + "-wal") &&
               std::filesystem::file_size(path + "-wal") > 0);
}

}  // namespace
}  // namespace foid::store
