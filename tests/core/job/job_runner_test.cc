#include "core/job/job_runner.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/invalid_argument.h"

namespace foid {
namespace {

using nlohmann::json;

json SimulateSpec(double alpha) {
  return {{"kind", "simulate"},
          {"plant", {{"gain", 1.0}, {"time_constant", 1.0}, {"alpha", alpha}}},
          {"sampling_time", 0.05},
          {"samples", 500},
          {"noise_variance", 0.1},
          {"noise_seed", 5},
          {"input", {{"type", "white"}, {"power", 1000.0}, {"seed", 9}}}};
}

json IdentifySpecFor(const json& simulated, double alpha, const json& free) {
  return {{"kind", "identify"},
          {"plant", {{"alpha", alpha}}},
          {"model", {{"free", free}}},
          {"data",
           {{"u", simulated["result"]["simulation"]["u"]},
            {"y", simulated["result"]["simulation"]["y"]}}}};
}

TEST(RunJob, SimulateIsReproducibleBySeed) {
  const json first = RunJobJson(ParseJobSpec(SimulateSpec(0.9)));
  const json second = RunJobJson(ParseJobSpec(SimulateSpec(0.9)));
  EXPECT_EQ(first["status"], "done");
  EXPECT_EQ(first["result"]["simulation"]["y"], second["result"]["simulation"]["y"]);
  json other = SimulateSpec(0.9);
  other["noise_seed"] = 6;
  EXPECT_NE(RunJobJson(ParseJobSpec(other))["result"]["simulation"]["y"],
            first["result"]["simulation"]["y"]);
  EXPECT_EQ(first["result"]["simulation"]["y"].size(), 500u);
  EXPECT_EQ(first["result"]["simulation"]["solver"]["name"], "cvode-adams");
}

TEST(RunJob, CvodeAndExactRecursionAgree) {
  json exact = SimulateSpec(1.1);
  exact["simulation"] = {{"method", "exact"}};
  const std::vector<double> y_exact =
      RunJobJson(ParseJobSpec(exact))["result"]["simulation"]["y_noiseless"];
  const std::vector<double> y_cvode =
      RunJobJson(ParseJobSpec(SimulateSpec(1.1)))["result"]["simulation"]["y_noiseless"];
  double largest = 0.0, difference = 0.0;
  for (std::size_t i = 0; i < y_exact.size(); ++i) {
    largest = std::max(largest, std::abs(y_exact[i]));
    difference = std::max(difference, std::abs(y_exact[i] - y_cvode[i]));
  }
  EXPECT_LT(difference / largest, 1e-6);
}

// "arkode" is a method of its own, named in the result, within 1e-9 of the exact recursion.
TEST(RunJob, ArkodeAndExactRecursionAgree) {
  json exact = SimulateSpec(0.9);
  exact["simulation"] = {{"method", "exact"}};
  json arkode = SimulateSpec(0.9);
  arkode["simulation"] = {{"method", "arkode"}};
  const json exact_result = RunJobJson(ParseJobSpec(exact));
  const json arkode_result = RunJobJson(ParseJobSpec(arkode));
  ASSERT_EQ(arkode_result["status"], "done");
  EXPECT_EQ(arkode_result["result"]["simulation"]["solver"]["method"], "arkode");
  EXPECT_EQ(arkode_result["result"]["simulation"]["solver"]["name"], "arkode-erk");
  const std::vector<double> y_exact = exact_result["result"]["simulation"]["y_noiseless"];
  const std::vector<double> y_arkode = arkode_result["result"]["simulation"]["y_noiseless"];
  ASSERT_EQ(y_arkode.size(), y_exact.size());
  double largest = 0.0, difference = 0.0;
  for (std::size_t i = 0; i < y_exact.size(); ++i) {
    largest = std::max(largest, std::abs(y_exact[i]));
    difference = std::max(difference, std::abs(y_exact[i] - y_arkode[i]));
  }
  EXPECT_LE(difference / largest, 1e-9);
}

// Simulate then identify, as a user does with the CLI: the estimate lies within 3σ of the
// true θ0 (the simulated plant is the model itself here), per parameter.
TEST(RunJob, IdentifiesSimulatedDataWithinThreeSigma) {
  for (const auto& [alpha, free] : std::vector<std::pair<double, json>>{
           {1.0, "all"}, {0.9, "numerator"}, {1.1, "numerator"}}) {
    const json simulated = RunJobJson(ParseJobSpec(SimulateSpec(alpha)));
    const json identified = RunJobJson(ParseJobSpec(IdentifySpecFor(simulated, alpha, free)));
    ASSERT_EQ(identified["status"], "done");
    const json& estimate = identified["result"]["estimate"];
    EXPECT_EQ(estimate["status"], "converged") << alpha;
    const std::vector<double> theta = estimate["theta"];
    const std::vector<double> theta0 = identified["result"]["model"]["theta0"];
    const std::vector<int> indices = estimate["free"];
    const std::vector<double> sigma = estimate["standard_deviation"];
    for (std::size_t k = 0; k < indices.size(); ++k) {
      EXPECT_LT(std::abs(theta[indices[k]] - theta0[indices[k]]), 3.0 * sigma[k])
          << "α = " << alpha << ", θ" << indices[k] + 1;
    }
    EXPECT_NEAR(estimate["noise_variance"].get<double>(), 0.1, 0.03) << alpha;
    EXPECT_GT(estimate["fit"].get<double>(), 50.0) << alpha;
  }
}

TEST(RunJob, HighFidelityPlantDiffersFromItsOnePairModel) {
  json spec = SimulateSpec(0.9);
  spec["plant_ora"] = {{"band", {1e-3, 1e3}}, {"pairs", 8}};
  spec["noise_variance"] = 0.0;
  const json high = RunJobJson(ParseJobSpec(spec));
  EXPECT_EQ(high["result"]["simulation"]["plant_states"], 8);
  EXPECT_EQ(high["result"]["model"]["states"], 1);
  spec.erase("plant_ora");
  const json low = RunJobJson(ParseJobSpec(spec));
  EXPECT_NE(high["result"]["simulation"]["y"], low["result"]["simulation"]["y"]);
}

TEST(RunJob, RejectsFreeIndicesOutsideTheModel) {
  json spec = SimulateSpec(1.0);
  spec["model"] = {{"free", {0, 2}}};
  try {
    RunJobJson(ParseJobSpec(spec));
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), "model.free[1]");
  }
  spec["model"] = {{"free", {1, 1}}};
  EXPECT_THROW(RunJobJson(ParseJobSpec(spec)), InvalidArgument);
  spec["model"] = {{"free", "denominator"}};
  EXPECT_NO_THROW(RunJobJson(ParseJobSpec(spec)));
}

