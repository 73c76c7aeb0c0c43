// foid_flood_bench — can one participant that floods foidd stall everyone else?
//
// A real foidd (tests/server/daemon_harness, two workers) on this process's loopback domain.
// foid_request_flooder, a process of its own, writes a burst of `health` requests and then reads
// its replies slowly (or never); meanwhile this process calls `health` every 100 ms as a
// legitimate client. Printed: the legitimate round trips (count, p50, p99, max), the calls
// that went unanswered, foidd's resident memory before and after, the replies foidd could not
// write, and the flooder's own summary. With --security both foidd and the flooder
// authenticate (a project written by `foid security init`), as an authenticated flooder
// would.
//
//   build/bench/foid_flood_bench [--requests N] [--read-per-second R] [--stay S]
//                                [--distinct-clients] [--security] [--json]

#include <iomanip>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "tests/server/daemon_harness.h"
#include "tests/server/flood_probe.h"

namespace {

using nlohmann::json;

json Report(const foid::testing::FloodObservation& observation) {
  json report = {{"health_answered", observation.health_ms.size()},
                 {"health_unanswered", observation.health_unanswered},
                 {"rss_before_kib", observation.rss_before_kib},
                 {"rss_after_kib", observation.rss_after_kib},
                 {"reply_write_failures", observation.reply_write_failures},
                 {"flooder", observation.flooder}};
  if (!observation.health_ms.empty()) {
    report["health_p50_ms"] = foid::testing::Percentile(observation.health_ms, 0.50);
    report["health_p99_ms"] = foid::testing::Percentile(observation.health_ms, 0.99);
    report["health_max_ms"] = foid::testing::Percentile(observation.health_ms, 1.0);
  }
  return report;
}

}  // namespace

int main(int argc, char** argv) {
  foid::testing::FloodSettings settings;
  bool secured = false, as_json = false;
  CLI::App app{"foid_flood_bench: health round trips while another participant floods foidd"};
  app.add_option("--requests", settings.requests, "the flooder's burst")->check(CLI::Range(1, 10'000'000));
  app.add_option("--read-per-second", settings.reads_per_second,
                 "the flooder's reply reads per second (0: never)");
  app.add_option("--stay", settings.stay_seconds, "seconds the flooder stays after its burst");
  app.add_flag("--distinct-clients", settings.distinct_clients,
               "a new client id per flood request");
  app.add_flag("--security", secured, "foidd and the flooder with DDS Security");
  app.add_flag("--json", as_json, "the report as JSON");
  CLI11_PARSE(app, argc, argv);
  try {
    foid::testing::DaemonProcess daemon;
    if (secured) {
      const std::string project = (daemon.folder() / "project").string();
      if (foid::testing::RunProgram({FOID_CLI, "security", "init", project}).exit_code != 0)
        throw std::runtime_error("foid security init failed");
      daemon.UseSecurity(project + "/viewer");
      settings.security_folder = project + "/submitter";
      daemon.Start({"--security", project + "/daemon"});
    } else {
      daemon.Start();
    }
    const json report = Report(foid::testing::ObserveFlood(daemon, settings));
    daemon.Stop();
    if (as_json) {
      std::cout << report.dump(2) << "\n";
      return 0;
    }
    std::cout << std::fixed << std::setprecision(1) << "flood of " << settings.requests
              << " health requests" << (secured ? " (DDS Security)" : "") << ", flooder reads "
              << settings.reads_per_second << "/s: legitimate health "
              << report["health_answered"] << " answered";
    if (report.contains("health_p99_ms"))
      std::cout << ", p50 " << report["health_p50_ms"].get<double>() << " ms, p99 "
                << report["health_p99_ms"].get<double>() << " ms, max "
                << report["health_max_ms"].get<double>() << " ms";
    std::cout << ", " << report["health_unanswered"] << " unanswered; foidd RSS "
              << report["rss_before_kib"] << " → " << report["rss_after_kib"]
              << " KiB; reply writes failed " << report["reply_write_failures"]
              << "; flooder " << report["flooder"].dump() << "\n";
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "foid_flood_bench: " << error.what() << "\n";
    return 1;
  }
}
