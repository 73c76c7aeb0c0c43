#include "server/worker/worker_process.h"
#include "core/invalid_argument.h"
#include "core/invariant.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/eventfd.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

extern char** environ;

namespace foid::server {
namespace {

using Clock = std::chrono::steady_clock;

constexpr int kTaskFd = 3;
constexpr int kResultFd = 4;
constexpr int kFirstFreeFd = 5;
// How long a worker that closed its pipes, or was told to stop, may take to exit.
constexpr auto kExitGrace = std::chrono::seconds(1);

[[noreturn]] void ThrowErrno(const std::string& what) {
  throw std::system_error(errno, std::generic_category(), what);
}

// An fd owned until Release().
class Fd {
 public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() { Reset(); }
  Fd(Fd&& other) noexcept : fd_(other.Release()) {}
  Fd& operator=(Fd&& other) noexcept {
    Reset();
    fd_ = other.Release();
    return *this;
  }
  int get() const { return fd_; }
  int Release() { return std::exchange(fd_, -1); }
  void Reset() {
    if (fd_ >= 0) close(fd_);
    fd_ = -1;
  }

 private:
  int fd_ = -1;
};

// Moves `fd` above the fds the child rebinds (0, 1, 3, 4), so dup2 never clobbers one.
Fd AboveChildFds(Fd fd) {
  if (fd.get() >= kFirstFreeFd) return fd;
  const int moved = fcntl(fd.get(), F_DUPFD_CLOEXEC, kFirstFreeFd);
  if (moved < 0) ThrowErrno("fcntl(F_DUPFD_CLOEXEC)");
  return Fd(moved);
}

struct Pipe {
  Fd read;
  Fd write;
};

Pipe MakePipe() {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) ThrowErrno("pipe2");
  return {AboveChildFds(Fd(fds[0])), AboveChildFds(Fd(fds[1]))};
}

// The worker's environment: the daemon's, with BLAS and OpenMP pinned to one thread.
std::vector<std::string> WorkerEnvironment() {
  std::vector<std::string> environment;
  for (char** entry = environ; entry != nullptr && *entry != nullptr; ++entry) {
    const std::string_view text(*entry);
    if (text.starts_with("OPENBLAS_NUM_THREADS=") || text.starts_with("OMP_NUM_THREADS="))
      continue;
    environment.emplace_back(text);
  }
  environment.emplace_back("OPENBLAS_NUM_THREADS=1");
  environment.emplace_back("OMP_NUM_THREADS=1");
  return environment;
}

std::vector<char*> PointersOf(std::vector<std::string>& strings) {
  std::vector<char*> pointers;
  for (std::string& text : strings) pointers.push_back(text.data());
  pointers.push_back(nullptr);
  return pointers;
}

// In the child: hands errno to the parent through the exec-error pipe and exits.
[[noreturn]] void FailExec(int exec_error) {
  const int error = errno;
  [[maybe_unused]] const ssize_t ignored = write(exec_error, &error, sizeof error);
  _exit(127);
}

// Between fork and exec only async-signal-safe calls: the daemon has other threads, and
// one of them may hold the allocator's lock.
[[noreturn]] void ExecWorker(const char* path, char* const argv[], char* const envp[],
                             int task_read, int result_write, int dev_null, int exec_error,
                             pid_t parent, int max_fd) {
  // Signals: default dispositions (an ignored SIGPIPE or SIGINT survives exec), none
  // blocked (the daemon may block signals it waits for).
  struct sigaction default_action{};
  default_action.sa_handler = SIG_DFL;
  for (int signal_number = 1; signal_number < NSIG; ++signal_number) {
    if (signal_number != SIGKILL && signal_number != SIGSTOP)
      sigaction(signal_number, &default_action, nullptr);
  }
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  setpgid(0, 0);
  if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0) FailExec(exec_error);
  if (getppid() != parent) _exit(127);  // the daemon died before prctl
  if (dup2(task_read, kTaskFd) < 0 || dup2(result_write, kResultFd) < 0 ||
      dup2(dev_null, STDIN_FILENO) < 0 || dup2(dev_null, STDOUT_FILENO) < 0)
    FailExec(exec_error);
  // The daemon's other fds (SQLite, DDS sockets) must not leak into the worker.
  if (close_range(kFirstFreeFd, ~0U, CLOSE_RANGE_CLOEXEC) != 0) {
    for (int fd = kFirstFreeFd; fd < max_fd; ++fd) fcntl(fd, F_SETFD, FD_CLOEXEC);
  }
  execve(path, argv, envp);
  FailExec(exec_error);
}

