// Designs that end in a signal a rig can play: the design.signal families through RunJob,
// under an amplitude bound (core/job/amplitude_design.h).
#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "core/invalid_argument.h"
#include "core/job/job_runner.h"
#include "core/simulation/input_realization.h"

namespace foid {
namespace {

using nlohmann::json;

// The paper's α = 0.9 plant, θ = (b0, b1) free, A-optimal at δ (eqs. 33-35).
json Design(double power_bound, const json& signal) {
  json spec = {{"kind", "design"},
               {"plant", {{"alpha", 0.9}}},
               {"samples", 500},
               {"noise_variance", 0.1},
               {"model", {{"free", "numerator"}}},
               {"design",
                {{"objective", "A"},
                 {"fir_length", 20},
                 {"power_bound", power_bound},
                 {"application", {{"gamma", 100}, {"mode", "check"}}}}}};
  if (!signal.is_null()) spec["design"]["signal"] = signal;
  return spec;
}

double MaxDeviation(const json& signal) {
  const double offset = signal["offset"].get<double>();
  double largest = 0.0;
  for (const json& u : signal["u"]) largest = std::max(largest, std::abs(u.get<double>() - offset));
  return largest;
}

TEST(SignalDesign, GaussianDefaultKeepsTodaysRealization) {
  const json result = RunJobJson(ParseJobSpec(Design(1.0, nullptr)));
  ASSERT_EQ(result["status"], "done") << result.dump();
  const json& design = result["result"];
  const std::vector<double> c = design["spectrum"]["c"].get<std::vector<double>>();
  const RealizedInput expected = RealizeInput(c, 500, 1);
  EXPECT_EQ(design["signal"]["u"].get<std::vector<double>>(), expected.u);
  EXPECT_EQ(design["signal"]["type"], "gaussian");
  EXPECT_EQ(design["signal"]["max_instantaneous_power"].get<double>(), expected.max_instantaneous_power);
  EXPECT_FALSE(design.contains("amplitude_search"));
}

// Under u_max = 1 the multisine's crest factor sets the power: (u_max / CF)², with its own
// information nearly the designed one (the start-up transient costs a few per cent).
TEST(SignalDesign, MultisineUnderAnAmplitudeBoundFillsItAndKeepsTheInformation) {
  const json result = RunJobJson(ParseJobSpec(Design(1.0, {{"type", "multisine"}, {"amplitude_bound", 1.0}})));
  ASSERT_EQ(result["status"], "done") << result.dump();
  const json& signal = result["result"]["signal"];
  EXPECT_EQ(signal["type"], "multisine");
  EXPECT_LE(MaxDeviation(signal), 1.0);
  EXPECT_NEAR(signal["peak"].get<double>(), 1.0, 1e-6);
  const double crest = signal["crest_factor"].get<double>();
  EXPECT_LT(crest, 1.6);
  EXPECT_LT(crest, signal["schroeder_crest_factor"].get<double>() + 1e-12);
  EXPECT_NEAR(signal["sample_power"].get<double>(), 1.0 / (crest * crest), 1e-6);
  // The design was re-solved at the power the signal fits.
  EXPECT_NEAR(result["result"]["spectrum"]["power"].get<double>(), signal["sample_power"].get<double>(), 1e-5);
  EXPECT_GE(result["result"]["amplitude_search"].size(), 2u);
  EXPECT_GE(signal["information"]["kept"].get<double>(), 0.9);
  EXPECT_TRUE(signal["application"].is_object());
}

TEST(SignalDesign, BinaryTakesTwoValuesAtTheBoundAroundTheOffset) {
  // No power bound: the amplitude alone limits the design (a power of at most u_max² = 4).
  json spec = Design(1.0, {{"type", "binary"}, {"range", {0.0, 10.0}}, {"amplitude_bound", 2.0}});
  spec["design"].erase("power_bound");
  const json result = RunJobJson(ParseJobSpec(spec));
  ASSERT_EQ(result["status"], "done") << result.dump();
  const json& signal = result["result"]["signal"];
  const std::vector<double> u = signal["u"].get<std::vector<double>>();
  const std::set<double> values(u.begin(), u.end());
  ASSERT_EQ(values.size(), 2u);
  EXPECT_DOUBLE_EQ(*values.begin(), 3.0);
  EXPECT_DOUBLE_EQ(*values.rbegin(), 7.0);
  EXPECT_EQ(signal["offset"].get<double>(), 5.0);
  EXPECT_NEAR(signal["sample_power"].get<double>(), 4.0, 1e-9);
  EXPECT_TRUE(signal["spectral_mismatch"].is_number());
}

json MinPower(double amplitude, const std::string& type) {
  json spec = Design(1.0, {{"type", type}, {"amplitude_bound", amplitude}});
  spec["design"].erase("power_bound");
  spec["design"]["objective"] = "min-power";
  spec["design"]["application"]["mode"] = "constrain";
  return spec;
}

// No |u − u0| ≤ u_max signal has a mean square above u_max²: a least-costly power beyond it
// certifies that no family can meet the requirement.
TEST(SignalDesign, MinPowerAboveTheSquaredBoundIsCertifiedInfeasible) {
  const json result = RunJobJson(ParseJobSpec(MinPower(0.5, "binary")));
  ASSERT_EQ(result["status"], "failed");
  EXPECT_EQ(result["error"]["field"], "design.signal.amplitude_bound");
  const std::string rule = result["error"]["rule"];
  EXPECT_NE(rule.find("u_max² = 0.25"), std::string::npos) << rule;
  EXPECT_NE(rule.find("P* = "), std::string::npos) << rule;
}

// With room, the multisine is scaled to the least power at which its own information meets
// the requirement: the check with the realized information holds with a margin of ~0.
TEST(SignalDesign, MinPowerMultisineMeetsTheRequirementWithItsOwnInformation) {
  const json result = RunJobJson(ParseJobSpec(MinPower(100.0, "multisine")));
  ASSERT_EQ(result["status"], "done") << result.dump();
  const json& signal = result["result"]["signal"];
  EXPECT_TRUE(signal["application"]["satisfied"].get<bool>());
  EXPECT_NEAR(signal["application"]["margin"].get<double>(), 0.0, 1e-6);
  EXPECT_LE(MaxDeviation(signal), 100.0);
  // The least-costly P* of this plant (paper: ≈ 10^2-10^3) and the signal's power agree to the
  // information the realization loses or gains.
  const double ratio = signal["sample_power"].get<double>() / result["result"]["spectrum"]["power"].get<double>();
  EXPECT_GT(ratio, 0.9);
  EXPECT_LT(ratio, 1.3);
}

TEST(SignalDesign, MinPowerMultisineThatDoesNotFitNamesItsPeak) {
  // Fits in power (P* < u_max²) but not in amplitude at the multisine's crest factor.
  const json least = RunJobJson(ParseJobSpec(MinPower(100.0, "multisine")));
  ASSERT_EQ(least["status"], "done");
  const double needed_peak = least["result"]["signal"]["peak"].get<double>();
  const double power = least["result"]["signal"]["sample_power"].get<double>();
  const double bound = 0.5 * (needed_peak + std::sqrt(power));  // between rms and peak
  const json result = RunJobJson(ParseJobSpec(MinPower(bound, "multisine")));
  ASSERT_EQ(result["status"], "failed") << result.dump();
  EXPECT_EQ(result["error"]["field"], "design.signal.amplitude_bound");
  EXPECT_NE(result["error"]["rule"].get<std::string>().find("peaks at |u − u0|"), std::string::npos);
}

std::string RejectedRule(const json& spec, const std::string& field) {
  try {
    ParseJobSpec(spec);
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), field);
    return error.rule();
  }
  ADD_FAILURE() << "accepted: " << spec.dump();
  return "";
}

