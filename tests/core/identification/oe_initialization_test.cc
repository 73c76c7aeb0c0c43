#include "core/identification/oe_initialization.h"

#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/invalid_argument.h"
#include "core/simulation/white_noise.h"

namespace foid {
namespace {

constexpr double kSamplingPeriodS = 0.05;

// The paper's α = 1.1 model (two poles at 0.93 ± 0.05j, nb = 2, nk = 1): the richest of its
// three, and one whose ARX fit is visibly biased at this noise level.
DiscreteOeModel TrueModel() {
  return DiscreteOeModel{{0.0327, -0.0262}, {1.0, -1.86, 0.8663}, 1, kSamplingPeriodS};
}
constexpr OeStructure kStructure{2, 2, 1};

struct Experiment {
  std::vector<double> input;
  std::vector<double> output;
};

// Unit-power white input; white output noise of variance 10^-3, about 20 % of the output's
// variance (≈ 5·10^-3 for this low-pass model), so equation-error (ARX) bias is large.
Experiment Simulate(std::size_t samples, std::uint64_t seed) {
  Experiment data;
  data.input = WhiteGaussianNoise(samples, 1.0, 2 * seed + 1);
  data.output = TrueModel().Filter(data.input);
  const std::vector<double> noise = WhiteGaussianNoise(samples, 1e-3, 2 * seed + 2);
  for (std::size_t t = 0; t < samples; ++t) data.output[t] += noise[t];
  return data;
}

std::vector<int> AllParameters(int count) {
  std::vector<int> free(static_cast<std::size_t>(count));
  std::iota(free.begin(), free.end(), 0);
  return free;
}

// The structure-only fit (ARX → SRIV → PEM) ends at the minimum that the PEM started at the
// true θ0 reaches: the loss to 1e-10 relative and θ to 1e-6 relative (both searches stop at
// tolerance 1e-12 on the loss, i.e. a step ≤ 1e-6 ‖θ‖ scaled; the minimum is the same one).
TEST(IdentifyOutputErrorFromData, ReachesTheMinimumOfTheFitStartedAtTheTruth) {
  for (std::uint64_t seed : {1, 2, 3}) {
    const Experiment data = Simulate(1000, seed);
    const OeStructureEstimate from_data =
        IdentifyOutputErrorFromData(data.input, data.output, kStructure, kSamplingPeriodS);
    const OeEstimate from_truth =
        IdentifyOutputError(data.input, data.output, TrueModel(), AllParameters(4));
    EXPECT_EQ(from_data.estimate.status, IdentificationStatus::kConverged) << seed;
    EXPECT_NEAR(from_data.estimate.loss, from_truth.loss, 1e-10 * from_truth.loss) << seed;
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_NEAR(from_data.estimate.theta[i], from_truth.theta[i],
                  1e-6 * std::abs(from_truth.theta[i]) + 1e-9)
          << "seed " << seed << " θ" << i;
    }
  }
}

// A start far from θ0 (the ARX of an unrelated structure guess is not used: the search
// starts from a plain F = 1 − 0.5 q⁻¹) also reaches that minimum: the structure-only fit's
// answer is not an artefact of a start near the truth.
TEST(IdentifyOutputErrorFromData, AFarStartReachesTheSameMinimum) {
  const Experiment data = Simulate(1000, 4);
  const OeStructureEstimate from_data =
      IdentifyOutputErrorFromData(data.input, data.output, kStructure, kSamplingPeriodS);
  const DiscreteOeModel far{{0.1, 0.1}, {1.0, -0.5, 0.0}, 1, kSamplingPeriodS};
  const OeEstimate from_far = IdentifyOutputError(data.input, data.output, far, AllParameters(4));
  EXPECT_NEAR(from_data.estimate.loss, from_far.loss, 1e-10 * from_far.loss);
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_NEAR(from_data.estimate.theta[i], from_far.theta[i], 1e-6 * std::abs(from_far.theta[i]) + 1e-9);
}

// ARX + SRIV alone is close to the PEM minimum: SRIV is consistent and, for OE data with
// white noise, asymptotically as efficient as the PEM (Young 2008), so the two estimates
// differ by much less than one PEM standard deviation; we allow 0.5 σ per parameter. The
// ARX step alone is biased by the coloured equation error: its OE loss is worse.
TEST(InitializeOutputError, InstrumentalVariablesLandWithinHalfASigmaOfThePem) {
  for (std::uint64_t seed : {5, 6, 7}) {
    const Experiment data = Simulate(1000, seed);
    const OeStructureEstimate fit =
        IdentifyOutputErrorFromData(data.input, data.output, kStructure, kSamplingPeriodS);
    const std::vector<double> start = fit.initialization.instrumental.Theta();
    for (std::size_t i = 0; i < 4; ++i) {
      const double sigma = std::sqrt(fit.estimate.covariance(static_cast<Eigen::Index>(i),
                                                             static_cast<Eigen::Index>(i)));
      EXPECT_NEAR(start[i], fit.estimate.theta[i], 0.5 * sigma) << "seed " << seed << " θ" << i;
    }
    EXPECT_GE(fit.initialization.instrumental_iterations, 1);
    EXPECT_GT(fit.initialization.arx_loss, fit.initialization.instrumental_loss) << seed;
    EXPECT_GE(fit.initialization.instrumental_loss, fit.estimate.loss) << seed;
  }
}

// nf = 0 is an FIR model: ARX = least squares = the OE minimum; the PEM confirms in one step.
TEST(IdentifyOutputErrorFromData, FiniteImpulseResponseIsTheLeastSquaresFit) {
  const Experiment data = Simulate(600, 8);
  const OeStructureEstimate fit =
      IdentifyOutputErrorFromData(data.input, data.output, {20, 0, 1}, kSamplingPeriodS);
  EXPECT_EQ(fit.initialization.instrumental_iterations, 0);
  EXPECT_EQ(fit.estimate.iterations, 1);
  const std::vector<double> start = fit.initialization.arx.Theta();
  // The ARX regression drops the first nk + nb − 1 = 20 rows and the PEM keeps them (zero
  // initial conditions), so the two least-squares fits differ by O(20/600) of σ-size noise.
  for (std::size_t i = 0; i < start.size(); ++i) {
    const double sigma = std::sqrt(fit.estimate.covariance(static_cast<Eigen::Index>(i),
                                                           static_cast<Eigen::Index>(i)));
    EXPECT_NEAR(start[i], fit.estimate.theta[i], sigma) << i;
  }
}

// A root outside the unit circle is reflected: |z| = 2 becomes 1/2.
TEST(InitializeOutputError, ReflectsAnUnstableArxDenominatorIntoTheUnitDisc) {
  // y(t) = 2 y(t−1) + u(t−1), noise-free: the ARX fit is exactly F = 1 − 2 q⁻¹.
  std::vector<double> input = WhiteGaussianNoise(40, 1.0, 9);
  std::vector<double> output(40, 0.0);
  for (std::size_t t = 1; t < 40; ++t) output[t] = 2.0 * output[t - 1] + input[t - 1];
  const OeInitialization start = InitializeOutputError(input, output, {1, 1, 1}, kSamplingPeriodS);
  EXPECT_TRUE(start.stabilized);
  ASSERT_EQ(start.arx.f.size(), 2u);
  EXPECT_NEAR(start.arx.f[1], -0.5, 1e-9);
  EXPECT_LT(std::abs(start.instrumental.f[1]), 1.0);
}

std::string FieldOf(const OeStructure& structure, std::size_t samples) {
  const std::vector<double> signal(samples, 1.0);
  try {
    IdentifyOutputErrorFromData(signal, signal, structure, kSamplingPeriodS);
  } catch (const InvalidArgument& error) {
    return error.field();
  }
  return "(accepted)";
}

TEST(IdentifyOutputErrorFromData, ValidationNamesTheField) {
  EXPECT_EQ(FieldOf({0, 1, 1}, 100), "model.structure.nb");
  EXPECT_EQ(FieldOf({101, 1, 1}, 1000), "model.structure.nb");
  EXPECT_EQ(FieldOf({1, -1, 1}, 100), "model.structure.nf");
  EXPECT_EQ(FieldOf({1, 1, -1}, 100), "model.structure.nk");
  // max(nf, nk + nb − 1) = 10 start-up samples leave 4 < 2 (nb + nf) = 6 rows.
  EXPECT_EQ(FieldOf({2, 1, 9}, 14), "model.structure");
  EXPECT_EQ(FieldOf({2, 1, 9}, 16), "(accepted)");
  EXPECT_THROW(IdentifyOutputErrorFromData({1.0, 2.0}, {1.0}, {1, 0, 0}, kSamplingPeriodS),
               InvalidArgument);
}

}  // namespace
}  // namespace foid
