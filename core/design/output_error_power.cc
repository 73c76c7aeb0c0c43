#include "core/design/output_error_power.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>

#include "core/invalid_argument.h"

namespace foid {
namespace {

constexpr double kPi = std::numbers::pi;

// Appends the 15 Kronrod points of [low, high] (and the 7-point Gauss weights on the even
// Kronrod nodes, which are the Gauss nodes).
void AddPanel(double low, double high, FrequencyGrid& grid) {
  const auto& x = boost::math::quadrature::gauss_kronrod<double, 15>::abscissa();
  const auto& wk = boost::math::quadrature::gauss_kronrod<double, 15>::weights();
  const auto& wg = boost::math::quadrature::gauss<double, 7>::weights();
  const double centre = 0.5 * (low + high);
  const double half = 0.5 * (high - low);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double gauss = i % 2 == 0 ? wg[i / 2] : 0.0;
    for (const double sign : {-1.0, 1.0}) {
      if (i == 0 && sign > 0) break;  // the centre once
      grid.omega.push_back(centre + sign * half * x[i]);
      grid.kronrod.push_back(half * wk[i]);
      grid.gauss.push_back(half * gauss);
      grid.panel.push_back(grid.panels);
    }
  }
  ++grid.panels;
}

}  // namespace

FrequencyGrid MakeFrequencyGrid(double lowest_rad_per_sample, int fir_length) {
  Require(lowest_rad_per_sample > 0.0 && lowest_rad_per_sample < kPi, "advise.frequency",
          "the lowest frequency of interest must be in (0, π) rad/sample");
  Require(fir_length >= 1 && fir_length <= 1000, "advise.frequency",
          "the FIR length of the spectrum must be from 1 to 1000");
  FrequencyGrid grid;
  const double first = lowest_rad_per_sample / 1000.0;
  const double widest = std::min(0.05, kPi / (2.0 * fir_length));
  const double ratio = std::pow(10.0, 0.1);
  AddPanel(0.0, first, grid);
  for (double low = first; low < kPi;) {
    const double high = std::min({low * ratio, low + widest, kPi});
    AddPanel(low, high, grid);
    low = high;
  }
  return grid;
}

std::vector<std::complex<double>> DiscreteFrequencyResponse(const StateSpace& discrete,
                                                            const std::vector<double>& omega) {
  using Complex = std::complex<double>;
  const Eigen::Index n = discrete.a.rows();
  std::vector<Complex> out(omega.size(), Complex(discrete.d, 0.0));
  if (n == 0) return out;
  const Eigen::HessenbergDecomposition<Eigen::MatrixXd> hessenberg(discrete.a);
  const Eigen::MatrixXd h = hessenberg.matrixH();
  const Eigen::MatrixXd q = hessenberg.matrixQ();
  const Eigen::VectorXd qb = q.transpose() * discrete.b;
  const Eigen::RowVectorXd cq = discrete.c * q;
  Eigen::MatrixXcd m(n, n);
  Eigen::VectorXcd x(n);
  for (std::size_t p = 0; p < omega.size(); ++p) {
    const Complex z = std::polar(1.0, omega[p]);
    m = -h.cast<Complex>();
    m.diagonal().array() += z;
    x = qb.cast<Complex>();
    // Gaussian elimination of the one subdiagonal, pivoting between the two rows it touches.
    for (Eigen::Index k = 0; k + 1 < n; ++k) {
      if (std::abs(m(k + 1, k)) > std::abs(m(k, k))) {
        m.row(k).segment(k, n - k).swap(m.row(k + 1).segment(k, n - k));
        std::swap(x(k), x(k + 1));
      }
      if (m(k + 1, k) == Complex(0.0)) continue;
      const Complex factor = m(k + 1, k) / m(k, k);
      m.row(k + 1).segment(k, n - k) -= factor * m.row(k).segment(k, n - k);
      x(k + 1) -= factor * x(k);
    }
    for (Eigen::Index k = n - 1; k >= 0; --k) {
      Complex sum = x(k);
      for (Eigen::Index j = k + 1; j < n; ++j) sum -= m(k, j) * x(j);
      x(k) = sum / m(k, k);
    }
    out[p] += (cq.cast<Complex>() * x)(0);
  }
  return out;
}

double FirSpectrum(const std::vector<double>& c, double omega) {
  double value = c.empty() ? 0.0 : c[0];
  for (std::size_t k = 1; k < c.size(); ++k) value += 2.0 * c[k] * std::cos(static_cast<double>(k) * omega);
  return value;
}

std::vector<double> SpectrumOnGrid(const FrequencyGrid& grid, const std::vector<double>& c) {
  std::vector<double> out(grid.omega.size());
  for (std::size_t p = 0; p < out.size(); ++p) out[p] = FirSpectrum(c, grid.omega[p]);
  return out;
}

OutputErrorPower IntegrateOutputError(const FrequencyGrid& grid,
                                      const std::vector<std::complex<double>>& response_a,
                                      const std::vector<std::complex<double>>& response_b,
                                      const std::vector<double>& c) {
  return IntegrateOutputErrorOnGrid(grid, response_a, response_b, SpectrumOnGrid(grid, c));
}

OutputErrorPower IntegrateOutputErrorOnGrid(const FrequencyGrid& grid,
                                            const std::vector<std::complex<double>>& response_a,
                                            const std::vector<std::complex<double>>& response_b,
                                            const std::vector<double>& spectrum_on_grid) {
  Require(response_a.size() == grid.omega.size() && response_b.size() == grid.omega.size() &&
              spectrum_on_grid.size() == grid.omega.size(),
          "advise.frequency", "the responses and Φu must be evaluated on the grid's points");
  std::vector<double> kronrod(grid.panels, 0.0);
  std::vector<double> gauss(grid.panels, 0.0);
  for (std::size_t p = 0; p < grid.omega.size(); ++p) {
    // (1/2π)∫_{−π}^{π} = (1/π)∫_0^π: |ΔG|² and Φu are even in ω for real systems.
    const double f = std::norm(response_a[p] - response_b[p]) * spectrum_on_grid[p] / kPi;
    kronrod[grid.panel[p]] += grid.kronrod[p] * f;
    gauss[grid.panel[p]] += grid.gauss[p] * f;
  }
  OutputErrorPower out;
  for (int i = 0; i < grid.panels; ++i) {
    out.power += kronrod[i];
    out.error_estimate += std::abs(kronrod[i] - gauss[i]);
  }
  return out;
}

}  // namespace foid
