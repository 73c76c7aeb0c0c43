#include "tests/server/daemon_harness.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "proto/uuid.h"
#include "tests/proto/loopback_domain.h"
#include "tests/support/wait_until.h"

namespace foid::testing {
namespace {

using nlohmann::json;

// Waits for a child; false if it still runs after `timeout`.
bool WaitForExit(pid_t pid, std::chrono::milliseconds timeout, int& status) {
  return test_support::WaitUntil(std::chrono::steady_clock::now() + timeout,
                                 [&] { return waitpid(pid, &status, WNOHANG) == pid; });
}

std::vector<char*> Argv(std::vector<std::string>& arguments) {
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);
  return argv;
}

// Every thread's stack of process `pid`, by gdb in batch mode (gdb may be missing: then it says
// so instead).
std::string ThreadBacktraces(int pid) {
  const std::string command = "gdb -p " + std::to_string(pid) +
                              " -batch -nx -ex 'thread apply all bt' 2>&1";
  std::string traces = "\n--- threads of process " + std::to_string(pid) + " ---\n";
  FILE* gdb = popen(command.c_str(), "r");
  if (gdb == nullptr) return traces + "(could not run gdb)\n";
  char line[4096];
  while (std::fgets(line, sizeof line, gdb) != nullptr) traces += line;
  pclose(gdb);
  return traces;
}

// CTest kills a test at its TIMEOUT and shows nothing of why. Shortly before (at
// FOID_TEST_STALL_REPORT_S seconds, which tests/CMakeLists.txt sets for every test; benches
// leave it unset), this prints the stacks of the test process's threads and of its children
// (foidd, the workers, a flooder) to stderr, then aborts, so that a stalled daemon test fails
// and says where it waited.
void ReportStall(std::chrono::seconds after) {
  const std::string self = std::to_string(getpid());
  // Into a file, not a pipe: gdb stops this process's threads, the reader of a pipe included.
  const std::string file = "/tmp/foid-test-stall-" + self + ".txt";
  const std::string children = "$(ps -o pid= --ppid " + self + ")";
  const std::string command = "for p in " + self + " " + children +
                              "; do echo \"--- threads of process $p ---\"; gdb -p $p -batch -nx "
                              "-ex 'thread apply all bt' 2>&1; done > " + file;
  std::fprintf(stderr, "\nThis test still runs after %lld s; the stacks of its processes:\n",
               static_cast<long long>(after.count()));
  if (std::system(command.c_str()) == 0) {
    std::ifstream traces(file);
    std::cerr << traces.rdbuf() << std::flush;
  }
  std::remove(file.c_str());
  std::abort();
}

const bool stall_reporter_started = [] {
  const char* setting = std::getenv("FOID_TEST_STALL_REPORT_S");
  if (setting == nullptr) return false;
  const std::chrono::seconds after(std::atoll(setting));
  if (after.count() <= 0) return false;
  std::thread([after] {
    std::this_thread::sleep_for(after);
    ReportStall(after);
  }).detach();
  return true;
}();

}  // namespace

std::uint32_t UseLoopbackDomain() { return transport::test_support::UseLoopbackDomain(); }

ProgramRun RunProgram(const std::vector<std::string>& arguments) {
  return RunProgram(arguments, std::nullopt, {});
}

ProgramRun RunProgram(const std::vector<std::string>& arguments,
                      std::optional<std::chrono::milliseconds> time_limit,
                      const std::vector<int>& trace_also) {
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) throw std::runtime_error("pipe failed");
  std::vector<std::string> copy = arguments;
  std::vector<char*> argv = Argv(copy);
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(pipe_fds[1], STDOUT_FILENO);
    close(pipe_fds[0]);
    close(pipe_fds[1]);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(pipe_fds[1]);
  ProgramRun run;
  const auto started = std::chrono::steady_clock::now();
  char buffer[65536];
  for (;;) {
    int wait_ms = -1;  // no limit: until it closes its output
    if (time_limit) {
      const auto left = *time_limit - std::chrono::duration_cast<std::chrono::milliseconds>(
                                          std::chrono::steady_clock::now() - started);
      wait_ms = static_cast<int>(std::clamp<long long>(left.count(), 0, 1000));
    }
    pollfd readable{pipe_fds[0], POLLIN, 0};
    const int ready = poll(&readable, 1, wait_ms);
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) {
      if (std::chrono::steady_clock::now() - started < *time_limit) continue;
      // Over its limit: what every thread of it (and of the processes it talks to) is doing
      // says why, where a bare timeout would say nothing.
      run.timed_out = true;
      run.out += ThreadBacktraces(pid);
      for (const int traced : trace_also) run.out += ThreadBacktraces(traced);
      kill(pid, SIGKILL);
      break;
    }
    const ssize_t got = read(pipe_fds[0], buffer, sizeof buffer);
    if (got <= 0) break;
    run.out.append(buffer, static_cast<std::size_t>(got));
  }
  close(pipe_fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return run;
}

