#include "server/worker/worker_process.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <system_error>
#include <thread>

#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/process_state.h"
#include "tests/support/wait_until.h"
#include "tests/worker/process_probe.h"
#include "tests/worker/worker_tasks.h"

namespace foid::server {
namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;
using testing::DesignTask;
using testing::LongTask;
using testing::ProcessIsGone;

constexpr auto kGenerous = testing::kGenerousTimeout;

WorkerProcessOptions Options(std::size_t memory_limit_mib = 0) {
  return {FOID_WORKER, memory_limit_mib};
}

void ExpectDesignCompleted(const TaskRun& run) {
  ASSERT_EQ(run.end, TaskEnd::kCompleted) << run.detail;
  const json result = json::parse(run.result_json);
  EXPECT_EQ(result["output"]["status"], "done") << run.result_json;
}

// Runs the worker's first task, a trivial one: after its reply the worker is done loading
// libraries and waits in its loop, reading nothing until the next task.
void Warm(WorkerProcess& worker) {
  ASSERT_EQ(worker.RunTask("{}", Clock::now() + kGenerous).end, TaskEnd::kCompleted);
}

// Runs `action` on another thread once the worker `pid` has read `task`, while the test thread
// sits in RunTask(task): the action then finds the task running, on any machine. The worker
// must be warm and idle when this is made (its read count is taken then).
class OnceTaskIsRead {
 public:
  template <typename Action>
  OnceTaskIsRead(pid_t pid, const std::string& task, Action action)
      : thread_([pid, baseline = testing::BytesReadBy(pid), bytes = task.size(), action] {
          EXPECT_GT(baseline, 0u) << "/proc/" << pid << "/io is unreadable";
          EXPECT_TRUE(testing::WaitUntilTaskIsRead(pid, baseline, bytes))
              << "the worker never read its task";
          action();
        }) {}
  ~OnceTaskIsRead() { thread_.join(); }
  OnceTaskIsRead(const OnceTaskIsRead&) = delete;
  OnceTaskIsRead& operator=(const OnceTaskIsRead&) = delete;

