// foid_service_bench — what the foidd service costs on this machine, measured from outside:
//   a. round trips of `health` and `status` (sequential, one client);
//   b. throughput of small design jobs on 1 and on 2 workers;
//   c. one 100-run Monte-Carlo experiment on 1 and on 2 workers, next to `foid run` of the same
//      spec in one process.
// Every measurement starts a foidd child of its own on a fresh SQLite file in a temporary
// folder and a DDS domain of this process's own (loopback only, tests/cyclonedds-loopback.xml);
// the child is stopped and reaped and the folder removed on every way out, errors included.
//
// A plain main rather than Google Benchmark: the things measured are multi-process wall-clock
// times of a few long runs, not a loop that a benchmark harness could repeat and time.
// The table goes to stdout, progress to stderr; --json prints one JSON document instead.

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/vfs.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "proto/participant.h"
#include "proto/request_client.h"
#include "proto/uuid.h"

namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

// Set by SIGINT/SIGTERM; every wait loop checks it, so that the children are stopped and the
// temporary folders removed by the destructors on the way out.
volatile std::sig_atomic_t stop_requested = 0;
void RequestStop(int) { stop_requested = 1; }
void ThrowIfStopRequested() {
  if (stop_requested) throw std::runtime_error("interrupted by a signal");
}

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

std::string SecondsText(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", seconds);
  return text;
}

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double Microseconds(Clock::duration duration) {
  return std::chrono::duration<double, std::micro>(duration).count();
}

json LoadAverage() {
  std::ifstream file("/proc/loadavg");
  double one = 0, five = 0, fifteen = 0;
  file >> one >> five >> fifteen;
  return {{"1min", one}, {"5min", five}, {"15min", fifteen}};
}

json ReadExample(const std::string& name) {
  const std::string path = std::string(FOID_EXAMPLES) + "/" + name;
  std::ifstream file(path);
  if (!file) throw std::runtime_error("cannot read " + path);
  return json::parse(file);
}

std::string ReadTail(const std::filesystem::path& path, std::size_t bytes) {
  std::ifstream file(path, std::ios::binary);
  std::stringstream text;
  text << file.rdbuf();
  const std::string all = text.str();
  if (all.empty()) return "(empty)\n";
  return all.size() <= bytes ? all : "…" + all.substr(all.size() - bytes);
}

// Nearest-rank percentiles and the maximum of a sample, in µs.
json Percentiles(std::vector<double> microseconds) {
  std::sort(microseconds.begin(), microseconds.end());
  const auto rank = [&](double p) {
    const std::size_t index = static_cast<std::size_t>(std::ceil(p * microseconds.size()));
    return microseconds[std::clamp<std::size_t>(index, 1, microseconds.size()) - 1];
  };
  return {{"count", microseconds.size()}, {"p50_us", rank(0.50)}, {"p90_us", rank(0.90)},
          {"p99_us", rank(0.99)},         {"max_us", microseconds.back()}};
}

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
json DesignSpec(int index) {
  json spec = ReadExample("design_alpha_1.0.json");
  spec["design"]["application"]["mode"] = "check";
  spec["design"]["power_bound"] = 1.0 + 0.5 * index;
  return spec;
}

std::string SubmitOne(FoiddSession& daemon, const json& spec) {
  const json reply = daemon.Call("submit", spec);
  if (reply["duplicate"].get<bool>())
    throw std::runtime_error("submit reported a duplicate: " + reply.dump());
  return reply["job"].get<std::string>();
}

json MeasureRoundTrips(FoiddSession& daemon, const std::string& method, const json& body,
                       const BenchOptions& options) {
  const std::string text = body.dump();
  for (int call = 0; call < options.warm_up_calls; ++call) daemon.CallText(method, text);
  std::vector<double> microseconds;
  microseconds.reserve(options.round_trips);
  std::size_t reply_bytes = 0;
  for (int call = 0; call < options.round_trips; ++call) {
    if (call % 256 == 0) ThrowIfStopRequested();
    const auto start = Clock::now();
    const auto reply = daemon.CallText(method, text, milliseconds(5000));
    microseconds.push_back(Microseconds(Clock::now() - start));
    if (reply.status != foid::transport::ReplyStatus::kOk)
      throw std::runtime_error(method + " failed: " + reply.error);
    reply_bytes = reply.body.size();
  }
  json stats = Percentiles(std::move(microseconds));
  stats["request_bytes"] = text.size();
  stats["reply_bytes"] = reply_bytes;
  return stats;
}

