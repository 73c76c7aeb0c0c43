#pragma once

// The harness of foid_service_bench: options, the stop flag, foidd children on fresh databases
// in temporary folders, `foid run` in-process runs, and small helpers for the report. Every
// child is stopped and reaped and every folder removed on every way out, errors included.

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "proto/daemon_presence.h"
#include "proto/participant.h"
#include "proto/request_client.h"
#include "proto/uuid.h"

namespace foid::bench {

using nlohmann::json;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

// Set by SIGINT/SIGTERM (main installs RequestStop); every wait loop checks it, so that the
// children are stopped and the temporary folders removed by the destructors on the way out.
void RequestStop(int);
void ThrowIfStopRequested();

struct BenchOptions {
  int design_jobs = 200;
  int round_trips = 2000;
  int warm_up_calls = 50;
  int runs_per_unit = 0;  // 0: foidd's own default
  double start_timeout_s = 30;
  double job_timeout_s = 1800;
  std::uint32_t domain = 1 + static_cast<std::uint32_t>(getpid()) % 230;
  std::string foidd = FOIDD;
  std::string temporary_root = "/tmp";
  bool skip_experiment = false;
  bool json_output = false;
};

std::string SecondsText(double seconds);
double SecondsSince(Clock::time_point start);
double Microseconds(Clock::duration duration);
json LoadAverage();
json ReadExample(const std::string& name);
std::string ReadTail(const std::filesystem::path& path, std::size_t bytes);
// Nearest-rank percentiles and the maximum of a sample, in µs.
json Percentiles(std::vector<double> microseconds);
// What the temporary folder's file system is (fsync costs differ by orders of magnitude).
std::string FileSystemType(const std::string& path);
std::string Format(const char* format, double value);

// A folder under `root`, removed with everything in it when this goes.
class TemporaryFolder {
 public:
  explicit TemporaryFolder(const std::string& root) {
    std::string pattern = root + "/foid-service-bench-XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr)
      throw std::runtime_error("cannot make a temporary folder under " + root);
    path_ = pattern;
  }
  ~TemporaryFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// A child process with stdout and stderr to `output`. The destructor stops it (SIGTERM, then
// SIGKILL after 30 s) and reaps it. The child gets a process group of its own, so a Ctrl-C
// reaches only this bench, which then stops it; and SIGTERM should this bench die first.
class ChildProcess {
 public:
  ChildProcess(std::vector<std::string> arguments, const std::filesystem::path& output) {
    std::vector<char*> argv;
    for (std::string& argument : arguments) argv.push_back(argument.data());
    argv.push_back(nullptr);
    const pid_t parent = getpid();
    pid_ = fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      setpgid(0, 0);
      prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (getppid() != parent) _exit(126);
      const int fd = open(output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd >= 0) {
        dup2(fd, STDOUT_FILENO);
        dup2(fd, STDERR_FILENO);
      }
      execv(argv[0], argv.data());
      _exit(127);
    }
  }
  ~ChildProcess() { Stop(); }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }

  // The exit status text if the child has ended ("exit code 3", "signal 9"), else nullopt.
  std::optional<std::string> Ended() {
    if (pid_ > 0) Reap(WNOHANG);
    return ended_;
  }

  // User + system CPU time of the child and of the children it waited for (foidd's workers);
  // known once it has ended.
  double cpu_seconds() const { return cpu_seconds_; }

  // Waits up to `timeout` for the child to end by itself; false if it still runs.
  bool WaitForEnd(std::chrono::duration<double> timeout) {
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(timeout);
    while (!Ended()) {
      if (Clock::now() >= deadline) return false;
      ThrowIfStopRequested();
      std::this_thread::sleep_for(milliseconds(10));
    }
    return true;
  }

  void Stop() {
    if (Ended()) return;
    kill(pid_, SIGTERM);
    if (!WaitForEndIgnoringSignals(std::chrono::seconds(30))) {
      std::cerr << "foid_service_bench: pid " << pid_ << " ignored SIGTERM for 30 s; SIGKILL\n";
      kill(pid_, SIGKILL);
      Reap(0);
    }
  }

 private:
  void Reap(int options) {
    int status = 0;
    rusage usage{};
    if (wait4(pid_, &status, options, &usage) != pid_) return;
    pid_ = -1;
    ended_ = WIFEXITED(status) ? "exit code " + std::to_string(WEXITSTATUS(status))
                               : "signal " + std::to_string(WTERMSIG(status));
    const auto seconds = [](const timeval& time) { return time.tv_sec + 1e-6 * time.tv_usec; };
    cpu_seconds_ = seconds(usage.ru_utime) + seconds(usage.ru_stime);
  }

  bool WaitForEndIgnoringSignals(std::chrono::seconds timeout) {
    const auto deadline = Clock::now() + timeout;
    while (!Ended() && Clock::now() < deadline) std::this_thread::sleep_for(milliseconds(10));
    return ended_.has_value();
  }

  pid_t pid_ = -1;
  std::optional<std::string> ended_;
  double cpu_seconds_ = 0;
};

