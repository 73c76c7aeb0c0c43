// experiment.mode "min-power" as a job: the spec's fields and their errors, and the answer
// of a well-identified model against the linearized (asymptotic) theory.

#include "core/job/min_power_jobs.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "core/job/experiment_units.h"
#include "core/job/job_runner.h"
#include "tests/core/job/rejected_field.h"

namespace foid {
namespace {

using nlohmann::json;

// The paper's α = 1.0 model (first order, θ = [b1, f1]): the ORA model is the plant, so the
// estimates have no bias and the linearized theory below applies as N grows.
json MinPowerSpec(int samples, int runs) {
  return {{"kind", "experiment"},
          {"plant", {{"gain", 1.0}, {"time_constant", 1.0}, {"alpha", 1.0}}},
          {"model_ora", {{"band", {0.1, 100.0}}, {"pairs", 1}}},
          {"sampling_time", 0.05},
          {"samples", samples},
          {"noise_variance", 0.1},
          {"design",
           {{"objective", "min-power"},
            {"fir_length", 20},
            {"application", {{"gamma", 100}, {"confidence", 0.95}}}}},
          {"simulation", {{"method", "exact"}}},
          {"experiment",
           {{"mode", "min-power"}, {"runs", runs}, {"seed", 2}, {"probability", 0.9},
            {"relative_tolerance", 0.05}}}};
}

TEST(MinPowerSpec, ParsesTheSearchSettings) {
  const JobSpec spec = ParseJobSpec(MinPowerSpec(500, 20));
  EXPECT_EQ(spec.experiment.mode, ExperimentMode::kMinPower);
  EXPECT_EQ(spec.experiment.min_power.probability, 0.9);
  EXPECT_EQ(spec.experiment.min_power.relative_tolerance, 0.05);
  EXPECT_EQ(spec.experiment.min_power.max_steps, 40);  // the default
  EXPECT_EQ(PlanJobUnits(spec, 5).size(), 1U);  // one unit: each level decides the next
  json table = MinPowerSpec(500, 20);
  table["experiment"].erase("mode");
  for (const char* key : {"probability", "relative_tolerance", "max_steps"}) table["experiment"].erase(key);
  table["design"]["power_bound"] = 1.0;
  EXPECT_EQ(ParseJobSpec(table).experiment.mode, ExperimentMode::kTable);
}

TEST(MinPowerSpec, BadFieldsAreNamed) {
  const auto with = [](const std::string& section, const std::string& key, const json& value) {
    json spec = MinPowerSpec(500, 20);
    if (value.is_null()) spec[section].erase(key);
    else spec[section][key] = value;
    return RejectedField(spec);
  };
  EXPECT_EQ(with("experiment", "mode", "min_pwr"), "experiment.mode");
  EXPECT_EQ(with("experiment", "probability", 1.0), "experiment.probability");
  EXPECT_EQ(with("experiment", "probability", 0.0), "experiment.probability");
  EXPECT_EQ(with("experiment", "relative_tolerance", 0.0), "experiment.relative_tolerance");
  EXPECT_EQ(with("experiment", "relative_tolerance", 2.0), "experiment.relative_tolerance");
  EXPECT_EQ(with("experiment", "max_steps", 1), "experiment.max_steps");
  EXPECT_EQ(with("experiment", "max_steps", 101), "experiment.max_steps");
  EXPECT_EQ(with("experiment", "power_bounds", json::array({1.0})), "experiment.power_bounds");
  EXPECT_EQ(with("design", "power_bound", 1.0), "design.power_bound");
  EXPECT_EQ(with("design", "spectrum_bound", 1.0), "design.spectrum_bound");
  EXPECT_EQ(with("design", "objective", "A"), "design.objective");
  EXPECT_EQ(with("design", "application", nullptr), "design.application");
  // runs × max_steps identifications are bounded like runs × power bounds.
  json heavy = MinPowerSpec(500, 5000);
  heavy["experiment"]["max_steps"] = 40;
  EXPECT_EQ(RejectedField(heavy), "experiment.runs");
  // The search's settings are refused by the table mode rather than ignored.
  json table = MinPowerSpec(500, 20);
  table["experiment"]["mode"] = "table";
  table["design"]["power_bound"] = 1.0;
  table["design"]["objective"] = "A";
  EXPECT_EQ(RejectedField(table), "experiment.probability");
}

Eigen::MatrixXd MatrixOf(const json& rows) {
  Eigen::MatrixXd matrix(rows.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < rows.size(); ++j) matrix(i, j) = rows[i][j].get<double>();
  return matrix;
}

// The (γ/2)·q-quantile of Σ λ_i z_i², z ~ N(0, I), λ the eigenvalues of (N M)⁻¹ V''app: the
// scale s at which the linearized estimate θ̂ − θ0 ~ N(0, (s N M)⁻¹) lies in Θapp,
// ½ (θ̂−θ0)ᵀ V'' (θ̂−θ0) ≤ 1/γ, with probability q. Sampled (2·10^5 seeded draws: the quantile's
// own error is then ~0.1 %, far inside the band below).
double LinearizedScale(const Eigen::VectorXd& lambda, double gamma, double q) {
  std::mt19937_64 random(7);
  std::normal_distribution<double> normal;
  std::vector<double> sums(200000);
  for (double& sum : sums) {
    sum = 0.0;
    for (Eigen::Index i = 0; i < lambda.size(); ++i) sum += lambda(i) * std::pow(normal(random), 2);
  }
  const auto k = static_cast<std::size_t>(q * static_cast<double>(sums.size()));
  std::nth_element(sums.begin(), sums.begin() + static_cast<std::ptrdiff_t>(k), sums.end());
  return gamma / 2.0 * sums[k];
}

// For the well-identified first-order model at N = 2000, the estimates are close to the
// linearized N(θ0, (s N M)⁻¹), so the Monte-Carlo answer is the linearized scale of the
// least-costly design's own M and V''. Band: R runs estimate the share with standard error
// σ = √(p(1−p)/R) (0.03 at p = 0.9, R = 100), so the share found can be the linearized one
// at p ± 3σ; the answer lies on the grid at most one step (1 + tol) above the crossing.
TEST(MinPowerExperiment, WellIdentifiedRatioMatchesTheLinearizedTheory) {
  const int runs = 100;
  const int samples = 2000;
  const json spec_json = MinPowerSpec(samples, runs);
  const JobSpec spec = ParseJobSpec(spec_json);
  const json out = RunJobJson(spec);
  ASSERT_EQ(out["status"], "done") << out["error"].dump();
  const json& search = out["result"]["monte_carlo"]["min_power"];
  const json& design = out["result"]["monte_carlo"]["least_costly_design"];
  const double p = 0.9;
  const double tol = 0.05;
  EXPECT_EQ(search["probability"], p);
  EXPECT_EQ(search["asymptotic_power"], design["spectrum"]["power"]);
  const Eigen::MatrixXd hessian = MatrixOf(out["result"]["application_hessian"]);
  const Eigen::MatrixXd information = samples * MatrixOf(design["fim"]);
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> pencil(hessian, information);
  ASSERT_EQ(pencil.info(), Eigen::Success);
  const double sigma = std::sqrt(p * (1.0 - p) / runs);
  const double low = LinearizedScale(pencil.eigenvalues(), 100.0, p - 3.0 * sigma);
  const double high = LinearizedScale(pencil.eigenvalues(), 100.0, p + 3.0 * sigma) * (1.0 + tol);
  const double ratio = search["ratio"].get<double>();
  RecordProperty("ratio", std::to_string(ratio));
  RecordProperty("band", std::to_string(low) + " to " + std::to_string(high));
  EXPECT_GE(ratio, low) << "band [" << low << ", " << high << "]";
  EXPECT_LE(ratio, high) << "band [" << low << ", " << high << "]";
  EXPECT_DOUBLE_EQ(search["monte_carlo_power"].get<double>(),
                   ratio * search["asymptotic_power"].get<double>());
  // The least-costly LMI N M ⪰ κ V'' (κ = γ χ²_0.95(2)/2) holds with equality in some
  // direction: the largest λ is 1/κ (χ²_0.95(2) = 5.9915, −2 ln 0.05), to the SDP's accuracy.
  EXPECT_NEAR(pencil.eigenvalues().maxCoeff() * 100.0 * 5.991464547 / 2.0, 1.0, 1e-3);
  const double inside = search["inside_fraction"].get<double>();
  EXPECT_GE(inside, p);
  EXPECT_LT(search["below"]["inside_fraction"].get<double>(), p);
  EXPECT_LE(search["confidence_interval"]["low"].get<double>(), inside);
  EXPECT_GE(search["confidence_interval"]["high"].get<double>(), inside);
}

}  // namespace
}  // namespace foid
