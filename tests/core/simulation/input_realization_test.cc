#include "core/simulation/input_realization.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/invalid_argument.h"
#include "core/model/polynomial.h"
#include "core/simulation/white_noise.h"

namespace foid {
namespace {

// c_k = Σ_t h_t h_{t+k}, k = 0 … m−1.
std::vector<double> Autocorrelation(const std::vector<double>& h) {
  std::vector<double> c(h.size(), 0.0);
  for (std::size_t k = 0; k < h.size(); ++k) {
    for (std::size_t t = 0; t + k < h.size(); ++t) c[k] += h[t] * h[t + k];
  }
  return c;
}

std::vector<double> Convolve(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> result(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) result[i + j] += a[i] * b[j];
  }
  return result;
}

// max_k |Σ_t h_t h_{t+k} − c_k|, relative to c_0.
double RelativeReconstructionError(const std::vector<double>& h, const std::vector<double>& c) {
  const std::vector<double> r = Autocorrelation(h);
  double error = 0.0;
  for (std::size_t k = 0; k < c.size(); ++k) error = std::max(error, std::abs(r[k] - c[k]));
  return error / c[0];
}

// Largest |z| over the zeros of H(z) = Σ h_t z^{−t}, i.e. the roots of
// h_0 z^{m−1} + … + h_{m−1}, as eigenvalues of the companion matrix.
double LargestZeroMagnitude(const std::vector<double>& h) {
  const Eigen::Index degree = static_cast<Eigen::Index>(h.size()) - 1;
  if (degree == 0) return 0.0;
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(degree, degree);
  for (Eigen::Index j = 0; j < degree; ++j) companion(0, j) = -h[j + 1] / h[0];
  for (Eigen::Index i = 1; i < degree; ++i) companion(i, i - 1) = 1.0;
  return std::abs(SortedEigenvalues(companion).back());
}

// The paper's designed spectra vanish at isolated frequencies: H(z) gets the factor
// 1 − 2 cos θ z^{−1} + z^{−2}, a conjugate pair of zeros on the unit circle at ±θ.
std::vector<double> UnitCircleZeroPair(double theta) { return {1.0, -2.0 * std::cos(theta), 1.0}; }

TEST(SpectralFactor, WhiteSpectrumGivesConstantFilter) {
  const std::vector<double> h = SpectralFactor({2.5});
  ASSERT_EQ(h.size(), 1U);
  EXPECT_NEAR(h[0], std::sqrt(2.5), 1e-15);
}

TEST(SpectralFactor, MovingAverageOfOrderOneIsMinimumPhase) {
  for (double a : {-0.9, -0.3, 0.0, 0.5, 0.99}) {
    const std::vector<double> h = SpectralFactor({1.0 + a * a, a});
    ASSERT_EQ(h.size(), 2U);
    EXPECT_NEAR(h[0], 1.0, 1e-12) << a;
    EXPECT_NEAR(h[1], a, 1e-12) << a;
  }
  // For |a| > 1, h = (1, a) has its zero outside; the same spectrum has the factor (a, 1).
  for (double a : {-3.0, 1.5, 7.0}) {
    const std::vector<double> c = {1.0 + a * a, a};
    const std::vector<double> h = SpectralFactor(c);
    EXPECT_NEAR(h[0], std::abs(a), 1e-12 * c[0]) << a;
    EXPECT_NEAR(h[1], a / std::abs(a), 1e-12 * c[0]) << a;
    EXPECT_LE(RelativeReconstructionError(h, c), 1e-12) << a;
  }
}

TEST(SpectralFactor, ScalesWithThePowerOverTheWholeDoubleRange) {
  for (double power : {1e-300, 1e300}) {
    const std::vector<double> h = SpectralFactor({1.25 * power, 0.5 * power});
    ASSERT_EQ(h.size(), 2U);
    EXPECT_NEAR(h[0] / std::sqrt(power), 1.0, 1e-12) << power;
    EXPECT_NEAR(h[1] / std::sqrt(power), 0.5, 1e-12) << power;
  }
}

TEST(SpectralFactor, StrictlyPositiveRandomSpectraAreFactoredToRoundingAndMinimumPhase) {
  std::uint64_t seed = 100;
  for (std::size_t m : {2U, 5U, 20U, 80U}) {
    for (int trial = 0; trial < 5; ++trial) {
      std::vector<double> c = Autocorrelation(WhiteGaussianNoise(m, 1.0, ++seed));
      c[0] += 0.1;  // + 0.1·δ_k keeps Φu ≥ 0.1
      const std::vector<double> h = SpectralFactor(c);
      ASSERT_EQ(h.size(), m);
      EXPECT_LE(RelativeReconstructionError(h, c), 1e-9) << "m = " << m << " seed " << seed;
      EXPECT_GT(h[0], 0.0);
      EXPECT_LT(LargestZeroMagnitude(h), 1.0) << "m = " << m << " seed " << seed;
    }
  }
}

TEST(SpectralFactor, SpectraWithZerosOnTheUnitCircleAreFactoredTo1e6) {
  // The 20-tap filter with a double zero pair at ω = 0.3 (Φu has fourth-order zeros there).
  const std::vector<double> pair = UnitCircleZeroPair(0.3);
  const std::vector<double> double_zero_at_0p3 =
      Convolve(Convolve(pair, pair), WhiteGaussianNoise(16, 1.0, 7));
  // A single zero pair at ω = 0.3 (Φu has ordinary double zeros) in a 20-tap filter.
  const std::vector<double> single_zero_at_0p3 = Convolve(pair, WhiteGaussianNoise(18, 1.0, 8));
  // All 19 zeros on the circle: Φu vanishes at ten frequencies, the most concentrated case.
  std::vector<double> all_zeros_on_circle = {1.0, 1.0};  // zero at ω = π
  for (int i = 1; i <= 9; ++i) {
    all_zeros_on_circle = Convolve(all_zeros_on_circle, UnitCircleZeroPair(0.3 * i));
  }
  // A quadruple zero pair (Φu vanishes to order 8): beyond unregularized Newton's reach.
  // Measured errors, in this order: 4e−16, 1e−12, 1e−12, 3e−16, 7e−16, 3e−12.
  const std::vector<double> quadruple_zero = Convolve(Convolve(pair, pair), Convolve(pair, pair));
  const std::vector<std::vector<double>> filters = {
      {1.0, -1.0},         {1.0, 2.0, 1.0},     double_zero_at_0p3,
      single_zero_at_0p3, all_zeros_on_circle, quadruple_zero};
  for (const std::vector<double>& filter : filters) {
    const std::vector<double> c = Autocorrelation(filter);
    const std::vector<double> h = SpectralFactor(c);
    ASSERT_EQ(h.size(), filter.size());
    const double error = RelativeReconstructionError(h, c);
    EXPECT_LE(error, 1e-6) << "m = " << filter.size();
    // Zeros on the circle are only approached (from inside) to about √error.
    EXPECT_LE(LargestZeroMagnitude(h), 1.0 + 1e-6) << "m = " << filter.size();
  }
}

TEST(SpectralFactor, ToleratesRoundingLevelNegativeDips) {
  // Φu(0) = −1e−12 (an SDP solution on the boundary): inside the 1e−9·c_0 tolerance.
  const std::vector<double> c = {2.0 - 1e-12, -1.0};
  const std::vector<double> h = SpectralFactor(c);
  EXPECT_LE(RelativeReconstructionError(h, c), 1e-6);
}

TEST(RealizeInput, IsReproducibleStationaryAndHasTheDesignedCovariance) {
  std::vector<double> c = Autocorrelation(Convolve(UnitCircleZeroPair(1.2), {1.0, 0.4, -0.3}));
  const std::size_t m = c.size();
  constexpr std::size_t kSamples = 1'000'000;
  const RealizedInput input = RealizeInput(c, kSamples, 42);
  ASSERT_EQ(input.u.size(), kSamples);
  EXPECT_EQ(input.u, RealizeInput(c, kSamples, 42).u);
  EXPECT_NE(input.u, RealizeInput(c, kSamples, 43).u);
  EXPECT_EQ(input.filter, SpectralFactor(c));

  EXPECT_NEAR(input.sample_power, c[0], 0.01 * c[0]);
  for (std::size_t k = 1; k < m + 2; ++k) {
    double sum = 0.0;
    for (std::size_t t = 0; t + k < kSamples; ++t) sum += input.u[t] * input.u[t + k];
    const double expected = k < m ? c[k] : 0.0;  // an MA(m−1) is uncorrelated beyond m − 1
    EXPECT_NEAR(sum / kSamples, expected, 0.01 * c[0]) << "lag " << k;
  }
  double max_square = 0.0;
  for (double value : input.u) max_square = std::max(max_square, value * value);
  EXPECT_EQ(input.max_instantaneous_power, max_square);
  EXPECT_GE(input.max_instantaneous_power, input.sample_power);

  // Burn-in: u(0) already uses m noise samples, so a short record is the start of a long one.
  const RealizedInput short_input = RealizeInput(c, 10, 42);
  EXPECT_TRUE(std::equal(short_input.u.begin(), short_input.u.end(), input.u.begin()));
  double u0 = 0.0;
  const std::vector<double> noise = WhiteGaussianNoise(m, 1.0, 42);
  for (std::size_t i = 0; i < m; ++i) u0 += input.filter[i] * noise[m - 1 - i];
  EXPECT_DOUBLE_EQ(input.u[0], u0);
}

TEST(SpectrumMaximum, MatchesADenseBruteForceGrid) {
  std::vector<std::vector<double>> spectra = {{2.0, 1.0}, {2.0, -1.0}, {3.0}};
  for (std::size_t m : {5U, 20U}) {
    std::vector<double> c = Autocorrelation(WhiteGaussianNoise(m, 1.0, 500 + m));
    c[0] += 0.1;
    spectra.push_back(c);
  }
  spectra.push_back(Autocorrelation(Convolve(UnitCircleZeroPair(0.3), {1.0, 0.5})));
  constexpr int kGrid = 1'000'000;
  for (const std::vector<double>& c : spectra) {
    double brute_force = -std::numeric_limits<double>::infinity();
    for (int i = 0; i <= kGrid; ++i) {
      brute_force = std::max(brute_force, SpectrumAt(c, std::numbers::pi * i / kGrid));
    }
    const double maximum = SpectrumMaximum(c);
    // The grid can only undershoot; by ≤ max|Φu''|·(π/2·10^6)²/2 ≈ 1e−10 relative for m ≤ 20.
    EXPECT_GE(maximum, brute_force * (1.0 - 1e-15)) << "m = " << c.size();
    EXPECT_NEAR(maximum, brute_force, 1e-9 * brute_force) << "m = " << c.size();
  }
}

TEST(SpectrumAt, EvaluatesTheCosineSeries) {
  const std::vector<double> c = {3.0, 1.0, -0.5};
  EXPECT_NEAR(SpectrumAt(c, 0.0), 3.0 + 2.0 - 1.0, 1e-15);
  EXPECT_NEAR(SpectrumAt(c, std::numbers::pi), 3.0 - 2.0 - 1.0, 1e-14);
  EXPECT_NEAR(SpectrumAt(c, 0.7), 3.0 + 2.0 * std::cos(0.7) - std::cos(1.4), 1e-15);
}

void ExpectInvalidSpectrum(const std::vector<double>& c, const std::string& rule_part) {
  try {
    SpectralFactor(c);
    ADD_FAILURE() << "no exception for " << rule_part;
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), "spectrum.c");
    EXPECT_NE(error.rule().find(rule_part), std::string::npos) << error.rule();
  }
}