TEST(SignalDesign, BadSignalFieldsAreNamed) {
  EXPECT_EQ(RejectedRule(Design(1.0, {{"type", "multisine"}, {"period", 30}}), "design.signal.period"),
            "must be at least 2m − 1 = 39 samples for m = 20 spectrum coefficients (got 30)");
  EXPECT_EQ(RejectedRule(Design(1.0, {{"type", "multisine"}, {"period", 501}}), "design.signal.period"),
            "must be at most the experiment's 500 samples (got 501)");
  EXPECT_EQ(RejectedRule(Design(1.0, {{"type", "binary"}, {"amplitude_bound", 0}}), "design.signal.amplitude_bound"),
            "must be > 0 (got 0)");
  EXPECT_EQ(RejectedRule(Design(1.0, {{"type", "binary"}, {"range", {0, 10}}, {"offset", 12}}), "design.signal.offset"),
            "must lie inside range [0, 10] (got 12)");
  EXPECT_EQ(RejectedRule(Design(1.0, {{"type", "binary"}, {"range", {0, 10}}, {"offset", 8}, {"amplitude_bound", 3}}),
                         "design.signal.amplitude_bound"),
            "offset ± amplitude_bound = 8 ± 3 must fit in range [0, 10] (at most 2)");
  EXPECT_EQ(RejectedRule(Design(1.0, {{"type", "multisine"}, {"seed", 3}}), "design.signal.seed"),
            "is for the \"gaussian\" signal; a multisine signal is deterministic");
  EXPECT_EQ(RejectedRule(Design(1.0, {{"type", "gaussian"}, {"period", 100}}), "design.signal.period"),
            "is for the periodic signals (\"multisine\", \"binary\"), not \"gaussian\"");
  EXPECT_EQ(RejectedRule(Design(1.0, {{"type", "prbs"}}), "design.signal.type"),
            "must be \"gaussian\", \"multisine\" or \"binary\" (got \"prbs\")");
  RejectedRule(Design(1.0, {{"type", "binary"}, {"amplitde_bound", 1}}), "design.signal.amplitde_bound");
}