json MeasureLatency(const BenchOptions& options) {
  std::cerr << "round trips: starting foidd --workers 1\n";
  FoiddSession daemon(options, 1);
  // `status` asks about a finished job, so that no work runs while it is measured.
  const std::string job = SubmitOne(daemon, DesignSpec(0));
  daemon.WaitForTerminalJobs(1, options.job_timeout_s, milliseconds(20));
  std::cerr << "round trips: " << options.round_trips << " × health, status\n";
  json report = {{"foidd_start_s", daemon.start_seconds()}, {"load_average", LoadAverage()}};
  report["health"] = MeasureRoundTrips(daemon, "health", json::object(), options);
  report["status"] = MeasureRoundTrips(daemon, "status", {{"job", job}}, options);
  return report;
}

// `foid run SPEC --json`, `copies` processes at once, no daemon: the wall time until the last
// has ended, RunJob's own time (the first's timing.seconds) and the processes' CPU time.
json RunInProcess(const BenchOptions& options, const json& spec, int copies = 1) {
  const TemporaryFolder folder(options.temporary_root);
  const std::filesystem::path spec_path = folder.path() / "spec.json";
  std::ofstream(spec_path) << spec.dump(2);
  const auto output = [&](int copy) { return folder.path() / ("result" + std::to_string(copy)); };
  const auto start = Clock::now();
  std::vector<std::unique_ptr<ChildProcess>> runs;
  for (int copy = 0; copy < copies; ++copy)
    runs.push_back(std::make_unique<ChildProcess>(
        std::vector<std::string>{FOID_CLI, "run", spec_path.string(), "--json"}, output(copy)));
  const auto timeout = std::chrono::duration<double>(options.job_timeout_s);
  for (const auto& run : runs)
    if (!run->WaitForEnd(timeout - (Clock::now() - start)))
      throw std::runtime_error("foid run did not finish within " +
                               SecondsText(options.job_timeout_s));
  const double wall_s = SecondsSince(start);
  double cpu_s = 0;
  json first;
  for (int copy = 0; copy < copies; ++copy) {
    if (*runs[copy]->Ended() != "exit code 0")
      throw std::runtime_error("foid run ended with " + *runs[copy]->Ended() + ": " +
                               ReadTail(output(copy), 2000));
    std::ifstream file(output(copy));
    const json result = json::parse(file);
    if (result["status"] != "done") throw std::runtime_error("foid run: " + result["status"].dump());
    if (copy == 0) first = result;
    cpu_s += runs[copy]->cpu_seconds();
  }
  return {{"copies", copies},
          {"wall_s", wall_s},
          {"job_s", first.at("timing").at("seconds")},
          {"cpu_s", cpu_s},
          {"load_average", LoadAverage()}};
}

// The median of `foid run` of one design spec over a few runs: what a design job costs
// without the service.
json MeasureDesignInProcess(const BenchOptions& options) {
  constexpr int kRuns = 5;
  std::cerr << "design jobs: " << kRuns << " × foid run (in-process)\n";
  std::vector<double> wall_s, job_s;
  for (int run = 0; run < kRuns; ++run) {
    const json timing = RunInProcess(options, DesignSpec(run));
    wall_s.push_back(timing["wall_s"].get<double>());
    job_s.push_back(timing["job_s"].get<double>());
  }
  std::sort(wall_s.begin(), wall_s.end());
  std::sort(job_s.begin(), job_s.end());
  return {{"runs", kRuns}, {"median_wall_s", wall_s[kRuns / 2]}, {"median_job_s", job_s[kRuns / 2]}};
}

