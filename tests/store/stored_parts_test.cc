#include <gtest/gtest.h>

#include "server/store/job_store.h"
#include "server/store/store_error.h"
#include "tests/store/store_test_support.h"
#include "tests/support/refusal.h"

namespace foid::store {
namespace {

using test_support::Refusal;
using test_support::RefusalOf;
using testing::DesignJob;
using testing::TempDirectory;

class StoredPartsTest : public ::testing::Test {
 protected:
  StoredPartsTest() : path_(directory_.File("jobs.sqlite")), store_(JobStore::Open(path_)) {}

  // Six units: 0-1 here, 2-3 on peer "b", 4-5 on peer "c".
  std::string SubmitSpread() {
    NewJob job = DesignJob("spread-1", 6);
    job.parts = {{2, 2, "b"}, {4, 2, "c"}};
    return store_.jobs().Submit(job).job.id;
  }
  std::vector<JobState> UnitStates(const std::string& job_id) {
    std::vector<JobState> states;
    for (const UnitRecord& unit : store_.units().OfJob(job_id)) states.push_back(unit.state);
    return states;
  }

  TempDirectory directory_;
  std::string path_;
  JobStore store_;
};

constexpr JobState kQ = JobState::kQueued, kR = JobState::kRunning, kD = JobState::kDone;

TEST_F(StoredPartsTest, APeersUnitsAreNeverClaimedHere) {
  const std::string job = SubmitSpread();
  EXPECT_EQ(UnitStates(job), (std::vector<JobState>{kQ, kQ, kR, kR, kR, kR}));
  EXPECT_EQ(store_.units().ClaimNext()->index, 0);
  EXPECT_EQ(store_.units().ClaimNext()->index, 1);
  EXPECT_FALSE(store_.units().ClaimNext().has_value());
  const std::vector<PartRecord> parts = store_.parts().Placed();
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[1].daemon, "c");
  EXPECT_EQ(parts[1].first_unit, 4);
  EXPECT_EQ(parts[1].unit_count, 2);
}

// A restart (or a clean stop) re-queues what this daemon's workers ran, not what a peer runs.
TEST_F(StoredPartsTest, RequeueInterruptedLeavesPlacedPartsToTheirPeers) {
  const std::string job = SubmitSpread();
  store_.units().ClaimNext();
  EXPECT_EQ(store_.jobs().RequeueInterrupted(), 1);
  EXPECT_EQ(UnitStates(job), (std::vector<JobState>{kQ, kQ, kR, kR, kR, kR}));
  std::vector<std::string> refused;
  store_.units().ClaimNext();
  store_.jobs().RequeueInterrupted(&refused);
  EXPECT_TRUE(refused.empty());
  EXPECT_EQ(UnitStates(job), (std::vector<JobState>{kQ, kQ, kR, kR, kR, kR}));
}

TEST_F(StoredPartsTest, ATakenBackPartRunsHereAndItsCopyBecomesStale) {
  const std::string job = SubmitSpread();
  store_.parts().SetPeerJob(job, 0, "peerjob");
  store_.units().Complete(job, 2, "{}");  // one unit of the part recorded before a crash
  store_.parts().TakeBack(job, 0);
  EXPECT_EQ(UnitStates(job), (std::vector<JobState>{kQ, kQ, kD, kQ, kR, kR}));
  ASSERT_EQ(store_.parts().Stale().size(), 1u);
  EXPECT_EQ(store_.parts().Stale()[0].peer_job, "peerjob");
  EXPECT_EQ(store_.parts().Placed().size(), 1u);
  store_.parts().TakeBack(job, 0);  // not placed any more: nothing changes
  store_.parts().SetPeerJob(job, 0, "");
  EXPECT_TRUE(store_.parts().Stale().empty());
  // Closing part 1 leaves its units as units().Complete left them; a closed part is not reopened.
  store_.parts().Close(job, 1, PartState::kDone);
  store_.parts().TakeBack(job, 1);
  EXPECT_EQ(store_.parts().OfJob(job)[1].state, PartState::kDone);
  EXPECT_TRUE(store_.parts().Placed().empty());
  EXPECT_EQ(RefusalOf([&] { store_.parts().Close(job, 1, PartState::kTakenBack); }),
            (Refusal{"state", "must be done or cancelled (got taken back)"}));
}

// A part's outputs arrive at once: one commit for all its units, the part closed with them.
TEST_F(StoredPartsTest, CompletePartRecordsEveryOutputAndSaysWhenTheJobIsWhole) {
  const std::string job = SubmitSpread();
  EXPECT_EQ(RefusalOf([&] { store_.parts().Complete(job, 0, {"{}"}); }),  // one of two
            (Refusal{"outputs", "must hold one output per unit of the part"}));
  EXPECT_EQ(store_.parts().OfJob(job)[0].state, PartState::kPlaced);  // rolled back
  EXPECT_FALSE(store_.parts().Complete(job, 0, {R"({"u":2})", R"({"u":3})"}));
  EXPECT_EQ(store_.units().OfJob(job)[3].result_json, R"({"u":3})");
  EXPECT_EQ(store_.parts().OfJob(job)[0].state, PartState::kDone);
  EXPECT_FALSE(store_.parts().Complete(job, 0, {"{}", "{}"}));  // not placed any more
  EXPECT_EQ(store_.units().OfJob(job)[3].result_json, R"({"u":3})");
  for (int i = 0; i < 2; ++i) {
    const std::optional<UnitRecord> unit = store_.units().ClaimNext();
    store_.units().Complete(job, unit->index, "{}");
  }
  EXPECT_TRUE(store_.parts().Complete(job, 1, {"{}", "{}"}));
  EXPECT_EQ(store_.jobs().Find(job)->units_done, 6);
  EXPECT_DOUBLE_EQ(store_.jobs().Find(job)->progress, 1.0);
}

TEST_F(StoredPartsTest, PartsMustBeDisjointRangesWithinTheJob) {
  NewJob job = DesignJob("bad", 4);
  const auto refusal = [&] { return RefusalOf([&] { store_.jobs().Submit(job); }); };
  const Refusal outside{"NewJob.parts", "must be non-empty unit ranges within the job, each with a daemon"};
  job.parts = {{2, 3, "b"}};
  EXPECT_EQ(refusal(), outside);
  job.parts = {{1, 2, "b"}, {2, 1, "c"}};
  EXPECT_EQ(refusal(), (Refusal{"NewJob.parts", "must not overlap"}));
  job.parts = {{1, 1, ""}};
  EXPECT_EQ(refusal(), outside);
  EXPECT_FALSE(store_.jobs().FindByRequestId("bad").has_value());  // nothing written
}

// A number that is no PartState (here past the CHECK that the schema puts on the column) is
// refused when read, naming the column, rather than handed on as a part in no known state.
TEST_F(StoredPartsTest, AStoredStateThatIsNoPartStateIsRefused) {
  const std::string job = SubmitSpread();
  SqliteDatabase::Open(path_).Execute(
      "PRAGMA ignore_check_constraints = ON;"
      " UPDATE job_parts SET state = 1 WHERE part_index = 0;");
  try {
    store_.parts().OfJob(job);
    FAIL() << "a part in state 1 was read";
  } catch (const StoreError& error) {
    EXPECT_NE(std::string(error.what()).find("job_parts.state"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find(" 1 "), std::string::npos) << error.what();
  }
  EXPECT_EQ(store_.parts().Placed().size(), 1u);  // part 1, still placed, reads as it is
}

}  // namespace
}  // namespace foid::store
