// foidd and foid on different hosts: network namespaces made by the test (tests/support/
// netns_hosts.h), each with its own address on a bridge, Cyclone DDS with multicast off and
// unicast discovery to the other hosts' addresses. A client on host B submits the paper's
// design example to foidd on host A, waits, lists and queries; and without the peer list the
// client finds no daemon, so it is the unicast configuration that makes the first test work.
// Three daemons on three hosts and a client on a fourth look like one service; one of them
// killed mid-run leaves the others answering and loses nothing it acknowledged; an experiment
// spread from one of them puts parts on the other two hosts, and survives a part holder killed.
// Needs CAP_NET_ADMIN and CAP_SYS_ADMIN; skips, naming them, without.

#include <gtest/gtest.h>

#include <chrono>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/server/multi_daemon_helpers.h"
#include "tests/support/netns_hosts.h"
#include "tests/support/wait_until.h"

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
                   const std::string& probe_config,
                   const std::vector<std::string>& extra_arguments = {}) {
  daemon.UseLauncher(
      [&hosts, host, daemon_config](std::vector<std::string> argv) {
        return hosts.Command(host, daemon_config, argv);
      },
      [&hosts, &daemon, probe_host, probe_config] {
        return RunClientOn(hosts, probe_host, probe_config, {"health", "--timeout", "3"},
                           daemon.domain())
                   .exit_code == 0;
      });
  daemon.Start(extra_arguments);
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

// Issue 12's three hosts: a daemon each (ids h1, h2, h3, host i+1 runs h{i+1}), all with
// --runs-per-unit 4, and the client on a fourth host.
struct ThreeHostService {
  ThreeHostService() {
    for (std::size_t i = 0; i < 3; ++i) {
      configs[i] = hosts.WriteDdsConfig(i);
      daemons[i].UseDaemonId("h" + std::to_string(i + 1));
    }
    for (std::size_t i = 0; i < 3; ++i) Start(i);
  }
  void Start(std::size_t i) {
    StartDaemonOn(daemons[i], hosts, i, configs[i], kClient, client_config, {"--runs-per-unit", "4"});
  }
  // `foid ARGUMENTS --json` on the client's host, expected to succeed.
  ClientCall client() const {
    return [this](std::vector<std::string> arguments) {
      arguments.push_back("--json");
      const ProgramRun run = RunClientOn(hosts, kClient, client_config, arguments, domain);
      EXPECT_EQ(run.exit_code, 0) << arguments[0] << ": " << run.out;
      return json::parse(run.out, nullptr, /*allow_exceptions=*/false);
    };
  }
  static constexpr std::size_t kClient = 3;
  NetnsHosts hosts{4};  // before the daemons: foidd goes before its namespace
  const std::string client_config = hosts.WriteDdsConfig(kClient);
  std::string configs[3];
  DaemonProcess daemons[3];
  const std::uint32_t domain = daemons[0].domain();  // every harness of a process: one domain
};

// Jobs addressed to each daemon run there and the merged list names all three; h2 is killed
// while it runs an acknowledged experiment: health and list keep answering from h1 and h3, and
// when h2 returns (same database) the experiment finishes there with `foid run`'s numbers.
TEST_F(RemoteHosts, ThreeDaemonsOnThreeHostsAreOneServiceAndSurviveAKill) {
  ThreeHostService service;
  const ClientCall client = service.client();
  DaemonProcess(&daemons)[3] = service.daemons;
  ASSERT_EQ(client({"health"})["daemons"].size(), 3u);

  const std::string design = std::string(FOID_EXAMPLES) + "/design_alpha_1.0.json";
  std::vector<std::string> jobs;
  for (const std::string daemon : {"h1", "h2", "h3"}) {
    jobs.push_back(client({"submit", design, "--daemon", daemon})["job"].get<std::string>());
  }
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    EXPECT_EQ(client({"wait", jobs[i], "--max-wait", "120"})["daemon"], "h" + std::to_string(i + 1));
  }
  const json listed = client({"list"});
  EXPECT_EQ(listed["total"], 3);
  std::set<std::string> ran_on;
  for (const json& row : listed["jobs"]) ran_on.insert(row["daemon"].get<std::string>());
  EXPECT_EQ(ran_on, (std::set<std::string>{"h1", "h2", "h3"}));

  // An experiment of many units keeps h2 busy for seconds; kill it once it runs.
  const std::string spec =
      WriteSpec(daemons[0].folder(), "experiment.json", MidRunKillExperiment(5));
  const std::string long_job = client({"submit", spec, "--daemon", "h2"})["job"].get<std::string>();
  ASSERT_TRUE(test_support::WaitUntil(
      std::chrono::steady_clock::now() + std::chrono::seconds(60),
      [&] { return client({"status", long_job})["state"] == "running"; }, kClientPollInterval));
  daemons[1].Kill();
  EXPECT_EQ(client({"list"})["total"], 2);  // h1's and h3's designs; h2's jobs are away with it
  EXPECT_TRUE(test_support::WaitUntil(  // its lease lapses
      std::chrono::steady_clock::now() + std::chrono::seconds(30),
      [&] { return client({"health"})["daemons"].size() == 2u; }, kClientPollInterval));

  service.Start(1);
  const json finished = client({"wait", long_job, "--max-wait", "180"});
  EXPECT_EQ(finished["status"], "done") << finished.dump();
  EXPECT_EQ(finished["daemon"], "h2");
  EXPECT_EQ(WithoutTimes(finished), WithoutTimes(RunInProcess(spec)));
  EXPECT_EQ(client({"list"})["total"], 4);
  for (DaemonProcess& daemon : daemons) EXPECT_EQ(daemon.Stop(), 0);
}

