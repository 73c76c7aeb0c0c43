// foidd and foid on different hosts: network namespaces made by the test (tests/support/
// netns_hosts.h), each with its own address on a bridge, Cyclone DDS with multicast off and
// unicast discovery to the other hosts' addresses. A client on host B submits the paper's
// design example to foidd on host A, waits, lists and queries; and without the peer list the
// client finds no daemon, so it is the unicast configuration that makes the first test work.
// Needs CAP_NET_ADMIN and CAP_SYS_ADMIN; skips, naming them, without.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/server/daemon_harness.h"
#include "tests/support/netns_hosts.h"

namespace foid::testing {
namespace {

using nlohmann::json;
using test_support::NetnsHosts;

constexpr std::size_t kDaemonHost = 0;
constexpr std::size_t kClientHost = 1;

// `foid ARGUMENTS --domain D` on `host` with `dds_config`.
ProgramRun RunClientOn(const NetnsHosts& hosts, std::size_t host, const std::string& dds_config,
                       std::vector<std::string> arguments, std::uint32_t domain) {
  arguments.insert(arguments.begin(), FOID_CLI);
  arguments.insert(arguments.end(), {"--domain", std::to_string(domain)});
  return RunProgram(hosts.Command(host, dds_config, arguments));
}

// foidd on `host` with `daemon_config`; its health asked by `foid health` on `probe_host` with
// `probe_config` (the test process itself is on no host). One call per daemon, so several
// hosts with a daemon each are a loop.
void StartDaemonOn(DaemonProcess& daemon, const NetnsHosts& hosts, std::size_t host,
                   const std::string& daemon_config, std::size_t probe_host,
                   const std::string& probe_config) {
  daemon.UseLauncher(
      [&hosts, host, daemon_config](std::vector<std::string> argv) {
        return hosts.Command(host, daemon_config, argv);
      },
      [&hosts, &daemon, probe_host, probe_config] {
        return RunClientOn(hosts, probe_host, probe_config, {"health", "--timeout", "3"},
                           daemon.domain())
                   .exit_code == 0;
      });
  daemon.Start();
}

class RemoteHosts : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string reason = test_support::NetnsUnavailableReason();
    if (!reason.empty()) GTEST_SKIP() << reason;
  }
};

TEST_F(RemoteHosts, ClientOnAnotherHostSubmitsWaitsListsAndQueries) {
  NetnsHosts hosts(2);  // declared before the daemon: foidd goes before its namespace
  const std::string daemon_config = hosts.WriteDdsConfig(kDaemonHost);
  const std::string client_config = hosts.WriteDdsConfig(kClientHost);
  DaemonProcess daemon;
  StartDaemonOn(daemon, hosts, kDaemonHost, daemon_config, kClientHost, client_config);
  const std::uint32_t domain = daemon.domain();
  const auto client = [&](std::vector<std::string> arguments) {
    return RunClientOn(hosts, kClientHost, client_config, std::move(arguments), domain);
  };

  const ProgramRun submitted =
      client({"submit", std::string(FOID_EXAMPLES) + "/design_alpha_1.0.json", "--json"});
  ASSERT_EQ(submitted.exit_code, 0) << submitted.out << daemon.Log();
  const std::string job = json::parse(submitted.out).at("job").get<std::string>();

  const ProgramRun waited = client({"wait", job, "--max-wait", "120"});
  ASSERT_EQ(waited.exit_code, 0) << waited.out << daemon.Log();

  const ProgramRun listed = client({"list", "--json"});
  ASSERT_EQ(listed.exit_code, 0) << listed.out;
  EXPECT_NE(listed.out.find(job), std::string::npos) << listed.out;

  const ProgramRun queried = client({"query", "--kind", "design", "--status", "done", "--json"});
  ASSERT_EQ(queried.exit_code, 0) << queried.out;
  EXPECT_NE(queried.out.find(job), std::string::npos) << queried.out;

  const ProgramRun result = client({"result", job, "--json"});
  ASSERT_EQ(result.exit_code, 0) << result.out;
  const json served = json::parse(result.out);
  EXPECT_EQ(served.at("status"), "done") << result.out;
  // The design that crossed the hosts is the one `foid run` computes in-process, to the last
  // bit (one OpenBLAS thread in both, as in DaemonJobs), but for job id and timings.
  const ProgramRun local =
      RunProgram({FOID_CLI, "run", std::string(FOID_EXAMPLES) + "/design_alpha_1.0.json", "--json"});
  ASSERT_EQ(local.exit_code, 0) << local.out;
  EXPECT_EQ(WithoutTimes(served), WithoutTimes(json::parse(local.out)));
  EXPECT_EQ(daemon.Stop(), 0);
}

TEST_F(RemoteHosts, WithoutPeersAndMulticastTheClientFindsNoDaemon) {
  NetnsHosts hosts(2);
  const std::string daemon_config = hosts.WriteDdsConfig(kDaemonHost, NetnsHosts::Peers::kNone);
  const std::string client_config = hosts.WriteDdsConfig(kClientHost, NetnsHosts::Peers::kNone);
  // The daemon is known to be up through the unicast configuration on host B...
  const std::string reachable_config = hosts.WriteDdsConfig(kClientHost);
  DaemonProcess daemon;
  StartDaemonOn(daemon, hosts, kDaemonHost, daemon_config, kClientHost, reachable_config);
  // ...and a client without the peer list, multicast off, finds nothing.
  const ProgramRun health =
      RunClientOn(hosts, kClientHost, client_config, {"health", "--timeout", "3"}, daemon.domain());
  EXPECT_NE(health.exit_code, 0) << health.out;
  EXPECT_EQ(daemon.Stop(), 0);
}

}  // namespace
}  // namespace foid::testing