// Every run of an experiment plays the same periodic signal; the noise differs.
TEST(SignalDesign, ExperimentRowsPlayTheFamilySignal) {
  json spec = Design(1.0, {{"type", "multisine"}, {"amplitude_bound", 1.0}});
  spec["kind"] = "experiment";
  spec["simulation"] = {{"method", "exact"}};
  spec["experiment"] = {{"runs", 4}, {"seed", 2}};
  const json result = RunJobJson(ParseJobSpec(spec));
  ASSERT_EQ(result["status"], "done") << result.dump();
  const json& row = result["result"]["monte_carlo"]["table"][0];
  EXPECT_EQ(row["signal"]["type"], "multisine");
  const double power = row["signal"]["sample_power"].get<double>();
  EXPECT_NEAR(row["mean_sample_power"].get<double>(), power, 1e-12);
  EXPECT_LE(row["max_instantaneous_power"].get<double>(), 1.0);
  const json& estimates = row["estimates"];
  EXPECT_NE(estimates[0], estimates[1]);  // the noise differs
}

TEST(SignalDesign, SimulateJobsPlayAPeriodicInputOfAGivenSpectrum) {
  const json spec = {{"kind", "simulate"},
                     {"plant", {{"alpha", 1.0}}},
                     {"samples", 400},
                     {"noise_variance", 0.0},
                     {"simulation", {{"method", "exact"}}},
                     {"input", {{"type", "multisine"}, {"c", {2.0, 0.5}}, {"period", 200}, {"offset", 1.0}, {"amplitude_bound", 1.5}}}};
  const json result = RunJobJson(ParseJobSpec(spec));
  ASSERT_EQ(result["status"], "done") << result.dump();
  const std::vector<double> u = result["result"]["simulation"]["u"].get<std::vector<double>>();
  ASSERT_EQ(u.size(), 400u);
  for (std::size_t t = 200; t < 400; ++t) EXPECT_EQ(u[t], u[t - 200]);
  for (double value : u) EXPECT_LE(std::abs(value - 1.0), 1.5);
  EXPECT_EQ(result["result"]["input_signal"]["type"], "multisine");
  json bad = spec;
  bad["input"]["c"] = {1.0, 0.8};  // Φu(π) = 1 − 1.6 < 0
  EXPECT_NE(RejectedRule(bad, "input.c").find("dips to"), std::string::npos);
  json white = {{"type", "white"}, {"period", 100}};
  bad["input"] = white;
  EXPECT_EQ(RejectedRule(bad, "input.period"),
            "is for the periodic inputs (type \"multisine\" or \"binary\"), not \"white\"");
}

// Rig data whose recording of y starts after the lead-in (zeros before it): with the lead-in as
// the predictor's warm-up the fit recovers θ0 from noise-free data; without it the zeros bias
// it. A warm-up that leaves nothing is named.
TEST(SignalDesign, IdentifyLeavesTheLeadInOutOfTheFit) {
  json design = Design(1.0, {{"type", "multisine"}});
  const json designed = RunJobJson(ParseJobSpec(design));
  ASSERT_EQ(designed["status"], "done");
  const json& signal = designed["result"]["signal"];
  const std::vector<double> u = signal["u"].get<std::vector<double>>();
  const long lead_in = signal["lead_in"].get<long>();
  ASSERT_GT(lead_in, 0);
  const JobSpec parsed = ParseJobSpec(design);
  const DiscreteOeModel model = BuildPlantModel(parsed.plant, parsed.model_ora, 0.05).oe;
  std::vector<double> y = model.Filter(u);
  std::fill(y.begin(), y.begin() + lead_in, 0.0);
  json identify = {{"kind", "identify"}, {"plant", {{"alpha", 0.9}}}, {"model", {{"free", "numerator"}}},
                   {"data", {{"u", u}, {"y", y}}}, {"identification", {{"warm_up_samples", lead_in}}}};
  const json result = RunJobJson(ParseJobSpec(identify));
  ASSERT_EQ(result["status"], "done") << result.dump();
  const std::vector<double> theta = result["result"]["estimate"]["theta"].get<std::vector<double>>();
  const std::vector<double> theta0 = model.Theta();
  for (std::size_t i = 0; i < 2; ++i) EXPECT_NEAR(theta[i], theta0[i], 1e-9 * std::abs(theta0[i]));
  json without = identify;
  without.erase("identification");
  const std::vector<double> biased =
      RunJobJson(ParseJobSpec(without))["result"]["estimate"]["theta"].get<std::vector<double>>();
  EXPECT_GT(std::abs(biased[0] - theta0[0]), 1e-3 * std::abs(theta0[0]));
  identify["identification"]["warm_up_samples"] = static_cast<long>(u.size());
  EXPECT_EQ(RejectedRule(identify, "identification.warm_up_samples"),
            "must leave samples to fit after the warm-up (got " + std::to_string(u.size()) + " of " +
                std::to_string(u.size()) + ")");
}

}  // namespace
}  // namespace foid