TEST(SpectralFactor, RejectsInvalidSpectra) {
  // Φu(π) = 1 − 1.8 < 0.
  ExpectInvalidSpectrum({1.0, 0.9}, "the spectrum is negative at ω = 3.14159");
  // A dip to −1e−6·c_0 at ω = 1, far narrower than the check's grid cells: the grid alone
  // sees Φu > 0 there, only the refinement finds the negative minimum.
  std::vector<double> dipping = Autocorrelation(Convolve(UnitCircleZeroPair(1.0), {1.0, 0.2}));
  dipping[0] -= 1e-6 * dipping[0];
  try {
    SpectralFactor(dipping);
    ADD_FAILURE() << "no exception for a narrow negative dip";
  } catch (const InvalidArgument& error) {
    const std::string marker = "negative at ω = ";
    const std::size_t at = error.rule().find(marker);
    ASSERT_NE(at, std::string::npos) << error.rule();
    EXPECT_NEAR(std::stod(error.rule().substr(at + marker.size())), 1.0, 1e-6) << error.rule();
  }
  ExpectInvalidSpectrum({}, "at least c_0");
  ExpectInvalidSpectrum({std::nan(""), 0.1}, "finite");
  ExpectInvalidSpectrum({1.0, std::numeric_limits<double>::infinity()}, "finite");
  ExpectInvalidSpectrum({0.0}, "must be > 0");
  ExpectInvalidSpectrum({-1.0, 0.0}, "must be > 0");
  EXPECT_THROW(SpectrumMaximum({}), InvalidArgument);
}

