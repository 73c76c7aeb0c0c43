// A campaign on a rig through the real foidd and the real `foid campaign` commands: the rig is
// played by this test, which simulates the true plant of examples/campaign.json (core's
// SimulateSampled, as the simulated campaign does) on each signal the daemon returns and adds
// the result as the t,u,y CSV a rig would write. The rounds must be `foid run
// examples/campaign.json`'s; a restart of foidd between rounds loses nothing; bad inputs are
// refused by field.

#include <cmath>

#include <gtest/gtest.h>

#include "core/job/job_runner.h"
#include "core/job/job_spec.h"
#include "core/simulation/sampled_simulation.h"
#include "tests/server/daemon_harness.h"
#include "tests/server/rig_csv.h"

namespace foid::testing {
namespace {

using nlohmann::json;

std::string RigSpec() { return std::string(FOID_EXAMPLES) + "/campaign_rig.json"; }

json RunJson(std::vector<std::string> arguments, std::uint32_t domain, int expected_exit = 0) {
  arguments.push_back("--json");
  const ProgramRun run = RunClient(arguments, domain);
  EXPECT_EQ(run.exit_code, expected_exit) << run.out;
  const json out = json::parse(run.out, nullptr, /*allow_exceptions=*/false);
  EXPECT_FALSE(out.is_discarded()) << run.out;
  return out;
}

// The true plant of examples/campaign.json behind the rig, and what it has been played.
class SimulatedRig {
 public:
  // Plays the signal in `signal_csv` after everything played before and writes the rig's
  // measurement of this round (its t, u, y) to `data_csv`.
  void Play(const std::string& signal_csv, const std::string& data_csv) {
    const std::vector<double> signal = ReadSignalCsv(signal_csv);
    record_.insert(record_.end(), signal.begin(), signal.end());
    const std::vector<double> y =
        SimulateSampled(plant_.continuous.state_space, record_, spec_.sampling_period_s,
                        spec_.noise_variance, spec_.campaign.seed, spec_.simulation)
            .output;
    WriteRigDataCsv(data_csv, signal,
                    std::vector<double>(y.end() - static_cast<long>(signal.size()), y.end()),
                    spec_.sampling_period_s);
  }

