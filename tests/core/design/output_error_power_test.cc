#include "core/design/output_error_power.h"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/invalid_argument.h"

namespace foid {
namespace {

// b q⁻¹ / (1 − a q⁻¹): x(t+1) = a x + u, y = b x; impulse response b a^{t−1} (t ≥ 1).
StateSpace FirstOrder(double a, double b) {
  StateSpace system;
  system.a = Eigen::MatrixXd::Constant(1, 1, a);
  system.b = Eigen::VectorXd::Ones(1);
  system.c = Eigen::RowVectorXd::Constant(1, b);
  system.sampling_period_s = 1.0;
  return system;
}

// ρ_k = Σ_t d_t d_{t+k} of d_t = b1 a1^{t−1} − b2 a2^{t−1}, summed as geometric series:
//   ρ_k = b1² a1^k/(1−a1²) + b2² a2^k/(1−a2²) − b1 b2 (a1^k + a2^k)/(1 − a1 a2).
double Autocorrelation(double a1, double b1, double a2, double b2, int k) {
  return b1 * b1 * std::pow(a1, k) / (1 - a1 * a1) + b2 * b2 * std::pow(a2, k) / (1 - a2 * a2) -
         b1 * b2 * (std::pow(a1, k) + std::pow(a2, k)) / (1 - a1 * a2);
}

double Quadrature(double a1, double b1, double a2, double b2, const std::vector<double>& c,
                  OutputErrorPower* detail = nullptr) {
  const double lowest = std::min(1 - a1, 1 - a2);  // the slowest corner, rad/sample
  const FrequencyGrid grid = MakeFrequencyGrid(lowest, static_cast<int>(c.size()));
  const OutputErrorPower power =
      IntegrateOutputError(grid, DiscreteFrequencyResponse(FirstOrder(a1, b1), grid.omega),
                           DiscreteFrequencyResponse(FirstOrder(a2, b2), grid.omega), c);
  if (detail) *detail = power;
  return power.power;
}

// White input (Φu = c_0): Parseval, b² = c_0 Σ_t d_t² = c_0 ρ_0. Tolerance 1e-10 relative:
// GK15 on 1/10-decade panels integrates these rational functions to near rounding (the
// embedded Gauss rule's estimate is asserted below it too); a pole at 0.999 puts a corner
// at 10⁻³ rad/sample, the case a uniform grid would need 10⁵ points for.
TEST(OutputErrorPowerTest, WhiteInputMatchesParseval) {
  for (const auto& [a1, b1, a2, b2] : {std::array{0.9, 1.0, 0.5, 2.0}, std::array{0.999, 0.001, 0.99, 0.01},
                                       std::array{-0.7, 0.3, 0.2, 0.3}}) {
    const double expected = 2.5 * Autocorrelation(a1, b1, a2, b2, 0);
    OutputErrorPower detail;
    EXPECT_NEAR(Quadrature(a1, b1, a2, b2, {2.5}, &detail), expected, 1e-10 * expected)
        << a1 << " " << a2;
    EXPECT_LT(detail.error_estimate, 1e-6 * expected);
  }
}

// Coloured input: Φu = c_0 + 2 Σ c_k cos kω gives b² = c_0 ρ_0 + 2 Σ_{k≥1} c_k ρ_k (the
// time-domain form: E (Δy)² for an input of autocovariance c_k).
TEST(OutputErrorPowerTest, ColouredInputMatchesAutocorrelation) {
  const double a1 = 0.95, b1 = 0.05, a2 = 0.8, b2 = 0.2;
  const std::vector<double> c{1.0, 0.45, 0.2, -0.1};  // the identity holds for any c
  double expected = c[0] * Autocorrelation(a1, b1, a2, b2, 0);
  for (int k = 1; k < 4; ++k) expected += 2 * c[k] * Autocorrelation(a1, b1, a2, b2, k);
  EXPECT_NEAR(Quadrature(a1, b1, a2, b2, c), expected, 1e-10 * std::abs(expected));
}

// A long FIR spectrum narrows the panels (cos kω up to k = 199) and the result holds.
TEST(OutputErrorPowerTest, LongSpectrumIsResolved) {
  const double a1 = 0.6, b1 = 1.0, a2 = 0.3, b2 = 1.0;
  std::vector<double> c(200, 0.0);
  c[0] = 1.0;
  c[199] = 0.3;
  const double expected = Autocorrelation(a1, b1, a2, b2, 0) + 0.6 * Autocorrelation(a1, b1, a2, b2, 199);
  EXPECT_NEAR(Quadrature(a1, b1, a2, b2, c), expected, 1e-10 * expected);
}

// The Hessenberg evaluation against a dense complex solve (StateSpace::Evaluate), on a random
// stable 8-state system: both are backward stable, so 1e-10 relative.
TEST(OutputErrorPowerTest, HessenbergResponseMatchesDenseSolve) {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  StateSpace system;
  system.a = Eigen::MatrixXd::NullaryExpr(8, 8, [&] { return normal(rng); });
  system.a *= 0.9 / system.a.eigenvalues().cwiseAbs().maxCoeff();
  system.b = Eigen::VectorXd::NullaryExpr(8, [&] { return normal(rng); });
  system.c = Eigen::RowVectorXd::NullaryExpr(8, [&] { return normal(rng); });
  system.d = 0.3;
  system.sampling_period_s = 1.0;
  const std::vector<double> omega{0.0, 1e-4, 0.3, 1.7, 3.14159};
  const std::vector<std::complex<double>> response = DiscreteFrequencyResponse(system, omega);
  for (std::size_t i = 0; i < omega.size(); ++i) {
    const std::complex<double> dense = system.Evaluate(std::polar(1.0, omega[i]));
    EXPECT_LT(std::abs(response[i] - dense), 1e-10 * std::abs(dense)) << omega[i];
  }
}

TEST(OutputErrorPowerTest, GridRejectsBadArguments) {
  EXPECT_THROW(MakeFrequencyGrid(0.0, 20), InvalidArgument);
  EXPECT_THROW(MakeFrequencyGrid(1e-3, 0), InvalidArgument);
  const FrequencyGrid grid = MakeFrequencyGrid(1e-3, 20);
  double sum = 0;
  for (const double w : grid.kronrod) sum += w;
  EXPECT_NEAR(sum, M_PI, 1e-12);  // the weights integrate a constant over [0, π] exactly
}

}  // namespace
}  // namespace foid