ProgramRun RunClient(std::vector<std::string> arguments, std::uint32_t domain) {
  arguments.insert(arguments.begin(), FOID_CLI);
  arguments.push_back("--domain");
  arguments.push_back(std::to_string(domain));
  return RunProgram(arguments);
}

json ReadExample(const std::string& name) {
  std::ifstream file(std::string(FOID_EXAMPLES) + "/" + name);
  if (!file) throw std::runtime_error("cannot read example " + name);
  return json::parse(file);
}

std::string WriteSpec(const std::filesystem::path& folder, const std::string& name,
                      const json& spec) {
  const std::filesystem::path path = folder / name;
  std::ofstream(path) << spec.dump(2);
  return path.string();
}

json WithoutTimes(json result) {
  result.erase("job");
  result.erase("daemon");  // where it ran (docs/service.md "Several daemons")
  result.erase("timing");
  json& body = result["result"];
  // The solver's time, in total and per attempt of the recovery ladder.
  const auto erase_seconds = [](json& solver) {
    solver.erase("seconds");
    for (json& attempt : solver["attempts"]) attempt.erase("seconds");
  };
  if (body.is_object() && body.contains("solver")) erase_seconds(body["solver"]);
  if (body.is_object() && body.contains("monte_carlo")) {
    for (json& row : body["monte_carlo"]["table"]) erase_seconds(row["design"]["solver"]);
    if (body["monte_carlo"].contains("least_costly_design"))  // a min-power search
      erase_seconds(body["monte_carlo"]["least_costly_design"]["solver"]);
  }
  return result;
}

DaemonProcess::DaemonProcess() : domain_(UseLoopbackDomain()) {}

DaemonProcess::~DaemonProcess() {
  client_.reset();
  participant_.reset();
  if (pid_ > 0) Kill();
}

void DaemonProcess::Start(const std::vector<std::string>& extra_arguments) {
  std::vector<std::string> arguments = {FOIDD,         "--db",       database(),
                                        "--domain",    std::to_string(domain_),
                                        "--workers",   "2",
                                        "--worker-executable", FOID_WORKER};
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer reserves terabytes of address space: an RLIMIT_AS stops its workers.
  arguments.insert(arguments.end(), {"--worker-memory-mib", "0"});
#endif
  if (!daemon_id_.empty()) arguments.insert(arguments.end(), {"--daemon-id", daemon_id_});
  arguments.insert(arguments.end(), extra_arguments.begin(), extra_arguments.end());
  if (launcher_) arguments = launcher_(arguments);
  std::vector<char*> argv = Argv(arguments);
  const std::string log = folder_.File("foidd.log");
  pid_ = fork();
  if (pid_ == 0) {
    const int log_fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    dup2(log_fd, STDERR_FILENO);
    dup2(log_fd, STDOUT_FILENO);
    execv(argv[0], argv.data());
    _exit(127);
  }
  if (!participant_ && !healthy_) {
    participant_.emplace(domain_, security_folder_);
    client_.emplace(*participant_, transport::RandomUuid());
  }
  const bool answered =
      test_support::WaitUntil(std::chrono::steady_clock::now() + std::chrono::seconds(30), [&] {
        if (!Running())
          throw std::runtime_error("foidd exited at start-up (" + last_exit_ + "): " + Log());
        return healthy_ ? healthy_() : Call("health", "{}", std::chrono::seconds(2)).status == 0;
      });
  if (answered) return;
  throw std::runtime_error("foidd did not answer health within 30 s: " + Log());
}

int DaemonProcess::Stop() {
  if (pid_ <= 0) return -1;
  kill(pid_, SIGTERM);
  int status = 0;
  if (!WaitForExit(pid_, std::chrono::seconds(30), status)) {
    Kill();
    throw std::runtime_error("foidd did not stop within 30 s of SIGTERM");
  }
  pid_ = -1;
  return status;
}

void DaemonProcess::Kill() {
  if (pid_ <= 0) return;
  kill(pid_, SIGKILL);
  int status = 0;
  waitpid(pid_, &status, 0);
  pid_ = -1;
}

bool DaemonProcess::Running() {
  if (pid_ <= 0) return false;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) == pid_) {
    pid_ = -1;
    last_exit_ = WIFEXITED(status) ? "exit code " + std::to_string(WEXITSTATUS(status))
                                   : "signal " + std::to_string(WTERMSIG(status));
    return false;
  }
  return true;
}

DaemonProcess::Reply DaemonProcess::Call(const std::string& method, const std::string& body,
                                         std::chrono::milliseconds timeout) {
  if (!client_) throw std::logic_error("DaemonProcess::Call: no participant of its own (UseLauncher)");
  Reply reply;
  const auto message = client_->Call(transport::RandomUuid(), method, body, timeout,
                                     std::chrono::milliseconds(500), daemon_id_);
  if (!message) return reply;
  reply.status = static_cast<int>(message->status);
  reply.error = message->error;
  reply.body = json::parse(message->body, nullptr, false);
  return reply;
}

std::string DaemonProcess::Log() const {
  std::ifstream file(folder_.File("foidd.log"));
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

}  // namespace foid::testing
