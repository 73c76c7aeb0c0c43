#include "core/simulation/input_realization.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <Eigen/Dense>

#include "core/invalid_argument.h"
#include "core/sample_limit.h"
#include "core/simulation/white_noise.h"

namespace foid {
namespace {

// Φu may dip this far below zero (relative to c_0) and still count as non-negative: an
// SDP solver returns c with Φu ≥ 0 only to its own tolerance.
constexpr double kNegativeSpectrumTolerance = 1e-9;
// Wilson's iteration stops after this many steps without a new best residual. Near a zero
// on the circle the residual still falls at every step until rounding takes over, so a
// stall means the floor is reached; a few extra steps let a wandering iterate recover.
constexpr int kStallSteps = 6;
constexpr int kMaxWilsonSteps = 300;

struct Extremum {
  double omega_rad_per_sample;
  double value;
};

void RequireValidCoefficients(const std::vector<double>& c) {
  Require(!c.empty(), "spectrum.c", "must hold at least c_0");
  for (double value : c) RequireFinite(value, "spectrum.c");
}

// max_ω sign·Φu(ω) over [0, π]. Golden section rather than Newton on Φu': it needs no
// derivative, cannot leave its bracket, and at a maximum the value is insensitive to the
// √eps error in the abscissa, so it is exact to rounding.
Extremum LocateExtremum(const std::vector<double>& c, double sign) {
  const std::size_t grid_points = 8 * c.size() + 64;
  const double step = std::numbers::pi / static_cast<double>(grid_points - 1);
  std::vector<double> grid(grid_points);
  for (std::size_t i = 0; i < grid_points; ++i) {
    grid[i] = sign * SpectrumAt(c, step * static_cast<double>(i));
  }
  auto f = [&](double omega) { return sign * SpectrumAt(c, omega); };
  Extremum best{0.0, grid[0]};
  for (std::size_t i = 0; i < grid_points; ++i) {
    const bool left_ok = i == 0 || grid[i] >= grid[i - 1];
    const bool right_ok = i + 1 == grid_points || grid[i] >= grid[i + 1];
    if (!left_ok || !right_ok) continue;
    // The true peak lies within one cell of a grid maximum.
    double lo = step * static_cast<double>(i == 0 ? 0 : i - 1);
    double hi = std::min(std::numbers::pi, step * static_cast<double>(i + 1));
    const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
    double x1 = hi - ratio * (hi - lo);
    double x2 = lo + ratio * (hi - lo);
    double f1 = f(x1);
    double f2 = f(x2);
    for (int iteration = 0; iteration < 80 && hi - lo > 1e-13; ++iteration) {
      if (f1 < f2) {
        lo = x1, x1 = x2, f1 = f2;
        x2 = lo + ratio * (hi - lo), f2 = f(x2);
      } else {
        hi = x2, x2 = x1, f2 = f1;
        x1 = hi - ratio * (hi - lo), f1 = f(x1);
      }
    }
    // The grid point itself may beat the interior (a peak at ω = 0 or π).
    for (const Extremum& candidate :
         {Extremum{step * static_cast<double>(i), grid[i]}, Extremum{x1, f1}, Extremum{x2, f2}}) {
      if (candidate.value > best.value) best = candidate;
    }
  }
  return {best.omega_rad_per_sample, sign * best.value};
}

// r_k(h) = Σ_t h_t h_{t+k}: the autocovariance a filter h produces from unit white noise.
Eigen::VectorXd Autocovariance(const Eigen::VectorXd& h) {
  const Eigen::Index m = h.size();
  Eigen::VectorXd r(m);
  for (Eigen::Index k = 0; k < m; ++k) r(k) = h.head(m - k).dot(h.tail(m - k));
  return r;
}

// Wilson's Newton iteration for r(h) = c, from the minimum-phase h = (√c_0, 0, …, 0). It
// returns the iterate of smallest residual max_k |r_k(h) − c_k|.
Eigen::VectorXd WilsonIteration(const Eigen::VectorXd& c) {
  const Eigen::Index m = c.size();
  Eigen::VectorXd h = Eigen::VectorXd::Zero(m);
  h(0) = std::sqrt(c(0));
  Eigen::VectorXd best = h;
  double best_residual = (Autocovariance(h) - c).cwiseAbs().maxCoeff();
  Eigen::MatrixXd jacobian(m, m);
  int stalled = 0;
  for (int step = 0; step < kMaxWilsonSteps && stalled < kStallSteps; ++step) {
    for (Eigen::Index k = 0; k < m; ++k) {
      for (Eigen::Index j = 0; j < m; ++j) {
        jacobian(k, j) = (j >= k ? h(j - k) : 0.0) + (j + k < m ? h(j + k) : 0.0);
      }
    }
    // r is quadratic, so J(h) h = 2 r(h) and the Newton step h⁺ = h − J⁻¹(r − c) is the
    // solution of J(h) h⁺ = c + r(h). Column-pivoted QR because near a zero on the circle
    // J approaches singularity and a partial-pivoting LU loses more digits.
    h = jacobian.colPivHouseholderQr().solve(c + Autocovariance(h));
    const double residual = (Autocovariance(h) - c).cwiseAbs().maxCoeff();
    if (!std::isfinite(residual)) break;
    if (residual < best_residual) {
      best = h, best_residual = residual, stalled = 0;
    } else {
      ++stalled;
    }
    if (best_residual <= 1e-15 * c(0)) break;  // at rounding level already
  }
  return best;
}

}  // namespace

double SpectrumAt(const std::vector<double>& c, double omega_rad_per_sample) {
  if (c.empty()) return 0.0;
  // cos(kω) evaluated directly rather than by a Chebyshev recurrence: the recurrence
  // amplifies rounding near ω = 0 and π, exactly where designed spectra tend to vanish.
  double sum = 0.0;
  for (std::size_t k = c.size() - 1; k >= 1; --k) {
    sum += c[k] * std::cos(static_cast<double>(k) * omega_rad_per_sample);
  }
  return c[0] + 2.0 * sum;
}

double SpectrumMaximum(const std::vector<double>& c) {
  RequireValidCoefficients(c);
  return LocateExtremum(c, 1.0).value;
}

double SpectrumMinimum(const std::vector<double>& c) {
  RequireValidCoefficients(c);
  return LocateExtremum(c, -1.0).value;
}

// Why Wilson's Newton iteration rather than the alternatives:
// - Root selection splits each double zero on the circle into a pair √eps apart, and
//   picking "the inside half" becomes a coin toss that can break conjugate symmetry.
// - Bauer's Toeplitz-Cholesky and Riccati fixed-point iterations converge like 1/n or
//   geometrically with rate → 1 when Φu touches zero: thousands of steps for 1e−6.
// - A Schur solution of the DARE must order eigenvalues that sit on the circle in
//   Jordan pairs, again only √eps accurate, and needs a QZ with reordering.
// - The cepstral method needs a huge FFT to resolve log Φu near its zeros and truncates
//   an IIR factor.
// Newton on r(h) = c converges quadratically for Φu > 0 and still linearly at simple zeros
// of H on the circle (the Jacobian is singular only at the limit), every iterate stays
// minimum phase (Wilson 1969), and one step costs one m×m solve.
std::vector<double> SpectralFactor(const std::vector<double>& c) {
  RequireValidCoefficients(c);
  const double power = c[0];
  Require(power > 0.0, "spectrum.c", "c_0 (the input power) must be > 0 (got " +
                                         FormatValue(power) + ")");
  const Extremum minimum = LocateExtremum(c, -1.0);
  Require(minimum.value >= -kNegativeSpectrumTolerance * power, "spectrum.c",
          "the spectrum is negative at ω = " + FormatValue(minimum.omega_rad_per_sample) +
              " rad/sample (Φu = " + FormatValue(minimum.value) + ", c_0 = " +
              FormatValue(power) + ")");

  // Factored as c / c_0 and rescaled by √c_0 after: the iteration is scale-invariant, and
  // this keeps r(h) + c from overflowing for c_0 near the top of the double range.
  const Eigen::VectorXd target =
      Eigen::Map<const Eigen::VectorXd>(c.data(), static_cast<Eigen::Index>(c.size())) / power;
  Eigen::VectorXd best;
  double best_residual = std::numeric_limits<double>::infinity();
  // Where H has a multiple zero on the circle (Φu vanishes to order 4 or more, e.g.
  // c from h = (1, 2, 1)) the Jacobian is so near singular that Newton stalls at a
  // residual of ~√eps·c_0 and then wanders. Factoring Φu + ε·c_0 instead, which is strictly
  // positive, converges to rounding and misses c by only ε·c_0 (measured: 1e−12 against
  // 1e−8 unregularized). Larger ε are the fallback for spectra that dip below zero within
  // the tolerance; ε = 2e−9 lifts even the deepest admitted dip above zero.
  for (double epsilon : {0.0, 1e-12, 1e-10, 2e-9}) {
    if (best_residual <= std::max(epsilon, 1e-14)) break;  // ε·c_0 is its error already
    Eigen::VectorXd regularized = target;
    regularized(0) += epsilon;
    const Eigen::VectorXd h = WilsonIteration(regularized);
    const double residual = (Autocovariance(h) - target).cwiseAbs().maxCoeff();
    if (residual < best_residual) best = h, best_residual = residual;
  }
  best *= std::sqrt(power);
  return std::vector<double>(best.data(), best.data() + best.size());
}

RealizedInput RealizeInput(const std::vector<double>& c, std::size_t samples,
                           std::uint64_t seed) {
  Require(samples >= 1 && samples <= kMaxSignalSamples, "samples",
          "must be in 1..10^7 (got " + std::to_string(samples) + ")");
  return RealizeInputFromFactor(SpectralFactor(c), samples, seed);
}

RealizedInput RealizeInputFromFactor(const std::vector<double>& filter, std::size_t samples,
                                     std::uint64_t seed) {
  Require(samples >= 1 && samples <= kMaxSignalSamples, "samples",
          "must be in 1..10^7 (got " + std::to_string(samples) + ")");
  Require(!filter.empty(), "spectrum.filter", "must hold at least h_0");
  RealizedInput input;
  input.filter = filter;
  const std::size_t m = input.filter.size();
  // e[t + m − 1] is the noise at time t; the leading m − 1 samples fill the filter memory.
  const std::vector<double> noise = WhiteGaussianNoise(samples + m - 1, 1.0, seed);
  input.u.resize(samples);
  double sum_of_squares = 0.0;
  for (std::size_t t = 0; t < samples; ++t) {
    double value = 0.0;
    for (std::size_t i = 0; i < m; ++i) value += input.filter[i] * noise[t + m - 1 - i];
    input.u[t] = value;
    sum_of_squares += value * value;
    input.max_instantaneous_power = std::max(input.max_instantaneous_power, value * value);
  }
  input.sample_power = sum_of_squares / static_cast<double>(samples);
  return input;
}

}  // namespace foid
