#include "server/store/unsynced_commits.h"

#include <gtest/gtest.h>

#include "server/store/job_store.h"
#include "server/store/sqlite_statement.h"
#include "server/store/store_error.h"
#include "tests/store/store_test_support.h"

namespace foid::store {
namespace {

using testing::DesignJob;
using testing::TempDirectory;

int Synchronous(SqliteDatabase& database) {
  Statement statement(database, "PRAGMA synchronous");
  EXPECT_TRUE(statement.Step());
  return statement.ColumnInt(0);
}

constexpr int kNormal = 1, kFull = 2;

class UnsyncedCommitsTest : public ::testing::Test {
 protected:
  UnsyncedCommitsTest() {
    JobStore::Open(path_);  // creates the schema
  }

  TempDirectory directory_;
  std::string path_ = directory_.File("jobs.sqlite");
  SqliteDatabase database_ = SqliteDatabase::Open(path_);
};

TEST_F(UnsyncedCommitsTest, SyncsAgainWhenItEnds) {
  ASSERT_EQ(Synchronous(database_), kFull);
  {
    const UnsyncedCommits unsynced(database_);
    EXPECT_EQ(Synchronous(database_), kNormal);
  }
  EXPECT_EQ(Synchronous(database_), kFull);
}

TEST_F(UnsyncedCommitsTest, AClaimLeavesTheConnectionSyncingWhateverItsEnd) {
  StoredJobs jobs(database_);
  StoredUnits units(database_);
  const std::string job_id = jobs.Submit(DesignJob("a", 1)).job.id;
  ASSERT_TRUE(units.ClaimNext().has_value());
  EXPECT_EQ(Synchronous(database_), kFull);
  // The claim is visible to another connection like any commit.
  JobStore other = JobStore::Open(path_);
  EXPECT_EQ(other.jobs().Find(job_id)->state, JobState::kRunning);

  EXPECT_EQ(units.ClaimNext(), std::nullopt);  // nothing queued
  EXPECT_EQ(Synchronous(database_), kFull);

  jobs.Submit(DesignJob("b", 1));
  database_.Execute("CREATE TRIGGER refuse BEFORE UPDATE ON job_units"
                    " BEGIN SELECT RAISE(ABORT, 'refused by the test'); END;");
  EXPECT_THROW(units.ClaimNext(), StoreError);
  EXPECT_EQ(Synchronous(database_), kFull);
  EXPECT_TRUE(database_.InAutocommit()) << "the failed claim was rolled back";
}

}  // namespace
}  // namespace foid::store
