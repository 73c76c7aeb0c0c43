// The delta-method spreads of an identified model's responses against the spread of the
// same responses over θ drawn from N(θ̂, Cov θ̂) (seeded): with standard deviations a few
// per cent of θ̂ the responses are nearly linear in θ, so both agree within the sampling
// error of 20 000 draws (≈ 1 % on a standard deviation) plus the small curvature.

#include "client/plot/estimate_uncertainty.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "tests/client/plot/small_identification.h"

namespace foid::client {
namespace {

constexpr int kDraws = 20000;

// θ drawn from N(θ̂, Cov θ̂) over the free entries, the others kept.
class ThetaSampler {
 public:
  explicit ThetaSampler(const IdentifiedModel& estimate)
      : estimate_(estimate), factor_(Eigen::LLT<Eigen::MatrixXd>(estimate.covariance).matrixL()) {}
  DiscreteOeModel Draw(std::mt19937_64& random) const {
    std::normal_distribution<double> normal;
    Eigen::VectorXd z(factor_.rows());
    for (Eigen::Index k = 0; k < z.size(); ++k) z(k) = normal(random);
    const Eigen::VectorXd step = factor_ * z;
    std::vector<double> theta = estimate_.theta;
    for (std::size_t k = 0; k < estimate_.free.size(); ++k) theta[estimate_.free[k]] += step(static_cast<Eigen::Index>(k));
    return estimate_.model.WithTheta(theta);
  }

 private:
  const IdentifiedModel& estimate_;
  Eigen::MatrixXd factor_;
};

double StandardDeviation(const std::vector<double>& values) {
  double mean = 0.0, square = 0.0;
  for (double v : values) mean += v;
  mean /= values.size();
  for (double v : values) square += (v - mean) * (v - mean);
  return std::sqrt(square / (values.size() - 1));
}

// b0, b1 free (the example of docs/client.md "Export") and, with a wider covariance, b0, b1 and f1 free, so
// that the f-sensitivity (−z^{-i} Ĝ/F) is exercised too.
std::vector<IdentifiedModel> Estimates() {
  const IdentifiedModel numerator = *ReadIdentifiedModel(JobResultFromJson(testing::SmallIdentificationResult()));
  IdentifiedModel all = numerator;
  all.free = {0, 1, 2};
  all.covariance = Eigen::MatrixXd(3, 3);
  all.covariance << 4e-6, -2e-6, 1e-6, -2e-6, 4e-6, 5e-7, 1e-6, 5e-7, 1e-6;
  all.standard_deviation = {2e-3, 2e-3, 1e-3};
  return {numerator, all};
}

TEST(EstimateUncertainty, FrequencyResponseSpreadMatchesSampledModels) {
  for (const IdentifiedModel& estimate : Estimates()) {
    const ThetaSampler sampler(estimate);
    for (double omega : {0.05, 1.0, 10.0, 40.0}) {
      std::mt19937_64 random(29);
      std::vector<double> magnitudes, phases;
      for (int k = 0; k < kDraws; ++k) {
        const std::complex<double> g = sampler.Draw(random).FrequencyResponse(omega);
        magnitudes.push_back(std::abs(g));
        phases.push_back(std::arg(g));
      }
      const FrequencyResponseSpread spread = FrequencyResponseOf(estimate, omega);
      EXPECT_NEAR(std::abs(spread.response), std::abs(estimate.model.FrequencyResponse(omega)), 1e-15);
      EXPECT_NEAR(spread.magnitude_sd / StandardDeviation(magnitudes), 1.0, 0.04)
          << "ω = " << omega << ", " << estimate.free.size() << " free";
      EXPECT_NEAR(spread.phase_sd_rad / StandardDeviation(phases), 1.0, 0.04)
          << "ω = " << omega << ", " << estimate.free.size() << " free";
    }
  }
}

TEST(EstimateUncertainty, StepResponseSpreadMatchesSampledModels) {
  constexpr long kSamples = 120;
  for (const IdentifiedModel& estimate : Estimates()) {
    const ThetaSampler sampler(estimate);
    const StepResponseSpread spread = StepResponseOf(estimate, kSamples);
    ASSERT_EQ(spread.response.size(), static_cast<std::size_t>(kSamples));
    EXPECT_EQ(spread.response, estimate.model.Filter(std::vector<double>(kSamples, 1.0)));
    std::mt19937_64 random(29);
    std::vector<std::vector<double>> draws(kSamples);
    for (int k = 0; k < kDraws; ++k) {
      const std::vector<double> y = sampler.Draw(random).Filter(std::vector<double>(kSamples, 1.0));
      for (long t = 0; t < kSamples; ++t) draws[t].push_back(y[t]);
    }
    for (long t : {0L, 5L, 30L, 119L})
      EXPECT_NEAR(spread.sd[t] / StandardDeviation(draws[t]), 1.0, 0.04)
          << "t = " << t << ", " << estimate.free.size() << " free";
  }
}

}  // namespace
}  // namespace foid::client