json MeasureDesignThroughput(const BenchOptions& options, int workers) {
  std::cerr << "design jobs: " << options.design_jobs << " on foidd --workers " << workers << "\n";
  FoiddSession daemon(options, workers);
  std::vector<json> specs;
  for (int index = 0; index < options.design_jobs; ++index) specs.push_back(DesignSpec(index));
  std::vector<double> submit_microseconds;
  std::vector<std::string> jobs;
  const auto start = Clock::now();
  for (const json& spec : specs) {
    const auto submit_start = Clock::now();
    jobs.push_back(SubmitOne(daemon, spec));
    submit_microseconds.push_back(Microseconds(Clock::now() - submit_start));
  }
  const double submitted_s = SecondsSince(start);
  const json health = daemon.WaitForTerminalJobs(options.design_jobs, options.job_timeout_s,
                                                 milliseconds(20));
  const double wall_s = SecondsSince(start);
  const json load = LoadAverage();

  // After the clock: every job's own result, to check it and to see where the time went.
  double job_seconds = 0, solver_seconds = 0;
  int done = 0;
  std::size_t result_bytes = 0;
  for (const std::string& job : jobs) {
    const auto reply = daemon.CallText("result", json{{"job", job}}.dump());
    const json result = json::parse(reply.body);
    result_bytes += reply.body.size();
    if (result.value("status", "") != "done") continue;
    ++done;
    job_seconds += result.at("timing").at("seconds").get<double>();
    solver_seconds += result.at("result").at("solver").at("seconds").get<double>();
  }
  const double cpu_s = daemon.StopForCpuSeconds();
  return {{"workers", workers},
          {"jobs", options.design_jobs},
          {"done", done},
          {"failed", health["jobs"]["failed"]},
          {"cancelled", health["jobs"]["cancelled"]},
          {"submit", Percentiles(submit_microseconds)},
          {"submit_request_bytes", specs.front().dump().size()},
          {"submit_all_s", submitted_s},
          {"wall_s", wall_s},
          {"jobs_per_s", options.design_jobs / wall_s},
          {"mean_job_s", done ? job_seconds / done : 0.0},
          {"mean_solver_s", done ? solver_seconds / done : 0.0},
          {"mean_result_bytes", result_bytes / jobs.size()},
          {"session_cpu_s", cpu_s},
          {"foidd_start_s", daemon.start_seconds()},
          {"load_average", load}};
}

json MeasureExperiment(const BenchOptions& options, const json& spec, int workers) {
  std::cerr << "experiment: foidd --workers " << workers << "\n";
  FoiddSession daemon(options, workers);
  const auto start = Clock::now();
  const json submitted = daemon.Call("submit", spec);
  json status;
  // When each unit was seen done (to the poll interval): shows how evenly the workers share.
  std::vector<double> units_done_at_s;
  while (true) {
    ThrowIfStopRequested();
    status = daemon.Call("status", {{"job", submitted["job"]}});
    const double now_s = SecondsSince(start);
    while (static_cast<int>(units_done_at_s.size()) < status["units"]["done"].get<int>())
      units_done_at_s.push_back(now_s);
    const std::string state = status["state"].get<std::string>();
    if (state != "queued" && state != "running") break;
    if (SecondsSince(start) > options.job_timeout_s)
      throw std::runtime_error("the experiment did not finish within " +
                               SecondsText(options.job_timeout_s) + ": " + status.dump());
    std::this_thread::sleep_for(milliseconds(20));
  }
  const double wall_s = SecondsSince(start);
  const json load = LoadAverage();
  if (status["state"] != "done") throw std::runtime_error("the experiment ended " + status.dump());
  const auto reply = daemon.CallText("result", json{{"job", submitted["job"]}}.dump());
  const json result = json::parse(reply.body);
  return {{"workers", workers},
          {"units", submitted["units"]},
          {"wall_s", wall_s},
          {"job_s", result.at("timing").at("seconds")},
          {"queued_s", result.at("timing").at("queued_seconds")},
          {"units_done_at_s", units_done_at_s},
          {"result_bytes", reply.body.size()},
          {"session_cpu_s", daemon.StopForCpuSeconds()},
          {"load_average", load}};
}

std::string FileSystemType(const std::string& path) {
  struct statfs info {};
  if (statfs(path.c_str(), &info) != 0) return "unknown";
  switch (static_cast<unsigned long>(info.f_type)) {
    case 0x01021994: return "tmpfs (fsync costs nothing)";
    case 0xEF53: return "ext2/3/4";
    case 0x58465342: return "xfs";
    case 0x9123683E: return "btrfs";
    case 0x794C7630: return "overlayfs";
    default: {
      char text[32];
      std::snprintf(text, sizeof text, "type 0x%lx", static_cast<unsigned long>(info.f_type));
      return text;
    }
  }
}

std::string Format(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}


