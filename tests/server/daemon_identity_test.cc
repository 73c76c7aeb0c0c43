// The id a daemon answers under is kept in its database (schema version 4): a restart with
// another host name (a new container on the same volume) is still the same daemon to clients.
#include <string>

#include <gtest/gtest.h>

#include "server/store/job_store.h"
#include "tests/server/daemon_harness.h"

namespace foid::testing {
namespace {

std::string HealthId(DaemonProcess& daemon) {
  const DaemonProcess::Reply health = daemon.Call("health", "{}");
  EXPECT_EQ(health.status, 0) << health.error;
  return health.body["daemon"]["id"].get<std::string>();
}

TEST(DaemonIdentity, AFreshDatabaseKeepsTheDefaultIdOfItsFirstStart) {
  DaemonProcess daemon;
  daemon.Start();
  const std::string first = HealthId(daemon);
  ASSERT_EQ(daemon.Stop(), 0);
  // What the first start stored is what any later start adopts.
  EXPECT_EQ(store::JobStore::Open(daemon.database()).daemon_id().Adopt("another-00000000"), first);
  daemon.Start();
  EXPECT_EQ(HealthId(daemon), first);
}

TEST(DaemonIdentity, ADaemonAnswersUnderTheIdItsDatabaseKeepsNotItsHostName) {
  DaemonProcess daemon;
  // As if the database had been made by a daemon on another host (another container).
  ASSERT_EQ(store::JobStore::Open(daemon.database()).daemon_id().Adopt("elsewhere-0123abcd"),
            "elsewhere-0123abcd");
  daemon.Start();
  EXPECT_EQ(HealthId(daemon), "elsewhere-0123abcd");
  ASSERT_EQ(daemon.Stop(), 0);
  daemon.Start();
  EXPECT_EQ(HealthId(daemon), "elsewhere-0123abcd");
}

}  // namespace
}  // namespace foid::testing
