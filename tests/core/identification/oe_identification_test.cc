#include "core/identification/oe_identification.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/invalid_argument.h"
#include "core/identification/oe_predictor.h"
#include "core/simulation/white_noise.h"

namespace foid {
namespace {

constexpr double kSamplingPeriodS = 0.05;

// The paper's discretized models (ZOH, Ts = 0.05 s, of 1/(s^α + 1) after ORA).
DiscreteOeModel AlphaOneModel() {  // G0 = 0.0487 q⁻¹ / (1 − 0.9512 q⁻¹)
  return DiscreteOeModel{{0.0487}, {1.0, -0.9512}, 1, kSamplingPeriodS};
}
DiscreteOeModel AlphaZeroPointNineModel() {
  return DiscreteOeModel{{0.0156, 0.0379}, {1.0, -0.9397}, 0, kSamplingPeriodS};
}
DiscreteOeModel AlphaOnePointOneModel() {
  return DiscreteOeModel{{0.0327, -0.0262}, {1.0, -1.86, 0.8663}, 1, kSamplingPeriodS};
}

struct Experiment {
  std::vector<double> input;
  std::vector<double> output;
};

// White unit-power input through the true model plus white output noise; the two seeds
// are kept apart so that run r's noise is never another run's input.
Experiment Simulate(const DiscreteOeModel& model, std::size_t samples, double noise_variance,
                    std::uint64_t seed) {
  Experiment experiment;
  experiment.input = WhiteGaussianNoise(samples, 1.0, 2 * seed + 1);
  experiment.output = model.Filter(experiment.input);
  const std::vector<double> noise = WhiteGaussianNoise(samples, noise_variance, 2 * seed + 2);
  for (std::size_t t = 0; t < samples; ++t) experiment.output[t] += noise[t];
  return experiment;
}

std::vector<double> Scaled(const std::vector<double>& theta, const std::vector<double>& factors) {
  std::vector<double> out(theta);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] *= factors[i];
  return out;
}

Eigen::VectorXd FreePart(const std::vector<double>& theta, const std::vector<int>& free) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(free.size()));
  for (std::size_t j = 0; j < free.size(); ++j) out[static_cast<Eigen::Index>(j)] = theta[free[j]];
  return out;
}

bool AllFinite(const OeEstimate& estimate) {
  for (double value : estimate.theta) {
    if (!std::isfinite(value)) return false;
  }
  return estimate.covariance.allFinite() && std::isfinite(estimate.loss) &&
         std::isfinite(estimate.noise_variance) && std::isfinite(estimate.fit_percent);
}

TEST(IdentificationStatus, ToString) {
  EXPECT_STREQ(ToString(IdentificationStatus::kConverged), "converged");
  EXPECT_STREQ(ToString(IdentificationStatus::kMaxIterations), "max-iterations");
  EXPECT_STREQ(ToString(IdentificationStatus::kStalled), "stalled");
}

// (a) Noise-free data: the loss minimum is θ0 itself.
TEST(IdentifyOutputError, NoiseFreeAlphaOneRecoversTheta) {
  const DiscreteOeModel truth = AlphaOneModel();
  const Experiment data = Simulate(truth, 500, 0.0, 1);
  const DiscreteOeModel start = truth.WithTheta(Scaled(truth.Theta(), {1.3, 0.9}));
  const OeEstimate estimate = IdentifyOutputError(data.input, data.output, start, {0, 1});
  EXPECT_EQ(estimate.status, IdentificationStatus::kConverged) << ToString(estimate.status);
  ASSERT_EQ(estimate.theta.size(), 2U);
  EXPECT_NEAR(estimate.theta[0], 0.0487, 1e-8);
  EXPECT_NEAR(estimate.theta[1], -0.9512, 1e-8);
  EXPECT_NEAR(estimate.model.b[0], 0.0487, 1e-8);
  EXPECT_NEAR(estimate.model.f[1], -0.9512, 1e-8);
  EXPECT_EQ(estimate.model.delay, 1);
  EXPECT_EQ(estimate.model.sampling_period_s, kSamplingPeriodS);
  EXPECT_EQ(estimate.free, (std::vector<int>{0, 1}));
  EXPECT_LT(estimate.loss, 1e-20);
  EXPECT_GT(estimate.fit_percent, 99.9999);
  EXPECT_LT(estimate.iterations, 30);
  EXPECT_TRUE(AllFinite(estimate));
}