std::string SignalName(int signal_number) {
  const char* abbreviation = sigabbrev_np(signal_number);
  return abbreviation != nullptr ? std::string("SIG") + abbreviation
                                 : "signal " + std::to_string(signal_number);
}

std::string DescribeExit(int status) {
  if (WIFSIGNALED(status)) return "worker killed by " + SignalName(WTERMSIG(status));
  if (WIFEXITED(status))
    return "worker exited with status " + std::to_string(WEXITSTATUS(status));
  return "worker ended with wait status " + std::to_string(status);
}

// waitpid without WNOHANG, through EINTR.
int WaitBlocking(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return 0;
  }
  return status;
}

// Waits up to `grace` for `pid` to exit, then kills it. Returns its wait status.
int ReapWithin(pid_t pid, Clock::duration grace) {
  const auto give_up = Clock::now() + grace;
  int status = 0;
  while (Clock::now() < give_up) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid || (done < 0 && errno != EINTR)) return status;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  kill(pid, SIGKILL);
  return WaitBlocking(pid);
}

}  // namespace

WorkerProcess::WorkerProcess(WorkerProcessOptions options) : options_(std::move(options)) {
  kill_fd_ = eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  if (kill_fd_ < 0) ThrowErrno("eventfd");
}

WorkerProcess::~WorkerProcess() {
  Stop();
  close(kill_fd_);
}

void WorkerProcess::Start() {
  if (pid_.load() > 0) return;
  // Everything the child needs is built here: after fork it may not allocate.
  std::string path = options_.executable;
  // The worker lowers its own RLIMIT_AS once OpenBLAS has its buffer (memory_limit.h).
  std::string limit_flag = "--memory-limit-mib";
  std::string limit_mib = std::to_string(options_.memory_limit_mib);
  std::vector<char*> argv{path.data(), nullptr};
  if (options_.memory_limit_mib > 0) argv = {path.data(), limit_flag.data(), limit_mib.data(), nullptr};
  std::vector<std::string> environment = WorkerEnvironment();
  const std::vector<char*> envp = PointersOf(environment);
  Pipe task = MakePipe();
  Pipe result = MakePipe();
  Pipe exec_error = MakePipe();
  Fd dev_null(open("/dev/null", O_RDWR | O_CLOEXEC));
  if (dev_null.get() < 0) ThrowErrno("open /dev/null");
  dev_null = AboveChildFds(std::move(dev_null));
  rlimit open_files{};
  getrlimit(RLIMIT_NOFILE, &open_files);
  const int max_fd = static_cast<int>(std::min<rlim_t>(open_files.rlim_cur, 1 << 20));
  const pid_t parent = getpid();

  const pid_t child = fork();
  if (child < 0) ThrowErrno("fork");
  if (child == 0) {
    ExecWorker(path.c_str(), argv.data(), envp.data(), task.read.get(), result.write.get(),
               dev_null.get(), exec_error.write.get(), parent, max_fd);
  }
  exec_error.write.Reset();
  int exec_errno = 0;
  ssize_t got;
  while ((got = read(exec_error.read.get(), &exec_errno, sizeof exec_errno)) < 0 &&
         errno == EINTR) {
  }
  if (got > 0) {  // the pipe closed at a successful exec; a failure wrote errno first
    WaitBlocking(child);
    throw std::system_error(exec_errno, std::generic_category(),
                            "cannot start the worker " + options_.executable);
  }
  if (fcntl(task.write.get(), F_SETFL, O_NONBLOCK) != 0) {
    kill(child, SIGKILL);
    WaitBlocking(child);
    ThrowErrno("fcntl(O_NONBLOCK)");
  }
  task_fd_ = task.write.Release();
  result_fd_ = result.read.Release();
  pid_.store(child);
}

