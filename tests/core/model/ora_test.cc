#include "core/model/ora.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/invalid_argument.h"

namespace foid {
namespace {

// Worst magnitude (dB) and phase (degrees) error of an approximation of s^γ against the
// exact (jω)^γ on a log grid over [low, high] rad/s.
struct BandError {
  double magnitude_db = 0.0;
  double phase_deg = 0.0;
};

BandError WorstError(const StateSpace& filter, double fractional_power, double low, double high) {
  BandError worst;
  for (int i = 0; i <= 400; ++i) {
    const double w = low * std::pow(high / low, i / 400.0);
    const std::complex<double> ratio =
        filter.FrequencyResponse(w) / std::pow(std::complex<double>(0.0, w), fractional_power);
    worst.magnitude_db = std::max(worst.magnitude_db, std::abs(20.0 * std::log10(std::abs(ratio))));
    worst.phase_deg = std::max(worst.phase_deg, std::abs(std::arg(ratio)) * 180.0 / std::numbers::pi);
  }
  return worst;
}

TEST(OustaloupCorners, OnePairMatchesPaperEquation9) {
  // N = 1 (the paper's n = 0 … written 2n+1 = 1): ω' = ω_b μ^{(1−γ)/2}, ω = ω_b μ^{(1+γ)/2}.
  const OustaloupFilter filter = OustaloupCorners(0.9, 1, 0.1, 100.0);
  ASSERT_EQ(filter.zero_corners_rad_s.size(), 1u);
  EXPECT_NEAR(filter.zero_corners_rad_s[0], 0.1 * std::pow(1000.0, 0.05), 1e-13);
  EXPECT_NEAR(filter.pole_corners_rad_s[0], 0.1 * std::pow(1000.0, 0.95), 1e-11);
  EXPECT_NEAR(filter.gain, std::pow(100.0, 0.9), 1e-12);
}

TEST(OustaloupCorners, InterleaveAndStayInsideTheBand) {
  const OustaloupFilter filter = OustaloupCorners(0.4, 9, 1e-3, 1e3);
  for (int i = 0; i < 9; ++i) {
    EXPECT_GT(filter.zero_corners_rad_s[i], 1e-3);
    EXPECT_LT(filter.zero_corners_rad_s[i], filter.pole_corners_rad_s[i]);
    if (i > 0) {
      EXPECT_GT(filter.zero_corners_rad_s[i], filter.pole_corners_rad_s[i - 1]);
    }
    EXPECT_LT(filter.pole_corners_rad_s[i], 1e3);
  }
}

// The state-space cascade must reproduce K Π (jω + ω')/(jω + ω) evaluated directly.
TEST(FractionalPowerApproximation, CascadeEqualsFactoredFilter) {
  OraOptions options{.band_low_rad_s = 1e-3, .band_high_rad_s = 1e3, .pairs = 12};
  const OustaloupFilter filter = OustaloupCorners(0.7, 12, 1e-3, 1e3);
  const StateSpace cascade = FractionalPowerApproximation(0.7, options);
  ASSERT_EQ(cascade.states(), 12);
  for (double w : {1e-4, 1e-2, 1.0, 37.0, 1e4}) {
    std::complex<double> direct = filter.gain;
    for (int i = 0; i < 12; ++i) {
      direct *= (std::complex<double>(0.0, w) + filter.zero_corners_rad_s[i]) /
                (std::complex<double>(0.0, w) + filter.pole_corners_rad_s[i]);
    }
    EXPECT_NEAR(std::abs(cascade.FrequencyResponse(w) / direct - 1.0), 0.0, 1e-12) << w;
  }
}

// Accuracy inside the band, two decades away from its edges. The bounds are not a theorem:
// they are regression bounds over the measured worst errors (ω ∈ [0.1, 10] rad/s for a band
// [1e-3, 1e3]: 0.04 dB, 0.57°), set with a margin of about 25 % and 75 % so that a change of
// the corner-frequency formula (which moves the errors by factors, not percent) fails here.
// The independent check of the formula itself is the exact-cascade test above and the
// continuous-model test against the exact fractional response.
TEST(FractionalPowerApproximation, NinePairsAreAccurateInsideTheBand) {
  OraOptions options{.band_low_rad_s = 1e-3, .band_high_rad_s = 1e3, .pairs = 9};
  for (double gamma : {0.1, 0.5, 0.9}) {
    const BandError error =
        WorstError(FractionalPowerApproximation(gamma, options), gamma, 0.1, 10.0);
    EXPECT_LT(error.magnitude_db, 0.05) << gamma;
    EXPECT_LT(error.phase_deg, 1.0) << gamma;
  }
}

TEST(FractionalPowerApproximation, ErrorFallsWithMorePairs) {
  double previous = 1e9;
  for (int pairs : {1, 3, 5, 9}) {
    OraOptions options{.band_low_rad_s = 1e-2, .band_high_rad_s = 1e2, .pairs = pairs};
    const double error =
        WorstError(FractionalPowerApproximation(0.5, options), 0.5, 0.1, 10.0).magnitude_db;
    EXPECT_LT(error, previous) << pairs;
    previous = error;
  }
  EXPECT_LT(previous, 0.02);
}

TEST(FractionalPowerApproximation, RefinedFilterIsBetterNearTheBandEdges) {
  OraOptions plain{.band_low_rad_s = 1e-2, .band_high_rad_s = 1e2, .pairs = 9};
  OraOptions refined = plain;
  refined.method = OraMethod::kRefinedOustaloup;
  const BandError plain_error = WorstError(FractionalPowerApproximation(0.9, plain), 0.9, 0.1, 10);
  const BandError refined_error =
      WorstError(FractionalPowerApproximation(0.9, refined), 0.9, 0.1, 10);
  EXPECT_LT(refined_error.phase_deg, plain_error.phase_deg / 5.0);
  EXPECT_LT(refined_error.magnitude_db, 0.02);
  EXPECT_EQ(FractionalPowerApproximation(0.9, refined).states(), 11);
}

TEST(IntegratorChain, IsExactPowerOfOneOverS) {
  const StateSpace chain = IntegratorChain(3);
  const std::complex<double> s(0.0, 2.5);
  EXPECT_NEAR(std::abs(chain.Evaluate(s) - 1.0 / (s * s * s)), 0.0, 1e-14);
  EXPECT_EQ(IntegratorChain(0).d, 1.0);
}

TEST(ValidateOraOptions, NamesTheFieldAndRule) {
  auto expect_error = [](OraOptions options, const std::string& field) {
    try {
      ValidateOraOptions(options, "model_ora");
      ADD_FAILURE() << "expected an error on " << field;
    } catch (const InvalidArgument& error) {
      EXPECT_EQ(error.field(), field);
    }
  };
  expect_error({.band_low_rad_s = 0.0}, "model_ora.band[0]");
  expect_error({.band_low_rad_s = -1.0}, "model_ora.band[0]");
  expect_error({.band_low_rad_s = 100.0, .band_high_rad_s = 100.0}, "model_ora.band");
  expect_error({.band_low_rad_s = 10.0, .band_high_rad_s = 1.0}, "model_ora.band");
  expect_error({.band_high_rad_s = std::numeric_limits<double>::infinity()}, "model_ora.band[1]");
  expect_error({.band_low_rad_s = std::nan("")}, "model_ora.band[0]");
  expect_error({.pairs = 0}, "model_ora.pairs");
  expect_error({.pairs = 51}, "model_ora.pairs");
  EXPECT_NO_THROW(ValidateOraOptions({.pairs = 50}, "model_ora"));
}

}  // namespace
}  // namespace foid