struct MonteCarloSummary {
  Eigen::VectorXd mean_error;          // mean(θ̂) − θ0
  Eigen::MatrixXd sample_covariance;   // of θ̂, denominator R − 1
  Eigen::MatrixXd predicted_covariance;  // average of the per-run estimates
  double coverage = 0.0;               // share with (θ̂−θ0)ᵀ P⁻¹ (θ̂−θ0) ≤ χ²₀.₉₅(p)
  int not_converged = 0;
};

MonteCarloSummary RunMonteCarlo(const DiscreteOeModel& truth, const std::vector<int>& free,
                                const std::vector<double>& start_factors, double chi_square_95,
                                std::uint64_t first_seed) {
  constexpr int kRuns = 200;
  constexpr std::size_t kSamples = 500;
  constexpr double kNoiseVariance = 0.1;
  const Eigen::VectorXd theta0 = FreePart(truth.Theta(), free);
  const Eigen::Index p = theta0.size();
  const DiscreteOeModel start = truth.WithTheta(Scaled(truth.Theta(), start_factors));
  Eigen::MatrixXd estimates(p, kRuns);
  MonteCarloSummary summary;
  summary.predicted_covariance = Eigen::MatrixXd::Zero(p, p);
  int inside = 0;
  for (int run = 0; run < kRuns; ++run) {
    const Experiment data = Simulate(truth, kSamples, kNoiseVariance, first_seed + run);
    const OeEstimate estimate = IdentifyOutputError(data.input, data.output, start, free);
    summary.not_converged += estimate.status != IdentificationStatus::kConverged;
    const Eigen::VectorXd error = FreePart(estimate.theta, free) - theta0;
    estimates.col(run) = FreePart(estimate.theta, free);
    summary.predicted_covariance += estimate.covariance / kRuns;
    inside += error.dot(estimate.covariance.ldlt().solve(error)) <= chi_square_95;
  }
  const Eigen::VectorXd mean = estimates.rowwise().mean();
  const Eigen::MatrixXd centered = estimates.colwise() - mean;
  summary.mean_error = mean - theta0;
  summary.sample_covariance = centered * centered.transpose() / (kRuns - 1);
  summary.coverage = static_cast<double>(inside) / kRuns;
  return summary;
}

void ExpectAgreement(const MonteCarloSummary& summary, const char* label) {
  constexpr int kRuns = 200;
  const Eigen::Index p = summary.mean_error.size();
  for (Eigen::Index i = 0; i < p; ++i) {
    const double sample = summary.sample_covariance(i, i);
    const double predicted = summary.predicted_covariance(i, i);
    const double standard_error = std::sqrt(sample / kRuns);
    std::printf("%s θ%ld: sample var %.4g, predicted var %.4g, ratio %.3f; mean error %.3g = %.2f"
                " standard errors\n",
                label, static_cast<long>(i), sample, predicted, sample / predicted,
                summary.mean_error[i], summary.mean_error[i] / standard_error);
    // The sample variance of 200 runs has a relative standard deviation of
    // √(2/199) ≈ 10 %, so 25 % is 2.5 of them.
    EXPECT_NEAR(sample / predicted, 1.0, 0.25) << label << " θ" << i;
    EXPECT_LE(std::abs(summary.mean_error[i]), 3.0 * standard_error) << label << " θ" << i;
  }
  const auto correlation = [](const Eigen::MatrixXd& c) {
    return c(0, 1) / std::sqrt(c(0, 0) * c(1, 1));
  };
  std::printf("%s correlation: sample %.3f, predicted %.3f; coverage %.3f\n", label,
              correlation(summary.sample_covariance), correlation(summary.predicted_covariance),
              summary.coverage);
  // The standard error of a sample correlation ρ from 200 runs is (1 − ρ²)/√200 < 0.071.
  EXPECT_NEAR(correlation(summary.sample_covariance), correlation(summary.predicted_covariance),
              0.15)
      << label;
  // A binomial share of 200 at 0.95 has standard deviation 0.015.
  EXPECT_GE(summary.coverage, 0.90) << label;
  EXPECT_LE(summary.coverage, 0.99) << label;
  EXPECT_EQ(summary.not_converged, 0) << label;
}

