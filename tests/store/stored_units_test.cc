#include "server/store/stored_units.h"


#include <gtest/gtest.h>

#include "server/store/job_store.h"
#include "tests/store/store_test_support.h"
#include "tests/support/refusal.h"

namespace foid::store {
namespace {

using test_support::Refusal;
using test_support::RefusalOf;
using testing::DesignJob;
using testing::TempDirectory;

class StoredUnitsTest : public ::testing::Test {
 protected:
  StoredUnitsTest() : store_(JobStore::Open(directory_.File("jobs.sqlite"))) {}

  std::string SubmitDesign(const std::string& request_id, int units = 1) {
    return store_.jobs().Submit(DesignJob(request_id, units)).job.id;
  }
  JobState StateOf(const std::string& job_id) { return store_.jobs().Find(job_id)->state; }

  TempDirectory directory_;
  JobStore store_;
};

TEST_F(StoredUnitsTest, ClaimsFifoAcrossJobsAndUnits) {
  const std::string a = SubmitDesign("a", 2);
  const std::string b = SubmitDesign("b", 1);
  const std::string c = SubmitDesign("c", 2);
  const std::vector<std::pair<std::string, int>> expected = {
      {a, 0}, {a, 1}, {b, 0}, {c, 0}, {c, 1}};
  for (const auto& [job_id, index] : expected) {
    const std::optional<UnitRecord> unit = store_.units().ClaimNext();
    ASSERT_TRUE(unit.has_value());
    EXPECT_EQ(unit->job_id, job_id);
    EXPECT_EQ(unit->index, index);
    EXPECT_EQ(unit->state, JobState::kRunning);
    EXPECT_EQ(unit->attempts, 1);
    EXPECT_EQ(unit->payload_json, R"({"unit":)" + std::to_string(index) + "}");
  }
  EXPECT_EQ(store_.units().ClaimNext(), std::nullopt);
  for (const std::string& job_id : {a, b, c}) {
    const JobRecord job = *store_.jobs().Find(job_id);
    EXPECT_EQ(job.state, JobState::kRunning);
    EXPECT_EQ(job.attempts, 1) << "one queued → running step, however many units";
    EXPECT_TRUE(job.started_at.has_value());
    for (const UnitRecord& unit : store_.units().OfJob(job_id)) EXPECT_EQ(unit.state, JobState::kRunning);
  }
}

TEST_F(StoredUnitsTest, ARequeuedUnitGoesBeforeLaterJobs) {
  const std::string a = SubmitDesign("a", 1);
  const std::string b = SubmitDesign("b", 1);
  ASSERT_EQ(store_.units().ClaimNext()->job_id, a);
  const double started_at = *store_.jobs().Find(a)->started_at;
  store_.units().Requeue(a, 0);
  EXPECT_EQ(store_.units().OfJob(a)[0].state, JobState::kQueued);
  EXPECT_EQ(StateOf(a), JobState::kRunning);  // the job has started; only its unit waits again
  const UnitRecord again = *store_.units().ClaimNext();
  EXPECT_EQ(again.job_id, a);
  EXPECT_EQ(again.attempts, 2);
  EXPECT_EQ(store_.jobs().Find(a)->started_at, started_at);
  EXPECT_EQ(store_.jobs().Find(a)->attempts, 1);
  EXPECT_EQ(store_.units().ClaimNext()->job_id, b);
  // Requeueing a unit that is not running changes nothing.
  store_.jobs().Finish(b, JobState::kFailed, "", R"({"field":"x","rule":"y"})");
  store_.units().Requeue(b, 0);
  EXPECT_TRUE(store_.units().OfJob(b).empty());  // removed with its finished job
  EXPECT_EQ(RefusalOf([&] { store_.units().Requeue(b, 1); }),
            (Refusal{"job_id", "no unit 1 of job \"" + b + "\""}));
}

TEST_F(StoredUnitsTest, CompletingTheLastUnitReturnsTrue) {
  const std::string job_id = SubmitDesign("a", 3);
  for (int claim = 0; claim < 3; ++claim) store_.units().ClaimNext();
  EXPECT_FALSE(store_.units().Complete(job_id, 0, R"({"r":0})"));
  EXPECT_NEAR(store_.jobs().Find(job_id)->progress, 1.0 / 3.0, 1e-15);
  EXPECT_FALSE(store_.units().Complete(job_id, 2, R"({"r":2})"));
  EXPECT_NEAR(store_.jobs().Find(job_id)->progress, 2.0 / 3.0, 1e-15);
  EXPECT_TRUE(store_.units().Complete(job_id, 1, R"({"r":1})"));
  const JobRecord job = *store_.jobs().Find(job_id);
  EXPECT_EQ(job.units_done, 3);
  EXPECT_EQ(job.progress, 1.0);
  EXPECT_EQ(job.state, JobState::kRunning);  // until the scheduler calls Finish
  const std::vector<UnitRecord> units = store_.units().OfJob(job_id);
  for (int index = 0; index < 3; ++index) {
    EXPECT_EQ(units[index].state, JobState::kDone);
    EXPECT_EQ(units[index].result_json, R"({"r":)" + std::to_string(index) + "}");
  }
  // A second report of a finished unit is ignored.
  EXPECT_FALSE(store_.units().Complete(job_id, 1, R"({"r":"late"})"));
  EXPECT_EQ(store_.units().OfJob(job_id)[1].result_json, R"({"r":1})");
  EXPECT_EQ(store_.jobs().Find(job_id)->units_done, 3);
  EXPECT_EQ(RefusalOf([&] { store_.units().Complete(job_id, 3, "{}"); }),
            (Refusal{"job_id", "no unit 3 of job \"" + job_id + "\""}));
  EXPECT_EQ(RefusalOf([&] { store_.units().Complete("no-such-job", 0, "{}"); }),
            (Refusal{"job_id", "no unit 0 of job \"no-such-job\""}));
}

TEST_F(StoredUnitsTest, CompleteIgnoresAUnitThatWasNotClaimed) {
  const std::string job_id = SubmitDesign("a", 2);
  EXPECT_FALSE(store_.units().Complete(job_id, 0, "{}"));
  EXPECT_EQ(store_.units().OfJob(job_id)[0].state, JobState::kQueued);
  EXPECT_EQ(store_.jobs().Find(job_id)->units_done, 0);
}

}  // namespace
}  // namespace foid::store
