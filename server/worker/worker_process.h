#pragma once

#include <sys/types.h>

#include <atomic>
#include <cstddef>
#include <string>
#include <string_view>

#include "server/worker/frame.h"

namespace foid::server {

struct WorkerProcessOptions {
  std::string executable;            ///< Path of foid-worker (not searched in PATH).
  /// RLIMIT_AS of the worker process (it must exceed the worker's start-up footprint, about
  /// 190 MiB with OpenBLAS); 0: no limit.
  std::size_t memory_limit_mib = 0;
};

/// How one task ended on the supervisor's side.
enum class TaskEnd {
  kCompleted,  ///< The worker sent a result frame (which may itself report an error).
  kTimedOut,   ///< The deadline passed; the worker was killed.
  kKilled,     ///< Kill() was called; the worker was killed.
  kCrashed,    ///< The worker died, broke the protocol, or could not be started.
};

struct TaskRun {
  TaskEnd end = TaskEnd::kCompleted;
  std::string result_json;  ///< The result frame, when kCompleted.
  std::string detail;       ///< Otherwise how it ended, e.g. "worker killed by SIGSEGV".
  double seconds = 0;       ///< Wall time of RunTask.
};

/// One supervised foid-worker child process (worker_main.cc, worker_loop.h).
///
/// The child gets the task pipe as fd 3, the result pipe as fd 4, /dev/null as stdin and
/// stdout (solver libraries print), the daemon's stderr, default signal dispositions, its
/// own process group (a terminal's Ctrl-C reaches only the daemon), the memory limit as
/// `--memory-limit-mib M` (the worker sets its RLIMIT_AS itself, after OpenBLAS has mapped
/// its work buffer: memory_limit.h), and OPENBLAS_NUM_THREADS=OMP_NUM_THREADS=1 (one BLAS thread per worker is
/// faster here than sharing the cores). Every other fd of the daemon is closed at exec.
/// The child is killed (PR_SET_PDEATHSIG) when the thread that started it exits, so use
/// one WorkerProcess from one long-lived thread; only Kill() and pid() are for others.
///
/// The worker is started on demand and restarted by the next RunTask after any death.
class WorkerProcess {
 public:
  explicit WorkerProcess(WorkerProcessOptions options);
  ~WorkerProcess();  ///< Stop().
  WorkerProcess(const WorkerProcess&) = delete;
  WorkerProcess& operator=(const WorkerProcess&) = delete;

  /// Starts the worker unless it is running. Throws std::system_error if fork or exec fails
  /// (the errno of exec is reported by the child).
  void Start();

  /// Sends one task frame and waits for its result until `deadline`. On the deadline or a
  /// Kill() the worker gets SIGKILL and is reaped; if it dies, it is reaped and `detail`
  /// says how. Throws InvalidArgument (field "task_json") only for a task over
  /// kMaxMessageBytes.
  TaskRun RunTask(std::string_view task_json, FrameDeadline deadline);

  /// Ends the running task as kKilled, from any thread. Without a running task the request
  /// waits for the next RunTask (which then ends at once) unless ClearKill() drops it.
  void Kill();
  void ClearKill();

  /// Ends the worker: closes its task pipe (it exits on EOF), waits up to a second, then
  /// SIGKILL; always reaps. Idempotent.
  void Stop();

  /// The worker's pid, 0 when none is running. Any thread.
  pid_t pid() const { return pid_.load(); }

 private:
  bool KillPending() const;
  void KillAndReap();
  // Reaps a worker that closed its result pipe and describes how it ended.
  std::string ReapDeadWorker();
  void ReapIfExitedWhileIdle();
  void ForgetWorker();

  WorkerProcessOptions options_;
  std::atomic<pid_t> pid_{0};
  int task_fd_ = -1;    // write end of the worker's fd 3 (non-blocking)
  int result_fd_ = -1;  // read end of the worker's fd 4
  int kill_fd_ = -1;    // eventfd: Kill() makes it readable; RunTask's waits poll it
};

}  // namespace foid::server
