#pragma once

// What the tests of several daemons on one domain share (multi_daemon_service_test,
// multi_daemon_spread_test, remote_hosts_test): three daemons d1..d3, the client's --json
// output, experiments of many small units, and waiting on what the client reports.

#include <chrono>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/server/daemon_harness.h"
#include "tests/support/wait_until.h"

namespace foid::testing {

inline nlohmann::json ClientJson(std::vector<std::string> arguments, std::uint32_t domain) {
  arguments.push_back("--json");
  const ProgramRun run = RunClient(arguments, domain);
  EXPECT_EQ(run.exit_code, 0) << arguments[0] << ": " << run.out;
  return nlohmann::json::parse(run.out, nullptr, /*allow_exceptions=*/false);
}

// An experiment of many small units (the exact recursion: 400 runs of two bounds take two
// workers about 0.2 s), for tests that compare a daemon's result with `foid run`'s.
inline nlohmann::json LongExperiment(int seed, int runs = 400) {
  nlohmann::json spec = ReadExample("paper_experiment_alpha_0.9.json");
  spec["simulation"]["method"] = "exact";
  spec["experiment"] = {{"runs", runs}, {"seed", seed}, {"power_bounds", {10, 1000}}};
  return spec;
}

/// An experiment that runs for seconds on any machine (600 runs simulated with CVODE, ≈ 9 ms a
/// run: ≈ 5.4 s of CPU) and is still short enough to run again in-process for a comparison: what
/// a test that kills its daemon mid-job needs. LongExperiment would not: since a worker keeps
/// each bound's design for the bound's next units, its 800 exact runs take ≈ 0.2 s.
inline nlohmann::json MidRunKillExperiment(int seed) {
  nlohmann::json spec = LongExperiment(seed, 300);
  spec["simulation"]["method"] = "cvode";
  return spec;
}

/// An experiment that keeps a daemon busy for far longer than any test waits (6000 runs
/// simulated with CVODE, ≈ 9 ms a run: ≈ 54 s of CPU), so that a job queued behind it,
/// a cancel or a kill find it unfinished on any machine. The exact recursion (≈ 0.06 ms a run)
/// would not: a quiet machine finished LongExperiment(1, 3000) within a 5 s time limit.
/// Tests cancel it or kill its daemon.
inline nlohmann::json BusyExperiment(int seed = 1) {
  nlohmann::json spec = LongExperiment(seed, 3000);
  spec["simulation"]["method"] = "cvode";
  return spec;
}

/// `foid run SPEC --json` in this process: the reference a daemon's result must equal.
inline nlohmann::json RunInProcess(const std::string& spec_path) {
  const ProgramRun run = RunProgram({FOID_CLI, "run", spec_path, "--json"});
  EXPECT_EQ(run.exit_code, 0) << run.out;
  return nlohmann::json::parse(run.out, nullptr, /*allow_exceptions=*/false);
}

/// `foid ARGUMENTS --json` wherever the client runs (this process's loopback domain, or a
/// network-namespace host), its output parsed.
using ClientCall = std::function<nlohmann::json(std::vector<std::string>)>;

/// Between two looks through the client: each runs a `foid` process that discovers the
/// daemons anew, so looking more often than this only loads the machine.
inline constexpr std::chrono::milliseconds kClientPollInterval{100};

inline ClientCall LoopbackClient(std::uint32_t domain) {
  return [domain](std::vector<std::string> arguments) {
    return ClientJson(std::move(arguments), domain);
  };
}

/// Until `ready` holds for the job's status (60 s at most); the last status seen.
inline nlohmann::json StatusUntil(const ClientCall& client, const std::string& job,
                                  const std::function<bool(const nlohmann::json&)>& ready) {
  nlohmann::json status;
  const bool became_ready =
      test_support::WaitUntil(std::chrono::steady_clock::now() + std::chrono::seconds(60), [&] {
        status = client({"status", job});
        return ready(status);
      }, kClientPollInterval);
  if (!became_ready) ADD_FAILURE() << "status never became ready: " << status.dump();
  return status;
}

/// A coordinator learns its peers from their announcements (refreshed every 250 ms): waits
/// (30 s at most) until each of `count` daemons' health lists the other count-1 as peers it
/// would spread to (daemon.peers).
inline void WaitForPeers(const ClientCall& client, std::size_t count) {
  const auto all_see_the_others = [count](const nlohmann::json& health) {
    if (!health.contains("daemons") || health["daemons"].size() < count) return false;
    for (const nlohmann::json& daemon : health["daemons"])
      if (daemon["daemon"]["peers"].size() < count - 1) return false;
    return true;
  };
  ASSERT_TRUE(test_support::WaitUntil(std::chrono::steady_clock::now() + std::chrono::seconds(30),
                                      [&] { return all_see_the_others(client({"health"})); },
                                      kClientPollInterval))
      << "the daemons never saw each other as peers";
}

/// Whether a spread parent's status says its part on `daemon` was acknowledged there and is
/// unfinished (server/spread_coordinator.cc's "part N on D: queued|running …").
inline bool PartWaitsOn(const nlohmann::json& status, const std::string& daemon) {
  const std::string message = status.value("message", "");
  return message.find("on " + daemon + ": queued") != std::string::npos ||
         message.find("on " + daemon + ": running") != std::string::npos;
}

/// Every daemon's experiments (parent jobs and parts), counted by daemon.
inline std::map<std::string, int> ExperimentsByDaemon(const ClientCall& client) {
  std::map<std::string, int> counts;
  const nlohmann::json page =
      client({"list", "--kind", "experiment", "--parts", "--limit", "50"});
  for (const nlohmann::json& row : page["jobs"]) ++counts[row["daemon"].get<std::string>()];
  return counts;
}

/// The first cancelled job (parts included) `daemon` lists, waited for (30 s at most; empty if none came).
inline nlohmann::json CancelledJobOn(const ClientCall& client, const std::string& daemon) {
  nlohmann::json found;
  test_support::WaitUntil(std::chrono::steady_clock::now() + std::chrono::seconds(30), [&] {
    const nlohmann::json page = client({"list", "--status", "cancelled", "--parts"});
    for (const nlohmann::json& row : page["jobs"]) {
      if (row["daemon"] == daemon) {
        found = row;
        return true;
      }
    }
    return false;
  }, kClientPollInterval);
  return found;
}

struct ThreeDaemons {
  ThreeDaemons() {
    for (int i = 0; i < 3; ++i) {
      daemons[i].UseDaemonId("d" + std::to_string(i + 1));
      daemons[i].Start(arguments);
    }
  }
  std::uint32_t domain() const { return daemons[0].domain(); }
  const std::filesystem::path& folder() const { return daemons[0].folder(); }
  std::vector<std::string> arguments = {"--runs-per-unit", "4"};
  DaemonProcess daemons[3];
};

}  // namespace foid::testing