void PrintTable(const json& report, std::ostream& out) {
  const json& load = report["load_average_start"];
  out << "foid service bench: foidd children on loopback DDS domain " << report["domain"]
      << ", databases on " << report["temporary_root"].get<std::string>() << " ("
      << report["temporary_file_system"].get<std::string>() << ")\n"
      << "load average at start " << load["1min"] << " " << load["5min"] << " " << load["15min"]
      << " (1/5/15 min), " << report["cores"] << " cores\n\n";

  const json& trips = report["round_trips"];
  out << "request-reply round trips (" << trips["health"]["count"]
      << " sequential calls after " << report["options"]["warm_up_calls"] << " warm-up calls)\n"
      << "  method        p50         p90         p99         max   request     reply\n";
  for (const char* method : {"health", "status"}) {
    const json& stats = trips[method];
    out << "  " << std::left << std::setw(8) << method << std::right;
    for (const char* key : {"p50_us", "p90_us", "p99_us", "max_us"})
      out << Format("%9.0f µs", stats[key].get<double>());
    out << Format("%8.0f B", stats["request_bytes"].get<double>())
        << Format("%8.0f B", stats["reply_bytes"].get<double>()) << "\n";
  }

  const json& designs = report["design_throughput"];
  out << "\ndesign jobs (examples/design_alpha_1.0.json, power_bound 1, 1.5, 2, …; mode check)\n"
      << "  workers  jobs  failed   submit p50   submit p99  all submitted       wall"
         "      throughput  mean job  mean solver    CPU used\n";
  for (const json& row : designs["runs"]) {
    out << Format("  %7.0f", row["workers"].get<double>())
        << Format("%6.0f", row["jobs"].get<double>())
        << Format("%8.0f", row["failed"].get<double>())
        << Format("%10.0f µs", row["submit"]["p50_us"].get<double>())
        << Format("%10.0f µs", row["submit"]["p99_us"].get<double>())
        << Format("%13.2f s", row["submit_all_s"].get<double>())
        << Format("%9.2f s", row["wall_s"].get<double>())
        << Format("%9.1f jobs/s", row["jobs_per_s"].get<double>())
        << Format("%7.1f ms", 1e3 * row["mean_job_s"].get<double>())
        << Format("%10.1f ms", 1e3 * row["mean_solver_s"].get<double>())
        << Format("%8.2f s", row["session_cpu_s"].get<double>())
        << Format(" = %.2f cores\n", row["session_cpu_s"].get<double>() / row["wall_s"].get<double>());
  }
  const json& alone = designs["foid_run"];
  out << Format("  speed-up 2 vs 1 worker: %.2f ×;", designs["speed_up"].get<double>())
      << Format(" foid run of one design: %.1f ms in RunJob", 1e3 * alone["median_job_s"].get<double>())
      << Format(", %.0f ms process wall (median of 5)\n", 1e3 * alone["median_wall_s"].get<double>())
      << "  (mean job: the daemon's started-to-finished time; CPU used: foidd and its workers over"
         " the whole session, and that over the wall time)\n";

  if (!report.contains("experiment")) return;
  const json& experiment = report["experiment"];
  out << "\nexperiment (examples/paper_experiment_alpha_0.9.json: CVODE, 3 power bounds × 100 "
         "runs, "
      << experiment["runs"][0]["units"] << " units)\n";
  for (const json& row : experiment["runs"]) {
    out << Format("  foidd, %.0f worker(s)      ", row["workers"].get<double>())
        << Format("%8.2f s submit to done", row["wall_s"].get<double>())
        << Format(" (%.2f s running),", row["job_s"].get<double>())
        << Format(" %.2f s CPU", row["session_cpu_s"].get<double>())
        << Format(" = %.2f cores\n", row["session_cpu_s"].get<double>() / row["wall_s"].get<double>());
    out << "    units done at";
    for (const json& at : row["units_done_at_s"]) out << Format(" %.1f", at.get<double>());
    out << " s\n";
  }
  out << Format("  speed-up 2 vs 1 worker:   %8.2f ×\n", experiment["speed_up"].get<double>());
  const json& run = experiment["foid_run"];
  out << Format("  foid run (one process)   %8.2f s process wall", run["wall_s"].get<double>())
      << Format(" (%.2f s in RunJob),", run["job_s"].get<double>())
      << Format(" %.2f s CPU\n", run["cpu_s"].get<double>());
  const json& pair = experiment["foid_run_pair"];
  out << Format("  2 × foid run at once      %8.2f s until both ended", pair["wall_s"].get<double>())
      << Format(", %.2f s CPU", pair["cpu_s"].get<double>())
      << Format(": the machine's own 2-process speed-up now %.2f ×\n",
                experiment["machine_speed_up"].get<double>());
}

