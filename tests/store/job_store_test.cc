#include "server/store/job_store.h"

#include <signal.h>

#include <cmath>

#include <gtest/gtest.h>

#include "server/store/store_error.h"
#include "tests/store/store_test_support.h"
#include "tests/support/refusal.h"

namespace foid::store {
namespace {

using test_support::Refusal;
using test_support::RefusalOf;
using testing::DesignJob;
using testing::ForkedChild;
using testing::TempDirectory;

class JobStoreTest : public ::testing::Test {
 protected:
  JobStoreTest() : path_(directory_.File("jobs.sqlite")), store_(JobStore::Open(path_)) {}

  std::string SubmitDesign(const std::string& request_id, int units = 1) {
    return store_.jobs().Submit(DesignJob(request_id, units)).job.id;
  }
  JobState StateOf(const std::string& job_id) { return store_.jobs().Find(job_id)->state; }

  TempDirectory directory_;
  std::string path_;
  JobStore store_;
};

TEST_F(JobStoreTest, TheFirstAdoptedDaemonIdIsKeptForGoodAndOnDisk) {
  EXPECT_EQ(store_.daemon_id().Adopt("host-a-00000001"), "host-a-00000001");
  EXPECT_EQ(store_.daemon_id().Adopt("host-b-00000002"), "host-a-00000001");
  EXPECT_EQ(JobStore::Open(path_).daemon_id().Adopt("host-c-00000003"), "host-a-00000001");
}

// A part handed out before its JobStore moved still reads and writes the same connection
// (the scheduler and the HTTP front keep theirs in members that move).
TEST_F(JobStoreTest, APartOutlivesAMoveOfItsStore) {
  StoredJobs jobs = store_.jobs();
  const std::string id = jobs.Submit(DesignJob("before", 2)).job.id;
  JobStore moved = std::move(store_);
  EXPECT_EQ(jobs.Find(id)->units_total, 2);
  EXPECT_EQ(jobs.Submit(DesignJob("after")).duplicate, false);
  EXPECT_EQ(moved.jobs().Count({}), 2);
}

TEST_F(JobStoreTest, SubmitThenFindRoundTrips) {
  NewJob job = DesignJob("request-1", 2);
  job.client_id = "client-7";
  job.power_bound_min = 1.0;
  job.power_bound_max = 170.0;
  job.objective = "min-power";
  const SubmitOutcome outcome = store_.jobs().Submit(job);
  EXPECT_FALSE(outcome.duplicate);
  const JobRecord& submitted = outcome.job;
  EXPECT_EQ(submitted.id.size(), 16u);
  EXPECT_EQ(submitted.id.find_first_not_of("0123456789abcdef"), std::string::npos) << submitted.id;

  const std::optional<JobRecord> found = store_.jobs().Find(submitted.id);
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->id, submitted.id);
  EXPECT_EQ(found->request_id, "request-1");
  EXPECT_EQ(found->client_id, "client-7");
  EXPECT_EQ(found->kind, JobKind::kDesign);
  EXPECT_EQ(found->state, JobState::kQueued);
  EXPECT_EQ(found->spec_json, job.spec_json);
  EXPECT_EQ(found->result_json, "");
  EXPECT_EQ(found->error_json, "");
  EXPECT_EQ(found->message, "");
  EXPECT_EQ(found->progress, 0.0);
  const double now =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  EXPECT_NEAR(found->created_at, now, 60.0);
  EXPECT_EQ(found->created_at, submitted.created_at);
  EXPECT_EQ(found->started_at, std::nullopt);
  EXPECT_EQ(found->finished_at, std::nullopt);
  EXPECT_EQ(found->attempts, 0);
  EXPECT_EQ(found->alpha, 0.9);
  EXPECT_EQ(found->objective, "min-power");
  EXPECT_EQ(found->power_bound_min, 1.0);
  EXPECT_EQ(found->power_bound_max, 170.0);
  EXPECT_EQ(found->time_limit_s, 60.0);
  EXPECT_EQ(found->units_total, 2);
  EXPECT_EQ(found->units_done, 0);

