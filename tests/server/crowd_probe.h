#pragma once

// Many clients joining foidd at once: the many-clients test (tests/server/daemon_crowd_test.cc)
// and bench/crowd_bench.cc run the same probe. The clients are participants of this one process
// (one Cyclone domain instance, so one participant index: a host's unicast discovery has only
// MaxAutoParticipantIndex + 1 of those, 24 in the tests' configuration).

#include <vector>

#include "tests/server/daemon_harness.h"

namespace foid::testing {

struct CrowdObservation {
  int clients = 0;
  int answered = 0;                 ///< clients whose health call was answered
  std::vector<double> discovery_ms;  ///< per client: participant created → daemon matched
  std::vector<double> first_call_ms;  ///< per client: participant created → health answered
  double all_answered_ms = 0;       ///< the first participant created → the last answer
  long rss_before_kib = 0;          ///< foidd's resident memory before the crowd
  long rss_with_crowd_kib = 0;      ///< … with every client still joined
  long rss_after_kib = 0;           ///< … a lease (plus margin) after they all left
};

/// Creates `clients` participants within a moment (threads of their own), each with a
/// RequestClient that waits for foidd and calls `health` once; measures, then deletes them.
CrowdObservation ObserveCrowd(DaemonProcess& daemon, int clients);

}  // namespace foid::testing
