#include <gtest/gtest.h>

#include "server/store/job_store.h"
#include "tests/store/store_test_support.h"

namespace foid::store {
namespace {

using testing::DesignJob;
using testing::TempDirectory;

class JobPartsTest : public ::testing::Test {
 protected:
  JobPartsTest() : path_(directory_.File("jobs.sqlite")), store_(JobStore::Open(path_)) {}

  // Six units: 0-1 here, 2-3 on peer "b", 4-5 on peer "c".
  std::string SubmitSpread() {
    NewJob job = DesignJob("spread-1", 6);
    job.parts = {{2, 2, "b"}, {4, 2, "c"}};
    return store_.Submit(job).job.id;
  }
  std::vector<JobState> UnitStates(const std::string& job_id) {
    std::vector<JobState> states;
    for (const UnitRecord& unit : store_.Units(job_id)) states.push_back(unit.state);
    return states;
  }

  TempDirectory directory_;
  std::string path_;
  JobStore store_;
};

constexpr JobState kQ = JobState::kQueued, kR = JobState::kRunning, kD = JobState::kDone;

TEST_F(JobPartsTest, APeersUnitsAreNeverClaimedHere) {
  const std::string job = SubmitSpread();
  EXPECT_EQ(UnitStates(job), (std::vector<JobState>{kQ, kQ, kR, kR, kR, kR}));
  EXPECT_EQ(store_.ClaimNextUnit()->index, 0);
  EXPECT_EQ(store_.ClaimNextUnit()->index, 1);
  EXPECT_FALSE(store_.ClaimNextUnit().has_value());
  const std::vector<PartRecord> parts = store_.PlacedParts();
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[1].daemon, "c");
  EXPECT_EQ(parts[1].first_unit, 4);
  EXPECT_EQ(parts[1].unit_count, 2);
}

// A restart (or a clean stop) re-queues what this daemon's workers ran, not what a peer runs.
TEST_F(JobPartsTest, RequeueInterruptedLeavesPlacedPartsToTheirPeers) {
  const std::string job = SubmitSpread();
  store_.ClaimNextUnit();
  EXPECT_EQ(store_.RequeueInterrupted(), 1);
  EXPECT_EQ(UnitStates(job), (std::vector<JobState>{kQ, kQ, kR, kR, kR, kR}));
  std::vector<std::string> refused;
  store_.ClaimNextUnit();
  store_.RequeueInterrupted(&refused);
  EXPECT_TRUE(refused.empty());
  EXPECT_EQ(UnitStates(job), (std::vector<JobState>{kQ, kQ, kR, kR, kR, kR}));
}

TEST_F(JobPartsTest, ATakenBackPartRunsHereAndItsCopyBecomesStale) {
  const std::string job = SubmitSpread();
  store_.SetPartPeerJob(job, 0, "peerjob");
  store_.CompleteUnit(job, 2, "{}");  // one unit of the part recorded before a crash
  store_.TakeBackPart(job, 0);
  EXPECT_EQ(UnitStates(job), (std::vector<JobState>{kQ, kQ, kD, kQ, kR, kR}));
  ASSERT_EQ(store_.StaleParts().size(), 1u);
  EXPECT_EQ(store_.StaleParts()[0].peer_job, "peerjob");
  EXPECT_EQ(store_.PlacedParts().size(), 1u);
  store_.TakeBackPart(job, 0);  // not placed any more: nothing changes
  store_.SetPartPeerJob(job, 0, "");
  EXPECT_TRUE(store_.StaleParts().empty());
  // Closing part 1 leaves its units as CompleteUnit left them; a closed part is not reopened.
  store_.ClosePart(job, 1, 2);
  store_.TakeBackPart(job, 1);
  EXPECT_EQ(store_.Parts(job)[1].state, 2);
  EXPECT_TRUE(store_.PlacedParts().empty());
  EXPECT_THROW(store_.ClosePart(job, 1, 3), std::invalid_argument);
}

// A part's outputs arrive at once: one commit for all its units, the part closed with them.
TEST_F(JobPartsTest, CompletePartRecordsEveryOutputAndSaysWhenTheJobIsWhole) {
  const std::string job = SubmitSpread();
  EXPECT_THROW(store_.CompletePart(job, 0, {"{}"}), std::invalid_argument);  // one of two
  EXPECT_EQ(store_.Parts(job)[0].state, 0);  // rolled back
  EXPECT_FALSE(store_.CompletePart(job, 0, {R"({"u":2})", R"({"u":3})"}));
  EXPECT_EQ(store_.Units(job)[3].result_json, R"({"u":3})");
  EXPECT_EQ(store_.Parts(job)[0].state, 2);
  EXPECT_FALSE(store_.CompletePart(job, 0, {"{}", "{}"}));  // not placed any more
  EXPECT_EQ(store_.Units(job)[3].result_json, R"({"u":3})");
  for (int i = 0; i < 2; ++i) {
    const std::optional<UnitRecord> unit = store_.ClaimNextUnit();
    store_.CompleteUnit(job, unit->index, "{}");
  }
  EXPECT_TRUE(store_.CompletePart(job, 1, {"{}", "{}"}));
  EXPECT_EQ(store_.Find(job)->units_done, 6);
  EXPECT_DOUBLE_EQ(store_.Find(job)->progress, 1.0);
}

TEST_F(JobPartsTest, PartsMustBeDisjointRangesWithinTheJob) {
  NewJob job = DesignJob("bad", 4);
  job.parts = {{2, 3, "b"}};
  EXPECT_THROW(store_.Submit(job), std::invalid_argument);
  job.parts = {{1, 2, "b"}, {2, 1, "c"}};
  EXPECT_THROW(store_.Submit(job), std::invalid_argument);
  job.parts = {{1, 1, ""}};
  EXPECT_THROW(store_.Submit(job), std::invalid_argument);
  EXPECT_FALSE(store_.FindByRequestId("bad").has_value());  // nothing written
}

}  // namespace
}  // namespace foid::store
