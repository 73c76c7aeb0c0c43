// Several JobStore connections on one file: threads of one process, and processes.
#include <signal.h>

#include <exception>
#include <set>
#include <thread>

#include <gtest/gtest.h>

#include "server/store/job_store.h"
#include "tests/store/store_test_support.h"

namespace foid::store {
namespace {

using testing::DesignJob;
using testing::ForkedChild;
using testing::TempDirectory;

// Runs `work(thread_index)` on two threads at once and rethrows the first failure.
template <typename Work>
void OnTwoThreads(Work work) {
  std::exception_ptr failures[2];
  std::thread threads[2];
  for (int thread = 0; thread < 2; ++thread) {
    threads[thread] = std::thread([&, thread] {
      try {
        work(thread);
      } catch (...) {
        failures[thread] = std::current_exception();
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  for (const std::exception_ptr& failure : failures) {
    if (failure) std::rethrow_exception(failure);
  }
}

// Both threads open a new file at the same moment (both race to migrate it) and then submit
// as fast as they can: the busy timeout must absorb every collision.
TEST(JobStoreConcurrency, TwoConnectionsSubmitConcurrently) {
  TempDirectory directory;
  const std::string path = directory.File("jobs.sqlite");
  constexpr int kJobsPerThread = 100;
  std::vector<std::string> ids[2];
  ASSERT_NO_THROW(OnTwoThreads([&](int thread) {
    JobStore store = JobStore::Open(path);
    for (int job = 0; job < kJobsPerThread; ++job) {
      const SubmitOutcome outcome =
          store.jobs().Submit(DesignJob("t" + std::to_string(thread) + "-" + std::to_string(job), 2));
      EXPECT_FALSE(outcome.duplicate);
      ids[thread].push_back(outcome.job.id);
    }
  }));
  JobStore store = JobStore::Open(path);
  EXPECT_EQ(store.jobs().Count({}), 2 * kJobsPerThread);
  std::set<std::string> unique(ids[0].begin(), ids[0].end());
  unique.insert(ids[1].begin(), ids[1].end());
  EXPECT_EQ(unique.size(), 2u * kJobsPerThread);
}

TEST(JobStoreConcurrency, ARequestIdRaceStoresOneJob) {
  TempDirectory directory;
  const std::string path = directory.File("jobs.sqlite");
  JobStore::Open(path);
  constexpr int kRequests = 50;
  std::vector<SubmitOutcome> outcomes[2];
  ASSERT_NO_THROW(OnTwoThreads([&](int thread) {
    JobStore store = JobStore::Open(path);
    for (int request = 0; request < kRequests; ++request) {
      outcomes[thread].push_back(store.jobs().Submit(DesignJob("same-" + std::to_string(request))));
    }
  }));
  for (int request = 0; request < kRequests; ++request) {
    EXPECT_EQ(outcomes[0][request].job.id, outcomes[1][request].job.id);
    EXPECT_NE(outcomes[0][request].duplicate, outcomes[1][request].duplicate);
  }
  EXPECT_EQ(JobStore::Open(path).jobs().Count({}), kRequests);
}

// Two schedulers claiming from one queue: every unit is handed out exactly once.
TEST(JobStoreConcurrency, EveryUnitIsClaimedOnce) {
  TempDirectory directory;
  const std::string path = directory.File("jobs.sqlite");
  {
    JobStore store = JobStore::Open(path);
    for (int job = 0; job < 20; ++job) store.jobs().Submit(DesignJob("job-" + std::to_string(job), 3));
  }
  std::vector<std::pair<std::string, int>> claimed[2];
  int last_units[2] = {0, 0};
  ASSERT_NO_THROW(OnTwoThreads([&](int thread) {
    JobStore store = JobStore::Open(path);
    while (const std::optional<UnitRecord> unit = store.units().ClaimNext()) {
      claimed[thread].emplace_back(unit->job_id, unit->index);
      if (store.units().Complete(unit->job_id, unit->index, "{}")) {
        ++last_units[thread];
        store.jobs().Finish(unit->job_id, JobState::kDone, "{}", "");
      }
    }
  }));
  std::set<std::pair<std::string, int>> unique(claimed[0].begin(), claimed[0].end());
  unique.insert(claimed[1].begin(), claimed[1].end());
  EXPECT_EQ(claimed[0].size() + claimed[1].size(), 60u);
  EXPECT_EQ(unique.size(), 60u);
  EXPECT_EQ(last_units[0] + last_units[1], 20);  // one "last unit" per job
  EXPECT_EQ(JobStore::Open(path).jobs().Counts().done, 20);
}

// A process that is killed the moment Submit returns has still stored the job.
TEST(JobStoreConcurrency, ASubmittedJobSurvivesItsProcess) {
  TempDirectory directory;
  const std::string path = directory.File("jobs.sqlite");
  ForkedChild child([&](auto report) {
    JobStore store = JobStore::Open(path);
    report(store.jobs().Submit(DesignJob("durable", 2)).job.id);
    raise(SIGKILL);
    return 1;
  });
  const std::string id = child.Read(16);
  ASSERT_EQ(id.size(), 16u);
  const int status = child.Wait();
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  JobStore fresh = JobStore::Open(path);
  const std::optional<JobRecord> job = fresh.jobs().Find(id);
  ASSERT_TRUE(job.has_value());
  EXPECT_EQ(job->request_id, "durable");
  EXPECT_EQ(fresh.units().OfJob(id).size(), 2u);
}

TEST(JobStoreConcurrency, AnotherConnectionSeesASubmitAtOnce) {
  TempDirectory directory;
  const std::string path = directory.File("jobs.sqlite");
  JobStore writer = JobStore::Open(path);
  JobStore reader = JobStore::Open(path);
  const std::string id = writer.jobs().Submit(DesignJob("seen")).job.id;
  ASSERT_TRUE(reader.jobs().Find(id).has_value());
  EXPECT_EQ(reader.units().ClaimNext()->job_id, id);
  EXPECT_EQ(writer.jobs().Find(id)->state, JobState::kRunning);
}

}  // namespace
}  // namespace foid::store