TEST(ModelReport, PrintsThePapersModels) {
  json spec = SimulateSpec(0.9);
  const json report = ModelReport(ParseModelSpec(spec));
  const json& discrete = report["model"]["discrete"];
  EXPECT_NEAR(discrete["b"][0].get<double>(), 0.0156, 1e-4);
  EXPECT_NEAR(discrete["b"][1].get<double>(), 0.0379, 1e-4);
  EXPECT_NEAR(discrete["f"][1].get<double>(), -0.9397, 1e-4);
  EXPECT_EQ(discrete["nk"], 0);
  EXPECT_EQ(report["model"]["continuous"]["states"], 1);
  EXPECT_NEAR(discrete["state_space"]["a"][0][0].get<double>(), 0.9397, 1e-4);  // one state: Ad = −f_1
}

}  // namespace
}  // namespace foid

namespace foid {
namespace {

TEST(RunJob, DesignReportsSpectrumApplicationSolverAndSignal) {
  const nlohmann::json spec = {
      {"kind", "design"},
      {"plant", {{"alpha", 1.0}}},
      {"noise_variance", 0.1},
      {"design", {{"objective", "A"}, {"power_bound", 1.0}, {"signal_seed", 3},
                  {"application", {{"gamma", 100}, {"mode", "check"}}}}}};
  const nlohmann::json result = RunJobJson(ParseJobSpec(spec));
  ASSERT_EQ(result["status"], "done");
  const nlohmann::json& body = result["result"];
  EXPECT_NEAR(body["spectrum"]["power"].get<double>(), 1.0, 1e-6);
  EXPECT_EQ(body["spectrum"]["c"].size(), 20u);
  EXPECT_GE(body["spectrum"]["max"].get<double>(), body["spectrum"]["power"].get<double>());
  EXPECT_TRUE(body["application"]["satisfied"].get<bool>());  // the paper: α = 1 passes at δ = 1
  EXPECT_EQ(body["solver"]["status"], "optimal");
  EXPECT_EQ(body["signal"]["u"].size(), 500u);
  EXPECT_EQ(RunJobJson(ParseJobSpec(spec))["result"]["signal"]["u"], body["signal"]["u"]);
  EXPECT_GE(body["signal"]["max_instantaneous_power"].get<double>(),
            body["signal"]["sample_power"].get<double>());
  // An infeasible constrained design is a failed job with the reason, not an exception.
  nlohmann::json constrained = spec;
  constrained["plant"]["alpha"] = 0.9;
  constrained["model"] = {{"free", "numerator"}};
  constrained["design"]["application"]["mode"] = "constrain";
  const nlohmann::json infeasible = RunJobJson(ParseJobSpec(constrained));
  EXPECT_EQ(infeasible["status"], "failed");
  EXPECT_EQ(infeasible["result"]["solver"]["status"], "primal-infeasible");
  // Certified by the least-costly power (≈ 266 for α = 0.9), which the error names.
  EXPECT_EQ(infeasible["error"]["field"], "design.power_bound");
  EXPECT_NE(infeasible["error"]["rule"].get<std::string>().find("least-costly power"), std::string::npos);
  EXPECT_GT(infeasible["result"]["solver"]["least_costly_power"].get<double>(), 1.0);
}

}  // namespace
}  // namespace foid
