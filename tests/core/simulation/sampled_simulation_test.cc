#include "core/simulation/sampled_simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "core/model/continuous_model.h"
#include "core/invalid_argument.h"
#include "core/simulation/test_input.h"
#include "core/simulation/white_noise.h"

namespace foid {
namespace {

constexpr double kSamplingPeriodS = 0.05;
constexpr std::size_t kSamples = 500;

// k = 1, T = 1 fractional inertial plant approximated with `pairs` ORA pairs on a band.
StateSpace InertialPlant(double alpha, int pairs, double band_low, double band_high) {
  OraOptions ora;
  ora.band_low_rad_s = band_low;
  ora.band_high_rad_s = band_high;
  ora.pairs = pairs;
  return ApproximateFractionalPlant(FractionalInertialPlant(1.0, 1.0, alpha), ora).state_space;
}

SimulationOptions Method(SimulationMethod method) {
  SimulationOptions options;
  options.method = method;
  return options;
}

constexpr SimulationMethod kEveryMethod[] = {SimulationMethod::kCvode, SimulationMethod::kArkode,
                                             SimulationMethod::kExactRecursion};

// max |Δy| / max |y|, the agreement measure of the design (docs/design.md §1 "Simulation").
double RelativeDifference(const std::vector<double>& reference, const std::vector<double>& other) {
  double largest_difference = 0.0;
  double largest_value = 0.0;
  for (std::size_t k = 0; k < reference.size(); ++k) {
    largest_difference = std::max(largest_difference, std::abs(reference[k] - other[k]));
    largest_value = std::max(largest_value, std::abs(reference[k]));
  }
  return largest_difference / largest_value;
}

// The shared fixture of both backends: the same plant and white input, noise-free.
struct BothMethods {
  SampledSimulation cvode;
  SampledSimulation exact;
};

BothMethods SimulateWithBoth(const StateSpace& plant, std::size_t samples) {
  const std::vector<double> input = GenerateTestInput(TestInputType::kWhite, samples, 1.0, 17);
  return {SimulateSampled(plant, input, kSamplingPeriodS, 0.0, 1, Method(SimulationMethod::kCvode)),
          SimulateSampled(plant, input, kSamplingPeriodS, 0.0, 1,
                          Method(SimulationMethod::kExactRecursion))};
}

struct PlantCase {
  const char* name;
  double alpha;
  int pairs;
  double band_low;
  double band_high;
  const char* solver;  // CVODE's method for this plant's stiffness ρ(A)·Ts
};

class CvodeAgainstRecursion : public testing::TestWithParam<PlantCase> {};

TEST_P(CvodeAgainstRecursion, AgreeToOnePartPerMillion) {
  const PlantCase& plant_case = GetParam();
  const auto [cvode, exact] = SimulateWithBoth(
      InertialPlant(plant_case.alpha, plant_case.pairs, plant_case.band_low, plant_case.band_high),
      kSamples);
  ASSERT_TRUE(cvode.diagnostics.succeeded) << cvode.diagnostics.message;
  ASSERT_EQ(cvode.noiseless_output.size(), kSamples);
  ASSERT_EQ(exact.noiseless_output.size(), kSamples);
  const double difference = RelativeDifference(exact.noiseless_output, cvode.noiseless_output);
  EXPECT_LE(difference, 1e-6);
  EXPECT_EQ(cvode.diagnostics.solver, plant_case.solver);
  EXPECT_EQ(exact.diagnostics.solver, "exact-zoh");
  EXPECT_GE(cvode.diagnostics.internal_steps, static_cast<long>(kSamples - 1));
  EXPECT_GT(cvode.diagnostics.rhs_evaluations, cvode.diagnostics.internal_steps);
  EXPECT_GT(cvode.diagnostics.jacobian_evaluations, 0);
  EXPECT_EQ(exact.diagnostics.internal_steps, 0);
  RecordProperty("relative_difference", FormatValue(difference));
  RecordProperty("cvode_steps", std::to_string(cvode.diagnostics.internal_steps));
}

INSTANTIATE_TEST_SUITE_P(
    PaperAndHighFidelityPlants, CvodeAgainstRecursion,
    testing::Values(PlantCase{"alpha_1_0_one_pair", 1.0, 1, 0.1, 100.0, "cvode-adams"},
                    PlantCase{"alpha_0_9_one_pair", 0.9, 1, 0.1, 100.0, "cvode-adams"},
                    PlantCase{"alpha_1_1_one_pair", 1.1, 1, 0.1, 100.0, "cvode-adams"},
                    // Poles spread over [1e-3, 1e3] rad/s: mildly stiff at Ts = 0.05 s.
                    PlantCase{"alpha_0_9_eight_pairs", 0.9, 8, 1e-3, 1e3, "cvode-adams"}),
    [](const testing::TestParamInfo<PlantCase>& info) { return std::string(info.param.name); });

class ArkodeAgainstRecursion : public testing::TestWithParam<PlantCase> {};

// The same plants as CVODE's, all below ρ(A)·Ts = 1000: the explicit Verner pair.
TEST_P(ArkodeAgainstRecursion, AgreeToOnePartPerBillion) {
  const PlantCase& plant_case = GetParam();
  const StateSpace plant =
      InertialPlant(plant_case.alpha, plant_case.pairs, plant_case.band_low, plant_case.band_high);
  const std::vector<double> input = GenerateTestInput(TestInputType::kWhite, kSamples, 1.0, 17);
  const SampledSimulation arkode = SimulateSampled(plant, input, kSamplingPeriodS, 0.0, 1,
                                                   Method(SimulationMethod::kArkode));
  const SampledSimulation exact = SimulateSampled(plant, input, kSamplingPeriodS, 0.0, 1,
                                                  Method(SimulationMethod::kExactRecursion));
  ASSERT_TRUE(arkode.diagnostics.succeeded) << arkode.diagnostics.message;
  ASSERT_EQ(arkode.noiseless_output.size(), kSamples);
  const double difference = RelativeDifference(exact.noiseless_output, arkode.noiseless_output);
  EXPECT_LE(difference, 1e-9);
  EXPECT_EQ(arkode.diagnostics.solver, "arkode-erk");
  // The stop time at every sample ends one step there at least.
  EXPECT_GE(arkode.diagnostics.internal_steps, static_cast<long>(kSamples - 1));
  EXPECT_GT(arkode.diagnostics.rhs_evaluations, arkode.diagnostics.internal_steps);
  EXPECT_EQ(arkode.diagnostics.jacobian_evaluations, 0);  // explicit: no Jacobian
  RecordProperty("relative_difference", FormatValue(difference));
  RecordProperty("arkode_steps", std::to_string(arkode.diagnostics.internal_steps));
}

INSTANTIATE_TEST_SUITE_P(
    PaperAndHighFidelityPlants, ArkodeAgainstRecursion,
    testing::Values(PlantCase{"alpha_1_0_one_pair", 1.0, 1, 0.1, 100.0, "arkode-erk"},
                    PlantCase{"alpha_0_9_one_pair", 0.9, 1, 0.1, 100.0, "arkode-erk"},
                    PlantCase{"alpha_1_1_one_pair", 1.1, 1, 0.1, 100.0, "arkode-erk"},
                    PlantCase{"alpha_0_9_eight_pairs", 0.9, 8, 1e-3, 1e3, "arkode-erk"}),
    [](const testing::TestParamInfo<PlantCase>& info) { return std::string(info.param.name); });

// The accuracy CVODE's defaults are tuned to: the paper's α = 0.9 plant (one ORA pair) under
// 500 samples of white input, the case of bench/compare's Monte-Carlo run, within 1e-9 relative
// of the exact recursion (measured 1.5e-10 with Adams, 1.4e-9 with BDF at the same tolerances).
// Steps are deterministic for a fixed input and SUNDIALS build; the bound sits 15 % above the
// 7606 measured with Debian's SUNDIALS 6.4.1, below BDF's 18580 on the same input.
TEST(SimulateSampled, CvodeOnThePaperPlantIsAccurateInFewSteps) {
  const auto [cvode, exact] = SimulateWithBoth(InertialPlant(0.9, 1, 0.1, 100.0), kSamples);
  ASSERT_TRUE(cvode.diagnostics.succeeded) << cvode.diagnostics.message;
  EXPECT_EQ(cvode.diagnostics.solver, "cvode-adams");
  const double difference = RelativeDifference(exact.noiseless_output, cvode.noiseless_output);
  EXPECT_LE(difference, 1e-9);
  EXPECT_LE(cvode.diagnostics.internal_steps, 8750);
  RecordProperty("relative_difference", FormatValue(difference));
  RecordProperty("cvode_steps", std::to_string(cvode.diagnostics.internal_steps));
}

// The case for which foid has the ARKODE backend (docs/design.md §1, "Simulation"): the paper's
// α = 0.9 plant under 500 white samples (u jumps at every sample). ARKODE's one-step method resumes
// after each jump with the step it had, where CVODE restarts from order 1: measured 1141 steps
// against CVODE's 7606 with Debian's SUNDIALS 6.4.1, at 8.2e-14 against 1.5e-10 relative error. The
// step bound sits 15 % above 1141.
TEST(SimulateSampled, ArkodeOnThePaperPlantIsAccurateInFewerStepsThanCvode) {
  const StateSpace plant = InertialPlant(0.9, 1, 0.1, 100.0);
  const std::vector<double> input = GenerateTestInput(TestInputType::kWhite, kSamples, 1.0, 17);
  const SampledSimulation arkode = SimulateSampled(plant, input, kSamplingPeriodS, 0.0, 1,
                                                   Method(SimulationMethod::kArkode));
  const auto [cvode, exact] = SimulateWithBoth(plant, kSamples);
  ASSERT_TRUE(arkode.diagnostics.succeeded) << arkode.diagnostics.message;
  ASSERT_TRUE(cvode.diagnostics.succeeded) << cvode.diagnostics.message;
  EXPECT_EQ(arkode.diagnostics.solver, "arkode-erk");
  const double difference = RelativeDifference(exact.noiseless_output, arkode.noiseless_output);
  EXPECT_LE(difference, 1e-9);
  EXPECT_LE(arkode.diagnostics.internal_steps, 1310);
  EXPECT_LT(4 * arkode.diagnostics.internal_steps, cvode.diagnostics.internal_steps);
  RecordProperty("relative_difference", FormatValue(difference));
  RecordProperty("arkode_steps", std::to_string(arkode.diagnostics.internal_steps));
}

// A PRBS holds u over runs of samples and jumps between them, so both branches run
// (ARKStepReset where u jumps, the step simply continuing where u is held).
TEST(SimulateSampled, ArkodeIsExactWhereTheInputIsHeldAndWhereItJumps) {
  const StateSpace plant = InertialPlant(0.9, 1, 0.1, 100.0);
  const std::vector<double> prbs = GenerateTestInput(TestInputType::kPrbs, kSamples, 1.0, 4);
  std::size_t held = 0;
  for (std::size_t k = 1; k < prbs.size(); ++k) held += prbs[k] == prbs[k - 1] ? 1 : 0;
  ASSERT_GT(held, 0U);
  ASSERT_LT(held, kSamples - 1);
  const SampledSimulation arkode = SimulateSampled(plant, prbs, kSamplingPeriodS, 0.0, 1,
                                                   Method(SimulationMethod::kArkode));
  const SampledSimulation exact = SimulateSampled(plant, prbs, kSamplingPeriodS, 0.0, 1,
                                                  Method(SimulationMethod::kExactRecursion));
  ASSERT_TRUE(arkode.diagnostics.succeeded) << arkode.diagnostics.message;
  EXPECT_LE(RelativeDifference(exact.noiseless_output, arkode.noiseless_output), 1e-9);
}

// Poles up to ≈ 10^6 rad/s (ρ(A)·Ts = 4268 > 1000): the explicit method's stability bound
// would set its step, so the implicit ESDIRK runs, with Newton on the exact Jacobian.
TEST(SimulateSampled, ArkodeUsesAnImplicitMethodOnAVeryStiffPlant) {
  const StateSpace plant = InertialPlant(0.9, 8, 1e-3, 1e6);
  const std::vector<double> input = GenerateTestInput(TestInputType::kWhite, 60, 1.0, 17);
  const SampledSimulation arkode = SimulateSampled(plant, input, kSamplingPeriodS, 0.0, 1,
                                                   Method(SimulationMethod::kArkode));
  const SampledSimulation exact = SimulateSampled(plant, input, kSamplingPeriodS, 0.0, 1,
                                                  Method(SimulationMethod::kExactRecursion));
  ASSERT_TRUE(arkode.diagnostics.succeeded) << arkode.diagnostics.message;
  EXPECT_EQ(arkode.diagnostics.solver, "arkode-dirk");
  EXPECT_GT(arkode.diagnostics.jacobian_evaluations, 0);
  EXPECT_LE(RelativeDifference(exact.noiseless_output, arkode.noiseless_output), 1e-6);
}

// Poles up to ≈ 10^5 rad/s (ρ(A)·Ts = 561 > 500): Adams' stability region binds, so BDF runs.
TEST(SimulateSampled, CvodeUsesBdfOnAStiffPlant) {
  const auto [cvode, exact] = SimulateWithBoth(InertialPlant(0.9, 8, 1e-3, 1e5), 60);
  ASSERT_TRUE(cvode.diagnostics.succeeded) << cvode.diagnostics.message;
  EXPECT_EQ(cvode.diagnostics.solver, "cvode-bdf");
  EXPECT_LE(RelativeDifference(exact.noiseless_output, cvode.noiseless_output), 1e-6);
}

// 1/(s + 1) from rest under a unit step: y(k·Ts) = 1 − exp(−k·Ts) in closed form.
TEST(SimulateSampled, FirstOrderStepResponseMatchesClosedForm) {
  StateSpace plant;
  plant.a = Eigen::MatrixXd::Constant(1, 1, -1.0);
  plant.b = Eigen::VectorXd::Ones(1);
  plant.c = Eigen::RowVectorXd::Ones(1);
  const std::vector<double> step = GenerateTestInput(TestInputType::kStep, 200, 1.0, 0);
  for (SimulationMethod method : kEveryMethod) {
    const SampledSimulation result =
        SimulateSampled(plant, step, kSamplingPeriodS, 0.0, 1, Method(method));
    ASSERT_TRUE(result.diagnostics.succeeded) << result.diagnostics.message;
    ASSERT_EQ(result.output.size(), step.size());
    for (std::size_t k = 0; k < step.size(); ++k) {
      const double t = static_cast<double>(k) * kSamplingPeriodS;
      EXPECT_EQ(result.time_s[k], t);
      EXPECT_NEAR(result.noiseless_output[k], 1.0 - std::exp(-t), 1e-8) << k;
    }
  }
}

// CVODE restarts only where the held input jumps: under a step (one jump, at t = 0) it keeps
// its history across every later sample, so it takes several times fewer steps than under
// white noise (a jump at every sample, measured ≈ 15 steps a sample), with the same accuracy.
TEST(SimulateSampled, CvodeRestartsOnlyWhereTheInputJumps) {
  const StateSpace plant = InertialPlant(0.9, 1, 0.1, 100.0);
  const std::vector<double> step = GenerateTestInput(TestInputType::kStep, kSamples, 1.0, 0);
  const std::vector<double> white = GenerateTestInput(TestInputType::kWhite, kSamples, 1.0, 17);
  const SimulationOptions cvode = Method(SimulationMethod::kCvode);
  const SampledSimulation held = SimulateSampled(plant, step, kSamplingPeriodS, 0.0, 1, cvode);
  const SampledSimulation jumping = SimulateSampled(plant, white, kSamplingPeriodS, 0.0, 1, cvode);
  const SampledSimulation exact = SimulateSampled(plant, step, kSamplingPeriodS, 0.0, 1,
                                                  Method(SimulationMethod::kExactRecursion));
  ASSERT_TRUE(held.diagnostics.succeeded) << held.diagnostics.message;
  ASSERT_TRUE(jumping.diagnostics.succeeded) << jumping.diagnostics.message;
  EXPECT_LE(RelativeDifference(exact.noiseless_output, held.noiseless_output), 1e-6);
  // The stop time at every sample ends one step there at least.
  EXPECT_GE(held.diagnostics.internal_steps, static_cast<long>(kSamples - 1));
  EXPECT_LT(4 * held.diagnostics.internal_steps, jumping.diagnostics.internal_steps);
  RecordProperty("step_input_steps", std::to_string(held.diagnostics.internal_steps));
  RecordProperty("white_input_steps", std::to_string(jumping.diagnostics.internal_steps));
}

// The α = 0.9 ORA plant is biproper: its output jumps with the input at t = 0.
TEST(SimulateSampled, FirstSampleIsTheFeedthroughOfTheFirstInput) {
  const StateSpace plant = InertialPlant(0.9, 1, 0.1, 100.0);
  ASSERT_GT(plant.d, 0.0);
  const std::vector<double> input = {0.7, -1.2, 0.4};
  for (SimulationMethod method : kEveryMethod) {
    const SampledSimulation result =
        SimulateSampled(plant, input, kSamplingPeriodS, 0.0, 1, Method(method));
    EXPECT_DOUBLE_EQ(result.noiseless_output[0], plant.d * 0.7);
    EXPECT_EQ(result.input, input);
  }
}

TEST(SimulateSampled, StaticGainIsFeedthroughOnly) {
  const std::vector<double> input = {1.0, -2.0, 3.0};
  for (SimulationMethod method : kEveryMethod) {
    const SampledSimulation result =
        SimulateSampled(StaticGain(2.5), input, kSamplingPeriodS, 0.0, 1, Method(method));
    EXPECT_EQ(result.noiseless_output, (std::vector<double>{2.5, -5.0, 7.5}));
  }
}

TEST(SimulateSampled, AddsReproducibleNoiseOfTheRequestedVariance) {
  constexpr std::size_t kCount = 20000;
  constexpr double kNoiseVariance = 0.1;
  const StateSpace plant = InertialPlant(0.9, 1, 0.1, 100.0);
  const std::vector<double> input = GenerateTestInput(TestInputType::kPrbs, kCount, 1.0, 4);
  const SimulationOptions exact = Method(SimulationMethod::kExactRecursion);
  const SampledSimulation first =
      SimulateSampled(plant, input, kSamplingPeriodS, kNoiseVariance, 99, exact);
  const SampledSimulation again =
      SimulateSampled(plant, input, kSamplingPeriodS, kNoiseVariance, 99, exact);
  const SampledSimulation other =
      SimulateSampled(plant, input, kSamplingPeriodS, kNoiseVariance, 100, exact);
  EXPECT_EQ(first.output, again.output);
  EXPECT_NE(first.output, other.output);
  EXPECT_EQ(first.noiseless_output, other.noiseless_output);

  const std::vector<double> noise = WhiteGaussianNoise(kCount, kNoiseVariance, 99);
  double sum_of_squares = 0.0;
  for (std::size_t k = 0; k < kCount; ++k) {
    // The same floating-point sum as the implementation's, so equality is exact.
    EXPECT_EQ(first.output[k], first.noiseless_output[k] + noise[k]) << k;
    sum_of_squares += noise[k] * noise[k];
  }
  // Standard error of the sample variance: λ √(2/N) = 1% of λ; allow 5.
  EXPECT_NEAR(sum_of_squares / kCount, kNoiseVariance,
              5.0 * kNoiseVariance * std::sqrt(2.0 / kCount));

  const SampledSimulation silent = SimulateSampled(plant, input, kSamplingPeriodS, 0.0, 99, exact);
  EXPECT_EQ(silent.output, silent.noiseless_output);
}

// An integrator failure is an outcome: reported with the flag and the sample, not thrown.
TEST(SimulateSampled, CvodeFailureIsReportedNotThrown) {
  const StateSpace plant = InertialPlant(0.9, 8, 1e-3, 1e3);
  const std::vector<double> input = GenerateTestInput(TestInputType::kWhite, 50, 1.0, 2);
  SimulationOptions options;
  options.max_steps_per_sample = 1;
  SampledSimulation result;
  ASSERT_NO_THROW(result = SimulateSampled(plant, input, kSamplingPeriodS, 0.1, 3, options));
  EXPECT_FALSE(result.diagnostics.succeeded);
  EXPECT_NE(result.diagnostics.message.find("CV_TOO_MUCH_WORK"), std::string::npos)
      << result.diagnostics.message;
  EXPECT_NE(result.diagnostics.message.find("sample 0"), std::string::npos)
      << result.diagnostics.message;
  // Only y(0) = D u(0) was reached; its noise is the first of the seeded sequence.
  ASSERT_EQ(result.noiseless_output.size(), 1U);
  ASSERT_EQ(result.output.size(), 1U);
  ASSERT_EQ(result.time_s.size(), 1U);
  EXPECT_EQ(result.input, input);
  EXPECT_EQ(result.output[0], result.noiseless_output[0] + WhiteGaussianNoise(1, 0.1, 3)[0]);
}

TEST(SimulateSampled, ArkodeFailureIsReportedNotThrown) {
  const StateSpace plant = InertialPlant(0.9, 8, 1e-3, 1e3);
  const std::vector<double> input = GenerateTestInput(TestInputType::kWhite, 50, 1.0, 2);
  SimulationOptions options = Method(SimulationMethod::kArkode);
  options.max_steps_per_sample = 1;
  SampledSimulation result;
  ASSERT_NO_THROW(result = SimulateSampled(plant, input, kSamplingPeriodS, 0.1, 3, options));
  EXPECT_FALSE(result.diagnostics.succeeded);
  EXPECT_NE(result.diagnostics.message.find("ARK_TOO_MUCH_WORK"), std::string::npos)
      << result.diagnostics.message;
  EXPECT_NE(result.diagnostics.message.find("sample 0"), std::string::npos)
      << result.diagnostics.message;
  ASSERT_EQ(result.noiseless_output.size(), 1U);
  EXPECT_EQ(result.output[0], result.noiseless_output[0] + WhiteGaussianNoise(1, 0.1, 3)[0]);
}

void ExpectInvalid(const std::vector<double>& input, double sampling_period_s,
                   double noise_variance, const SimulationOptions& options,
                   const std::string& field) {
  const StateSpace plant = InertialPlant(1.0, 1, 0.1, 100.0);
  try {
    SimulateSampled(plant, input, sampling_period_s, noise_variance, 1, options);
    ADD_FAILURE() << "no throw; expected a complaint about " << field;
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), field) << error.what();
  }
}