TaskRun WorkerProcess::RunTask(std::string_view task_json, FrameDeadline deadline) {
  Require(task_json.size() <= kMaxMessageBytes, "task_json",
          "must be at most " + std::to_string(kMaxMessageBytes) + " bytes (got " +
              std::to_string(task_json.size()) + ")");
  const auto start = Clock::now();
  TaskRun run;
  const auto end = [&](TaskEnd how, std::string detail) {
    run.end = how;
    run.detail = std::move(detail);
    run.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return run;
  };
  if (KillPending()) {
    ClearKill();
    return end(TaskEnd::kKilled, "killed before it started");
  }
  if (start >= deadline) return end(TaskEnd::kTimedOut, "the deadline passed before it started");
  try {
    ReapIfExitedWhileIdle();
    Start();
  } catch (const std::exception& error) {
    return end(TaskEnd::kCrashed, error.what());
  }
  try {
    FrameWait wait = WriteFrameUntil(task_fd_, task_json, deadline, kill_fd_);
    if (wait == FrameWait::kDone) {
      FrameReadResult result = ReadFrameUntil(result_fd_, deadline, kill_fd_);
      wait = result.wait;
      run.result_json = std::move(result.payload);
    }
    switch (wait) {
      case FrameWait::kDone:
        return end(TaskEnd::kCompleted, "");
      case FrameWait::kEndOfFile:
        return end(TaskEnd::kCrashed, ReapDeadWorker());
      case FrameWait::kDeadline:
        KillAndReap();
        return end(TaskEnd::kTimedOut, "exceeded the time limit");
      case FrameWait::kWoken:
        KillAndReap();
        ClearKill();
        return end(TaskEnd::kKilled, "killed on request");
    }
  } catch (const FrameProtocolError& error) {
    KillAndReap();
    return end(TaskEnd::kCrashed, std::string("worker broke the protocol: ") + error.what());
  } catch (const std::exception& error) {
    KillAndReap();
    return end(TaskEnd::kCrashed, std::string("supervisor error: ") + error.what());
  }
  FOID_UNREACHABLE("a FrameWait outside the enum");
}

void WorkerProcess::Kill() {
  const std::uint64_t one = 1;
  [[maybe_unused]] const ssize_t ignored = write(kill_fd_, &one, sizeof one);
}

void WorkerProcess::ClearKill() {
  std::uint64_t count = 0;
  [[maybe_unused]] const ssize_t ignored = read(kill_fd_, &count, sizeof count);
}

bool WorkerProcess::KillPending() const {
  pollfd fd{kill_fd_, POLLIN, 0};
  return poll(&fd, 1, 0) > 0;
}

void WorkerProcess::Stop() {
  const pid_t pid = pid_.load();
  if (pid <= 0) return;
  close(task_fd_);  // EOF on the worker's fd 3: it exits after its current task
  task_fd_ = -1;
  ReapWithin(pid, kExitGrace);
  ForgetWorker();
}

void WorkerProcess::KillAndReap() {
  const pid_t pid = pid_.load();
  if (pid <= 0) return;
  kill(pid, SIGKILL);
  WaitBlocking(pid);
  ForgetWorker();
}

std::string WorkerProcess::ReapDeadWorker() {
  const int status = ReapWithin(pid_.load(), kExitGrace);
  ForgetWorker();
  return DescribeExit(status);
}

void WorkerProcess::ReapIfExitedWhileIdle() {
  const pid_t pid = pid_.load();
  if (pid <= 0) return;
  int status = 0;
  if (waitpid(pid, &status, WNOHANG) == pid) ForgetWorker();
}

void WorkerProcess::ForgetWorker() {
  if (task_fd_ >= 0) close(task_fd_);
  if (result_fd_ >= 0) close(result_fd_);
  task_fd_ = result_fd_ = -1;
  pid_.store(0);
}

}  // namespace foid::server
