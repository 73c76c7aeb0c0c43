#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "server/store/job_store.h"
#include "server/store/sqlite_statement.h"
#include "tests/store/store_test_support.h"
#include "tests/support/refusal.h"

namespace foid::store {
namespace {

using test_support::Refusal;
using test_support::RefusalOf;
using testing::DesignJob;
using testing::TempDirectory;

// Jobs in every state; the finished ones with finished_at set to chosen ages (unix seconds).
class JobUpkeepTest : public ::testing::Test {
 protected:
  JobUpkeepTest() : path_(directory_.File("jobs.sqlite")), store_(JobStore::Open(path_)) {
    done_old_ = Finished("done-old", JobState::kDone, 100);
    failed_old_ = Finished("failed-old", JobState::kFailed, 200);
    cancelled_old_ = Finished("cancelled-old", JobState::kCancelled, 300);
    done_new_ = Finished("done-new", JobState::kDone, 5000);
    running_ = store_.jobs().Submit(DesignJob("running")).job.id;
    store_.units().ClaimNext();
    queued_ = store_.jobs().Submit(DesignJob("queued")).job.id;
    SetFinishedAt(queued_, 1);  // whatever a row says, a queued or running job stays
    SetFinishedAt(running_, 1);
  }

  std::string Finished(const std::string& request_id, JobState state, double finished_at) {
    const std::string id = store_.jobs().Submit(DesignJob(request_id)).job.id;
    store_.jobs().Finish(id, state, R"({"result":")" + request_id + R"("})", "");
    SetFinishedAt(id, finished_at);
    return id;
  }

  void SetFinishedAt(const std::string& id, double finished_at) {
    SqliteDatabase database = SqliteDatabase::Open(path_);
    Statement update(database, "UPDATE jobs SET finished_at = :at WHERE id = :id");
    update.Bind(":at", finished_at).Bind(":id", id).Run();
  }

  static std::vector<std::string> Ids(const std::vector<PrunedJob>& jobs) {
    std::vector<std::string> ids;
    for (const PrunedJob& job : jobs) ids.push_back(job.id);
    return ids;
  }

  int Rows(const std::string& table) {
    SqliteDatabase database = SqliteDatabase::Open(path_);
    Statement count(database, "SELECT count(*) FROM " + table);
    count.Step();
    return count.ColumnInt(0);
  }

