#include "core/identification/oe_predictor.h"

#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "core/model/polynomial.h"
#include "core/simulation/white_noise.h"

namespace foid {
namespace {

// The paper's α = 1.1 model (two poles, two numerator terms, one delay): every branch of
// the predictor is exercised.
DiscreteOeModel AlphaOnePointOneModel() {
  return DiscreteOeModel{{0.0327, -0.0262}, {1.0, -1.86, 0.8663}, 1, 0.05};
}

Eigen::VectorXd WhiteInput(std::size_t samples, std::uint64_t seed) {
  const std::vector<double> noise = WhiteGaussianNoise(samples, 1.0, seed);
  return Eigen::Map<const Eigen::VectorXd>(noise.data(), static_cast<Eigen::Index>(noise.size()));
}

TEST(FilterByInverseDenominator, FirstOrderImpulseResponseIsGeometric) {
  Eigen::VectorXd impulse = Eigen::VectorXd::Zero(6);
  impulse[0] = 1.0;
  const Eigen::VectorXd response = FilterByInverseDenominator({1.0, -0.5}, impulse);
  for (Eigen::Index t = 0; t < response.size(); ++t) {
    EXPECT_DOUBLE_EQ(response[t], std::pow(0.5, static_cast<double>(t))) << t;
  }
}

TEST(PredictOutputError, MatchesDiscreteOeModelFilter) {
  const DiscreteOeModel model = AlphaOnePointOneModel();
  const Eigen::VectorXd input = WhiteInput(400, 3);
  const std::vector<double> reference =
      model.Filter(std::vector<double>(input.data(), input.data() + input.size()));
  const OutputErrorPrediction prediction = PredictOutputError(model, input);
  ASSERT_EQ(prediction.output.size(), input.size());
  for (Eigen::Index t = 0; t < input.size(); ++t) {
    EXPECT_NEAR(prediction.output[t], reference[t], 1e-13) << t;
  }
}

TEST(PredictOutputError, DelayLongerThanTheRecordGivesZero) {
  DiscreteOeModel model = AlphaOnePointOneModel();
  model.delay = 10;
  const OutputErrorPrediction prediction = PredictOutputError(model, WhiteInput(5, 4));
  EXPECT_EQ(prediction.output, Eigen::VectorXd::Zero(5));
}

// The analytic sensitivities against central differences of the predictor (a test-only
// oracle; the estimator itself never differentiates numerically).
TEST(OutputErrorSensitivities, MatchCentralDifferences) {
  const DiscreteOeModel model = AlphaOnePointOneModel();
  const Eigen::VectorXd input = WhiteInput(300, 5);
  const std::vector<int> free = {3, 0, 2, 1};  // any order: columns follow `free`
  const Eigen::MatrixXd sensitivities =
      OutputErrorSensitivities(model, PredictOutputError(model, input), free);
  ASSERT_EQ(sensitivities.rows(), input.size());
  ASSERT_EQ(sensitivities.cols(), 4);
  const std::vector<double> theta = model.Theta();
  for (std::size_t column = 0; column < free.size(); ++column) {
    const double step = 1e-6;
    std::vector<double> up = theta;
    std::vector<double> down = theta;
    up[free[column]] += step;
    down[free[column]] -= step;
    const Eigen::VectorXd difference = (PredictOutputError(model.WithTheta(up), input).output -
                                        PredictOutputError(model.WithTheta(down), input).output) /
                                       (2.0 * step);
    const Eigen::VectorXd analytic = sensitivities.col(static_cast<Eigen::Index>(column));
    EXPECT_LT((analytic - difference).norm(), 1e-6 * analytic.norm()) << "θ index " << free[column];
  }
}

TEST(IsStableDenominator, EdgeCases) {
  EXPECT_TRUE(IsStableDenominator({1.0}));
  EXPECT_TRUE(IsStableDenominator({1.0, -0.999}));
  EXPECT_FALSE(IsStableDenominator({1.0, -1.0}));
  EXPECT_FALSE(IsStableDenominator({1.0, 1.0}));
  EXPECT_FALSE(IsStableDenominator({1.0, -2.0, 1.0}));  // double root at z = 1
  EXPECT_TRUE(IsStableDenominator({1.0, -1.86, 0.8663}));
  EXPECT_FALSE(IsStableDenominator({1.0, std::numeric_limits<double>::quiet_NaN()}));
  EXPECT_FALSE(IsStableDenominator({}));
}

// Polynomials built from known roots (conjugate pairs plus real roots, radii spread
// around 1, none within 1e-3 of it) against the root radii.
TEST(IsStableDenominator, AgreesWithTheRoots) {
  const std::vector<double> draws = WhiteGaussianNoise(4000, 1.0, 11);
  std::size_t next = 0;
  const auto draw = [&]() { return draws[next++ % draws.size()]; };
  int stable_cases = 0;
  int unstable_cases = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int pairs = trial % 3;
    const int reals = 1 + trial % 2;
    std::vector<std::complex<double>> roots;
    double largest_radius = 0.0;
    const auto radius = [&]() {
      double value = 0.0;
      do value = 0.95 + 0.1 * draw(); while (std::abs(value - 1.0) < 1e-3 || value <= 0.0);
      largest_radius = std::max(largest_radius, value);
      return value;
    };
    for (int k = 0; k < pairs; ++k) {
      const double r = radius();
      const double angle = std::numbers::pi * std::abs(draw()) / 3.0;
      roots.push_back(std::polar(r, angle));
      roots.push_back(std::polar(r, -angle));
    }
    for (int k = 0; k < reals; ++k) roots.emplace_back(draw() < 0.0 ? -radius() : radius(), 0.0);
    const bool expected = largest_radius < 1.0;
    (expected ? stable_cases : unstable_cases) += 1;
    EXPECT_EQ(IsStableDenominator(PolynomialFromRoots(roots)), expected) << "trial " << trial;
  }
  EXPECT_GT(stable_cases, 20);
  EXPECT_GT(unstable_cases, 20);
}

}  // namespace
}  // namespace foid
