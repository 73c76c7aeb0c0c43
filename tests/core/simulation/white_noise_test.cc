#include "core/simulation/white_noise.h"

#include <cmath>
#include <limits>
#include <numeric>

#include <gtest/gtest.h>

#include "core/invalid_argument.h"

namespace foid {
namespace {

TEST(WhiteGaussianNoise, SameSeedGivesSameSamples) {
  EXPECT_EQ(WhiteGaussianNoise(1001, 2.0, 42), WhiteGaussianNoise(1001, 2.0, 42));
}

TEST(WhiteGaussianNoise, DifferentSeedsGiveDifferentSamples) {
  const std::vector<double> first = WhiteGaussianNoise(100, 1.0, 1);
  const std::vector<double> second = WhiteGaussianNoise(100, 1.0, 2);
  int equal = 0;
  for (std::size_t i = 0; i < first.size(); ++i) equal += first[i] == second[i];
  EXPECT_EQ(equal, 0);
}

TEST(WhiteGaussianNoise, PrefixDoesNotDependOnCount) {
  const std::vector<double> odd = WhiteGaussianNoise(7, 1.0, 9);
  const std::vector<double> longer = WhiteGaussianNoise(20, 1.0, 9);
  for (std::size_t i = 0; i < odd.size(); ++i) EXPECT_EQ(odd[i], longer[i]) << i;
}

// Pins the algorithm (engine, 53-bit uniforms, polar method): a change to any of them
// changes every seeded experiment, so it must be deliberate. Reference values from the
// independent implementation tests/core/simulation/reference/white_noise_reference.py; std::log may
// differ in the last bit between C libraries, hence the 1e-15 relative tolerance.
TEST(WhiteGaussianNoise, FirstSamplesArePinned) {
  const std::vector<double> samples = WhiteGaussianNoise(4, 1.0, 1);
  const std::vector<double> pinned = {-0.039399956754155314, -0.38683176162103955,
                                      -0.24894784633514516, 0.68682363917932521};
  ASSERT_EQ(samples.size(), pinned.size());
  for (std::size_t i = 0; i < pinned.size(); ++i) {
    EXPECT_NEAR(samples[i], pinned[i], 1e-15 * std::abs(pinned[i])) << i;
  }
}

TEST(WhiteGaussianNoise, SampleMomentsMatchVariance) {
  constexpr std::size_t kCount = 200000;
  constexpr double kVariance = 2.5;
  const std::vector<double> samples = WhiteGaussianNoise(kCount, kVariance, 12345);
  const double mean = std::accumulate(samples.begin(), samples.end(), 0.0) / kCount;
  double sum_of_squares = 0.0;
  double sum_of_fourth_powers = 0.0;
  for (double e : samples) {
    sum_of_squares += (e - mean) * (e - mean);
    sum_of_fourth_powers += std::pow(e - mean, 4);
  }
  const double variance = sum_of_squares / (kCount - 1);
  // Standard errors: mean √(λ/N) ≈ 0.0035, variance λ√(2/N) ≈ 0.0079; allow 5 of them
  // (a false alarm has probability ~6e-7 per check).
  EXPECT_NEAR(mean, 0.0, 5.0 * std::sqrt(kVariance / kCount));
  EXPECT_NEAR(variance, kVariance, 5.0 * kVariance * std::sqrt(2.0 / kCount));
  // Gaussian kurtosis is 3 (standard error √(24/N) ≈ 0.011): catches a wrong shape with
  // the right variance, e.g. uniform or Laplace noise.
  const double kurtosis = sum_of_fourth_powers / kCount / (variance * variance);
  EXPECT_NEAR(kurtosis, 3.0, 5.0 * std::sqrt(24.0 / kCount));
}

TEST(WhiteGaussianNoise, ZeroVarianceGivesZeros) {
  EXPECT_EQ(WhiteGaussianNoise(5, 0.0, 3), std::vector<double>(5, 0.0));
  EXPECT_TRUE(WhiteGaussianNoise(0, 1.0, 3).empty());
}

TEST(WhiteGaussianNoise, BadVarianceThrowsNamingTheField) {
  for (double variance : {-1.0, -1e-300, std::numeric_limits<double>::quiet_NaN(),
                          std::numeric_limits<double>::infinity()}) {
    try {
      WhiteGaussianNoise(10, variance, 1);
      ADD_FAILURE() << "no throw for " << variance;
    } catch (const InvalidArgument& error) {
      EXPECT_EQ(error.field(), "noise_variance");
    }
  }
}

}  // namespace
}  // namespace foid
