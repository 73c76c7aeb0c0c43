#include "server/worker/worker_pool.h"

#include <signal.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/invalid_argument.h"
#include "tests/support/wait_until.h"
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
  EXPECT_TRUE(test_support::WaitUntil(Clock::now() + kGenerous, [&] {
    return static_cast<int>(pool.worker_pids().size()) == pool.workers();
  }, std::chrono::milliseconds(5)));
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
  ASSERT_TRUE(test_support::WaitUntil(Clock::now() + kGenerous, [&] { return pool.busy() == 0; },
                                      std::chrono::milliseconds(1)));
}

// A design on every slot, then all idle: each worker is past its start-up and reads nothing
// until its next task. A design takes tens of milliseconds and Start returns at once, so each
// lands on a slot of its own. Returns what each worker (by pid) had read then (BytesReadBy).
std::map<pid_t, std::uint64_t> WarmEveryWorker(WorkerPool& pool, Outcomes& outcomes) {
  WaitForWorkers(pool);
  const std::size_t before = outcomes.size();
  for (int slot = 0; slot < pool.workers(); ++slot) pool.Start(Task("warm-up", DesignTask()));
  outcomes.WaitFor(before + static_cast<std::size_t>(pool.workers()));
  WaitUntilAllIdle(pool);
  std::map<pid_t, std::uint64_t> idle_reads;
  for (const pid_t pid : pool.worker_pids()) idle_reads[pid] = testing::BytesReadBy(pid);
  EXPECT_EQ(static_cast<int>(idle_reads.size()), pool.workers());
  return idle_reads;
}

// Waits until every warm worker has read a task of at least `task_bytes`: the readiness signal
// for acting on running tasks (a kill, a cancel, a shutdown), whatever the machine's speed.
void WaitUntilEveryWorkerHasATask(const std::map<pid_t, std::uint64_t>& idle_reads,
                                  std::size_t task_bytes) {
  for (const auto& [pid, baseline] : idle_reads) {
    EXPECT_GT(baseline, 0u) << "/proc/" << pid << "/io is unreadable";
    EXPECT_TRUE(testing::WaitUntilTaskIsRead(pid, baseline, task_bytes))
        << "worker " << pid << " never read its task";
  }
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
  EXPECT_THROW(single.Start(Task("design", DesignTask())), InvalidArgument);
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
  const std::map<pid_t, std::uint64_t> idle_reads = WarmEveryWorker(pool, outcomes);
  const std::string task = LongTask();
  pool.Start(Task("victim", task, Clock::time_point::max(), 7));
  WaitUntilEveryWorkerHasATask(idle_reads, task.size());
  const std::vector<pid_t> pids = pool.worker_pids();
  ASSERT_EQ(pids.size(), 1u);
  ASSERT_EQ(kill(pids[0], SIGKILL), 0);
  const TaskOutcome crashed = outcomes.WaitFor(2).at(1);
  EXPECT_EQ(crashed.kind, TaskOutcomeKind::kCrashed);
  EXPECT_EQ(crashed.detail, "worker killed by SIGKILL");
  EXPECT_EQ(crashed.task.unit_index, 7);
  EXPECT_TRUE(ProcessIsGone(pids[0]));
  ExpectTheSlotRecovers(pool, outcomes, 3);
}

TEST(WorkerPool, CancelJobKillsOnlyThatJobsUnits) {
  Outcomes outcomes;
  WorkerPool pool(Options(2), outcomes.Sink());
  const std::map<pid_t, std::uint64_t> idle_reads = WarmEveryWorker(pool, outcomes);
  const std::string keep = ExperimentTask(4);  // the shorter task
  pool.Start(Task("cancel-me", LongTask()));
  pool.Start(Task("keep-me", keep));
  EXPECT_EQ(pool.busy(), 2);
  EXPECT_FALSE(pool.WaitForIdleSlot(std::chrono::milliseconds(0)));
  EXPECT_THROW(pool.Start(Task("no-room", DesignTask())), InvalidArgument);
  WaitUntilEveryWorkerHasATask(idle_reads, keep.size());  // the cancel kills a running task
  pool.CancelJob("cancel-me");
  pool.CancelJob("no-such-job");
  const std::vector<TaskOutcome> all = outcomes.WaitFor(4);
  const std::vector<TaskOutcome> done(all.begin() + 2, all.end());  // after the warm-ups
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
  for (std::size_t i = 4; i < 6; ++i) ExpectDone(outcomes.WaitFor(6).at(i));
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
    const std::map<pid_t, std::uint64_t> idle_reads = WarmEveryWorker(pool, outcomes);
    const std::string task = LongTask();
    pool.Start(Task("a", task));
    pool.Start(Task("b", task));
    WaitUntilEveryWorkerHasATask(idle_reads, task.size());  // both tasks are running
    pids = pool.worker_pids();
    ASSERT_EQ(pids.size(), 2u);
    // Shutdown kills the running tasks rather than waiting for them: they outlast the test,
    // and none reports an outcome (checked below).
    pool.Shutdown();
    EXPECT_TRUE(pool.worker_pids().empty());
    EXPECT_FALSE(pool.WaitForIdleSlot(std::chrono::milliseconds(0)));
    EXPECT_THROW(pool.Start(Task("late", DesignTask())), InvalidArgument);
    pool.Shutdown();  // idempotent; the destructor calls it a third time
  }
  for (const pid_t pid : pids) EXPECT_TRUE(ProcessIsGone(pid)) << pid;
  EXPECT_TRUE(testing::HasNoChildren());
  EXPECT_EQ(outcomes.size(), 2u);  // the warm-ups: interrupted units stay unfinished, unreported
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

// The field an InvalidArgument of `make` names, or "(none)" if it throws nothing.
template <class Make>
std::string RejectedField(Make make) {
  try {
    make();
  } catch (const InvalidArgument& error) {
    return error.field();
  }
  return "(none)";
}

TEST(WorkerPool, RejectsBadOptionsByField) {
  Outcomes outcomes;
  EXPECT_EQ(RejectedField([&] { WorkerPool(Options(0), outcomes.Sink()); }), "workers");
  EXPECT_EQ(RejectedField([&] { WorkerPool({2, "/nonexistent/foid-worker", 0}, outcomes.Sink()); }),
            "worker_executable");
  EXPECT_EQ(RejectedField([&] { WorkerPool(Options(1), nullptr); }), "on_outcome");
}

}  // namespace
}  // namespace foid::server
