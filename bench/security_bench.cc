// foid_security_bench — what DDS Security costs a foid round trip, and what it refuses.
//
// A real foidd (tests/server/daemon_harness) plain, then the same with `--security` (a project
// written by `foid security init` in a temporary folder), on this process's loopback domain:
//   a. CALLS sequential `health` and `status` round trips (after 50 warm-up calls) from one
//      client of the harness, p50/p90/p99/max, plain and secured side by side;
//   b. a fresh `foid health` process, start to exit (participant creation, discovery and, when
//      secured, the authentication handshake), median of 5;
//   c. the refusals: a viewer's submit, a client without credentials, one of another CA.
// The machine may be shared: the load average is printed; compare runs at similar loads.
//
//   build/bench/foid_security_bench [--calls N] [--json]

#include <stdlib.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/server/daemon_harness.h"

namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;
using foid::testing::DaemonProcess;
using foid::testing::RunClient;
using foid::testing::RunProgram;

double Microseconds(Clock::duration duration) {
  return std::chrono::duration<double, std::micro>(duration).count();
}

// Nearest-rank percentiles of `samples` (µs).
json Percentiles(std::vector<double> samples) {
  std::sort(samples.begin(), samples.end());
  const auto at = [&samples](double q) {
    return samples[std::min(samples.size() - 1, static_cast<std::size_t>(q * samples.size()))];
  };
  return {{"count", samples.size()},
          {"p50_us", at(0.50)},
          {"p90_us", at(0.90)},
          {"p99_us", at(0.99)},
          {"max_us", samples.back()}};
}

std::string LoadAverage() {
  std::ifstream file("/proc/loadavg");
  std::string one, five, fifteen;
  file >> one >> five >> fifteen;
  return one + " " + five + " " + fifteen;
}

json RoundTrips(DaemonProcess& daemon, const std::string& method, const std::string& body,
                int calls) {
  for (int call = 0; call < 50; ++call) daemon.Call(method, body);
  std::vector<double> samples;
  for (int call = 0; call < calls; ++call) {
    const Clock::time_point start = Clock::now();
    const DaemonProcess::Reply reply = daemon.Call(method, body, std::chrono::seconds(10));
    samples.push_back(Microseconds(Clock::now() - start));
    if (reply.status != 0) throw std::runtime_error(method + " failed: " + reply.error);
  }
  return Percentiles(std::move(samples));
}

// A fresh `foid ARGUMENTS` process: its exit code and wall time (median of `runs`).
json ClientProcess(const DaemonProcess& daemon, const std::vector<std::string>& arguments,
                   int runs) {
  std::vector<double> seconds;
  int exit_code = -1;
  for (int run = 0; run < runs; ++run) {
    const Clock::time_point start = Clock::now();
    exit_code = RunClient(arguments, daemon.domain()).exit_code;
    seconds.push_back(Microseconds(Clock::now() - start) * 1e-6);
  }
  std::sort(seconds.begin(), seconds.end());
  return {{"exit_code", exit_code}, {"median_s", seconds[seconds.size() / 2]}};
}

json Measure(DaemonProcess& daemon, const std::vector<std::string>& security, int calls) {
  const std::string spec = foid::testing::WriteSpec(
      daemon.folder(), "simulate.json", foid::testing::ReadExample("simulate_alpha_0.9.json"));
  std::vector<std::string> submit = {"submit", spec, "--wait", "--json"};
  submit.insert(submit.end(), security.begin(), security.end());
  const foid::testing::ProgramRun run = RunClient(submit, daemon.domain());
  if (run.exit_code != 0) throw std::runtime_error("submit failed: " + run.out);
  const std::string job = json::parse(run.out)["job"];
  std::vector<std::string> health = {"health"};
  health.insert(health.end(), security.begin(), security.end());
  return {{"health", RoundTrips(daemon, "health", "{}", calls)},
          {"status", RoundTrips(daemon, "status", json{{"job", job}}.dump(), calls)},
          {"foid_health_process", ClientProcess(daemon, health, 5)}};
}

}  // namespace