 private:
  JobSpec spec_ = ParseJobSpec(ReadExample("campaign.json"));
  PlantModel plant_ = BuildPlantModel(spec_.plant, spec_.plant_ora, spec_.sampling_period_s);
  std::vector<double> record_;
};

// Numbers of both documents agree to `relative` of their size (absolutely for sizes below 1);
// objects and arrays are walked, other values compared exactly.
void ExpectClose(const json& actual, const json& expected, double relative, const std::string& path) {
  if (expected.is_number() && actual.is_number()) {
    const double a = actual.get<double>(), e = expected.get<double>();
    EXPECT_LE(std::abs(a - e), relative * std::max(1.0, std::abs(e))) << path;
  } else if (expected.is_object() && actual.is_object()) {
    EXPECT_EQ(actual.size(), expected.size()) << path;
    for (const auto& [key, value] : expected.items())
      if (actual.contains(key)) ExpectClose(actual[key], value, relative, path + "." + key);
  } else if (expected.is_array() && actual.is_array()) {
    ASSERT_EQ(actual.size(), expected.size()) << path;
    for (std::size_t i = 0; i < expected.size(); ++i)
      ExpectClose(actual[i], expected[i], relative, path + "[" + std::to_string(i) + "]");
  } else {
    EXPECT_EQ(actual, expected) << path;
  }
}

std::string ErrorField(const json& reply) {
  return reply.value("error", json::object()).value("field", "");
}

TEST(DaemonCampaign, ARigCampaignEqualsFoidRunAndARestartBetweenRoundsLosesNothing) {
  DaemonProcess daemon;
  daemon.Start();
  const std::filesystem::path folder = daemon.folder();
  const ProgramRun simulated_run =
      RunProgram({FOID_CLI, "run", std::string(FOID_EXAMPLES) + "/campaign.json", "--json"});
  ASSERT_EQ(simulated_run.exit_code, 0) << simulated_run.out;
  const json simulated = json::parse(simulated_run.out)["result"];

  std::string signal = (folder / "round-1.csv").string();
  json step = RunJson({"campaign", "start", RigSpec(), "--out", signal}, daemon.domain());
  const std::string campaign = step["campaign"].get<std::string>();
  ASSERT_EQ(step["next"]["round"], 1);
  ASSERT_EQ(step["next"]["signal_file"], signal);
  SimulatedRig rig;
  std::vector<std::string> step_jobs{step["job"].get<std::string>()};
  for (int round = 1; step.contains("next"); ++round) {
    ASSERT_LE(round, 6);
    const std::string data = (folder / ("data-" + std::to_string(round) + ".csv")).string();
    rig.Play(signal, data);
    if (round == 2) {
      // foidd stopped and started between rounds: the campaign, its steps and its table are
      // as they were, and the next add goes on from them.
      const json before = RunJson({"campaign", "show", campaign}, daemon.domain());
      ASSERT_EQ(daemon.Stop(), 0);
      daemon.Start();
      const json after = RunJson({"campaign", "show", campaign}, daemon.domain());
      EXPECT_EQ(after["steps"], before["steps"]);
      EXPECT_EQ(WithoutTimes(after["result"]), WithoutTimes(before["result"]));
      EXPECT_EQ(after["result"]["result"]["rounds"].size(), 1u);
    }
    signal = (folder / ("round-" + std::to_string(round + 1) + ".csv")).string();
    step = RunJson({"campaign", "add", campaign, data, "--out", signal}, daemon.domain());
    step_jobs.push_back(step["job"].get<std::string>());
  }
  ASSERT_TRUE(step.contains("result")) << step.dump();
  const json& served = step["result"]["result"];
  EXPECT_EQ(served["totals"]["stopped"], "requirement met");
  // The same rounds as foid run's simulated campaign. The record is the same doubles (signals
  // and data go through CSV at 17 significant digits, which every double survives) and the same
  // code runs on them, in a worker process instead of the client: what differences remain come
  // from the order of floating-point sums alone (one OpenBLAS thread in both), far below 1e-9
  // of each value: expected 0, and 1e-9 still fails a round that differs in any digit shown.
  ExpectClose(served["rounds"], simulated["rounds"], 1e-9, "rounds");
  ExpectClose(served["totals"], simulated["totals"], 1e-9, "totals");

  // The steps are campaign jobs like any other: list and query find every one.
  const json listed = RunJson({"list", "--kind", "campaign"}, daemon.domain());
  std::vector<std::string> found;
  for (const json& row : listed["jobs"]) found.insert(found.begin(), row["job"].get<std::string>());
  EXPECT_EQ(found, step_jobs);
  EXPECT_EQ(RunJson({"query", "--where", "kind=campaign,status=done"}, daemon.domain())["total"],
            step_jobs.size());

  // After the requirement was met there is no round to add data to.
  const json refused = RunJson({"campaign", "add", campaign, (folder / "data-1.csv").string()},
                               daemon.domain(), 2);
  EXPECT_EQ(ErrorField(refused), "campaign");
  const json shown = RunJson({"campaign", "show", campaign}, daemon.domain());
  EXPECT_EQ(shown["steps"].size(), step_jobs.size());
  EXPECT_EQ(WithoutTimes(shown["result"]), WithoutTimes(step["result"]));
}

TEST(DaemonCampaign, BadInputsAreRefusedByField) {
  DaemonProcess daemon;
  daemon.Start();
  const std::filesystem::path folder = daemon.folder();
  json spec = ReadExample("campaign_rig.json");
  spec["campaign"]["rounds"] = 0;
  EXPECT_EQ(ErrorField(RunJson({"campaign", "start", WriteSpec(folder, "rounds_0.json", spec)},
                               daemon.domain(), 2)),
            "campaign.rounds");
  const std::string simulated = std::string(FOID_EXAMPLES) + "/campaign.json";
  EXPECT_EQ(ErrorField(RunJson({"campaign", "start", simulated}, daemon.domain(), 2)), "plant");

  const std::string data = (folder / "short.csv").string();
  WriteRigDataCsv(data, std::vector<double>(10, 0.5), std::vector<double>(10, 0.1), 0.05);
  EXPECT_EQ(ErrorField(RunJson({"campaign", "add", "0123456789abcdef", data}, daemon.domain(), 4)),
            "campaign");
  EXPECT_EQ(ErrorField(RunJson({"campaign", "show", "0123456789abcdef"}, daemon.domain(), 4)),
            "campaign");

  const std::string signal = (folder / "round-1.csv").string();
  const json started = RunJson({"campaign", "start", RigSpec(), "--out", signal}, daemon.domain());
  const std::string campaign = started["campaign"].get<std::string>();
  EXPECT_EQ(ErrorField(RunJson({"campaign", "add", campaign, data}, daemon.domain(), 2)), "data.u");
  // The right length at the wrong sampling time (0.1 s against the spec's 0.05 s).
  const std::size_t samples = ReadSignalCsv(signal).size();
  const std::string slow = (folder / "slow.csv").string();
  WriteRigDataCsv(slow, std::vector<double>(samples, 0.5), std::vector<double>(samples, 0.1), 0.1);
  EXPECT_EQ(ErrorField(RunJson({"campaign", "add", campaign, slow}, daemon.domain(), 2)), "data.t");
  // Nothing refused was stored: the campaign is still at its first step.
  EXPECT_EQ(RunJson({"campaign", "show", campaign}, daemon.domain())["steps"].size(), 1u);
}

}  // namespace
}  // namespace foid::testing