  const std::vector<UnitRecord> units = store_.units().OfJob(submitted.id);
  ASSERT_EQ(units.size(), 2u);
  for (int index = 0; index < 2; ++index) {
    EXPECT_EQ(units[index].job_id, submitted.id);
    EXPECT_EQ(units[index].index, index);
    EXPECT_EQ(units[index].payload_json, job.units[index]);
    EXPECT_EQ(units[index].state, JobState::kQueued);
    EXPECT_EQ(units[index].result_json, "");
    EXPECT_EQ(units[index].attempts, 0);
  }
  EXPECT_EQ(store_.jobs().Find("0123456789abcdef"), std::nullopt);
}

// A kind this foidd does not know (written by hand, or by a newer foidd) is refused when read,
// naming the column, rather than handed on as some other kind.
TEST_F(JobStoreTest, AStoredKindThatIsNoJobKindIsRefused) {
  const std::string id = SubmitDesign("a");
  SqliteDatabase::Open(path_).Execute("UPDATE jobs SET kind = 'Design' WHERE id = '" + id + "'");
  try {
    store_.jobs().Find(id);
    FAIL() << "a job of kind \"Design\" was read";
  } catch (const StoreError& error) {
    EXPECT_STREQ(error.what(), "jobs.kind: stored value \"Design\" is not a JobKind");
  }
}

TEST_F(JobStoreTest, JobsWithoutOptionalFieldsStoreNulls) {
  NewJob job = DesignJob("request-1");
  job.kind = JobKind::kSimulate;
  job.alpha.reset();
  job.objective = "";
  job.power_bound_min.reset();
  job.power_bound_max.reset();
  const JobRecord stored = *store_.jobs().Find(store_.jobs().Submit(job).job.id);
  EXPECT_EQ(stored.alpha, std::nullopt);
  EXPECT_EQ(stored.objective, "");
  EXPECT_EQ(stored.power_bound_min, std::nullopt);
  EXPECT_EQ(stored.power_bound_max, std::nullopt);
}

TEST_F(JobStoreTest, ASinglePowerBoundIsStoredAsARange) {
  NewJob job = DesignJob("request-1");
  job.power_bound_min.reset();
  job.power_bound_max = 500.0;
  const JobRecord stored = store_.jobs().Submit(job).job;
  EXPECT_EQ(stored.power_bound_min, 500.0);
  EXPECT_EQ(stored.power_bound_max, 500.0);
}

TEST_F(JobStoreTest, DuplicateRequestIdReturnsTheOriginal) {
  const JobRecord original = store_.jobs().Submit(DesignJob("request-1", 2)).job;
  NewJob again = DesignJob("request-1", 5);
  again.spec_json = R"({"kind":"design","other":true})";
  const SubmitOutcome outcome = store_.jobs().Submit(again);
  EXPECT_TRUE(outcome.duplicate);
  EXPECT_EQ(outcome.job.id, original.id);
  EXPECT_EQ(outcome.job.spec_json, original.spec_json);
  EXPECT_EQ(outcome.job.units_total, 2);
  EXPECT_EQ(store_.jobs().Count({}), 1);
  EXPECT_EQ(store_.units().OfJob(original.id).size(), 2u);
  // Still a duplicate after the original has run.
  store_.jobs().Finish(original.id, JobState::kDone, R"({"ok":1})", "");
  EXPECT_TRUE(store_.jobs().Submit(again).duplicate);
}

TEST_F(JobStoreTest, RejectsInvalidJobsAndWritesNothing) {
  const auto refusal = [&](const NewJob& job) { return RefusalOf([&] { store_.jobs().Submit(job); }); };
  EXPECT_EQ(refusal(DesignJob("request-1", 0)),
            (Refusal{"NewJob.units", "must hold at least one unit payload (got 0)"}));
  EXPECT_EQ(refusal(DesignJob("", 1)), (Refusal{"NewJob.request_id", "must not be empty"}));
  NewJob reversed = DesignJob("request-2");
  reversed.power_bound_min = 10.0;
  reversed.power_bound_max = 1.0;
  EXPECT_EQ(refusal(reversed),
            (Refusal{"NewJob.power_bound_min", "must not exceed power_bound_max (got 10 > 1)"}));
  NewJob not_a_number = DesignJob("request-3");
  not_a_number.alpha = std::nan("");
  EXPECT_EQ(refusal(not_a_number), (Refusal{"NewJob.alpha", "must be a finite number (got nan)"}));
  NewJob negative_limit = DesignJob("request-4");
  negative_limit.time_limit_s = -1;
  EXPECT_EQ(refusal(negative_limit), (Refusal{"NewJob.time_limit_s", "must be >= 0 (got -1)"}));
  EXPECT_EQ(store_.jobs().Count({}), 0);
}

TEST_F(JobStoreTest, FinishIsTerminalOnce) {
  const std::string job_id = SubmitDesign("a", 1);
  store_.units().ClaimNext();
  EXPECT_TRUE(store_.jobs().Finish(job_id, JobState::kDone, R"({"result":1})", ""));
  const JobRecord done = *store_.jobs().Find(job_id);
  EXPECT_EQ(done.state, JobState::kDone);
  EXPECT_EQ(done.result_json, R"({"result":1})");
  EXPECT_EQ(done.error_json, "");
  EXPECT_EQ(done.progress, 1.0);
  ASSERT_TRUE(done.finished_at.has_value());
  EXPECT_GE(*done.finished_at, *done.started_at);

  EXPECT_FALSE(store_.jobs().Finish(job_id, JobState::kFailed, "", R"({"field":"f","rule":"r"})"));
  const JobRecord after = *store_.jobs().Find(job_id);
  EXPECT_EQ(after.state, JobState::kDone);
  EXPECT_EQ(after.result_json, done.result_json);
  EXPECT_EQ(after.error_json, "");
  EXPECT_EQ(after.finished_at, done.finished_at);

  EXPECT_EQ(RefusalOf([&] { store_.jobs().Finish(job_id, JobState::kRunning, "", ""); }),
            (Refusal{"final_state", "must be done, failed or cancelled (got running)"}));
  EXPECT_EQ(RefusalOf([&] { store_.jobs().Finish("no-such-job", JobState::kDone, "", ""); }),
            (Refusal{"job_id", "no job \"no-such-job\""}));
}

TEST_F(JobStoreTest, FinishRemovesTheUnits) {
  const std::string job_id = SubmitDesign("a", 3);
  store_.units().ClaimNext();
  store_.units().ClaimNext();
  store_.units().Complete(job_id, 0, R"({"r":0})");
  EXPECT_TRUE(
      store_.jobs().Finish(job_id, JobState::kFailed, "", R"({"field":"design","rule":"infeasible"})"));
  // Done, running and queued alike: a finished job is its row and its result.
  EXPECT_TRUE(store_.units().OfJob(job_id).empty());
  const JobRecord failed = *store_.jobs().Find(job_id);
  EXPECT_EQ(failed.state, JobState::kFailed);
  EXPECT_EQ(failed.error_json, R"({"field":"design","rule":"infeasible"})");
  EXPECT_NEAR(failed.progress, 1.0 / 3.0, 1e-15);  // progress stays where it was
  // The worker still running unit 1 reports late, or dies: ignored. A unit the job never had
  // is still a caller's mistake.
  EXPECT_FALSE(store_.units().Complete(job_id, 1, "{}"));
  store_.units().Requeue(job_id, 1);
  EXPECT_TRUE(store_.units().OfJob(job_id).empty());
  EXPECT_EQ(store_.jobs().Find(job_id)->units_done, 1);
  EXPECT_EQ(RefusalOf([&] { store_.units().Complete(job_id, 3, "{}"); }),
            (Refusal{"job_id", "no unit 3 of job \"" + job_id + "\""}));
  EXPECT_EQ(RefusalOf([&] { store_.units().Requeue(job_id, -1); }),
            (Refusal{"job_id", "no unit -1 of job \"" + job_id + "\""}));
  EXPECT_EQ(store_.units().ClaimNext(), std::nullopt);
}

TEST_F(JobStoreTest, TheLastUnitsEndFinishesItsJobInOneStep) {
  const std::string single = SubmitDesign("single", 1);
  const std::string triple = SubmitDesign("triple", 3);
  for (int claim = 0; claim < 4; ++claim) store_.units().ClaimNext();
  ASSERT_TRUE(store_.jobs().FinishWithLastUnit(single, 0, JobState::kDone, R"({"r":"single"})", ""));
  const JobRecord done = *store_.jobs().Find(single);
  EXPECT_EQ(done.state, JobState::kDone);
  EXPECT_EQ(done.result_json, R"({"r":"single"})");
  EXPECT_EQ(done.units_done, 1);
  EXPECT_EQ(done.progress, 1.0);
  ASSERT_TRUE(done.finished_at.has_value());
  EXPECT_TRUE(store_.units().OfJob(single).empty());
  // Written once: a second report of the same unit changes nothing.
  EXPECT_FALSE(store_.jobs().FinishWithLastUnit(single, 0, JobState::kFailed, "", "{}"));
  EXPECT_EQ(store_.jobs().Find(single)->result_json, done.result_json);

  // Of three units, only the end of the last unfinished one finishes the job; before that
  // nothing is written (the caller records the unit by Complete).
  EXPECT_FALSE(store_.jobs().FinishWithLastUnit(triple, 1, JobState::kDone, "{}", ""));
  store_.units().Complete(triple, 0, R"({"r":0})");
  EXPECT_FALSE(store_.jobs().FinishWithLastUnit(triple, 1, JobState::kDone, "{}", ""));
  EXPECT_EQ(store_.jobs().Find(triple)->units_done, 1);
  store_.units().Complete(triple, 2, R"({"r":2})");
  EXPECT_FALSE(store_.jobs().FinishWithLastUnit(triple, 2, JobState::kDone, "{}", ""))
      << "unit 2 is done already, unit 1 still runs";
  ASSERT_TRUE(store_.jobs().FinishWithLastUnit(triple, 1, JobState::kFailed, R"({"r":"failed"})",
                                               R"({"field":"f","rule":"r"})"));
  const JobRecord failed = *store_.jobs().Find(triple);
  EXPECT_EQ(failed.state, JobState::kFailed);
  EXPECT_EQ(failed.units_done, 3);
  EXPECT_EQ(failed.error_json, R"({"field":"f","rule":"r"})");
  EXPECT_TRUE(store_.units().OfJob(triple).empty()) << "the outputs of units 0 and 2 go with them";

  // A job that ended otherwise (cancelled while its last unit ran) keeps its end.
  const std::string cancelled = SubmitDesign("cancelled", 1);
  store_.units().ClaimNext();
  store_.jobs().Cancel(cancelled);
  EXPECT_FALSE(store_.jobs().FinishWithLastUnit(cancelled, 0, JobState::kDone, "{}", ""));
  EXPECT_EQ(StateOf(cancelled), JobState::kCancelled);
  // A unit not yet claimed, an unknown unit or job: nothing to finish.
  const std::string queued = SubmitDesign("queued", 1);
  EXPECT_FALSE(store_.jobs().FinishWithLastUnit(queued, 0, JobState::kDone, "{}", ""));
  EXPECT_EQ(StateOf(queued), JobState::kQueued);
  EXPECT_FALSE(store_.jobs().FinishWithLastUnit(queued, 7, JobState::kDone, "{}", ""));
  EXPECT_FALSE(store_.jobs().FinishWithLastUnit("no-such-job", 0, JobState::kDone, "{}", ""));
  EXPECT_EQ(RefusalOf([&] { store_.jobs().FinishWithLastUnit(queued, 0, JobState::kRunning, "", ""); }),
            (Refusal{"final_state", "must be done, failed or cancelled (got running)"}));
}

TEST_F(JobStoreTest, CancelQueuedRunningTerminalAndUnknown) {
  const std::string queued = SubmitDesign("queued", 2);
  const std::string running = SubmitDesign("running", 1);
  const std::string done = SubmitDesign("done", 1);
  // Claim queued's units first: FIFO. Then cancel a fresh one for the queued case.
  store_.units().ClaimNext();
  store_.units().ClaimNext();
  store_.units().ClaimNext();
  store_.units().ClaimNext();
  store_.units().Complete(done, 0, "{}");
  store_.jobs().Finish(done, JobState::kDone, "{}", "");
  const std::string fresh = SubmitDesign("fresh", 1);

  EXPECT_EQ(store_.jobs().Cancel(fresh), JobState::kCancelled);
  EXPECT_EQ(store_.jobs().Cancel(running), JobState::kCancelled);
  EXPECT_EQ(store_.jobs().Cancel(done), JobState::kDone);
  EXPECT_EQ(store_.jobs().Cancel("0000000000000000"), std::nullopt);

  const JobRecord cancelled = *store_.jobs().Find(running);
  EXPECT_EQ(cancelled.state, JobState::kCancelled);
  EXPECT_EQ(cancelled.error_json, R"({"field":"job","rule":"cancelled by request"})");
  EXPECT_TRUE(cancelled.finished_at.has_value());
  EXPECT_TRUE(store_.units().OfJob(running).empty());
  EXPECT_TRUE(store_.units().OfJob(fresh).empty());
  EXPECT_EQ(store_.jobs().Find(done)->error_json, "");
  // Cancelling twice is harmless and keeps the first outcome.
  const double finished_at = *cancelled.finished_at;
  EXPECT_EQ(store_.jobs().Cancel(running), JobState::kCancelled);
  EXPECT_EQ(store_.jobs().Find(running)->finished_at, finished_at);
  EXPECT_EQ(StateOf(queued), JobState::kRunning);
}

TEST_F(JobStoreTest, RequeueInterruptedAfterReopening) {
  const std::string first = SubmitDesign("first", 2);
  const std::string second = SubmitDesign("second", 1);
  store_.units().ClaimNext();  // first/0
  store_.units().ClaimNext();  // first/1
  store_.units().Complete(first, 1, R"({"r":1})");
  const double started_at = *store_.jobs().Find(first)->started_at;
  store_ = JobStore::Open(directory_.File("unrelated.sqlite"));  // drops the connection, no Finish

  JobStore reopened = JobStore::Open(path_);
  EXPECT_EQ(reopened.jobs().Find(first)->state, JobState::kRunning);  // what the dead daemon left
  EXPECT_EQ(reopened.jobs().RequeueInterrupted(), 1);
  const JobRecord requeued = *reopened.jobs().Find(first);
  EXPECT_EQ(requeued.state, JobState::kQueued);
  EXPECT_EQ(requeued.units_done, 1);
  const std::vector<UnitRecord> units = reopened.units().OfJob(first);
  EXPECT_EQ(units[0].state, JobState::kQueued);
  EXPECT_EQ(units[0].attempts, 1);
  EXPECT_EQ(units[1].state, JobState::kDone);  // finished work is kept
  EXPECT_EQ(reopened.jobs().Find(second)->state, JobState::kQueued);

  const UnitRecord again = *reopened.units().ClaimNext();
  EXPECT_EQ(again.job_id, first);
  EXPECT_EQ(again.index, 0);
  EXPECT_EQ(again.attempts, 2);
  const JobRecord restarted = *reopened.jobs().Find(first);
  EXPECT_EQ(restarted.attempts, 2);
  EXPECT_EQ(restarted.started_at, started_at);
  EXPECT_TRUE(reopened.units().Complete(first, 0, R"({"r":0})"));
  EXPECT_EQ(reopened.jobs().RequeueInterrupted(), 1);  // first is running again
}

// A real crash: a child process claims a unit and is killed with SIGKILL mid-job.
TEST_F(JobStoreTest, RequeueInterruptedAfterAKilledProcess) {
  const std::string job_id = SubmitDesign("a", 1);
  ForkedChild child([&](auto) {
    JobStore own = JobStore::Open(path_);
    own.units().ClaimNext();
    raise(SIGKILL);
    return 1;
  });
  const int status = child.Wait();
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  JobStore reopened = JobStore::Open(path_);
  EXPECT_EQ(reopened.jobs().Find(job_id)->state, JobState::kRunning);
  EXPECT_EQ(reopened.jobs().RequeueInterrupted(), 1);
  EXPECT_EQ(reopened.units().ClaimNext()->attempts, 2);
}

TEST_F(JobStoreTest, RequeueInterruptedSkipsAJobWhoseRowRefusesTheUpdate) {
  const std::string refusing = SubmitDesign("refusing", 1);
  const std::string other = SubmitDesign("other", 1);
  store_.units().ClaimNext();
  store_.units().ClaimNext();
  SqliteDatabase::Open(path_).Execute(
      "CREATE TRIGGER refuse BEFORE UPDATE ON jobs WHEN OLD.id = '" + refusing +
      "' BEGIN SELECT RAISE(ABORT, 'refused'); END;");
  EXPECT_THROW(store_.jobs().RequeueInterrupted(), StoreError);  // all or nothing without `refused`
  std::vector<std::string> refused;
  EXPECT_EQ(store_.jobs().RequeueInterrupted(&refused), 1);
  ASSERT_EQ(refused.size(), 1u);
  EXPECT_EQ(refused[0].rfind(refusing + ": ", 0), 0u) << refused[0];
  EXPECT_NE(refused[0].find("refused"), std::string::npos) << refused[0];
  EXPECT_EQ(StateOf(other), JobState::kQueued);
  EXPECT_EQ(StateOf(refusing), JobState::kRunning);
  // The refusing job's unit stayed with its job (its transaction was rolled back whole).
  EXPECT_EQ(store_.units().OfJob(refusing)[0].state, JobState::kRunning);
  EXPECT_EQ(store_.units().ClaimNext()->job_id, other);
}

TEST_F(JobStoreTest, JobsAwaitingFinishAfterACrashBeforeFinish) {
  const std::string finished = SubmitDesign("finished", 1);
  const std::string pending = SubmitDesign("pending", 1);
  const std::string waiting = SubmitDesign("waiting", 1);
  store_.units().ClaimNext();
  store_.units().ClaimNext();
  store_.units().Complete(finished, 0, "{}");
  store_.jobs().Finish(finished, JobState::kDone, "{}", "");
  EXPECT_TRUE(store_.units().Complete(pending, 0, R"({"r":0})"));
  // The daemon dies here, before Finish(pending).
  EXPECT_EQ(store_.jobs().RequeueInterrupted(), 1);
  EXPECT_EQ(store_.jobs().AwaitingFinish(), std::vector<std::string>{pending});
  EXPECT_EQ(store_.units().ClaimNext()->job_id, waiting);
  EXPECT_EQ(store_.units().ClaimNext(), std::nullopt);
}

TEST_F(JobStoreTest, SetMessageAndCounts) {
  const std::string a = SubmitDesign("a");
  const std::string b = SubmitDesign("b");
  const std::string c = SubmitDesign("c");
  SubmitDesign("d");
  SubmitDesign("e");
  store_.jobs().SetMessage(a, "solving design 1 of 3");
  EXPECT_EQ(store_.jobs().Find(a)->message, "solving design 1 of 3");
  EXPECT_EQ(RefusalOf([&] { store_.jobs().SetMessage("no-such-job", "x"); }),
            (Refusal{"job_id", "no job \"no-such-job\""}));
  store_.units().ClaimNext();  // a
  store_.units().ClaimNext();  // b
  store_.jobs().Finish(b, JobState::kFailed, "", "{}");
  store_.jobs().Cancel(c);
  const StateCounts counts = store_.jobs().Counts();
  EXPECT_EQ(counts.queued, 2);
  EXPECT_EQ(counts.running, 1);
  EXPECT_EQ(counts.done, 0);
  EXPECT_EQ(counts.failed, 1);
  EXPECT_EQ(counts.cancelled, 1);
}

// The counts come from a table the triggers keep (schema version 5); a GROUP BY over the jobs
// themselves, on a connection of its own, is the independent count they must equal after every
// kind of state change: submit (and a duplicate submit), claim, complete, fail, cancel, and a
// crash's re-queue.
TEST_F(JobStoreTest, CountsEqualARecountAfterEveryKindOfChange) {
  SqliteDatabase database = SqliteDatabase::Open(path_);
  const auto expect_recount = [&](const char* after) {
    StateCounts recount;
    Statement select(database, "SELECT state, count(*) FROM jobs GROUP BY state");
    while (select.Step()) {
      int* slot[] = {&recount.queued, &recount.running, &recount.done, &recount.failed,
                     &recount.cancelled};
      *slot[select.ColumnInt(0)] = select.ColumnInt(1);
    }
    const StateCounts counts = store_.jobs().Counts();
    EXPECT_EQ(counts.queued, recount.queued) << after;
    EXPECT_EQ(counts.running, recount.running) << after;
    EXPECT_EQ(counts.done, recount.done) << after;
    EXPECT_EQ(counts.failed, recount.failed) << after;
    EXPECT_EQ(counts.cancelled, recount.cancelled) << after;
  };
  expect_recount("an empty store");
  std::vector<std::string> jobs;
  for (int i = 0; i < 6; ++i) jobs.push_back(SubmitDesign("r" + std::to_string(i), 2));
  SubmitDesign("r0", 2);  // a duplicate: no new row
  expect_recount("submits");
  const std::optional<UnitRecord> first = store_.units().ClaimNext();
  ASSERT_TRUE(first.has_value());
  expect_recount("a claim");
  store_.units().Complete(first->job_id, first->index, R"({"u":0})");
  const std::optional<UnitRecord> second = store_.units().ClaimNext();
  ASSERT_TRUE(second.has_value());
  store_.units().Complete(second->job_id, second->index, R"({"u":1})");
  ASSERT_TRUE(store_.jobs().Finish(first->job_id, JobState::kDone, R"({"r":1})", ""));
  expect_recount("a finish");
  store_.units().ClaimNext();
  store_.jobs().Finish(jobs[1], JobState::kFailed, "", R"({"field":"x","rule":"y"})");
  store_.jobs().Cancel(jobs[2]);
  store_.jobs().Cancel(jobs[2]);  // already ended: no change
  expect_recount("a failure and a cancel");
  store_.units().ClaimNext();
  store_.units().ClaimNext();
  ASSERT_GT(store_.jobs().Counts().running, 0);
  EXPECT_GT(JobStore::Open(path_).jobs().RequeueInterrupted(), 0);  // as a restart after a crash does
  expect_recount("a re-queue of interrupted jobs");
  EXPECT_EQ(store_.jobs().Counts().running, 0);
}

}  // namespace
}  // namespace foid::store
