// The daemon end to end: specs go in through the real `foid` client over loopback DDS, jobs
// run in foidd's worker processes, results come back out of its SQLite file.

#include <thread>

#include <gtest/gtest.h>

#include "tests/server/daemon_harness.h"
#include "tests/support/wait_until.h"

namespace foid::testing {
namespace {

using nlohmann::json;

json RunInProcess(const std::string& spec_path, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> arguments = {FOID_CLI, "run", spec_path, "--json"};
  arguments.insert(arguments.end(), extra.begin(), extra.end());
  const ProgramRun run = RunProgram(arguments);
  EXPECT_EQ(run.exit_code, 0) << run.out;
  return json::parse(run.out);
}

json SubmitAndWait(const DaemonProcess& daemon, const std::string& spec_path,
                   const std::vector<std::string>& extra = {}) {
  std::vector<std::string> arguments = {"submit", spec_path, "--wait", "--json"};
  arguments.insert(arguments.end(), extra.begin(), extra.end());
  const ProgramRun run = RunClient(arguments, daemon.domain());
  EXPECT_EQ(run.exit_code, 0) << run.out;
  return json::parse(run.out);
}

// A small experiment: the exact recursion keeps it fast; 4 units of 5 runs.
json SmallExperiment(double alpha, int runs) {
  json spec = ReadExample("paper_experiment_alpha_0.9.json");
  spec["plant"]["alpha"] = alpha;
  spec["simulation"]["method"] = "exact";
  spec["experiment"] = {{"runs", runs}, {"seed", 3}, {"power_bounds", {10, 1000}}};
  return spec;
}

TEST(DaemonJobs, TheDaemonsResultEqualsFoidRunForEveryKind) {
  DaemonProcess daemon;
  daemon.Start();
  // The identify example reads the data that the simulate example writes.
  const std::string data = (daemon.folder() / "simulated.csv").string();
  ASSERT_EQ(RunProgram({FOID_CLI, "run", std::string(FOID_EXAMPLES) + "/simulate_alpha_0.9.json",
                        "--data-out", data}).exit_code, 0);
  // The fractional-order fits read data of the high-fidelity (20-pair) plant.
  const std::string high_fidelity = (daemon.folder() / "simulated_high_fidelity.csv").string();
  ASSERT_EQ(RunProgram({FOID_CLI, "run",
                        std::string(FOID_EXAMPLES) + "/simulate_alpha_0.9_high_fidelity.json",
                        "--data-out", high_fidelity}).exit_code, 0);
  for (const std::string example :
       {"paper_experiment_alpha_0.9.json", "experiment_amplitude_alpha_0.9.json", "design_alpha_1.0.json",
        "design_robust_alpha_0.9.json",
        "simulate_alpha_0.9.json",
        "identify_alpha_0.9.json", "identify_structure_alpha_0.9.json",
        "identify_order_alpha_0.9.json", "identify_order_alpha_0.9_paper_ora.json",
        "advise_alpha_0.9.json"}) {
    const std::string path = std::string(FOID_EXAMPLES) + "/" + example;
    std::vector<std::string> extra;
    if (example.starts_with("identify_order")) extra = {"--data", high_fidelity};
    else if (example.starts_with("identify")) extra = {"--data", data};
    const json served = SubmitAndWait(daemon, path, extra);
    EXPECT_EQ(served["status"], "done") << example;
    EXPECT_TRUE(served["job"].is_string()) << example;
    EXPECT_EQ(WithoutTimes(served), WithoutTimes(RunInProcess(path, extra))) << example;
    if (example.starts_with("identify_structure")) {
      EXPECT_EQ(served["result"]["estimate"]["initialization"]["method"], "arx+sriv");
      EXPECT_EQ(served["result"]["model"]["structure"]["nf"], 1);
    }
    if (example.starts_with("design_robust")) {
      EXPECT_GE(served["result"]["robust"]["price_of_robustness"].get<double>(), 1.0);
      EXPECT_EQ(served["result"]["robust"]["scenarios"].size(), 3u);
    }
    if (example.starts_with("advise")) {  // `foid advise` runs the same job in-process
      const ProgramRun advised = RunProgram({FOID_CLI, "advise", path, "--json"});
      ASSERT_EQ(advised.exit_code, 0) << advised.out;
      EXPECT_EQ(WithoutTimes(served), WithoutTimes(json::parse(advised.out)));
      EXPECT_FALSE(served["result"]["advice"]["warnings"].empty());
    }
    if (example.starts_with("identify_order")) {
      const json& fractional = served["result"]["estimate"]["fractional"];
      EXPECT_GT(fractional["standard_deviation"]["alpha"].get<double>(), 0.0) << example;
      EXPECT_TRUE(fractional["ora_bias"].contains("alpha")) << example;
    }
  }
}

TEST(DaemonJobs, TwoClientsAtOnceEachGetTheirOwnResult) {
  DaemonProcess daemon;
  daemon.Start();
  const std::string first = WriteSpec(daemon.folder(), "a.json", SmallExperiment(0.9, 10));
  const std::string second = WriteSpec(daemon.folder(), "b.json", SmallExperiment(1.1, 10));
  json first_result, second_result;
  std::thread other([&] { second_result = SubmitAndWait(daemon, second); });
  first_result = SubmitAndWait(daemon, first);
  other.join();
  EXPECT_NE(first_result["job"], second_result["job"]);
  EXPECT_EQ(WithoutTimes(first_result), WithoutTimes(RunInProcess(first)));
  EXPECT_EQ(WithoutTimes(second_result), WithoutTimes(RunInProcess(second)));
}

TEST(DaemonJobs, ListAndQueryFilterTheStoredJobs) {
  DaemonProcess daemon;
  daemon.Start();
  json design = ReadExample("design_alpha_1.0.json");
  design["design"]["application"]["mode"] = "check";  // feasible at every δ below
  std::vector<std::string> ids;
  for (const auto& [alpha, objective, bound] :
       {std::tuple{1.0, "A", 1.0}, std::tuple{0.9, "A", 100.0}, std::tuple{0.9, "D", 1000.0}}) {
    design["plant"]["alpha"] = alpha;
    design["design"]["objective"] = objective;
    design["design"]["power_bound"] = bound;
    const json result =
        SubmitAndWait(daemon, WriteSpec(daemon.folder(), "d" + std::to_string(ids.size()) + ".json", design));
    ids.push_back(result["job"].get<std::string>());
  }
  const auto query = [&](std::vector<std::string> arguments) {
    arguments.push_back("--json");
    const ProgramRun run = RunClient(arguments, daemon.domain());
    EXPECT_EQ(run.exit_code, 0) << run.out;
    return json::parse(run.out);
  };
  const auto job_ids = [](const json& page) {
    std::vector<std::string> found;
    for (const json& row : page["jobs"]) found.push_back(row["job"].get<std::string>());
    return found;
  };
  // Newest first.
  EXPECT_EQ(job_ids(query({"list"})), (std::vector<std::string>{ids[2], ids[1], ids[0]}));
  EXPECT_EQ(job_ids(query({"list", "--kind", "simulate"})).size(), 0u);
  EXPECT_EQ(job_ids(query({"list", "--status", "done", "--limit", "1", "--offset", "1"})),
            (std::vector<std::string>{ids[1]}));
  EXPECT_EQ(query({"list", "--limit", "1"})["total"], 3);
  EXPECT_EQ(job_ids(query({"query", "--where", "alpha=0.9"})),
            (std::vector<std::string>{ids[2], ids[1]}));
  EXPECT_EQ(job_ids(query({"query", "--where", "alpha=0.9,objective=A"})),
            (std::vector<std::string>{ids[1]}));
  EXPECT_EQ(job_ids(query({"query", "--where", "power_bound>=50", "--where", "power_bound<=500"})),
            (std::vector<std::string>{ids[1]}));
  EXPECT_EQ(job_ids(query({"query", "--objective", "D"})), (std::vector<std::string>{ids[2]}));
  EXPECT_EQ(job_ids(query({"query", "--where", "created>=2000-01-01,kind=design"})).size(), 3u);
  EXPECT_EQ(job_ids(query({"query", "--where", "created<=2000-01-01"})).size(), 0u);
  const json with_results = query({"query", "--where", "alpha=1", "--results"});
  ASSERT_EQ(with_results["jobs"].size(), 1u);
  EXPECT_GT(with_results["jobs"][0]["result"]["spectrum"]["power"].get<double>(), 0.0);
}

TEST(DaemonJobs, ARestartKeepsEveryResult) {
  DaemonProcess daemon;
  daemon.Start();
  std::vector<json> before;
  for (double alpha : {0.9, 1.0, 1.1}) {
    before.push_back(SubmitAndWait(
        daemon, WriteSpec(daemon.folder(), "e" + std::to_string(before.size()) + ".json",
                          SmallExperiment(alpha, 4))));
  }
  EXPECT_EQ(daemon.Stop(), 0) << daemon.Log();
  daemon.Start();
  for (const json& result : before) {
    const ProgramRun run =
        RunClient({"result", result["job"].get<std::string>(), "--json"}, daemon.domain());
    ASSERT_EQ(run.exit_code, 0) << run.out;
    EXPECT_EQ(json::parse(run.out), result);
  }
}

// foidd killed with SIGKILL in the middle of an experiment: at restart the job is re-queued,
// its finished units are kept, and the result is the same as if nothing had happened.
TEST(DaemonJobs, AJobInterruptedByKillNineCompletesAfterARestart) {
  DaemonProcess daemon;
  daemon.Start({"--runs-per-unit", "2"});
  json spec = SmallExperiment(0.9, 40);
  spec["simulation"]["method"] = "cvode";  // slow enough to be caught in the middle
  const std::string path = WriteSpec(daemon.folder(), "long.json", spec);
  const ProgramRun submitted = RunClient({"submit", path, "--json"}, daemon.domain());
  ASSERT_EQ(submitted.exit_code, 0) << submitted.out;
  const std::string job = json::parse(submitted.out)["job"].get<std::string>();
  json status;
  test_support::WaitUntil(std::chrono::steady_clock::now() + std::chrono::seconds(60), [&] {
    status = daemon.Call("status", json{{"job", job}}.dump()).body;
    return status["units"]["done"].get<int>() >= 2;
  });
  ASSERT_EQ(status["state"], "running") << status.dump();
  daemon.Kill();
  daemon.Start({"--runs-per-unit", "2"});
  const ProgramRun waited = RunClient({"wait", job, "--json"}, daemon.domain());
  ASSERT_EQ(waited.exit_code, 0) << waited.out << daemon.Log();
  EXPECT_EQ(WithoutTimes(json::parse(waited.out)), WithoutTimes(RunInProcess(path)));
  EXPECT_EQ(daemon.Call("status", json{{"job", job}}.dump()).body["attempts"], 2);
}

TEST(DaemonJobs, CancelStopsARunningJobAndFreesItsWorkers) {
  DaemonProcess daemon;
  daemon.Start();
  json spec = SmallExperiment(0.9, 2000);
  spec["simulation"]["method"] = "cvode";
  const ProgramRun submitted =
      RunClient({"submit", WriteSpec(daemon.folder(), "long.json", spec), "--json"}, daemon.domain());
  const std::string job = json::parse(submitted.out)["job"].get<std::string>();
  ASSERT_TRUE(
      test_support::WaitUntil(std::chrono::steady_clock::now() + std::chrono::seconds(60), [&] {
        return daemon.Call("status", json{{"job", job}}.dump()).body["state"] == "running";
      }));
  const ProgramRun cancelled = RunClient({"cancel", job, "--json"}, daemon.domain());
  ASSERT_EQ(cancelled.exit_code, 0) << cancelled.out;
  EXPECT_EQ(json::parse(cancelled.out)["state"], "cancelled");
  const ProgramRun result = RunClient({"result", job, "--json"}, daemon.domain());
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(json::parse(result.out)["status"], "cancelled");
  // Both workers were killed and restart for the next job, which runs normally.
  const json next = SubmitAndWait(daemon, WriteSpec(daemon.folder(), "next.json", SmallExperiment(1.0, 4)));
  EXPECT_EQ(next["status"], "done");
  const ProgramRun again = RunClient({"cancel", job, "--json"}, daemon.domain());
  EXPECT_FALSE(json::parse(again.out)["cancelled"].get<bool>());
}

TEST(DaemonJobs, AJobOverItsTimeLimitFailsNamingTheLimit) {
  DaemonProcess daemon;
  daemon.Start();
  json spec = SmallExperiment(0.9, 2000);
  spec["simulation"]["method"] = "cvode";
  spec["limits"] = {{"time_s", 0.5}};
  const ProgramRun run = RunClient(
      {"submit", WriteSpec(daemon.folder(), "slow.json", spec), "--wait", "--json"}, daemon.domain());
  EXPECT_EQ(run.exit_code, 1) << run.out;
  const json result = json::parse(run.out);
  EXPECT_EQ(result["status"], "failed");
  EXPECT_EQ(result["error"]["field"], "limits.time_s");
}

TEST(DaemonJobs, ResubmittingWithTheSameRequestIdReturnsTheOriginalJob) {
  DaemonProcess daemon;
  daemon.Start();
  const std::string path = std::string(FOID_EXAMPLES) + "/design_alpha_1.0.json";
  const std::string request_id = "5b0c7d1e-2f3a-4b5c-8d9e-0f1a2b3c4d5e";
  const ProgramRun first = RunClient({"submit", path, "--request-id", request_id, "--json"}, daemon.domain());
  const ProgramRun second = RunClient({"submit", path, "--request-id", request_id, "--json"}, daemon.domain());
  ASSERT_EQ(first.exit_code, 0);
  ASSERT_EQ(second.exit_code, 0);
  EXPECT_EQ(json::parse(first.out)["job"], json::parse(second.out)["job"]);
  EXPECT_FALSE(json::parse(first.out)["duplicate"].get<bool>());
  EXPECT_TRUE(json::parse(second.out)["duplicate"].get<bool>());
  EXPECT_EQ(daemon.Call("list", "{}").body["total"], 1);
}

}  // namespace
}  // namespace foid::testing