constexpr double kChiSquare95TwoDegrees = 5.991;

// (b) The predicted covariance describes the actual spread of the estimates.
TEST(IdentifyOutputError, MonteCarloCovarianceAlphaOneLevenbergMarquardt) {
  const MonteCarloSummary summary =
      RunMonteCarlo(AlphaOneModel(), {0, 1}, {1.1, 0.98}, kChiSquare95TwoDegrees, 1000);
  ExpectAgreement(summary, "α=1 LM");
}

TEST(IdentifyOutputError, MonteCarloCovarianceAlphaZeroPointNineLeastSquares) {
  const MonteCarloSummary summary = RunMonteCarlo(AlphaZeroPointNineModel(), {0, 1}, {1.0, 1.0, 1.0},
                                                  kChiSquare95TwoDegrees, 5000);
  ExpectAgreement(summary, "α=0.9 LS");
}

// Normal equations ΦᵀΦ x = Φᵀ r with Φ's columns built by DiscreteOeModel::Filter — an
// independent route to the fixed-F solution.
Eigen::VectorXd NormalEquationSolution(const DiscreteOeModel& model, const std::vector<int>& free,
                                       const Experiment& data) {
  const Eigen::Index n = static_cast<Eigen::Index>(data.input.size());
  Eigen::MatrixXd regressors(n, static_cast<Eigen::Index>(free.size()));
  std::vector<double> target = data.output;
  for (int i = 0; i < model.numerator_terms(); ++i) {
    // q^{−nk−i} u / F is the response of the model with b = e_i.
    const DiscreteOeModel unit{{1.0}, model.f, model.delay + i, model.sampling_period_s};
    const std::vector<double> column = unit.Filter(data.input);
    bool is_free = false;
    for (std::size_t j = 0; j < free.size(); ++j) {
      if (free[j] != i) continue;
      is_free = true;
      regressors.col(static_cast<Eigen::Index>(j)) =
          Eigen::Map<const Eigen::VectorXd>(column.data(), n);
    }
    if (!is_free) {
      for (Eigen::Index t = 0; t < n; ++t) target[t] -= model.b[i] * column[t];
    }
  }
  const Eigen::Map<const Eigen::VectorXd> r(target.data(), n);
  return (regressors.transpose() * regressors).ldlt().solve(regressors.transpose() * r);
}

// (c) With F fixed the least-squares path, LM on the same free set and the normal
// equations give one answer.
TEST(IdentifyOutputError, FixedDenominatorLeastSquaresMatchesLevenbergMarquardt) {
  const DiscreteOeModel truth = AlphaZeroPointNineModel();
  const Experiment data = Simulate(truth, 500, 0.1, 77);
  const std::vector<int> free = {0, 1};

  const OeEstimate least_squares = IdentifyOutputError(data.input, data.output, truth, free);
  EXPECT_EQ(least_squares.status, IdentificationStatus::kConverged);
  EXPECT_EQ(least_squares.iterations, 1);
  EXPECT_EQ(least_squares.theta[2], truth.f[1]);  // fixed entries keep their values

  const Eigen::VectorXd normal = NormalEquationSolution(truth, free, data);
  const Eigen::VectorXd estimate = FreePart(least_squares.theta, free);
  EXPECT_LT((estimate - normal).norm(), 1e-12 * normal.norm());

  const OeEstimate from_optimum =
      IdentifyOutputErrorLevenbergMarquardt(data.input, data.output, least_squares.model, free);
  EXPECT_EQ(from_optimum.status, IdentificationStatus::kConverged);
  EXPECT_LE(from_optimum.iterations, 2);
  EXPECT_LT((FreePart(from_optimum.theta, free) - estimate).norm(), 1e-12 * estimate.norm());
  EXPECT_NEAR(from_optimum.loss, least_squares.loss, 1e-14 * least_squares.loss);
  EXPECT_LT((from_optimum.covariance - least_squares.covariance).norm(),
            1e-10 * least_squares.covariance.norm());

  const DiscreteOeModel perturbed = truth.WithTheta(Scaled(truth.Theta(), {1.5, 0.6, 1.0}));
  const OeEstimate from_afar =
      IdentifyOutputErrorLevenbergMarquardt(data.input, data.output, perturbed, free);
  EXPECT_EQ(from_afar.status, IdentificationStatus::kConverged);
  EXPECT_LT((FreePart(from_afar.theta, free) - estimate).norm(), 1e-9 * estimate.norm());

  // The covariance is λ̂ (ΦᵀΦ)⁻¹ with λ̂ = 2 V.
  EXPECT_DOUBLE_EQ(least_squares.noise_variance, 2.0 * least_squares.loss);
}