// A spread experiment across the hosts: h1 coordinates over unicast DDS and its parts land on
// h2 and h3. h3 is killed (SIGKILL) while its part waits there, acknowledged, behind a long job:
// h1 takes the part back and the merged table equals `foid run`'s to the bit. When h3 returns
// (same database) its long job is still there and its copy of the part is cancelled.
TEST_F(RemoteHosts, ASpreadExperimentAcrossHostsSurvivesAKilledPartHolder) {
  ThreeHostService service;
  const ClientCall client = service.client();
  const std::filesystem::path& folder = service.daemons[0].folder();
  const std::string busy = WriteSpec(folder, "busy.json", BusyExperiment());
  const std::string busy_job = client({"submit", busy, "--daemon", "h3"})["job"];
  WaitForPeers(client, 3);
  const std::string spec = WriteSpec(folder, "spread.json", LongExperiment(6, 120));
  const std::string job = client({"submit", spec, "--spread", "--daemon", "h1"})["job"];
  const json waiting =
      StatusUntil(client, job, [](const json& status) { return PartWaitsOn(status, "h3"); });
  EXPECT_NE(waiting["message"].get<std::string>().find("on h2: "), std::string::npos)
      << waiting.dump();
  service.daemons[2].Kill();

  const json result = client({"wait", job, "--max-wait", "120"});
  EXPECT_EQ(result["status"], "done") << result.dump();
  EXPECT_EQ(result["daemon"], "h1");
  EXPECT_EQ(WithoutTimes(result), WithoutTimes(RunInProcess(spec)));
  EXPECT_NE(service.daemons[0].Log().find("runs here: daemon h3 is not alive"), std::string::npos)
      << service.daemons[0].Log();
  // h2's part is a job of its own there, and done; h3's jobs are away with it.
  EXPECT_EQ(ExperimentsByDaemon(client), (std::map<std::string, int>{{"h1", 1}, {"h2", 1}}));

  service.Start(2);
  EXPECT_FALSE(CancelledJobOn(client, "h3").empty()) << "h3's stale copy of the part stays";
  // The long job h3 acknowledged before the kill is still there (resumed, or done by now).
  const json busy_status = client({"status", busy_job});
  EXPECT_EQ(busy_status["daemon"], "h3") << busy_status.dump();
  EXPECT_TRUE(busy_status["state"] == "queued" || busy_status["state"] == "running" ||
              busy_status["state"] == "done")
      << busy_status.dump();
  EXPECT_EQ(WithoutTimes(client({"result", job})), WithoutTimes(result));
  client({"cancel", busy_job});
  for (DaemonProcess& daemon : service.daemons) EXPECT_EQ(daemon.Stop(), 0);
}

}  // namespace
}  // namespace foid::testing
