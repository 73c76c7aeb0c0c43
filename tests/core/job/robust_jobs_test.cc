// Robust design jobs: result.robust of a design job and of an experiment row, against the
// same job's own nominal design and against a design job at the scenario's α alone.

#include "core/job/robust_jobs.h"

#include <fstream>

#include <gtest/gtest.h>

namespace foid {
namespace {

using nlohmann::json;

json Example() {
  std::ifstream file(std::string(FOID_EXAMPLES) + "/design_robust_alpha_0.9.json");
  return json::parse(file);
}

// Held to the design ladder's 1e-6 relative accuracy (input_design.h).
constexpr double kSolveTolerance = 1e-6;

TEST(RobustJobs, TheExampleCostsMoreThanTheNominalAndSatisfiesEveryScenario) {
  const json out = RunJobJson(ParseJobSpec(Example()));
  ASSERT_EQ(out["status"], "done") << out["error"].dump();
  const json& robust = out["result"]["robust"];
  ASSERT_EQ(robust["scenarios"].size(), 3u);
  EXPECT_EQ(robust["scenarios"][1]["alpha"], 0.9);
  for (const json& scenario : robust["scenarios"]) {
    EXPECT_TRUE(scenario["satisfied"].get<bool>() || scenario["margin"].get<double>() > -kSolveTolerance)
        << scenario.dump();
  }
  EXPECT_GE(robust["price_of_robustness"].get<double>(), 1.0 - kSolveTolerance);
  EXPECT_DOUBLE_EQ(robust["robust_power"].get<double>(),
                   out["result"]["spectrum"]["power"].get<double>());
  // The nominal twin is the same spec without design.robust.
  json plain = Example();
  plain["design"].erase("robust");
  const json nominal = RunJobJson(ParseJobSpec(plain));
  EXPECT_NEAR(robust["nominal_power"].get<double>(),
              nominal["result"]["spectrum"]["power"].get<double>(),
              kSolveTolerance * robust["nominal_power"].get<double>());
  // Each scenario's least-costly power alone, as its own design job at that α, bounds the
  // robust power from below.
  for (double alpha : {0.85, 0.95}) {
    json alone = plain;
    alone["plant"]["alpha"] = alpha;
    const json design = RunJobJson(ParseJobSpec(alone));
    ASSERT_EQ(design["status"], "done") << alpha;
    EXPECT_GE(robust["robust_power"].get<double>(),
              design["result"]["spectrum"]["power"].get<double>() * (1.0 - kSolveTolerance))
        << alpha;
  }
  // The nominal design misses the set at α = 0.85 (its margin there is the independent
  // CheckApplication on that scenario's model).
  EXPECT_FALSE(robust["scenarios"][0]["nominal"]["satisfied"].get<bool>());
}

TEST(RobustJobs, AnAOptimalDesignAtABoundReportsBothObjectives) {
  json spec = Example();
  spec["design"]["objective"] = "A";
  spec["design"]["power_bound"] = 1000.0;
  spec["design"]["robust"] = {{"alpha", {0.9}}};
  const json out = RunJobJson(ParseJobSpec(spec));
  ASSERT_EQ(out["status"], "done") << out["error"].dump();
  const json& objective = out["result"]["robust"]["objective"];
  EXPECT_EQ(objective["name"], "A");
  // With the nominal α as its only scenario the robust set is the nominal one.
  EXPECT_NEAR(objective["robust"].get<double>(), objective["nominal"].get<double>(),
              kSolveTolerance * objective["nominal"].get<double>());
}

TEST(RobustJobs, ABoundBelowTheRobustLeastCostlyPowerIsCertifiedInfeasible) {
  json spec = Example();
  spec["design"]["objective"] = "A";
  spec["design"]["power_bound"] = 300.0;  // above the nominal 266, below the robust 354
  const json out = RunJobJson(ParseJobSpec(spec));
  EXPECT_EQ(out["status"], "failed");
  EXPECT_EQ(out["error"]["field"], "design.power_bound") << out["error"].dump();
  EXPECT_EQ(out["result"]["solver"]["certificate"], "least-costly power");
}

TEST(RobustJobs, AnExperimentRowCarriesTheRobustDesign) {
  json spec = Example();
  spec["kind"] = "experiment";
  spec["simulation"] = {{"method", "exact"}};
  spec["experiment"] = {{"runs", 2}, {"seed", 1}};
  const json out = RunJobJson(ParseJobSpec(spec));
  ASSERT_EQ(out["status"], "done") << out["error"].dump();
  const json& row = out["result"]["monte_carlo"]["table"][0];
  ASSERT_TRUE(row["design"].contains("robust"));
  EXPECT_GE(row["design"]["robust"]["price_of_robustness"].get<double>(), 1.0 - kSolveTolerance);
}

}  // namespace
}  // namespace foid
