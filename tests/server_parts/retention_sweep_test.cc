#include "server/retention_sweep.h"

#include <sstream>

#include <gtest/gtest.h>

#include "server/store/job_store.h"
#include "server/store/sqlite_statement.h"
#include "tests/store/store_test_support.h"

namespace foid::server {
namespace {

using store::JobState;
using store::JobStore;

class RetentionSweepTest : public ::testing::Test {
 protected:
  RetentionSweepTest() : path_(directory_.File("jobs.sqlite")), store_(JobStore::Open(path_)) {}

  // A done job finished `days` ago.
  std::string FinishedDaysAgo(const std::string& request_id, double days) {
    const std::string id = store_.jobs().Submit(store::testing::DesignJob(request_id)).job.id;
    store_.jobs().Finish(id, JobState::kDone, "{}", "");
    store::SqliteDatabase database = store::SqliteDatabase::Open(path_);
    store::Statement update(database,
                            "UPDATE jobs SET finished_at = finished_at - :age WHERE id = :id");
    update.Bind(":age", days * 86400).Bind(":id", id).Run();
    return id;
  }

  store::testing::TempDirectory directory_;
  std::string path_;
  JobStore store_;
};

TEST_F(RetentionSweepTest, PrunesJobsOlderThanTheRetentionOncePerInterval) {
  const std::string old_job = FinishedDaysAgo("old", 8);
  const std::string recent = FinishedDaysAgo("recent", 6);
  RetentionSweep sweep(7);
  const auto start = RetentionSweep::Clock::now();
  EXPECT_EQ(sweep.Run(store_.jobs(), start), 1u);
  EXPECT_FALSE(store_.jobs().FindStatus(old_job).has_value());
  EXPECT_TRUE(store_.jobs().FindStatus(recent).has_value());

  const std::string older = FinishedDaysAgo("older", 9);
  EXPECT_EQ(sweep.Run(store_.jobs(), start + RetentionSweep::kInterval / 2), 0u);  // not due yet
  EXPECT_TRUE(store_.jobs().FindStatus(older).has_value());
  EXPECT_EQ(sweep.Run(store_.jobs(), start + RetentionSweep::kInterval), 1u);
  EXPECT_FALSE(store_.jobs().FindStatus(older).has_value());
}

TEST_F(RetentionSweepTest, ZeroDaysKeepsEveryJob) {
  const std::string old_job = FinishedDaysAgo("old", 1000);
  RetentionSweep sweep(0);
  EXPECT_EQ(sweep.Run(store_.jobs(), RetentionSweep::Clock::now()), 0u);
  EXPECT_TRUE(store_.jobs().FindStatus(old_job).has_value());
}

}  // namespace
}  // namespace foid::server
