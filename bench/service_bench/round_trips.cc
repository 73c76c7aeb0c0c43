// a. Request-reply round trips of `health` (a COUNT query on SQLite) and `status` (one job
// lookup), one at a time, to a foidd child with one worker.
#include <chrono>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "bench/service_bench/measurements.h"

namespace foid::bench {
namespace {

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

// A whole `foid` command against the same foidd, as a user types it: the process's start, its
// DDS participant and discovery, the calls, the printing and the exit. Measured once foidd's
// announcement lists its peers, as it does from --peer-discovery after its start on: then the
// client stops discovering as soon as it holds them (proto/daemon_presence.h).
json MeasureCommand(FoiddSession& daemon, const BenchOptions& options,
                    const std::vector<std::string>& command) {
  constexpr int kCommands = 20;
  daemon.WaitForPeerList(30);
  const TemporaryFolder folder(options.temporary_root);
  const std::filesystem::path output = folder.path() / "output.json";
  std::vector<std::string> arguments = {FOID_CLI, "--domain", std::to_string(options.domain)};
  arguments.insert(arguments.end(), command.begin(), command.end());
  arguments.push_back("--json");
  std::vector<double> microseconds;
  double cpu_s = 0;
  for (int run = 0; run < kCommands; ++run) {
    ThrowIfStopRequested();
    const auto start = Clock::now();
    ChildProcess client(arguments, output);
    if (!client.WaitForEnd(std::chrono::seconds(60)))
      throw std::runtime_error("foid " + command[0] + " did not end within 60 s");
    microseconds.push_back(Microseconds(Clock::now() - start));
    if (*client.Ended() != "exit code 0")
      throw std::runtime_error("foid " + command[0] + " ended with " + *client.Ended() + ": " +
                               ReadTail(output, 2000));
    cpu_s += client.cpu_seconds();
  }
  json stats = Percentiles(std::move(microseconds));
  stats["mean_cpu_us"] = 1e6 * cpu_s / kCommands;
  return stats;
}

}  // namespace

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
  std::cerr << "round trips: 20 × each of the whole commands foid health, foid wait (a finished job)\n";
  report["foid_health_command"] = MeasureCommand(daemon, options, {"health"});
  // Two calls (status, then result) and a job-event reader: a command that ends after more
  // than one request.
  report["foid_wait_command"] = MeasureCommand(daemon, options, {"wait", job});
  return report;
}

}  // namespace foid::bench
