#include "core/simulation/fractional_step_response.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/invalid_argument.h"

namespace foid {
namespace {

// Largest |y_GL(kh) − y(kh)| over 0 < kh ≤ horizon.
template <typename Exact>
double MaxError(const FractionalTransferFunction& plant, double h, double horizon, Exact exact) {
  const int steps = static_cast<int>(std::lround(horizon / h));
  const std::vector<double> y = FractionalStepResponse(plant, h, steps);
  double error = 0.0;
  for (int k = 1; k <= steps; ++k) error = std::max(error, std::abs(y[k] - exact(k * h)));
  return error;
}

// α = 1: the scheme is backward Euler on y' = 1 − y, whose step response is 1 − e^{−t}.
TEST(FractionalStepResponse, IntegerOrderMatchesTheExponentialToFirstOrder) {
  const FractionalTransferFunction plant = FractionalInertialPlant(1.0, 1.0, 1.0);
  const auto exact = [](double t) { return 1.0 - std::exp(-t); };
  const double coarse = MaxError(plant, 0.01, 5.0, exact);
  const double fine = MaxError(plant, 0.005, 5.0, exact);
  // Backward Euler's global error on this problem is (h/2)·t·e^{−t} + O(h²), largest at
  // t = 1: h/(2e) = 1.84e-3 at h = 0.01 (measured 1.83e-3); the bound leaves a factor 1.5.
  EXPECT_LT(coarse, 1.5 * 0.01 / (2.0 * std::exp(1.0)));
  EXPECT_NEAR(coarse / fine, 2.0, 0.1);  // first order: halving h halves the error
}

// α = 1/2, G = 1/(s^½ + 1): y(t) = 1 − E_½(−√t) = 1 − e^t erfc(√t) (Podlubny 1999, eq. 1.68:
// E_½(−z) = e^{z²} erfc(z)), an oracle independent of the scheme.
TEST(FractionalStepResponse, HalfOrderMatchesTheMittagLefflerClosedForm) {
  const FractionalTransferFunction plant = FractionalInertialPlant(1.0, 1.0, 0.5);
  const auto exact = [](double t) { return 1.0 - std::exp(t) * std::erfc(std::sqrt(t)); };
  const double coarse = MaxError(plant, 0.002, 3.0, exact);
  const double fine = MaxError(plant, 0.001, 3.0, exact);
  // Near t = 0, y ~ 2√(t/π) is not smooth, so there the error falls only as √h: measured
  // 5.7e-3 at h = 2e-3 and 4.1e-3 at h = 1e-3 (a ratio of √2).
  EXPECT_LT(fine, 5e-3);
  EXPECT_NEAR(coarse / fine, std::sqrt(2.0), 0.15);
}

// Gain and time constant scale as they must: k/(T s^α + 1) at T = 2 is the T = 1 response
// at t/T^{1/α}, times k.
TEST(FractionalStepResponse, GainAndTimeConstantScaleTheResponse) {
  const double alpha = 0.9, h = 0.01;
  const std::vector<double> unit = FractionalStepResponse(FractionalInertialPlant(1.0, 1.0, alpha), h, 400);
  const double stretch = std::pow(2.0, 1.0 / alpha);
  const std::vector<double> scaled =
      FractionalStepResponse(FractionalInertialPlant(3.0, 2.0, alpha), h * stretch, 400);
  for (int k = 0; k <= 400; k += 50) EXPECT_NEAR(scaled[k], 3.0 * unit[k], 1e-12 * 3.0) << k;
}

TEST(FractionalStepResponse, RejectsABadGrid) {
  const FractionalTransferFunction plant = FractionalInertialPlant(1.0, 1.0, 0.9);
  EXPECT_THROW(FractionalStepResponse(plant, 0.0, 10), InvalidArgument);
  EXPECT_THROW(FractionalStepResponse(plant, 0.01, 0), InvalidArgument);
  EXPECT_THROW(FractionalStepResponse(plant, 0.01, 100001), InvalidArgument);
}

}  // namespace
}  // namespace foid