// A fixed b_0 enters as a known offset.
TEST(IdentifyOutputError, FixedNumeratorCoefficientIsAnOffset) {
  const DiscreteOeModel truth = AlphaZeroPointNineModel();
  const Experiment data = Simulate(truth, 400, 0.1, 78);
  const std::vector<int> free = {1};
  const OeEstimate estimate = IdentifyOutputError(data.input, data.output, truth, free);
  EXPECT_EQ(estimate.status, IdentificationStatus::kConverged);
  EXPECT_EQ(estimate.theta[0], truth.b[0]);
  const Eigen::VectorXd normal = NormalEquationSolution(truth, free, data);
  EXPECT_NEAR(estimate.theta[1], normal[0], 1e-12 * std::abs(normal[0]));
  ASSERT_EQ(estimate.covariance.rows(), 1);
  EXPECT_GT(estimate.covariance(0, 0), 0.0);
}

// (d) Four parameters with a nearly double pole.
TEST(IdentifyOutputError, AlphaOnePointOneConvergesFromFivePercentOff) {
  const DiscreteOeModel truth = AlphaOnePointOneModel();
  // Signs chosen so that the start is stable: scaling f_1 and f_2 by the same 1.05
  // pushes a root outside the unit circle.
  const DiscreteOeModel start = truth.WithTheta(Scaled(truth.Theta(), {1.05, 0.95, 0.95, 1.05}));
  ASSERT_TRUE(IsStableDenominator(start.f));
  const std::vector<int> all = {0, 1, 2, 3};

  const Experiment clean = Simulate(truth, 500, 0.0, 21);
  const OeEstimate exact = IdentifyOutputError(clean.input, clean.output, start, all);
  EXPECT_EQ(exact.status, IdentificationStatus::kConverged) << ToString(exact.status);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(exact.theta[i], truth.Theta()[i], 1e-8) << i;

  const Experiment noisy = Simulate(truth, 500, 0.1, 22);
  const OeEstimate estimate = IdentifyOutputError(noisy.input, noisy.output, start, all);
  EXPECT_EQ(estimate.status, IdentificationStatus::kConverged) << ToString(estimate.status);
  EXPECT_TRUE(AllFinite(estimate));
  EXPECT_TRUE(IsStableDenominator(estimate.model.f));
  const Eigen::VectorXd error = FreePart(estimate.theta, all) - FreePart(truth.Theta(), all);
  // χ²₀.₉₉₉(4) = 18.47: a wrong local minimum would sit far outside.
  EXPECT_LT(error.dot(estimate.covariance.ldlt().solve(error)), 18.47);
  std::printf("α=1.1 noisy: %d iterations, loss %.5g, λ̂ %.4g, fit %.2f %%\n", estimate.iterations,
              estimate.loss, estimate.noise_variance, estimate.fit_percent);
}

// (e) Caller errors throw with the field; outcomes come back as a status.
void ExpectInvalid(const std::vector<double>& u, const std::vector<double>& y,
                   const DiscreteOeModel& model, const std::vector<int>& free,
                   const std::string& field, const IdentificationOptions& options = {}) {
  for (const auto identify : {&IdentifyOutputError, &IdentifyOutputErrorLevenbergMarquardt}) {
    try {
      identify(u, y, model, free, options);
      ADD_FAILURE() << "no exception; expected one on " << field;
    } catch (const InvalidArgument& error) {
      EXPECT_EQ(error.field(), field) << error.what();
    }
  }
}