json RunBench(const BenchOptions& options) {
  json report = {{"domain", options.domain},
                 {"cores", std::thread::hardware_concurrency()},
                 {"temporary_root", options.temporary_root},
                 {"temporary_file_system", FileSystemType(options.temporary_root)},
                 {"load_average_start", LoadAverage()},
                 {"options",
                  {{"jobs", options.design_jobs},
                   {"calls", options.round_trips},
                   {"warm_up_calls", options.warm_up_calls},
                   {"runs_per_unit", options.runs_per_unit}}}};
  report["round_trips"] = MeasureLatency(options);

  json designs = json::array();
  for (int workers : {1, 2}) designs.push_back(MeasureDesignThroughput(options, workers));
  const double design_speed_up =
      designs[1]["jobs_per_s"].get<double>() / designs[0]["jobs_per_s"].get<double>();
  report["design_throughput"] = {
      {"runs", designs}, {"speed_up", design_speed_up}, {"foid_run", MeasureDesignInProcess(options)}};

  if (!options.skip_experiment) {
    const json spec = ReadExample("paper_experiment_alpha_0.9.json");
    json runs = json::array();
    for (int workers : {1, 2}) runs.push_back(MeasureExperiment(options, spec, workers));
    std::cerr << "experiment: foid run (in-process), once and twice at once\n";
    const json in_process = RunInProcess(options, spec);
    // The control: what two independent processes gain here, on a machine others share.
    const json in_process_pair = RunInProcess(options, spec, 2);
    report["experiment"] = {
        {"runs", runs},
        {"speed_up", runs[0]["wall_s"].get<double>() / runs[1]["wall_s"].get<double>()},
        {"foid_run", in_process},
        {"foid_run_pair", in_process_pair},
        {"machine_speed_up", 2 * in_process["wall_s"].get<double>() /
                                 in_process_pair["wall_s"].get<double>()}};
  }
  report["load_average_end"] = LoadAverage();
  return report;
}

}  // namespace

int main(int argc, char** argv) {
  BenchOptions options;
  if (const char* tmpdir = std::getenv("TMPDIR"); tmpdir && *tmpdir) options.temporary_root = tmpdir;
  CLI::App app{"foid_service_bench: round trips, design-job throughput and experiment time of "
               "foidd over loopback DDS, each on a foidd child of its own"};
  app.add_option("--jobs", options.design_jobs, "design jobs per throughput run")
      ->check(CLI::Range(1, 100000))->capture_default_str();
  app.add_option("--calls", options.round_trips, "timed health and status calls each")
      ->check(CLI::Range(1, 10000000))->capture_default_str();
  app.add_option("--warm-up", options.warm_up_calls, "untimed calls before them")
      ->check(CLI::Range(0, 100000))->capture_default_str();
  app.add_option("--runs-per-unit", options.runs_per_unit, "foidd --runs-per-unit (0: its default)")
      ->check(CLI::Range(0, 1000000))->capture_default_str();
  app.add_option("--domain", options.domain, "DDS domain id of the foidd children")
      ->check(CLI::Range(0, 232))->capture_default_str();
  app.add_option("--start-timeout", options.start_timeout_s, "s for foidd to answer health")
      ->capture_default_str();
  app.add_option("--job-timeout", options.job_timeout_s, "s for any one measurement's jobs")
      ->capture_default_str();
  app.add_option("--tmp", options.temporary_root, "where the databases go (default $TMPDIR or /tmp)");
  app.add_option("--foidd", options.foidd, "the foidd executable")->capture_default_str();
  app.add_flag("--skip-experiment", options.skip_experiment, "leave out the 100-run experiment");
  app.add_flag("--json", options.json_output, "print one JSON document instead of the table");
  CLI11_PARSE(app, argc, argv);

  std::signal(SIGINT, RequestStop);
  std::signal(SIGTERM, RequestStop);
  std::signal(SIGPIPE, SIG_IGN);
  setenv("CYCLONEDDS_URI", "file://" FOID_CYCLONEDDS_LOOPBACK_XML, /*overwrite=*/1);

  json report;
  try {
    report = RunBench(options);
  } catch (const std::exception& error) {
    std::cerr << "foid_service_bench: error: " << error.what() << "\n";
    return 1;
  }
  if (options.json_output) {
    std::cout << report.dump(2) << "\n";
  } else {
    PrintTable(report, std::cout);
  }
  bool clean = true;
  for (const json& row : report["design_throughput"]["runs"])
    clean = clean && row["failed"] == 0 && row["done"] == row["jobs"];
  if (!clean) std::cerr << "foid_service_bench: some design jobs did not end done\n";
  return clean ? 0 : 1;
}
