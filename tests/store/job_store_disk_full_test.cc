// The store on a real full disk: a small tmpfs filled to the last byte by a ballast file.
// Writes fail with StoreError(kDiskFull) naming the cause and the file, nothing acknowledged
// is lost or half-written, reads go on, and once the ballast is removed the same connection
// writes again.

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "server/store/database_check.h"
#include "server/store/job_store.h"
#include "server/store/store_error.h"
#include "tests/store/store_test_support.h"
#include "tests/support/small_disk.h"

namespace foid::store {
namespace {

using testing::DesignJob;
using testing::TempDirectory;

constexpr long long kDiskBytes = 2 << 20;

// Submits new jobs until the disk refuses one; returns that refusal (nullopt if none came
// within `attempts`). `accepted` gets the request ids that were acknowledged.
std::optional<StoreError> SubmitUntilRefused(JobStore& store, std::vector<std::string>& accepted,
                                             int attempts) {
  for (int attempt = 0; attempt < attempts; ++attempt) {
    const std::string request = "fill-" + std::to_string(accepted.size());
    try {
      store.jobs().Submit(DesignJob(request, 3));
      accepted.push_back(request);
    } catch (const StoreError& error) {
      return error;
    }
  }
  return std::nullopt;
}

// Every acknowledged job is there whole: its row and all its units.
void ExpectWhole(JobStore& store, const std::vector<std::string>& accepted) {
  for (const std::string& request : accepted) {
    const std::optional<JobRecord> job = store.jobs().FindByRequestId(request);
    ASSERT_TRUE(job.has_value()) << request;
    EXPECT_EQ(job->spec_json, DesignJob(request, 3).spec_json);
    EXPECT_EQ(store.units().OfJob(job->id).size(), 3u) << request;
  }
}

class JobStoreDiskFull : public ::testing::Test {
 protected:
  void SetUp() override {
    if (disk_.mounted()) return;
    if (test_support::RunningOnCi()) FAIL() << disk_.refusal();
    GTEST_SKIP() << disk_.refusal();
  }

  TempDirectory folder_{"foid-store-disk-full"};
  test_support::SmallDisk disk_{folder_.path() / "disk", kDiskBytes};
};

TEST_F(JobStoreDiskFull, SubmitIsRefusedNamingTheCauseAndSucceedsOnceSpaceIsFreed) {
  const std::string path = disk_.File("jobs.sqlite");
  JobStore store = JobStore::Open(path);
  std::vector<std::string> accepted;
  ASSERT_FALSE(SubmitUntilRefused(store, accepted, 5).has_value());
  const std::string ballast = disk_.File("ballast");
  ASSERT_GT(test_support::FillToTheEdge(ballast), 0);

  const std::optional<StoreError> refused = SubmitUntilRefused(store, accepted, 1000);
  ASSERT_TRUE(refused.has_value()) << "the full disk took 1000 more jobs";
  EXPECT_EQ(refused->fault(), StoreFault::kDiskFull) << refused->what();
  const std::string message = refused->what();
  EXPECT_EQ(message.rfind("the job database's disk is full (" + path + "): ", 0), 0u) << message;
  EXPECT_NE(message.find(" free on its file system; nothing is written until space is freed"), std::string::npos) << message;
  // Reads go on while the disk is full.
  ExpectWhole(store, accepted);
  EXPECT_EQ(store.jobs().Counts().queued, static_cast<int>(accepted.size()));
  EXPECT_FALSE(store.jobs().FindByRequestId("fill-" + std::to_string(accepted.size())).has_value());

  std::filesystem::remove(ballast);
  const std::string retried = "fill-" + std::to_string(accepted.size());
  EXPECT_FALSE(store.jobs().Submit(DesignJob(retried, 3)).duplicate);
  accepted.push_back(retried);
  ExpectWhole(store, accepted);
  EXPECT_NO_THROW(CheckDatabaseAtStart(path));
}

TEST_F(JobStoreDiskFull, AUnitResultThatCannotBeStoredLeavesTheUnitRunningUntilItCan) {
  const std::string path = disk_.File("jobs.sqlite");
  JobStore store = JobStore::Open(path);
  const SubmitOutcome job = store.jobs().Submit(DesignJob("job", 1));
  const std::optional<UnitRecord> unit = store.units().ClaimNext();
  ASSERT_TRUE(unit.has_value());
  const std::string ballast = disk_.File("ballast");
  ASSERT_GT(test_support::FillToTheEdge(ballast), 0);
  // A result larger than any free page the file may still hold.
  const std::string output = R"({"result":")" + std::string(256 << 10, 'r') + R"("})";
  try {
    store.units().Complete(job.job.id, 0, output);
    FAIL() << "the full disk took a 256 KiB result";
  } catch (const StoreError& error) {
    EXPECT_EQ(error.fault(), StoreFault::kDiskFull) << error.what();
  }
  std::optional<JobRecord> status = store.jobs().FindStatus(job.job.id);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(status->state, JobState::kRunning);
  EXPECT_EQ(status->units_done, 0);

  std::filesystem::remove(ballast);
  EXPECT_TRUE(store.units().Complete(job.job.id, 0, output));
  EXPECT_EQ(store.units().OfJob(job.job.id).at(0).result_json, output);
}

}  // namespace
}  // namespace foid::store
