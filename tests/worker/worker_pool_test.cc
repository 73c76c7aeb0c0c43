#include "server/worker/worker_pool.h"

#include <signal.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <fstream>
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

// The share of the machine's CPU time that was busy over `window` (from /proc/stat), to tell
// a measurement spoiled by other work on the box from a pool that does not run in parallel.
double MachineBusyFraction(std::chrono::milliseconds window) {
  const auto sample = [] {
    std::ifstream stat("/proc/stat");
    std::string cpu;
    std::array<double, 8> ticks{};  // user nice system idle iowait irq softirq steal
    stat >> cpu;
    for (double& value : ticks) stat >> value;
    double total = 0;
    for (const double value : ticks) total += value;
    return std::pair{total, ticks[3] + ticks[4]};
  };
  const auto [total_before, idle_before] = sample();
  std::this_thread::sleep_for(window);
  const auto [total_after, idle_after] = sample();
  const double total = total_after - total_before;
  return total > 0 ? 1.0 - (idle_after - idle_before) / total : 0.0;
}

struct TwoTaskRun {
  double wall_seconds = 0;
  double overlap_seconds = 0;  // how long both tasks were in their workers at once
};

// Runs two equal experiment tasks on a pool of `workers`.
TwoTaskRun RunTwoExperiments(int workers, int runs) {
  Outcomes outcomes;
  std::mutex mutex;
  std::vector<std::pair<Clock::time_point, TaskOutcome>> arrivals;
  WorkerPool pool(Options(workers), [&](TaskOutcome outcome) {
    std::lock_guard lock(mutex);
    arrivals.emplace_back(Clock::now(), outcome);
    outcomes.Sink()(std::move(outcome));
  });
  WaitForWorkers(pool);
  const auto start = Clock::now();
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(pool.WaitForIdleSlot(kGenerous));
    pool.Start(Task("job-" + std::to_string(i), ExperimentTask(runs)));
  }
  outcomes.WaitFor(2);
  TwoTaskRun run;
  run.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  std::lock_guard lock(mutex);
  std::vector<std::pair<Clock::time_point, Clock::time_point>> intervals;
  for (const auto& [arrival, outcome] : arrivals) {
    ExpectDone(outcome);
    std::printf("[ parallel ] %d worker(s): %s in %.3f s\n", workers,
                outcome.task.job_id.c_str(), outcome.seconds);
    const auto length = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(outcome.seconds));
    intervals.emplace_back(arrival - length, arrival);
  }
  if (intervals.size() == 2) {
    const auto overlap = std::min(intervals[0].second, intervals[1].second) -
                         std::max(intervals[0].first, intervals[1].first);
    run.overlap_seconds = std::max(0.0, std::chrono::duration<double>(overlap).count());
  }
  return run;
}

TEST(WorkerPool, TwoWorkersRunTwoTasksInParallel) {
  constexpr int kRuns = 40;  // about 1 s per task in a release build
  constexpr int kAttempts = 3;
  double best_ratio = 1e9;
  double busy_before = 0;
  for (int attempt = 0; attempt < kAttempts && best_ratio >= 1.5; ++attempt) {
    busy_before = MachineBusyFraction(std::chrono::milliseconds(300));
    const TwoTaskRun serial = RunTwoExperiments(1, kRuns);
    const TwoTaskRun parallel = RunTwoExperiments(2, kRuns);
    const double one_task = serial.wall_seconds / 2;
    const double ratio = parallel.wall_seconds / one_task;
    best_ratio = std::min(best_ratio, ratio);
    std::printf("[ parallel ] two tasks: 1 worker %.3f s, 2 workers %.3f s; speed-up %.2fx, "
                "2-worker time / one task %.2f (machine %.0f%% busy before)\n",
                serial.wall_seconds, parallel.wall_seconds,
                serial.wall_seconds / parallel.wall_seconds, ratio, 100 * busy_before);
    // Structural: with two workers both tasks ran at the same time, for most of their length.
    EXPECT_GT(parallel.overlap_seconds, 0.5 * parallel.wall_seconds);
    EXPECT_LT(serial.overlap_seconds, 0.1 * serial.wall_seconds);
  }
  // Ideal is 1.0. Lenient, and only meaningful when the box was idle: on a shared 2-core box
  // a concurrent build takes a core away (autogroup scheduling ignores its nice level).
  if (best_ratio >= 1.8 && busy_before > 0.3)
    GTEST_SKIP() << "the machine was " << 100 * busy_before
                 << "% busy with other work; speed-up not measurable";
  EXPECT_LT(best_ratio, 1.8);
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
  EXPECT_LT(timed_out.seconds, 5.0);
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
      EXPECT_LT(outcome.seconds, 5.0);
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

TEST(WorkerPool, MemoryLimitIsReportedNotHung) {
  Outcomes outcomes;
  // Above the worker's start-up footprint (memory_limit.h), far below what the task needs.
  WorkerPool pool(Options(1, 512), outcomes.Sink());
  pool.Start(Task("big", testing::HugeSimulationTask(), Clock::now() + kGenerous));
  const TaskOutcome outcome = outcomes.WaitFor(1, std::chrono::seconds(30)).at(0);
  std::printf("[ memory   ] 512 MiB: kind %d, detail \"%s\", result %s\n",
              static_cast<int>(outcome.kind), outcome.detail.c_str(),
              outcome.result_json.c_str());
  if (outcome.kind == TaskOutcomeKind::kCompleted) {
    EXPECT_EQ(json::parse(outcome.result_json).value("class", ""), "internal");
  } else {  // a worker built with AddressSanitizer cannot start under RLIMIT_AS at all
    EXPECT_EQ(outcome.kind, TaskOutcomeKind::kCrashed);
    EXPECT_FALSE(outcome.detail.empty());
  }
}

TEST(WorkerPool, ShutdownWithRunningTasksIsPromptAndLeavesNoZombie) {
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
    const auto start = Clock::now();
    pool.Shutdown();
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    std::printf("[ shutdown ] with 2 running tasks: %.3f s\n", seconds);
    EXPECT_LT(seconds, 2.0);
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
