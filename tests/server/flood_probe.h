#pragma once

// What a legitimate client sees while another participant floods foidd: the flood test
// (tests/server/daemon_flood_test.cc, a short setting) and bench/flood_bench.cc (the long
// ones, with figures) run the same probe.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/server/daemon_harness.h"

namespace foid::testing {

struct FloodSettings {
  int requests = 10'000;          ///< the flooder's burst
  double reads_per_second = 10;   ///< its reply reading after the burst (0: never)
  int reply_queue = 16;           ///< its reply reader's max_samples
  double stay_seconds = 8;        ///< how long it stays after the burst
  bool distinct_clients = false;  ///< a new client id per flood request
  std::string security_folder;    ///< the flooder's identity (empty: none)
  double health_period_ms = 100;  ///< the legitimate client's call period
};

struct FloodObservation {
  std::vector<double> health_ms;  ///< each legitimate health round trip, answered ones
  int health_unanswered = 0;      ///< calls that got no reply within 10 s
  nlohmann::json flooder;         ///< foid_request_flooder's summary
  long rss_before_kib = 0;        ///< foidd's resident memory before the flood
  long rss_after_kib = 0;         ///< … and once the flooder has left
  int reply_write_failures = 0;   ///< foidd log lines "could not send the reply"
  std::string log;                ///< foidd's log, for a failing test's message
};

/// Starts foid_request_flooder against `daemon` (which runs) and, from the moment its burst
/// begins until it leaves, calls `health` every settings.health_period_ms through the
/// harness's own participant (a separate process from the flooder: each stays on its own
/// DDS stack).
FloodObservation ObserveFlood(DaemonProcess& daemon, const FloodSettings& settings);

/// How often `what` occurs in `text` (foidd log lines).
int CountOccurrences(const std::string& text, const std::string& what);

/// Nearest-rank percentile (0 ≤ q ≤ 1) of non-empty `samples`.
double Percentile(std::vector<double> samples, double q);

/// The resident set of process `pid` in KiB (/proc/PID/status VmRSS), 0 if unreadable.
long ResidentKib(int pid);

}  // namespace foid::testing
