// The network-namespace hosts of tests/support/netns_hosts.h on their own: three hosts with
// their addresses, each process run on the host it names, the DDS configurations listing the
// other hosts, and nothing left behind, neither by this run nor by a dead earlier one.
// Needs CAP_NET_ADMIN and CAP_SYS_ADMIN; skips, naming them, without.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/server/daemon_harness.h"
#include "tests/support/netns_hosts.h"
#include "tests/support/run_command.h"

namespace foid::testing {
namespace {

using test_support::NetnsHosts;

bool NamespaceExists(const std::string& name) {
  return std::filesystem::exists("/run/netns/" + name);
}

std::string ReadFile(const std::string& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

class NetnsHostsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string reason = test_support::NetnsUnavailableReason();
    if (!reason.empty()) GTEST_SKIP() << reason;
  }
};

TEST_F(NetnsHostsTest, ThreeHostsEachWithItsAddressAndTheOthersAsPeers) {
  NetnsHosts hosts(3);
  ASSERT_EQ(hosts.size(), 3U);
  for (std::size_t host = 0; host < hosts.size(); ++host) {
    const std::string config = hosts.WriteDdsConfig(host);
    // `ip addr` run through Command sees this host's interfaces only.
    const ProgramRun addresses =
        RunProgram(hosts.Command(host, config, {"/usr/sbin/ip", "-4", "-o", "addr", "show"}));
    ASSERT_EQ(addresses.exit_code, 0) << addresses.out;
    for (std::size_t other = 0; other < hosts.size(); ++other) {
      const bool own = addresses.out.find(" " + hosts.address(other) + "/24") != std::string::npos;
      EXPECT_EQ(own, other == host) << "host " << host << ": " << addresses.out;
    }
    EXPECT_NE(addresses.out.find("127.0.0.1/8"), std::string::npos) << "loopback up";
    const ProgramRun environment = RunProgram(hosts.Command(host, config, {"/usr/bin/env"}));
    EXPECT_NE(environment.out.find("CYCLONEDDS_URI=file://" + config), std::string::npos);

    const std::string xml = ReadFile(config);
    EXPECT_NE(xml.find("<NetworkInterface address=\"" + hosts.address(host) + "\"/>"),
              std::string::npos) << xml;
    EXPECT_NE(xml.find("<AllowMulticast>false</AllowMulticast>"), std::string::npos);
    for (std::size_t other = 0; other < hosts.size(); ++other) {
      const bool listed =
          xml.find("<Peer address=\"" + hosts.address(other) + "\"/>") != std::string::npos;
      EXPECT_EQ(listed, other != host) << xml;
    }
    EXPECT_EQ(ReadFile(hosts.WriteDdsConfig(host, NetnsHosts::Peers::kNone)).find("<Peer "),
              std::string::npos);
  }
}

TEST_F(NetnsHostsTest, NothingIsLeftAfterwardsNorOfADeadEarlierRun) {
  // A namespace named after a process that has exited, as a crashed run leaves one.
  const pid_t dead = fork();
  if (dead == 0) _exit(0);
  waitpid(dead, nullptr, 0);
  const std::string leftover = "foidnet-" + std::to_string(dead) + "-0";
  ASSERT_EQ(test_support::RunCommand("ip netns add " + leftover).exit_code, 0);
  ASSERT_TRUE(NamespaceExists(leftover));

  std::vector<std::string> names;
  {
    NetnsHosts hosts(2);
    EXPECT_FALSE(NamespaceExists(leftover)) << "the dead run's namespace is removed";
    for (std::size_t host = 0; host < hosts.size(); ++host) {
      names.push_back(hosts.name(host));
      EXPECT_TRUE(NamespaceExists(hosts.name(host)));
    }
  }
  for (const std::string& name : names) EXPECT_FALSE(NamespaceExists(name)) << name;
  EXPECT_FALSE(NamespaceExists("foidnet-" + std::to_string(getpid()) + "-switch"));
}

}  // namespace
}  // namespace foid::testing