// A realization from a factor computed before is the same realization, number for number.
TEST(RealizeInputFromFactor, EqualsRealizeInputOfTheSpectrum) {
  const std::vector<double> c = Autocorrelation({1.0, 0.4, -0.3});
  const std::vector<double> filter = SpectralFactor(c);
  const RealizedInput direct = RealizeInput(c, 500, 7);
  const RealizedInput shared = RealizeInputFromFactor(filter, 500, 7);
  EXPECT_EQ(shared.u, direct.u);
  EXPECT_EQ(shared.filter, direct.filter);
  EXPECT_EQ(shared.sample_power, direct.sample_power);
  EXPECT_EQ(shared.max_instantaneous_power, direct.max_instantaneous_power);
  try {
    RealizeInputFromFactor({}, 10, 1);
    ADD_FAILURE() << "an empty filter was accepted";
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), "spectrum.filter");
  }
}

TEST(RealizeInput, RejectsInvalidSampleCounts) {
  for (std::size_t samples : {std::size_t{0}, std::size_t{10'000'001}}) {
    try {
      RealizeInput({1.0}, samples, 1);
      ADD_FAILURE() << samples;
    } catch (const InvalidArgument& error) {
      EXPECT_EQ(error.field(), "samples");
    }
  }
  EXPECT_THROW(RealizeInput({1.0, 0.9}, 100, 1), InvalidArgument);
}

}  // namespace
}  // namespace foid
