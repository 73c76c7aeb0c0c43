#include "tests/server/flood_probe.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace foid::testing {
namespace {

using Clock = std::chrono::steady_clock;

// Beyond its stay: its match (at most 20 s) and its burst (well under a second on an idle
// machine, a few seconds on a loaded one).
constexpr std::chrono::seconds kFlooderSlack{90};

std::vector<std::string> FlooderArguments(const DaemonProcess& daemon,
                                          const FloodSettings& settings) {
  std::vector<std::string> arguments = {
      FOID_REQUEST_FLOODER,          "--domain",
      std::to_string(daemon.domain()), "--requests",
      std::to_string(settings.requests), "--read-per-second",
      std::to_string(settings.reads_per_second), "--reply-queue",
      std::to_string(settings.reply_queue), "--stay",
      std::to_string(settings.stay_seconds)};
  if (settings.distinct_clients) arguments.push_back("--distinct-clients");
  if (!settings.security_folder.empty())
    arguments.insert(arguments.end(), {"--security", settings.security_folder});
  return arguments;
}

}  // namespace

int CountOccurrences(const std::string& text, const std::string& what) {
  int count = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
    ++count;
  return count;
}

double Percentile(std::vector<double> samples, double q) {
  if (samples.empty()) throw std::invalid_argument("Percentile: no samples");
  std::sort(samples.begin(), samples.end());
  const auto rank = static_cast<std::size_t>(q * static_cast<double>(samples.size()));
  return samples[std::min(samples.size() - 1, rank)];
}

long ResidentKib(int pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) != 0) continue;
    std::istringstream fields(line.substr(6));
    long kib = 0;
    fields >> kib;
    return kib;
  }
  return 0;
}

FloodObservation ObserveFlood(DaemonProcess& daemon, const FloodSettings& settings) {
  FloodObservation observation;
  observation.rss_before_kib = ResidentKib(daemon.pid());
  const std::string log_before = daemon.Log();
  std::atomic<bool> flooding{true};
  ProgramRun flooder_run;
  // The flooder matches within 20 s, writes its burst and stays: far longer means a stall,
  // reported with its and foidd's stacks instead of a test that hangs until CTest kills it.
  const auto time_limit = std::chrono::milliseconds(
      static_cast<long long>((settings.stay_seconds + kFlooderSlack.count()) * 1000));
  std::thread flooder([&] {
    flooder_run = RunProgram(FlooderArguments(daemon, settings), time_limit, {daemon.pid()});
    flooding = false;
  });
  const auto period = std::chrono::microseconds(
      static_cast<long long>(settings.health_period_ms * 1000));
  Clock::time_point next = Clock::now();
  while (flooding.load()) {
    const Clock::time_point start = Clock::now();
    const DaemonProcess::Reply reply = daemon.Call("health", "{}", std::chrono::seconds(10));
    if (reply.status == 0)
      observation.health_ms.push_back(
          std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    else
      ++observation.health_unanswered;
    next += period;
    std::this_thread::sleep_until(std::max(next, Clock::now()));
  }
  flooder.join();
  if (flooder_run.timed_out)
    throw std::runtime_error("foid_request_flooder still ran after " +
                             std::to_string(time_limit.count()) + " ms; its threads and foidd's:" +
                             flooder_run.out + "\nfoidd's log:\n" +
                             daemon.Log().substr(log_before.size()));
  if (flooder_run.exit_code != 0)
    throw std::runtime_error("foid_request_flooder failed (exit " +
                             std::to_string(flooder_run.exit_code) + "): " + flooder_run.out);
  observation.flooder = nlohmann::json::parse(flooder_run.out, nullptr, false);
  observation.rss_after_kib = ResidentKib(daemon.pid());
  observation.log = daemon.Log().substr(log_before.size());
  observation.reply_write_failures =
      CountOccurrences(observation.log, "could not send the reply");
  return observation;
}

}  // namespace foid::testing
