// One participant that floods the real foidd and reads its replies slowly (or never) costs only
// itself: another client's health calls are all answered, foidd writes every reply (no flow
// control timeout), says once that it drops the flooder's excess, and keeps its memory.
// Short settings here; bench/flood_bench.cc measures the round trips (p99, max) and runs the
// long ones.

#include <gtest/gtest.h>

#include <string>

#include "tests/server/daemon_harness.h"
#include "tests/server/flood_probe.h"

namespace foid::testing {
namespace {

constexpr const char* kDropNotice = "sends requests faster than it is served";

void ExpectOnlyTheFlooderPaid(const FloodObservation& observation, int flood_requests) {
  EXPECT_EQ(observation.health_unanswered, 0) << observation.log;
  EXPECT_FALSE(observation.health_ms.empty());  // the client did call during the flood
  EXPECT_EQ(observation.reply_write_failures, 0) << observation.log;
  // All of the flood reached foidd (DDS did not push back on the flooder's writer for long)...
  EXPECT_EQ(observation.flooder.value("written", 0), flood_requests) << observation.flooder;
  // ...and if foidd dropped part of it (whether it must depends on how fast the flood arrives
  // against how fast foidd serves: with DDS Security it often keeps up), it said so once, not
  // per request.
  EXPECT_LE(CountOccurrences(observation.log, kDropNotice), 1) << observation.log;
  // What foidd holds for a flood is bounded (its queue: 256 requests of this sender). Not
  // under AddressSanitizer, whose quarantine keeps freed memory resident by design.
#if !defined(__SANITIZE_ADDRESS__)
  EXPECT_LT(observation.rss_after_kib - observation.rss_before_kib, 64 * 1024)
      << observation.rss_before_kib << " KiB before, " << observation.rss_after_kib << " after";
#endif
}

TEST(DaemonFlood, AParticipantThatFloodsAndReadsSlowlyDoesNotStallAnotherClient) {
  DaemonProcess daemon;
  daemon.Start();
  FloodSettings settings;
  settings.requests = 10'000;
  settings.reads_per_second = 10;
  settings.stay_seconds = 4;
  const FloodObservation observation = ObserveFlood(daemon, settings);
  ExpectOnlyTheFlooderPaid(observation, settings.requests);
  EXPECT_GT(observation.flooder.value("replies_read", 0), 0) << observation.flooder;
  EXPECT_EQ(daemon.Call("health", "{}").status, 0);
}

TEST(DaemonFlood, AFloodWithANewClientIdPerRequestIsStillOneSender) {
  DaemonProcess daemon;
  daemon.Start();
  FloodSettings settings;
  settings.requests = 10'000;
  settings.reads_per_second = 0;  // never reads a reply
  settings.stay_seconds = 4;
  settings.distinct_clients = true;
  ExpectOnlyTheFlooderPaid(ObserveFlood(daemon, settings), settings.requests);
  EXPECT_EQ(daemon.Call("health", "{}").status, 0);
}

TEST(DaemonFlood, AnAuthenticatedFlooderDoesNotStallAnotherClientUnderDdsSecurity) {
  DaemonProcess daemon;
  const std::string project = (daemon.folder() / "project").string();
  ASSERT_EQ(RunProgram({FOID_CLI, "security", "init", project}).exit_code, 0);
  daemon.UseSecurity(project + "/viewer");
  daemon.Start({"--security", project + "/daemon"});
  FloodSettings settings;
  settings.requests = 10'000;
  settings.reads_per_second = 10;
  settings.stay_seconds = 4;
  settings.security_folder = project + "/submitter";
  ExpectOnlyTheFlooderPaid(ObserveFlood(daemon, settings), settings.requests);
}

}  // namespace
}  // namespace foid::testing
