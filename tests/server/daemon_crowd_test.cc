// Two hundred clients joining the real foidd within a moment are all answered, and what foidd
// keeps for them goes once they leave. bench/crowd_bench.cc reports the discovery and answer
// times and the memory.

#include <gtest/gtest.h>

#include "tests/server/crowd_probe.h"
#include "tests/server/daemon_harness.h"

namespace foid::testing {
namespace {

TEST(DaemonCrowd, TwoHundredClientsJoiningAtOnceAreAllAnswered) {
  DaemonProcess daemon;
  daemon.Start();
  const CrowdObservation crowd = ObserveCrowd(daemon, 200);
  EXPECT_EQ(crowd.discovery_ms.size(), 200u);
  EXPECT_EQ(crowd.answered, 200);
  // Each joined participant costs foidd its discovery data and matched endpoints, a few
  // hundred KiB at most.
  // (Not under AddressSanitizer, whose quarantine keeps freed memory resident by design.)
#if !defined(__SANITIZE_ADDRESS__)
  EXPECT_LT(crowd.rss_with_crowd_kib - crowd.rss_before_kib, 200 * 1024)
      << crowd.rss_before_kib << " KiB before, " << crowd.rss_with_crowd_kib << " with the crowd";
#endif
  EXPECT_EQ(daemon.Call("health", "{}").status, 0);
  EXPECT_TRUE(daemon.Running());
}

}  // namespace
}  // namespace foid::testing