TEST(IdentifyOutputError, RejectsBadData) {
  const DiscreteOeModel model = AlphaOneModel();
  const Experiment data = Simulate(model, 50, 0.1, 3);
  const std::vector<int> all = {0, 1};
  ExpectInvalid({}, data.output, model, all, "data.u");
  ExpectInvalid(data.input, {}, model, all, "data.y");
  std::vector<double> shorter(data.output.begin(), data.output.end() - 1);
  ExpectInvalid(data.input, shorter, model, all, "data.y");
  std::vector<double> bad_input = data.input;
  bad_input[3] = std::numeric_limits<double>::quiet_NaN();
  ExpectInvalid(bad_input, data.output, model, all, "data.u[3]");
  std::vector<double> bad_output = data.output;
  bad_output[12] = std::numeric_limits<double>::infinity();
  ExpectInvalid(data.input, bad_output, model, all, "data.y[12]");
  const std::vector<double> huge(10'000'001, 0.0);
  ExpectInvalid(huge, huge, model, all, "data.u");
}

TEST(IdentifyOutputError, RejectsBadFreeSets) {
  const DiscreteOeModel model = AlphaOneModel();
  const Experiment data = Simulate(model, 50, 0.1, 4);
  ExpectInvalid(data.input, data.output, model, {}, "model.free");
  ExpectInvalid(data.input, data.output, model, {-1}, "model.free");
  ExpectInvalid(data.input, data.output, model, {2}, "model.free");
  ExpectInvalid(data.input, data.output, model, {0, 1, 0}, "model.free");
  const std::vector<double> two(data.input.begin(), data.input.begin() + 2);
  ExpectInvalid(two, two, model, {0, 1}, "model.free");
}

TEST(IdentifyOutputError, RejectsBadModelsAndOptions) {
  const DiscreteOeModel model = AlphaOneModel();
  const Experiment data = Simulate(model, 50, 0.1, 5);
  const std::vector<int> all = {0, 1};
  DiscreteOeModel unstable = model;
  unstable.f = {1.0, -1.2};
  ExpectInvalid(data.input, data.output, unstable, all, "model.f");
  unstable.f = {1.0, -1.0};  // on the border
  ExpectInvalid(data.input, data.output, unstable, all, "model.f");
  unstable.f = {1.0, -1.0};
  ExpectInvalid(data.input, data.output, unstable, {0}, "model.f");  // also with F fixed
  DiscreteOeModel not_monic = model;
  not_monic.f = {2.0, -0.9};
  ExpectInvalid(data.input, data.output, not_monic, all, "model.f");
  DiscreteOeModel no_numerator = model;
  no_numerator.b.clear();
  ExpectInvalid(data.input, data.output, no_numerator, {0}, "model.b");
  DiscreteOeModel negative_delay = model;
  negative_delay.delay = -1;
  ExpectInvalid(data.input, data.output, negative_delay, all, "model.delay");
  DiscreteOeModel not_finite = model;
  not_finite.f[1] = std::numeric_limits<double>::quiet_NaN();
  ExpectInvalid(data.input, data.output, not_finite, all, "model.f[1]");

  IdentificationOptions options;
  options.max_iterations = 0;
  ExpectInvalid(data.input, data.output, model, all, "options.max_iterations", options);
  options = {};
  options.tolerance = 0.0;
  ExpectInvalid(data.input, data.output, model, all, "options.tolerance", options);
  options.tolerance = std::numeric_limits<double>::quiet_NaN();
  ExpectInvalid(data.input, data.output, model, all, "options.tolerance", options);
}

