#include "core/model/continuous_model.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/invalid_argument.h"
#include "core/model/zero_order_hold.h"

namespace foid {
namespace {

using Complex = std::complex<double>;

// The paper's rational approximation evaluated by direct substitution: every s^α becomes
// s^⌊α⌋ K Π (s+ω')/(s+ω) at the point s. A second method, independent of the realization.
Complex SubstitutedResponse(const FractionalTransferFunction& plant, const OraOptions& options,
                            Complex s) {
  auto power = [&](double order) {
    const double integer = std::floor(order);
    Complex value = std::pow(s, integer);
    if (order - integer > 0.0) {
      const OustaloupFilter f = OustaloupCorners(order - integer, options.pairs,
                                                 options.band_low_rad_s, options.band_high_rad_s);
      value *= f.gain;
      for (int i = 0; i < options.pairs; ++i)
        value *= (s + f.zero_corners_rad_s[i]) / (s + f.pole_corners_rad_s[i]);
    }
    return value;
  };
  auto side = [&](const std::vector<FractionalTerm>& terms) {
    Complex sum = 0.0;
    for (const FractionalTerm& term : terms) sum += term.coefficient * power(term.order);
    return sum;
  };
  return side(plant.numerator) / side(plant.denominator);
}

void ExpectRealizes(const FractionalTransferFunction& plant, const OraOptions& options,
                    int expected_states) {
  const ContinuousModel model = ApproximateFractionalPlant(plant, options);
  EXPECT_EQ(model.state_space.states(), expected_states);
  for (double w : {1e-4, 1e-2, 0.3, 1.0, 7.0, 1e2, 1e4}) {
    const Complex expected = SubstitutedResponse(plant, options, Complex(0.0, w));
    EXPECT_NEAR(std::abs(model.state_space.FrequencyResponse(w) - expected) / std::abs(expected),
                0.0, 1e-9)
        << "ω = " << w;
  }
}

TEST(ApproximateFractionalPlant, RealizesInertialPlantsMinimally) {
  const OraOptions one_pair{};
  ExpectRealizes(FractionalInertialPlant(1.0, 1.0, 1.0), one_pair, 1);
  ExpectRealizes(FractionalInertialPlant(1.0, 1.0, 0.9), one_pair, 1);
  ExpectRealizes(FractionalInertialPlant(1.0, 1.0, 1.1), one_pair, 2);
  const OraOptions nine{.band_low_rad_s = 1e-3, .band_high_rad_s = 1e3, .pairs = 9};
  ExpectRealizes(FractionalInertialPlant(2.0, 0.5, 0.9), nine, 9);
  ExpectRealizes(FractionalInertialPlant(2.0, 0.5, 1.1), nine, 10);
  ExpectRealizes(FractionalInertialPlant(2.0, 0.5, 2.3), nine, 11);
}

TEST(ApproximateFractionalPlant, RealizesGeneralTransferFunctions) {
  const OraOptions five{.band_low_rad_s = 1e-2, .band_high_rad_s = 1e2, .pairs = 5};
  // (s^0.5 + 2) / (s^1.5 + 3 s^0.5 + 1): commensurate, numerator taps reused. The rational
  // degree is 1 + 5 (one integrator and the operator R_0.5⁻¹ shared by the constant terms).
  ExpectRealizes({{{1.0, 0.5}, {2.0, 0.0}}, {{1.0, 1.5}, {3.0, 0.5}, {1.0, 0.0}}}, five, 6);
  // Two distinct fractional parts: (s^0.3 + 1)/(2 s^1.7 + s^0.3 + 1).
  ExpectRealizes({{{1.0, 0.3}, {1.0, 0.0}}, {{2.0, 1.7}, {1.0, 0.3}, {1.0, 0.0}}}, five, 11);
  // A fractional part needed at two depths (s and 1 against s^1.5) costs one redundant
  // mode (the rational degree is 6); the response is still exact.
  const FractionalTransferFunction commensurate{
      {{1.0, 0.0}}, {{1.0, 1.5}, {2.0, 1.0}, {3.0, 0.5}, {1.0, 0.0}}};
  const ContinuousModel redundant = ApproximateFractionalPlant(commensurate, five);
  EXPECT_EQ(redundant.state_space.states(), 7);
  for (double w : {1e-2, 1.0, 1e2}) {
    const Complex expected = SubstitutedResponse(commensurate, five, Complex(0.0, w));
    EXPECT_NEAR(std::abs(redundant.state_space.FrequencyResponse(w) / expected - 1.0), 0.0, 1e-9);
  }
  // Integer orders are exact: (s + 3)/(s² + 3s + 2) has poles −1, −2 and zero −3.
  const ContinuousModel integer =
      ApproximateFractionalPlant({{{1.0, 1.0}, {3.0, 0.0}}, {{1.0, 2.0}, {3.0, 1.0}, {2.0, 0.0}}},
                                 five);
  ASSERT_EQ(integer.poles.size(), 2u);
  EXPECT_NEAR(integer.poles[0].real(), -1.0, 1e-12);
  EXPECT_NEAR(integer.poles[1].real(), -2.0, 1e-12);
  ASSERT_EQ(integer.zeros.size(), 1u);
  EXPECT_NEAR(integer.zeros[0].real(), -3.0, 1e-10);
  EXPECT_NEAR(integer.denominator[1], 3.0, 1e-12);
  EXPECT_NEAR(integer.numerator[0], 1.0, 1e-12);
}

TEST(ApproximateFractionalPlant, OnePairModelOfAlpha09HasClosedFormPoleAndZero) {
  // 1/(T K (s+ω')/(s+ω) + 1) = (s+ω)/((TK+1) s + TK ω' + ω), T = 1.
  const OustaloupFilter f = OustaloupCorners(0.9, 1, 0.1, 100.0);
  const ContinuousModel model = ApproximateFractionalPlant(FractionalInertialPlant(1, 1, 0.9), {});
  const double pole = -(f.gain * f.zero_corners_rad_s[0] + f.pole_corners_rad_s[0]) / (f.gain + 1);
  EXPECT_NEAR(model.poles[0].real(), pole, 1e-10 * std::abs(pole));
  EXPECT_NEAR(model.zeros[0].real(), -f.pole_corners_rad_s[0], 1e-9);
  EXPECT_NEAR(model.state_space.d, 1.0 / (f.gain + 1.0), 1e-14);
}

TEST(ApproximateFractionalPlant, DcGainOfManyPairPlantsIsExact) {
  // For α ≥ 1 the s^⌊α⌋ factor vanishes at s = 0, so G(0) = k exactly; for α < 1 the ORA
  // gives s^α(0) ≈ K Π ω'/ω = ω_b^α, so G(0) = k/(T ω_b^α + 1).
  const OraOptions nine{.band_low_rad_s = 1e-3, .band_high_rad_s = 1e3, .pairs = 9};
  for (double alpha : {1.1, 1.5, 2.3}) {
    const StateSpace plant =
        ApproximateFractionalPlant(FractionalInertialPlant(3.0, 1.0, alpha), nine).state_space;
    EXPECT_NEAR(plant.DcGain(), 3.0, 1e-11) << alpha;
    EXPECT_NEAR(DiscretizeZeroOrderHold(plant, 0.05).DcGain(), 3.0, 1e-9) << alpha;
  }
  const StateSpace plant =
      ApproximateFractionalPlant(FractionalInertialPlant(3.0, 2.0, 0.9), nine).state_space;
  EXPECT_NEAR(plant.DcGain(), 3.0 / (2.0 * std::pow(1e-3, 0.9) + 1.0), 1e-11);
}

TEST(ApproximateFractionalPlant, TracksTheExactFractionalResponseInBand) {
  const OraOptions nine{.band_low_rad_s = 1e-3, .band_high_rad_s = 1e3, .pairs = 9};
  const FractionalTransferFunction plant = FractionalInertialPlant(1.0, 1.0, 0.9);
  const StateSpace model = ApproximateFractionalPlant(plant, nine).state_space;
  for (double w : {0.1, 0.5, 1.0, 3.0, 10.0}) {
    const Complex exact = FractionalFrequencyResponse(plant, w);
    // Against the exact response 1/((jω)^0.9 + 1), an independent formula. What bounds the
    // error: with the approximation s^0.9·(1 + ε), the relative error of the plant is
    // |ε|·|s^0.9|/|s^0.9 + 1| < |ε| (the angle of s^0.9 is 81°, so |s^0.9 + 1| > |s^0.9|), and
    // on ω ∈ [0.1, 10] ora_test bounds this nine-pair s^0.9 by 0.05 dB and 1°, so
    // |ε| < |10^(0.05/20)·e^(j·1°) − 1| = 1.84 % < 2 %. Measured worst on this grid: 0.6 %.
    EXPECT_LT(std::abs(model.FrequencyResponse(w) - exact) / std::abs(exact), 0.02) << w;
  }
}

TEST(ApproximateFractionalPlant, RejectsBadPlants) {
  auto field_of = [](const FractionalTransferFunction& plant) -> std::string {
    try {
      ApproximateFractionalPlant(plant, {});
    } catch (const InvalidArgument& error) {
      return error.field();
    }
    return "";
  };
  EXPECT_EQ(field_of({{{1.0, 2.0}}, {{1.0, 1.5}, {1.0, 0.0}}}), "plant.num");  // improper
  EXPECT_EQ(field_of({{{1.0, 0.0}}, {}}), "plant.den");
  EXPECT_EQ(field_of({{{1.0, 0.0}}, {{0.0, 1.0}}}), "plant.den");
  EXPECT_EQ(field_of({{{std::nan(""), 0.0}}, {{1.0, 1.0}}}), "plant.num[0].coefficient");
  EXPECT_EQ(field_of({{{1.0, 0.0}}, {{1.0, -0.5}}}), "plant.den[0].order");
  EXPECT_EQ(field_of({{{1.0, 0.0}}, {{1.0, HUGE_VAL}}}), "plant.den[0].order");
  auto inertial_field = [](double k, double t, double alpha) -> std::string {
    try {
      FractionalInertialPlant(k, t, alpha);
    } catch (const InvalidArgument& error) {
      return error.field();
    }
    return "";
  };
  EXPECT_EQ(inertial_field(1, 1, 0.0), "plant.alpha");
  EXPECT_EQ(inertial_field(1, 1, -0.3), "plant.alpha");
  EXPECT_EQ(inertial_field(1, 1, std::nan("")), "plant.alpha");
  EXPECT_EQ(inertial_field(1, 0, 1), "plant.time_constant");
  EXPECT_EQ(inertial_field(HUGE_VAL, 1, 1), "plant.gain");
}

}  // namespace
}  // namespace foid
