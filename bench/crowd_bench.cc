// foid_crowd_bench — many clients joining foidd at once.
//
// A real foidd (tests/server/daemon_harness, two workers) on this process's loopback domain;
// N participants of this process are created at once, each a client that waits for foidd and
// calls `health` (tests/server/crowd_probe.h). Printed: how many were answered, the
// discovery time (participant created → foidd matched) and the first answer's time (p50, p99,
// max), the time until the last answer, and foidd's resident memory before, with the crowd,
// and after it left.
//
//   build/bench/foid_crowd_bench [--clients N] [--json]

#include <iomanip>
#include <iostream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "tests/server/crowd_probe.h"
#include "tests/server/daemon_harness.h"
#include "tests/server/flood_probe.h"

namespace {

nlohmann::json Spread(const std::vector<double>& samples) {
  if (samples.empty()) return {{"count", 0}};
  return {{"count", samples.size()},
          {"p50_ms", foid::testing::Percentile(samples, 0.50)},
          {"p99_ms", foid::testing::Percentile(samples, 0.99)},
          {"max_ms", foid::testing::Percentile(samples, 1.0)}};
}

}  // namespace

int main(int argc, char** argv) {
  int clients = 200;
  bool as_json = false;
  CLI::App app{"foid_crowd_bench: many clients joining foidd at once"};
  app.add_option("--clients", clients, "participants that join")->check(CLI::Range(1, 2000));
  app.add_flag("--json", as_json, "the report as JSON");
  CLI11_PARSE(app, argc, argv);
  try {
    foid::testing::DaemonProcess daemon;
    daemon.Start();
    const foid::testing::CrowdObservation crowd = foid::testing::ObserveCrowd(daemon, clients);
    daemon.Stop();
    const nlohmann::json report = {{"clients", crowd.clients},
                                   {"answered", crowd.answered},
                                   {"discovery", Spread(crowd.discovery_ms)},
                                   {"first_answer", Spread(crowd.first_call_ms)},
                                   {"all_answered_ms", crowd.all_answered_ms},
                                   {"rss_before_kib", crowd.rss_before_kib},
                                   {"rss_with_crowd_kib", crowd.rss_with_crowd_kib},
                                   {"rss_after_kib", crowd.rss_after_kib}};
    if (as_json) {
      std::cout << report.dump(2) << "\n";
      return 0;
    }
    std::cout << std::fixed << std::setprecision(1) << crowd.answered << " of " << crowd.clients
              << " clients answered; discovery " << report["discovery"].dump()
              << "; first answer " << report["first_answer"].dump() << "; all answered after "
              << crowd.all_answered_ms << " ms; foidd RSS " << crowd.rss_before_kib << " → "
              << crowd.rss_with_crowd_kib << " → " << crowd.rss_after_kib << " KiB\n";
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "foid_crowd_bench: " << error.what() << "\n";
    return 1;
  }
}