TEST(SimulateSampled, BadArgumentsThrowNamingTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double infinity = std::numeric_limits<double>::infinity();
  const std::vector<double> input(10, 1.0);
  const SimulationOptions defaults;
  for (double ts : {0.0, -0.05, nan, infinity})
    ExpectInvalid(input, ts, 0.0, defaults, "sampling_time");
  for (double variance : {-1.0, nan, infinity}) {
    ExpectInvalid(input, kSamplingPeriodS, variance, defaults, "noise_variance");
  }
  ExpectInvalid({}, kSamplingPeriodS, 0.0, defaults, "input");
  ExpectInvalid(std::vector<double>(10'000'001, 0.0), kSamplingPeriodS, 0.0, defaults, "input");
  std::vector<double> with_nan(30, 1.0);
  with_nan[17] = nan;
  ExpectInvalid(with_nan, kSamplingPeriodS, 0.0, defaults, "input.samples[17]");
  std::vector<double> with_infinity(30, 1.0);
  with_infinity[0] = -infinity;
  ExpectInvalid(with_infinity, kSamplingPeriodS, 0.0, defaults, "input.samples[0]");

  SimulationOptions options;
  options.relative_tolerance = 0.0;
  ExpectInvalid(input, kSamplingPeriodS, 0.0, options, "options.relative_tolerance");
  options = {};
  options.absolute_tolerance = nan;
  ExpectInvalid(input, kSamplingPeriodS, 0.0, options, "options.absolute_tolerance");
  options = {};
  options.max_steps_per_sample = 0;
  ExpectInvalid(input, kSamplingPeriodS, 0.0, options, "options.max_steps_per_sample");
}

}  // namespace
}  // namespace foid
