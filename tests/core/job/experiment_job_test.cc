#include <cmath>

#include <gtest/gtest.h>

#include "core/job/job_runner.h"

namespace foid {
namespace {

using nlohmann::json;

json Experiment(double alpha, const json& free, const json& bounds, int runs) {
  return {{"kind", "experiment"},
          {"plant", {{"alpha", alpha}}},
          {"samples", 500},
          {"noise_variance", 0.1},
          {"model", {{"free", free}}},
          {"design",
           {{"objective", "A"},
            {"fir_length", 20},
            {"application", {{"gamma", 100}, {"criterion", "relative-frequency-error"}, {"mode", "check"}}}}},
          {"simulation", {{"method", "exact"}}},
          {"experiment", {{"runs", runs}, {"seed", 4}, {"power_bounds", bounds}}}};
}

TEST(ExperimentJob, IsReproducibleBySeed) {
  const json spec = Experiment(1.0, "all", {10.0}, 5);
  const json first = RunJobJson(ParseJobSpec(spec));
  const json second = RunJobJson(ParseJobSpec(spec));
  ASSERT_EQ(first["status"], "done");
  EXPECT_EQ(first["result"]["monte_carlo"]["table"][0]["estimates"],
            second["result"]["monte_carlo"]["table"][0]["estimates"]);
  json other = spec;
  other["experiment"]["seed"] = 5;
  EXPECT_NE(RunJobJson(ParseJobSpec(other))["result"]["monte_carlo"]["table"][0]["estimates"],
            first["result"]["monte_carlo"]["table"][0]["estimates"]);
}

// For α = 1 (model = plant, no bias) the estimates' spread falls as 1/√δ, so MAPE(δ1)/MAPE(δ2)
// ≈ √(δ2/δ1) = 10 for δ ∈ {1, 100}. With 200 runs the MAPE of each row has a relative
// Monte-Carlo error of about 5 %, so the ratio is tested within ±25 %.
TEST(ExperimentJob, MapeFallsAsOneOverRootPowerForAlphaOne) {
  const json result = RunJobJson(ParseJobSpec(Experiment(1.0, "all", {1.0, 100.0}, 200)));
  ASSERT_EQ(result["status"], "done");
  const json& table = result["result"]["monte_carlo"]["table"];
  for (int k = 0; k < 2; ++k) {
    const double ratio = table[0]["mape"][k].get<double>() / table[1]["mape"][k].get<double>();
    EXPECT_NEAR(ratio, 10.0, 2.5) << "θ" << k + 1;
  }
  // The paper: ε_SI ⊂ Θapp already at δ = 1 for α = 1.
  EXPECT_TRUE(table[0]["design"]["application"]["satisfied"].get<bool>());
}

TEST(ExperimentJob, ReportsTheApplicationCheckPerRow) {
  const json result = RunJobJson(ParseJobSpec(Experiment(0.9, "numerator", {1.0, 1000.0}, 3)));
  const json& table = result["result"]["monte_carlo"]["table"];
  EXPECT_FALSE(table[0]["design"]["application"]["satisfied"].get<bool>());
  EXPECT_TRUE(table[1]["design"]["application"]["satisfied"].get<bool>());
  EXPECT_EQ(table[1]["estimates"].size(), 3u);
  EXPECT_GT(table[1]["max_instantaneous_power"].get<double>(), table[1]["mean_sample_power"].get<double>());
}

}  // namespace
}  // namespace foid