int main(int argc, char** argv) {
  int calls = 1000;
  bool as_json = false;
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    if (argument == "--json")
      as_json = true;
    else if (argument == "--calls" && i + 1 < argc)
      calls = std::max(1, std::atoi(argv[++i]));
    else {
      std::cerr << "usage: foid_security_bench [--calls N] [--json]\n";
      return 2;
    }
  }
  try {
    json report = {{"calls", calls}, {"load_average_start", LoadAverage()}};
    {
      std::cerr << "foid_security_bench: plain foidd\n";
      DaemonProcess plain;
      plain.Start();
      report["plain"] = Measure(plain, {}, calls);
    }
    DaemonProcess secured;
    const std::string project = (secured.folder() / "project").string();
    if (RunProgram({FOID_CLI, "security", "init", project}).exit_code != 0)
      throw std::runtime_error("foid security init failed");
    std::cerr << "foid_security_bench: foidd --security " << project << "/daemon\n";
    secured.UseSecurity(project + "/submitter");
    secured.Start({"--security", project + "/daemon"});
    report["secured"] = Measure(secured, {"--security", project + "/submitter"}, calls);
    const std::string spec = foid::testing::WriteSpec(
        secured.folder(), "simulate.json", foid::testing::ReadExample("simulate_alpha_0.9.json"));
    const std::string other = (secured.folder() / "other").string();
    if (RunProgram({FOID_CLI, "security", "init", other}).exit_code != 0)
      throw std::runtime_error("foid security init (other CA) failed");
    report["refusals"] = {
        {"viewer_submit",
         ClientProcess(secured, {"submit", spec, "--security", project + "/viewer"}, 1)},
        {"no_credentials_list", ClientProcess(secured, {"list", "--timeout", "3"}, 1)},
        {"other_ca_list",
         ClientProcess(secured, {"list", "--timeout", "3", "--security", other + "/submitter"},
                       1)}};
    report["load_average_end"] = LoadAverage();
    secured.Stop();
    if (as_json) {
      std::cout << report.dump(2) << "\n";
      return 0;
    }
    std::printf(
        "foid_security_bench: %d sequential calls each after 50 warm-up calls; load "
        "average %s at start, %s at end\n",
        calls, report["load_average_start"].get<std::string>().c_str(),
        report["load_average_end"].get<std::string>().c_str());
    std::printf("  %-8s %-8s %10s %10s %10s %10s   %s\n", "method", "foidd", "p50", "p90", "p99",
                "max", "fresh `foid health` process");
    for (const char* method : {"health", "status"})
      for (const char* mode : {"plain", "secured"}) {
        const json& stats = report[mode][method];
        std::printf("  %-8s %-8s %7.0f µs %7.0f µs %7.0f µs %7.0f µs", method, mode,
                    stats["p50_us"].get<double>(), stats["p90_us"].get<double>(),
                    stats["p99_us"].get<double>(), stats["max_us"].get<double>());
        if (std::string(method) == "health")
          std::printf("   %.3f s (median of 5)",
                      report[mode]["foid_health_process"]["median_s"].get<double>());
        std::printf("\n");
      }
    const json& refusals = report["refusals"];
    std::printf(
        "refusals (exit code, wall time):\n"
        "  viewer submit            exit %d in %.3f s (7: not permitted)\n"
        "  list without credentials exit %d in %.3f s (5: no answer, --timeout 3)\n"
        "  list with another CA     exit %d in %.3f s (5: no answer, --timeout 3)\n",
        refusals["viewer_submit"]["exit_code"].get<int>(),
        refusals["viewer_submit"]["median_s"].get<double>(),
        refusals["no_credentials_list"]["exit_code"].get<int>(),
        refusals["no_credentials_list"]["median_s"].get<double>(),
        refusals["other_ca_list"]["exit_code"].get<int>(),
        refusals["other_ca_list"]["median_s"].get<double>());
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "foid_security_bench: " << error.what() << "\n";
    return 1;
  }
}