// One foidd on a fresh database, and a client of it. Members go in reverse order: the client
// and its participant first, then foidd is stopped, then its folder removed.
class FoiddSession {
 public:
  FoiddSession(const BenchOptions& options, int workers)
      : folder_(options.temporary_root),
        foidd_(Arguments(options, workers, folder_.path()), folder_.path() / "foidd.log"),
        domain_(options.domain) {
    participant_.emplace(domain_);
    client_.emplace(*participant_, foid::transport::RandomUuid());
    const auto start = Clock::now();
    const auto timeout = std::chrono::duration<double>(options.start_timeout_s);
    while (true) {
      ThrowIfStopRequested();
      if (const auto ended = foidd_.Ended())
        throw std::runtime_error("foidd exited at start-up (" + *ended + "); its log:\n" + Log());
      if (Clock::now() - start > timeout)
        throw std::runtime_error("foidd (pid " + std::to_string(foidd_.pid()) +
                                 ") did not answer health within " +
                                 SecondsText(options.start_timeout_s) + " on DDS domain " +
                                 std::to_string(domain_) + "; its log:\n" + Log());
      if (!client_->WaitForService(milliseconds(250))) continue;
      const auto reply = client_->Call("health", "{}", milliseconds(1000), milliseconds(250));
      if (!reply || reply->status != foid::transport::ReplyStatus::kOk) continue;
      const json health = json::parse(reply->body);
      // Another foidd on this domain would answer too and spoil every number.
      if (health["daemon"]["pid"] != foidd_.pid())
        throw std::runtime_error("another foidd (pid " + health["daemon"]["pid"].dump() +
                                 ") serves DDS domain " + std::to_string(domain_) +
                                 "; pick a free one with --domain");
      break;
    }
    start_seconds_ = SecondsSince(start);
  }

  // A call that must succeed: the reply body, parsed. Throws on no reply or a non-ok status.
  json Call(const std::string& method, const json& body, milliseconds timeout = milliseconds(20000)) {
    const auto reply = CallText(method, body.dump(), timeout);
    if (reply.status != foid::transport::ReplyStatus::kOk)
      throw std::runtime_error(method + " failed: " + foid::transport::ToString(reply.status) +
                               " " + reply.error + " " + reply.body);
    return json::parse(reply.body);
  }

  foid::transport::ReplyMessage CallText(const std::string& method, const std::string& body,
                                         milliseconds timeout = milliseconds(20000)) {
    if (!client_) throw std::logic_error(method + " called after StopForCpuSeconds");
    auto reply = client_->Call(method, body, timeout, milliseconds(1000));
    if (!reply) {
      const std::string state = foidd_.Ended() ? "foidd has exited (" + *foidd_.Ended() + ")"
                                               : "foidd still runs";
      throw std::runtime_error("no reply to " + method + " within " +
                               std::to_string(timeout.count()) + " ms; " + state +
                               "; its log:\n" + Log());
    }
    return std::move(*reply);
  }

  // Polls `health` until `count` jobs are terminal; the health reply that saw it.
  json WaitForTerminalJobs(int count, double timeout_s, milliseconds poll_interval) {
    const auto start = Clock::now();
    while (true) {
      ThrowIfStopRequested();
      json health = Call("health", json::object());
      const json& jobs = health["jobs"];
      if (jobs["done"].get<int>() + jobs["failed"].get<int>() + jobs["cancelled"].get<int>() >=
          count)
        return health;
      if (SecondsSince(start) > timeout_s)
        throw std::runtime_error("jobs not finished within " + SecondsText(timeout_s) + ": " +
                                 jobs.dump());
      std::this_thread::sleep_for(poll_interval);
    }
  }

  // Waits until foidd's announcement lists its peers (--peer-discovery after its start), from
  // when a client need not wait for the daemon list to settle (proto/daemon_presence.h).
  void WaitForPeerList(double timeout_s) {
    const foid::transport::DaemonDirectory directory(*participant_);
    const auto start = Clock::now();
    while (true) {
      ThrowIfStopRequested();
      for (const foid::transport::DaemonEntry& entry : directory.Entries())
        if (entry.alive && !entry.announcement.peers.empty()) return;
      if (SecondsSince(start) > timeout_s)
        throw std::runtime_error("foidd's announcement listed no peers within " +
                                 SecondsText(timeout_s));
      std::this_thread::sleep_for(milliseconds(20));
    }
  }

  // Stops foidd (SIGTERM, as the destructor would) and returns the CPU seconds that it and its
  // workers used over the whole session.
  double StopForCpuSeconds() {
    client_.reset();
    participant_.reset();
    foidd_.Stop();
    return foidd_.cpu_seconds();
  }

  double start_seconds() const { return start_seconds_; }
  std::string Log() const { return ReadTail(folder_.path() / "foidd.log", 4000); }

 private:
  static std::vector<std::string> Arguments(const BenchOptions& options, int workers,
                                            const std::filesystem::path& folder) {
    std::vector<std::string> arguments = {
        options.foidd, "--db", (folder / "foid.sqlite").string(), "--domain",
        std::to_string(options.domain), "--workers", std::to_string(workers),
        "--worker-executable", FOID_WORKER};
    if (options.runs_per_unit > 0) {
      arguments.push_back("--runs-per-unit");
      arguments.push_back(std::to_string(options.runs_per_unit));
    }
    return arguments;
  }

  TemporaryFolder folder_;
  ChildProcess foidd_;
  std::uint32_t domain_;
  std::optional<foid::transport::Participant> participant_;
  std::optional<foid::transport::RequestClient> client_;
  double start_seconds_ = 0;
};

// The small design job, distinct per index through its power bound; "mode": "check" keeps the
// application constraint from making any of them infeasible.
json DesignSpec(int index);

std::string SubmitOne(FoiddSession& daemon, const json& spec);

// `foid run SPEC --json`, `copies` processes at once, no daemon: the wall time until the last
// has ended, RunJob's own time (the first's timing.seconds) and the processes' CPU time.
json RunInProcess(const BenchOptions& options, const json& spec, int copies = 1);

}  // namespace foid::bench
