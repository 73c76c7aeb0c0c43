#include "core/identification/fractional_order_fit.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/invalid_argument.h"
#include "core/model/continuous_model.h"
#include "core/model/fractional_plant.h"
#include "core/simulation/sampled_simulation.h"
#include "core/simulation/white_noise.h"

namespace foid {
namespace {

constexpr double kSamplingPeriodS = 0.05;
constexpr FractionalInertialParameters kTruth{1.0, 1.0, 0.9};
constexpr double kNoiseVariance = 1e-3;

OraOptions Ora(double low, double high, int pairs) {
  OraOptions ora;
  ora.band_low_rad_s = low;
  ora.band_high_rad_s = high;
  ora.pairs = pairs;
  return ora;
}

// The high-fidelity plant: 20 Oustaloup pairs on [1e-4, 1e4] rad/s, four decades beyond the
// data's band on either side (1/(N Ts) = 0.02 to π/Ts = 63 rad/s), sampled exactly (ZOH).
const OraOptions kPlantOra = Ora(1e-4, 1e4, 20);
// The fitted model's high-fidelity ORA: 9 pairs on [1e-3, 1e3].
const OraOptions kModelOra = Ora(1e-3, 1e3, 9);
// The paper's model ORA: one pair on [0.1, 100].
const OraOptions kPaperOra = Ora(0.1, 100.0, 1);

struct Experiment {
  std::vector<double> input;
  std::vector<double> output;
};

Experiment Simulate(std::size_t samples, std::uint64_t seed) {
  const ContinuousModel plant = ApproximateFractionalPlant(
      FractionalInertialPlant(kTruth.gain, kTruth.time_constant_s, kTruth.alpha), kPlantOra);
  Experiment data;
  data.input = WhiteGaussianNoise(samples, 1.0, 2 * seed + 1);
  const SampledSimulation simulation =
      SimulateSampled(plant.state_space, data.input, kSamplingPeriodS, kNoiseVariance,
                      2 * seed + 2, {SimulationMethod::kExactRecursion});
  data.output = simulation.output;
  return data;
}

const std::vector<FractionalParameter> kAll = {FractionalParameter::kGain,
                                               FractionalParameter::kTimeConstant,
                                               FractionalParameter::kAlpha};

Experiment NoiseFree(std::size_t samples, std::uint64_t seed) {
  Experiment data = Simulate(samples, seed);
  const ContinuousModel plant = ApproximateFractionalPlant(
      FractionalInertialPlant(kTruth.gain, kTruth.time_constant_s, kTruth.alpha), kPlantOra);
  data.output = SimulateSampled(plant.state_space, data.input, kSamplingPeriodS, 0.0, 1,
                                {SimulationMethod::kExactRecursion}).output;
  return data;
}

// A start far from the truth (k halved, T doubled, α = 0.6).
constexpr FractionalInertialParameters kStart{0.5, 2.0, 0.6};

// With a high-fidelity model ORA the estimate's bias (≈ −0.002 in α, measured below) is a
// third of its σ at N = 1000, so each parameter lies within 3σ of the truth (a 99.7 %
// interval; the seeds are fixed, so this is a check of the σ's size and of consistency).
TEST(FitFractionalInertialPlant, TheEstimateLiesWithinThreeSigmaOfTheTruth) {
  for (std::uint64_t seed : {1, 2}) {
    const Experiment data = Simulate(1000, seed);
    const FractionalFit fit =
        FitFractionalInertialPlant(data.input, data.output, kStart, kAll, kModelOra, kSamplingPeriodS);
    EXPECT_EQ(fit.status, IdentificationStatus::kConverged) << seed;
    for (FractionalParameter parameter : kAll) {
      const double sigma = fit.standard_deviation.Get(parameter);
      EXPECT_GT(sigma, 0.0);
      EXPECT_NEAR(fit.parameters.Get(parameter), kTruth.Get(parameter), 3.0 * sigma)
          << "seed " << seed << " " << ToString(parameter);
    }
    // λ̂ estimates the noise variance 10^-3; with N = 1000 its relative σ is √(2/N) = 4.5 %.
    EXPECT_NEAR(fit.noise_variance, kNoiseVariance, 4.0 * std::sqrt(2.0 / 1000) * kNoiseVariance);
  }
}

// The model ORA's bias, estimated at the fit (refit of a 16-pair model's noise-free output),
// matches the true bias α̂ − α of a noise-free fit with a coarse 3-pair ORA (+0.022 in α):
// to first order in the bias, so within 25 % of it.
TEST(EstimateOraBias, MatchesTheBiasOfACoarseOraOnNoiseFreeData) {
  const Experiment data = NoiseFree(1000, 3);
  const OraOptions coarse = Ora(0.01, 100.0, 3);
  const FractionalFit fit =
      FitFractionalInertialPlant(data.input, data.output, kStart, kAll, coarse, kSamplingPeriodS);
  const double true_bias = fit.parameters.alpha - kTruth.alpha;
  // A precondition on α (dimensionless, not a time): on noise-free data the fit's whole
  // error is the 3-pair ORA's bias, which must stand clear of zero (+0.022 measured, five
  // times the 9-pair model's) for the comparison below to test a bias estimate.
  EXPECT_GT(true_bias, 0.01);
  const FractionalOraBias bias = EstimateOraBias(data.input, fit, coarse, kSamplingPeriodS);
  EXPECT_NEAR(bias.bias.alpha, true_bias, 0.25 * std::abs(true_bias));
  EXPECT_EQ(bias.reference.pairs, 16);
  EXPECT_DOUBLE_EQ(bias.reference.band_low_rad_s, 1e-4);
  EXPECT_DOUBLE_EQ(bias.reference.band_high_rad_s, 1e4);
}

// The paper's one-pair ORA on [0.1, 100] cannot represent α = 0.9 over this band: the direct
// fit leaves the truth by far more than its σ (it settles near the integer order α = 1,
// where that model is exact s¹). Measured: α̂ = 1.000, k̂ = 0.81, T̂ = 0.66.
TEST(FitFractionalInertialPlant, ThePapersOnePairOraIsFarFromTheTruth) {
  const Experiment data = Simulate(1000, 4);
  const FractionalFit fit =
      FitFractionalInertialPlant(data.input, data.output, kStart, kAll, kPaperOra, kSamplingPeriodS);
  EXPECT_GT(std::abs(fit.parameters.alpha - kTruth.alpha), 10.0 * fit.standard_deviation.alpha);
}

// Only α free: k and T stay where they were put, with zero deviation; noise-free data from
// the very model recovers α to the finite-difference step's resolution.
TEST(FitFractionalInertialPlant, FixedParametersStayAndAloneAlphaIsExact) {
  FractionalInertialParameters start = kTruth;
  start.alpha = 0.5;
  const std::vector<double> input = WhiteGaussianNoise(400, 1.0, 11);
  const std::vector<double> output =
      SimulateFractionalInertialModel(kTruth, kModelOra, kSamplingPeriodS, input);
  const FractionalFit fit = FitFractionalInertialPlant(input, output, start, {FractionalParameter::kAlpha},
                                                       kModelOra, kSamplingPeriodS);
  EXPECT_NEAR(fit.parameters.alpha, kTruth.alpha, 1e-6);
  EXPECT_EQ(fit.parameters.gain, kTruth.gain);
  EXPECT_EQ(fit.parameters.time_constant_s, kTruth.time_constant_s);
  EXPECT_EQ(fit.standard_deviation.gain, 0.0);
  EXPECT_EQ(fit.covariance.rows(), 1);
}

std::string FieldOf(const FractionalInertialParameters& start,
                    const std::vector<FractionalParameter>& estimated) {
  const std::vector<double> signal = WhiteGaussianNoise(50, 1.0, 12);
  try {
    FitFractionalInertialPlant(signal, signal, start, estimated, kPaperOra, kSamplingPeriodS);
  } catch (const InvalidArgument& error) {
    return error.field();
  }
  return "(accepted)";
}

TEST(FitFractionalInertialPlant, ValidationNamesTheField) {
  EXPECT_EQ(FieldOf(kTruth, {}), "identification.estimate");
  EXPECT_EQ(FieldOf(kTruth, {FractionalParameter::kAlpha, FractionalParameter::kAlpha}),
            "identification.estimate");
  EXPECT_EQ(FieldOf({0.0, 1.0, 0.9}, kAll), "plant.gain");
  EXPECT_EQ(FieldOf({1.0, -1.0, 0.9}, kAll), "plant.time_constant");
  EXPECT_EQ(FieldOf({1.0, 1.0, 2.0}, kAll), "plant.alpha");
  EXPECT_STREQ(ToString(FractionalParameter::kTimeConstant), "time_constant");
}

}  // namespace
}  // namespace foid