namespace foid::testing {
namespace {

// "data_from": an identify job reads the u and y of a finished simulate job in the store; the
// result equals `foid run` on the same data written to CSV.
TEST(DaemonJobs, AnIdentifyJobTakesItsDataFromASimulateJob) {
  DaemonProcess daemon;
  daemon.Start();
  const std::string simulate = std::string(FOID_EXAMPLES) + "/simulate_alpha_0.9.json";
  const json simulated = SubmitAndWait(daemon, simulate);
  ASSERT_EQ(simulated["status"], "done");
  json identify = ReadExample("identify_alpha_0.9.json");
  identify.erase("data");
  identify["data_from"] = simulated["job"];
  const json identified = SubmitAndWait(daemon, WriteSpec(daemon.folder(), "identify.json", identify));
  const std::string data = (daemon.folder() / "simulated.csv").string();
  ASSERT_EQ(RunProgram({FOID_CLI, "run", simulate, "--data-out", data}).exit_code, 0);
  EXPECT_EQ(WithoutTimes(identified),
            WithoutTimes(RunInProcess(std::string(FOID_EXAMPLES) + "/identify_alpha_0.9.json",
                                      {"--data", data})));
  identify["data_from"] = identified["job"];  // not a simulate job
  const ProgramRun refused =
      RunClient({"submit", WriteSpec(daemon.folder(), "bad.json", identify), "--json"}, daemon.domain());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_EQ(json::parse(refused.out)["error"]["field"], "data_from");
}

// A minimum-power search is one unit (its levels run in sequence): foidd's result is foid
// run's, number for number. R = 40 keeps it short; the example itself runs R = 1000.
TEST(DaemonJobs, AMinPowerExperimentEqualsFoidRun) {
  DaemonProcess daemon;
  daemon.Start();
  json spec = ReadExample("experiment_min_power_alpha_1.0.json");
  spec["experiment"]["runs"] = 40;
  const std::string path = WriteSpec(daemon.folder(), "min_power.json", spec);
  const json served = SubmitAndWait(daemon, path);
  EXPECT_EQ(served["status"], "done");
  EXPECT_TRUE(served["result"]["monte_carlo"]["min_power"]["found"].get<bool>());
  const json in_process = WithoutTimes(RunInProcess(path));
  EXPECT_TRUE(WithoutTimes(served) == in_process) << json::diff(in_process, WithoutTimes(served));
}

// A campaign is a job kind like the others: the scheduler runs it as one unit, the store
// keeps it, and list and query find it by kind and by the plant it was run on.
TEST(DaemonJobs, ACampaignEqualsFoidRunAndIsListedAndQueried) {
  DaemonProcess daemon;
  daemon.Start();
  const std::string path = std::string(FOID_EXAMPLES) + "/campaign.json";
  const json served = SubmitAndWait(daemon, path);
  ASSERT_EQ(served["status"], "done") << served["error"].dump();
  EXPECT_EQ(served["result"]["totals"]["stopped"], "requirement met");
  const json in_process = WithoutTimes(RunInProcess(path));
  EXPECT_TRUE(WithoutTimes(served) == in_process) << json::diff(in_process, WithoutTimes(served));
  const auto listed = [&](std::vector<std::string> arguments) {
    arguments.push_back("--json");
    const ProgramRun run = RunClient(arguments, daemon.domain());
    EXPECT_EQ(run.exit_code, 0) << run.out;
    const json page = json::parse(run.out);
    std::vector<std::string> found;
    for (const json& row : page["jobs"]) found.push_back(row["job"].get<std::string>());
    return found;
  };
  const std::vector<std::string> expected{served["job"].get<std::string>()};
  EXPECT_EQ(listed({"list", "--kind", "campaign"}), expected);
  EXPECT_EQ(listed({"query", "--where", "kind=campaign,alpha=0.8"}), expected);
}

}  // namespace
}  // namespace foid::testing