  TempDirectory directory_;
  std::string path_;
  JobStore store_;
  std::string done_old_, failed_old_, cancelled_old_, done_new_, queued_, running_;
};

TEST_F(JobUpkeepTest, ADryRunListsTheOldFinishedJobsOldestFirstAndRemovesNothing) {
  const std::vector<PrunedJob> listed = store_.jobs().Prune({.finished_before = 1000}, true);
  EXPECT_EQ(Ids(listed), (std::vector<std::string>{done_old_, failed_old_, cancelled_old_}));
  EXPECT_EQ(listed[1].state, JobState::kFailed);
  EXPECT_EQ(listed[1].finished_at, 200);
  EXPECT_EQ(Rows("jobs"), 6);
}

TEST_F(JobUpkeepTest, RemovesTheJobWithItsUnitsAndDocumentsAndNeverAnUnfinishedOne) {
  EXPECT_EQ(Ids(store_.jobs().Prune({.finished_before = 1e12}, false)),
            (std::vector<std::string>{done_old_, failed_old_, cancelled_old_, done_new_}));
  EXPECT_FALSE(store_.jobs().FindStatus(done_old_).has_value());
  EXPECT_EQ(store_.jobs().FindStatus(queued_)->state, JobState::kQueued);
  EXPECT_EQ(store_.jobs().FindStatus(running_)->state, JobState::kRunning);
  EXPECT_EQ(Rows("jobs"), 2);
  EXPECT_EQ(Rows("job_units"), 2);
  EXPECT_EQ(Rows("document_pieces"), 0);
  const StateCounts counts = store_.jobs().Counts();  // the triggers followed the deletes
  EXPECT_EQ(counts.queued + counts.running, 2);
  EXPECT_EQ(counts.done + counts.failed + counts.cancelled, 0);
  SqliteDatabase database = SqliteDatabase::Open(path_);
  Statement free_pages(database, "PRAGMA freelist_count");
  free_pages.Step();
  EXPECT_EQ(free_pages.ColumnInt(0), 0);  // handed back by incremental_vacuum
}

TEST_F(JobUpkeepTest, FiltersByStateKindAndLimit) {
  EXPECT_EQ(Ids(store_.jobs().Prune({.finished_before = 1e12, .state = JobState::kFailed}, true)),
            std::vector<std::string>{failed_old_});
  EXPECT_TRUE(store_.jobs().Prune({.finished_before = 1e12, .kind = JobKind::kSimulate}, true).empty());
  EXPECT_EQ(store_.jobs().Prune({.finished_before = 1e12, .kind = JobKind::kDesign}, true).size(), 4u);
  EXPECT_EQ(Ids(store_.jobs().Prune({.finished_before = 1e12, .limit = 2}, false)),
            (std::vector<std::string>{done_old_, failed_old_}));
  EXPECT_EQ(Rows("jobs"), 4);
}

TEST_F(JobUpkeepTest, RefusesAnUnfinishedStateNamingTheField) {
  EXPECT_EQ(RefusalOf([&] {
              store_.jobs().Prune({.finished_before = 1e12, .state = JobState::kRunning}, true);
            }),
            (Refusal{"state", "must be done, failed or cancelled (got running)"}));
  EXPECT_EQ(RefusalOf([&] { store_.jobs().Prune({.finished_before = 1e12, .limit = 0}, true); }),
            (Refusal{"limit", "must be at least 1"}));
}

// A large unit output is removed when its job finishes; its pages beyond a reserve of 2048
// go back to the file system at once, not only at the next prune.
TEST_F(JobUpkeepTest, FinishingHandsBackTheFreedPagesBeyondAReserve) {
  const std::optional<UnitRecord> unit = store_.units().ClaimNext();  // `queued_`'s
  ASSERT_TRUE(unit.has_value());
  const std::string id = unit->job_id;
  std::string output = "[";
  std::uint64_t state = 88172645463325252ull;  // xorshift64: digits zstd cannot squeeze much
  while (output.size() < (std::size_t{24} << 20)) {
    state ^= state << 13, state ^= state >> 7, state ^= state << 17;
    output += std::to_string(state % 1000000007) + ",";
  }
  output += "0]";
  ASSERT_TRUE(store_.units().Complete(id, 0, output));
  ASSERT_TRUE(store_.jobs().Finish(id, JobState::kDone, R"({"small":true})", ""));
  SqliteDatabase database = SqliteDatabase::Open(path_);
  Statement free_pages(database, "PRAGMA freelist_count");
  free_pages.Step();
  EXPECT_LE(free_pages.ColumnInt(0), 2048);
}

TEST_F(JobUpkeepTest, ABackupOpensAsTheSameStore) {
  const std::string copy = directory_.File("copy.sqlite");
  store_.Backup(copy);
  JobStore restored = JobStore::Open(copy);
  EXPECT_EQ(restored.jobs().Find(done_old_)->result_json, store_.jobs().Find(done_old_)->result_json);
  EXPECT_EQ(restored.jobs().Find(done_old_)->spec_json, store_.jobs().Find(done_old_)->spec_json);
  EXPECT_EQ(restored.jobs().FindStatus(running_)->state, JobState::kRunning);
  EXPECT_EQ(restored.jobs().Counts().done, 2);
}

TEST_F(JobUpkeepTest, ABackupRefusesARelativeExistingOrHomelessFile) {
  const auto refusal = [&](const std::string& path) { return RefusalOf([&] { store_.Backup(path); }); };
  EXPECT_EQ(refusal("copy.sqlite"),
            (Refusal{"file", "must be an absolute path on the daemon's machine (got \"copy.sqlite\")"}));
  EXPECT_EQ(refusal(path_), (Refusal{"file", "must not exist (got \"" + path_ + "\")"}));
  const std::string homeless = directory_.File("no-such-folder/copy.sqlite");
  EXPECT_EQ(refusal(homeless),
            (Refusal{"file", "must be in an existing directory (got \"" + homeless + "\")"}));
}

}  // namespace
}  // namespace foid::store
