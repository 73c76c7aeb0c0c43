#include "server/worker/worker_pool.h"

#include <signal.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/worker/process_probe.h"
#include "tests/worker/worker_tasks.h"

namespace foid::server {
namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;
using testing::DesignTask;
using testing::ExperimentTask;
using testing::LongTask;
using testing::ProcessIsGone;

constexpr auto kGenerous = testing::kGenerousTimeout;

// Collects outcomes from the slot threads.
class Outcomes {
 public:
  std::function<void(TaskOutcome)> Sink() {
    return [this](TaskOutcome outcome) {
      {
        std::lock_guard lock(mutex_);
        outcomes_.push_back(std::move(outcome));
      }
      arrived_.notify_all();
    };
  }
  // Waits for `count` outcomes in all; throws if they do not come in time.
  std::vector<TaskOutcome> WaitFor(std::size_t count, Clock::duration timeout = kGenerous) {
    std::unique_lock lock(mutex_);
    if (!arrived_.wait_for(lock, timeout, [&] { return outcomes_.size() >= count; }))
      throw std::runtime_error("only " + std::to_string(outcomes_.size()) + " of " +
                               std::to_string(count) + " outcomes arrived");
    return outcomes_;
  }
  std::size_t size() const {
    std::lock_guard lock(mutex_);
    return outcomes_.size();
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable arrived_;
  std::vector<TaskOutcome> outcomes_;
};

WorkerPoolOptions Options(int workers, std::size_t memory_limit_mib = 0) {
  return {workers, FOID_WORKER, memory_limit_mib};
}

WorkerTask Task(std::string job_id, std::string payload,
                Clock::time_point deadline = Clock::time_point::max(), int unit_index = 0) {
  return {std::move(job_id), unit_index, std::move(payload), deadline};
}

// Waits until every slot has a live worker (they start with their threads).
void WaitForWorkers(const WorkerPool& pool) {
  const auto give_up = Clock::now() + std::chrono::seconds(30);
  while (static_cast<int>(pool.worker_pids().size()) < pool.workers() && Clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

// A completed task whose result frame carries an output (a design's is "done").
void ExpectDone(const TaskOutcome& outcome) {
  ASSERT_EQ(outcome.kind, TaskOutcomeKind::kCompleted) << outcome.detail;
  const json result = json::parse(outcome.result_json);
  ASSERT_TRUE(result.contains("output")) << result.value("error", json()).dump();
  if (result["output"].contains("status")) {
    EXPECT_EQ(result["output"]["status"], "done");
  }
}

// The `count`-th task of the test, a design started once a slot is idle, completes.
void ExpectTheSlotRecovers(WorkerPool& pool, Outcomes& outcomes, std::size_t count) {
  ASSERT_TRUE(pool.WaitForIdleSlot(kGenerous));
  pool.Start(Task("after", DesignTask()));
  ExpectDone(outcomes.WaitFor(count).at(count - 1));
}

// Waits until no slot is busy: a slot turns idle just after its on_outcome call returns.
void WaitUntilAllIdle(const WorkerPool& pool) {
  const auto give_up = Clock::now() + std::chrono::seconds(30);
  while (pool.busy() > 0 && Clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_EQ(pool.busy(), 0);
}

// Two workers run two tasks at once: a design finishes while the other worker is still busy
// with a task that outlasts the test. One worker could not start the design at all. (How much
// faster two workers are is measured by bench/run_service_bench.sh, never asserted here.)
TEST(WorkerPool, TwoWorkersRunTwoTasksAtOnce) {
  Outcomes outcomes;
  WorkerPool pool(Options(2), outcomes.Sink());
  pool.Start(Task("long", LongTask()));
  ASSERT_TRUE(pool.WaitForIdleSlot(std::chrono::milliseconds(0)));
  pool.Start(Task("design", DesignTask()));
  const TaskOutcome first = outcomes.WaitFor(1).at(0);
  EXPECT_EQ(first.task.job_id, "design");
  ExpectDone(first);
  EXPECT_EQ(outcomes.size(), 1u);  // the long task is still running beside it
  pool.CancelJob("long");
  EXPECT_EQ(outcomes.WaitFor(2).at(1).kind, TaskOutcomeKind::kCancelled);

  WorkerPool single(Options(1), outcomes.Sink());
  single.Start(Task("long", LongTask()));
  EXPECT_FALSE(single.WaitForIdleSlot(std::chrono::milliseconds(0)));
  EXPECT_THROW(single.Start(Task("design", DesignTask())), std::logic_error);
}

TEST(WorkerPool, SlotIsIdleWhenItsOutcomeArrives) {
  // The scheduler dispatches the next unit when an outcome wakes it: the slot must be free.
  Outcomes outcomes;
  WorkerPool* pool_seen_by_callback = nullptr;
  std::atomic<bool> idle_at_outcome{false};
  WorkerPool pool(Options(1), [&](TaskOutcome outcome) {
    idle_at_outcome = pool_seen_by_callback->WaitForIdleSlot(std::chrono::milliseconds(0));
    outcomes.Sink()(std::move(outcome));
  });
  pool_seen_by_callback = &pool;
  pool.Start(Task("first", DesignTask()));
  ExpectDone(outcomes.WaitFor(1).at(0));
  EXPECT_TRUE(idle_at_outcome);
}

TEST(WorkerPool, TimeLimitThenTheSlotWorksAgain) {
  Outcomes outcomes;
  WorkerPool pool(Options(1), outcomes.Sink());
  pool.Start(Task("slow", LongTask(), Clock::now() + std::chrono::milliseconds(300)));
  const TaskOutcome timed_out = outcomes.WaitFor(1).at(0);
  EXPECT_EQ(timed_out.kind, TaskOutcomeKind::kTimedOut);
  EXPECT_EQ(timed_out.detail, "exceeded the time limit");
  EXPECT_EQ(timed_out.task.job_id, "slow");
  ExpectTheSlotRecovers(pool, outcomes, 2);
}

TEST(WorkerPool, SigkillOfAWorkerIsACrashAndTheSlotRecovers) {
  Outcomes outcomes;
  WorkerPool pool(Options(1), outcomes.Sink());
  WaitForWorkers(pool);
  pool.Start(Task("victim", LongTask(), Clock::time_point::max(), 7));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const std::vector<pid_t> pids = pool.worker_pids();
  ASSERT_EQ(pids.size(), 1u);
  ASSERT_EQ(kill(pids[0], SIGKILL), 0);
  const TaskOutcome crashed = outcomes.WaitFor(1).at(0);
  EXPECT_EQ(crashed.kind, TaskOutcomeKind::kCrashed);
  EXPECT_EQ(crashed.detail, "worker killed by SIGKILL");
  EXPECT_EQ(crashed.task.unit_index, 7);
  EXPECT_TRUE(ProcessIsGone(pids[0]));
  ExpectTheSlotRecovers(pool, outcomes, 2);
}

TEST(WorkerPool, CancelJobKillsOnlyThatJobsUnits) {
  Outcomes outcomes;
  WorkerPool pool(Options(2), outcomes.Sink());
  pool.Start(Task("cancel-me", LongTask()));
  pool.Start(Task("keep-me", ExperimentTask(4)));
  EXPECT_EQ(pool.busy(), 2);
  EXPECT_FALSE(pool.WaitForIdleSlot(std::chrono::milliseconds(0)));
  EXPECT_THROW(pool.Start(Task("no-room", DesignTask())), std::logic_error);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  pool.CancelJob("cancel-me");
  pool.CancelJob("no-such-job");
  const std::vector<TaskOutcome> done = outcomes.WaitFor(2);
  for (const TaskOutcome& outcome : done) {
    if (outcome.task.job_id == "cancel-me") {
      EXPECT_EQ(outcome.kind, TaskOutcomeKind::kCancelled);
      EXPECT_EQ(outcome.detail, "cancelled");
    } else {
      ExpectDone(outcome);
    }
  }
  // The cancelled slot runs the next task normally.
  WaitUntilAllIdle(pool);
  pool.Start(Task("cancel-me", DesignTask()));
  pool.Start(Task("again", DesignTask()));
  for (std::size_t i = 2; i < 4; ++i) ExpectDone(outcomes.WaitFor(4).at(i));
}

TEST(WorkerPool, CancelBeforeTheSlotPicksTheTaskUp) {
  Outcomes outcomes;
  WorkerPool pool(Options(1), outcomes.Sink());
  pool.Start(Task("quick-cancel", LongTask()));
  pool.CancelJob("quick-cancel");
  EXPECT_EQ(outcomes.WaitFor(1).at(0).kind, TaskOutcomeKind::kCancelled);
}

// Under AddressSanitizer no worker starts with an address-space limit (its shadow memory is
// terabytes of reservations); worker_process_test covers that start-up failure.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif

// A task too big for the worker's memory limit ends as an error result naming the failed
// allocation, through the pool's outcome, and the slot goes on working.
TEST(WorkerPool, MemoryLimitIsReportedNotHung) {
  if (kAddressSanitizer) GTEST_SKIP() << "RLIMIT_AS and AddressSanitizer do not mix";
  Outcomes outcomes;
  // Above the worker's start-up footprint (memory_limit.h), far below what the task needs.
  WorkerPool pool(Options(1, 512), outcomes.Sink());
  pool.Start(Task("big", testing::HugeSimulationTask(), Clock::now() + kGenerous));
  const TaskOutcome outcome = outcomes.WaitFor(1).at(0);
  ASSERT_EQ(outcome.kind, TaskOutcomeKind::kCompleted) << outcome.detail;
  const json result = json::parse(outcome.result_json);
  EXPECT_EQ(result.value("class", ""), "internal") << outcome.result_json;
  EXPECT_EQ(result["error"]["rule"], "std::bad_alloc") << outcome.result_json;
  ExpectTheSlotRecovers(pool, outcomes, 2);
}

TEST(WorkerPool, ShutdownKillsRunningTasksAndLeavesNoZombie) {
  Outcomes outcomes;
  std::vector<pid_t> pids;
  {
    WorkerPool pool(Options(2), outcomes.Sink());
    WaitForWorkers(pool);
    pool.Start(Task("a", LongTask()));
    pool.Start(Task("b", LongTask()));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    pids = pool.worker_pids();
    ASSERT_EQ(pids.size(), 2u);
    // Shutdown kills the running tasks rather than waiting for them: they outlast the test,
    // and none reports an outcome (checked below).
    pool.Shutdown();
    EXPECT_TRUE(pool.worker_pids().empty());
    EXPECT_FALSE(pool.WaitForIdleSlot(std::chrono::milliseconds(0)));
    EXPECT_THROW(pool.Start(Task("late", DesignTask())), std::logic_error);
    pool.Shutdown();  // idempotent; the destructor calls it a third time
  }
  for (const pid_t pid : pids) EXPECT_TRUE(ProcessIsGone(pid)) << pid;
  EXPECT_TRUE(testing::HasNoChildren());
  EXPECT_EQ(outcomes.size(), 0u);  // interrupted units stay unfinished, unreported
}

TEST(WorkerPool, IdlePoolShutsDownAndReaps) {
  Outcomes outcomes;
  std::vector<pid_t> pids;
  {
    WorkerPool pool(Options(2), outcomes.Sink());
    WaitForWorkers(pool);
    pids = pool.worker_pids();
    EXPECT_EQ(pool.workers(), 2);
    EXPECT_EQ(pool.busy(), 0);
    EXPECT_TRUE(pool.WaitForIdleSlot(std::chrono::milliseconds(0)));
  }
  ASSERT_EQ(pids.size(), 2u);
  for (const pid_t pid : pids) EXPECT_TRUE(ProcessIsGone(pid)) << pid;
  EXPECT_TRUE(testing::HasNoChildren());
}

TEST(WorkerPool, RejectsBadOptions) {
  Outcomes outcomes;
  EXPECT_THROW(WorkerPool(Options(0), outcomes.Sink()), std::invalid_argument);
  EXPECT_THROW(WorkerPool({2, "/nonexistent/foid-worker", 0}, outcomes.Sink()),
               std::invalid_argument);
  EXPECT_THROW(WorkerPool(Options(1), nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace foid::server