// A zero input carries no information: nothing can decrease the loss and ΨᵀΨ = 0.
TEST(IdentifyOutputError, ZeroInputReportsStalledWithFiniteOutput) {
  const std::vector<double> u(100, 0.0);
  const std::vector<double> y = WhiteGaussianNoise(100, 0.1, 6);
  const DiscreteOeModel start = AlphaOneModel();
  const OeEstimate iterative = IdentifyOutputError(u, y, start, {0, 1});
  EXPECT_EQ(iterative.status, IdentificationStatus::kStalled);
  EXPECT_TRUE(AllFinite(iterative));
  EXPECT_EQ(iterative.theta, start.Theta());

  const OeEstimate linear = IdentifyOutputError(u, y, AlphaZeroPointNineModel(), {0, 1});
  EXPECT_EQ(linear.status, IdentificationStatus::kStalled);
  EXPECT_EQ(linear.iterations, 1);
  EXPECT_TRUE(AllFinite(linear));
}

// A numerator term delayed beyond the record has an all-zero regressor: the rank is
// deficient, the solution minimum-norm (that coefficient is not moved) and finite.
TEST(IdentifyOutputError, UnidentifiableNumeratorReportsStalled) {
  const std::vector<double> u = WhiteGaussianNoise(4, 1.0, 7);
  const std::vector<double> y = WhiteGaussianNoise(4, 0.1, 8);
  const DiscreteOeModel model{{0.01, 0.02, 0.03}, {1.0, -0.9397}, 2, kSamplingPeriodS};
  const OeEstimate estimate = IdentifyOutputError(u, y, model, {0, 1, 2});
  EXPECT_EQ(estimate.status, IdentificationStatus::kStalled);
  EXPECT_TRUE(AllFinite(estimate));
  EXPECT_NEAR(estimate.theta[2], 0.03, 1e-15);  // q^{−4} u is zero over four samples
}

// Data from an unstable system: the loss decreases towards the stability border, which
// no accepted step may cross.
TEST(IdentifyOutputError, OptimumBeyondTheStabilityBorderReportsAStatus) {
  const DiscreteOeModel unstable{{0.0487}, {1.0, -1.02}, 1, kSamplingPeriodS};
  const Experiment data = Simulate(unstable, 300, 0.01, 8);
  const DiscreteOeModel start = AlphaOneModel();
  const OeEstimate estimate = IdentifyOutputError(data.input, data.output, start, {0, 1});
  std::printf("unstable data: status %s after %d iterations, f1 = %.9f\n",
              ToString(estimate.status), estimate.iterations, estimate.theta[1]);
  EXPECT_TRUE(AllFinite(estimate));
  EXPECT_TRUE(IsStableDenominator(estimate.model.f));
  const std::vector<double> start_output = start.Filter(data.input);
  double start_loss = 0.0;
  for (std::size_t t = 0; t < start_output.size(); ++t) {
    start_loss += std::pow(data.output[t] - start_output[t], 2) / (2.0 * start_output.size());
  }
  EXPECT_LT(estimate.loss, start_loss);
}

TEST(IdentifyOutputError, IterationLimitIsAStatus) {
  const DiscreteOeModel truth = AlphaOnePointOneModel();
  const Experiment data = Simulate(truth, 500, 0.1, 9);
  IdentificationOptions options;
  options.max_iterations = 1;
  const OeEstimate estimate = IdentifyOutputError(
      data.input, data.output, truth.WithTheta(Scaled(truth.Theta(), {1.05, 0.95, 0.95, 1.05})),
      {0, 1, 2, 3}, options);
  EXPECT_EQ(estimate.status, IdentificationStatus::kMaxIterations);
  EXPECT_EQ(estimate.iterations, 1);
  EXPECT_TRUE(AllFinite(estimate));
}

TEST(IdentifyOutputError, ConstantOutputHasZeroFit) {
  const std::vector<double> u = WhiteGaussianNoise(50, 1.0, 10);
  const std::vector<double> y(50, 0.0);
  const OeEstimate estimate = IdentifyOutputError(u, y, AlphaZeroPointNineModel(), {0, 1});
  EXPECT_EQ(estimate.fit_percent, 0.0);
  EXPECT_NEAR(estimate.theta[0], 0.0, 1e-14);
  EXPECT_NEAR(estimate.theta[1], 0.0, 1e-14);
}

}  // namespace
}  // namespace foid