 private:
  std::thread thread_;
};

TEST(WorkerProcess, RunsADesignTask) {
  WorkerProcess worker(Options());
  ExpectDesignCompleted(worker.RunTask(DesignTask(), Clock::now() + kGenerous));
  EXPECT_GT(worker.pid(), 0);
}

TEST(WorkerProcess, ChildGetsTheProtocolFdsOneBlasThreadAndNothingElse) {
  // An fd of the "daemon" without O_CLOEXEC must not reach the worker.
  const int leaked = open("/dev/null", O_RDONLY);
  ASSERT_GE(leaked, 0);
  WorkerProcess worker(Options());
  // After one reply the worker is done loading libraries and waits in its loop.
  ASSERT_EQ(worker.RunTask("{}", Clock::now() + kGenerous).end, TaskEnd::kCompleted);
  const pid_t pid = worker.pid();
  const std::vector<std::string> environment = testing::EnvironmentOf(pid);
  EXPECT_NE(std::find(environment.begin(), environment.end(), "OPENBLAS_NUM_THREADS=1"),
            environment.end());
  EXPECT_NE(std::find(environment.begin(), environment.end(), "OMP_NUM_THREADS=1"),
            environment.end());
  std::vector<int> fd_numbers;
  for (const auto& [fd, target] : testing::OpenFdsOf(pid)) {
    fd_numbers.push_back(fd);
    if (fd == 0 || fd == 1) {
      EXPECT_EQ(target, "/dev/null") << "fd " << fd;
    }
    if (fd == 3 || fd == 4) {
      EXPECT_EQ(target.rfind("pipe:", 0), 0u) << "fd " << fd;
    }
  }
  std::sort(fd_numbers.begin(), fd_numbers.end());
  EXPECT_EQ(fd_numbers, (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(getpgid(pid), pid);  // its own process group
  close(leaked);
}

TEST(WorkerProcess, MissingExecutableIsReportedAsCrashed) {
  WorkerProcess worker({"/nonexistent/foid-worker", 0});
  try {
    worker.Start();
    FAIL() << "started a missing executable";
  } catch (const std::system_error& error) {
    EXPECT_EQ(error.code().value(), ENOENT);
  }
  const TaskRun run = worker.RunTask(DesignTask(), Clock::now() + kGenerous);
  EXPECT_EQ(run.end, TaskEnd::kCrashed);
  EXPECT_NE(run.detail.find("/nonexistent/foid-worker"), std::string::npos) << run.detail;
  EXPECT_EQ(worker.pid(), 0);
}

TEST(WorkerProcess, DeadlineKillsAndTheNextTaskGetsAFreshWorker) {
  WorkerProcess worker(Options());
  worker.Start();
  const pid_t first = worker.pid();
  // The long task outlasts the test: ending as timed out means the deadline killed it.
  const TaskRun run = worker.RunTask(LongTask(), Clock::now() + std::chrono::milliseconds(300));
  EXPECT_EQ(run.end, TaskEnd::kTimedOut);
  EXPECT_TRUE(ProcessIsGone(first));
  EXPECT_EQ(worker.pid(), 0);
  ExpectDesignCompleted(worker.RunTask(DesignTask(), Clock::now() + kGenerous));
  EXPECT_NE(worker.pid(), first);
}

TEST(WorkerProcess, PastDeadlineTimesOutWithoutTouchingTheWorker) {
  WorkerProcess worker(Options());
  worker.Start();
  const pid_t pid = worker.pid();
  EXPECT_EQ(worker.RunTask(DesignTask(), Clock::now()).end, TaskEnd::kTimedOut);
  EXPECT_EQ(worker.pid(), pid);
}

TEST(WorkerProcess, KillFromAnotherThreadEndsTheTask) {
  WorkerProcess worker(Options());
  Warm(worker);
  const pid_t first = worker.pid();
  const std::string task = LongTask();
  TaskRun run;
  {
    OnceTaskIsRead kill(first, task, [&] { worker.Kill(); });
    run = worker.RunTask(task, Clock::now() + kGenerous);
  }
  EXPECT_EQ(run.end, TaskEnd::kKilled) << run.detail;  // long before the task could end
  EXPECT_EQ(run.detail, "killed on request");           // while it ran, not before it started
  EXPECT_TRUE(ProcessIsGone(first));
  ExpectDesignCompleted(worker.RunTask(DesignTask(), Clock::now() + kGenerous));
}

TEST(WorkerProcess, KillBeforeATaskEndsThatTaskOnlyAndClearKillDropsIt) {
  WorkerProcess worker(Options());
  worker.Kill();
  EXPECT_EQ(worker.RunTask(DesignTask(), Clock::now() + kGenerous).end, TaskEnd::kKilled);
  ExpectDesignCompleted(worker.RunTask(DesignTask(), Clock::now() + kGenerous));
  worker.Kill();
  worker.ClearKill();
  ExpectDesignCompleted(worker.RunTask(DesignTask(), Clock::now() + kGenerous));
}

// Sends `signal_number` to the worker from outside while it runs a long task.
TaskRun SignalDuringATask(WorkerProcess& worker, int signal_number) {
  Warm(worker);
  const pid_t pid = worker.pid();
  const std::string task = LongTask();
  TaskRun run;
  {
    OnceTaskIsRead signal(pid, task, [=] { ::kill(pid, signal_number); });
    run = worker.RunTask(task, Clock::now() + kGenerous);
  }
  EXPECT_TRUE(ProcessIsGone(pid));
  return run;
}

TEST(WorkerProcess, SigkillFromOutsideIsACrashNamingTheSignal) {
  WorkerProcess worker(Options());
  const TaskRun run = SignalDuringATask(worker, SIGKILL);
  EXPECT_EQ(run.end, TaskEnd::kCrashed);
  EXPECT_EQ(run.detail, "worker killed by SIGKILL");
  ExpectDesignCompleted(worker.RunTask(DesignTask(), Clock::now() + kGenerous));
}

TEST(WorkerProcess, SegfaultIsACrashNamingTheSignal) {
  WorkerProcess worker(Options());
  const TaskRun run = SignalDuringATask(worker, SIGSEGV);
  EXPECT_EQ(run.end, TaskEnd::kCrashed);
  // AddressSanitizer turns a SEGV into a report and exit status 1, or SIGABRT with
  // ASAN_OPTIONS=abort_on_error=1 (as the test script sets it).
  EXPECT_TRUE(run.detail == "worker killed by SIGSEGV" ||
              run.detail == "worker exited with status 1" ||
              run.detail == "worker killed by SIGABRT")
      << run.detail;
}

TEST(WorkerProcess, WorkerThatDiedWhileIdleIsReplacedSilently) {
  WorkerProcess worker(Options());
  worker.Start();
  const pid_t pid = worker.pid();
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  // Dead before the next task is sent (a zombie until the supervisor reaps it, or gone).
  ASSERT_TRUE(test_support::WaitUntil(Clock::now() + kGenerous, [pid] {
    const char state = test_support::ProcessState(pid);
    return state == 'Z' || state == '?';
  }));
  ExpectDesignCompleted(worker.RunTask(DesignTask(), Clock::now() + kGenerous));
  EXPECT_NE(worker.pid(), pid);
}

// Under AddressSanitizer the worker cannot start with any address-space limit (its shadow
// memory is terabytes of reservations).
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif

TEST(WorkerProcess, TinyMemoryLimitStopsTheWorkerAtStartAndIsReported) {
  if (kAddressSanitizer) GTEST_SKIP() << "RLIMIT_AS and AddressSanitizer do not mix";
  WorkerProcess worker(Options(16));
  const auto start = Clock::now();
  const TaskRun run = worker.RunTask(DesignTask(), start + kGenerous);
  EXPECT_EQ(run.end, TaskEnd::kCrashed);
  // 16 MiB is below what the worker maps before it applies the limit: it refuses to start
  // (exit status 3, worker_main.cc) rather than fail its first allocation.
  EXPECT_EQ(run.detail, "worker exited with status 3");
  EXPECT_EQ(worker.pid(), 0);
}

TEST(WorkerProcess, MemoryLimitTurnsAnOversizeTaskIntoAnErrorAndTheWorkerLivesOn) {
  if (kAddressSanitizer) GTEST_SKIP() << "RLIMIT_AS and AddressSanitizer do not mix";
  // 512 MiB: room for the worker's footprint (about 190 MiB with OpenBLAS's 128 MiB work
  // buffer) and a design, far from the >1 GiB a 10^7-sample simulation needs. OpenBLAS as
  // libblas.so.3 retries a work buffer that the limit refuses forever, in blas_memory_alloc
  // (docs/design.md §2, "Workers"; memory_limit.h); the design runs first, so that a BLAS
  // buffer allocated under the limit would show as a hang here.
  WorkerProcess worker(Options(512));
  ExpectDesignCompleted(worker.RunTask(DesignTask(), Clock::now() + kGenerous));
  const pid_t pid = worker.pid();
  // Twice: the first task's unwinding used the headroom (memory_limit.h), and the limit must
  // be back in place for the second, which then fails and unwinds the same way.
  for (int attempt = 0; attempt < 2; ++attempt) {
    SCOPED_TRACE(attempt);
    const TaskRun run = worker.RunTask(testing::HugeSimulationTask(), Clock::now() + kGenerous);
    ASSERT_EQ(run.end, TaskEnd::kCompleted) << run.detail;
    const json result = json::parse(run.result_json);
    EXPECT_EQ(result.value("class", ""), "internal") << run.result_json;
    EXPECT_EQ(result["error"]["field"], "worker");
    EXPECT_EQ(result["error"]["rule"], "std::bad_alloc");
    ExpectDesignCompleted(worker.RunTask(DesignTask(), Clock::now() + kGenerous));
    EXPECT_EQ(worker.pid(), pid);
  }
}

TEST(WorkerProcess, StopAndDestructorReapTheWorker) {
  pid_t pid = 0;
  {
    WorkerProcess worker(Options());
    worker.Start();
    pid = worker.pid();
    worker.Stop();
    EXPECT_TRUE(ProcessIsGone(pid));
    worker.Stop();
    worker.Start();
    pid = worker.pid();
  }
  EXPECT_TRUE(ProcessIsGone(pid));
  EXPECT_TRUE(testing::HasNoChildren());
}

}  // namespace
}  // namespace foid::server
