// An experiment that sweeps power bounds through the real foidd: the paper's workflow, with the
// application set constrained, over bounds where the default backend's first attempt fails
// (δ = 0.11, 7.2 for α = 1; just above P* ≈ 266 for α = 0.9), so that only the recovery ladder
// (docs/design.md §1, "Design") gets a design, and bounds below the least-costly power. No row may
// fail for a solver's numerical error: a row either has a design (status optimal) or a certified
// infeasibility naming P*.

#include <cmath>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "tests/server/daemon_harness.h"

namespace foid::testing {
namespace {

using nlohmann::json;

json SubmitAndWait(const DaemonProcess& daemon, const std::string& spec_path) {
  const ProgramRun run = RunClient({"submit", spec_path, "--wait", "--json"}, daemon.domain());
  EXPECT_EQ(run.exit_code, 0) << run.out;
  return json::parse(run.out);
}

// Two Monte-Carlo runs per bound with the exact recursion: the designs are the point here.
json Sweep(const std::string& example, const json& bounds) {
  json spec = ReadExample(example);
  spec["design"]["application"]["mode"] = "constrain";
  spec["simulation"]["method"] = "exact";
  spec["experiment"] = {{"runs", 2}, {"seed", 5}, {"power_bounds", bounds}};
  return spec;
}

void ExpectNoNumericalFailure(const json& result, const std::string& example,
                              bool some_bound_is_too_small) {
  ASSERT_EQ(result["status"], "done") << result.dump();
  int designed = 0;
  int infeasible = 0;
  for (const json& row : result["result"]["monte_carlo"]["table"]) {
    const json& solver = row["design"]["solver"];
    const std::string where = example + " δ = " + row["power_bound"].dump();
    ASSERT_TRUE(solver["attempts"].is_array()) << where;
    EXPECT_GE(solver["attempts"].size(), 1u) << where;
    if (row.contains("error")) {
      ++infeasible;
      EXPECT_EQ(solver["status"], "primal-infeasible") << where << " " << row["error"].dump();
      EXPECT_EQ(row["error"]["field"], "design.power_bound") << where;
      const double least_costly = solver["least_costly_power"].get<double>();
      EXPECT_GT(least_costly, row["power_bound"].get<double>()) << where;
      EXPECT_NE(row["error"]["rule"].get<std::string>().find("least-costly power"),
                std::string::npos) << where;
    } else {
      ++designed;
      EXPECT_EQ(solver["status"], "optimal") << where << " " << solver.dump();
      EXPECT_GE(row["design"]["application"]["margin"].get<double>(), -1e-6) << where;
    }
  }
  EXPECT_GT(designed, 0) << example;
  if (some_bound_is_too_small) {
    EXPECT_GT(infeasible, 0) << example;
  }
}

TEST(DaemonDesignSweep, AnExperimentOverPowerBoundsNeverFailsForANumericalError) {
  DaemonProcess daemon;
  daemon.Start();
  // 12 bounds on a geometric grid from 0.1 to 2000, and the bounds whose first attempt fails.
  json bounds = json::array();
  for (int i = 0; i < 12; ++i) bounds.push_back(0.1 * std::pow(2e4, i / 11.0));
  for (const double bound : {0.11, 7.2, 268.0, 327.0, 343.0}) bounds.push_back(bound);
  // α = 0.9's least-costly power (≈ 266) lies inside the grid; α = 1.0's may lie below it.
  for (const auto& [example, some_too_small] :
       {std::pair<std::string, bool>{"paper_experiment_alpha_1.0.json", false},
        std::pair<std::string, bool>{"paper_experiment_alpha_0.9.json", true}}) {
    const std::string path = WriteSpec(daemon.folder(), "sweep.json", Sweep(example, bounds));
    ExpectNoNumericalFailure(SubmitAndWait(daemon, path), example, some_too_small);
  }
}

}  // namespace
}  // namespace foid::testing
