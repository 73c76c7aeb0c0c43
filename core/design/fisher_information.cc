#include "core/design/fisher_information.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <string>
#include <utility>

#include <Eigen/Eigenvalues>

#include "core/invalid_argument.h"
#include "core/model/polynomial.h"
#include "core/invariant.h"

namespace foid {
namespace {

// A zero this close to the unit circle makes 1/|G0|² non-integrable.
constexpr double kUnitCircleTolerance = 1e-9;

// Roots in z of c_0 + c_1 z⁻¹ + … + c_n z⁻ⁿ (c_0 ≠ 0), i.e. of c_0 zⁿ + … + c_n.
std::vector<std::complex<double>> RootsOfLagPolynomial(const std::vector<double>& c) {
  const int n = static_cast<int>(c.size()) - 1;
  if (n <= 0) return {};
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j) companion(0, j) = -c[j + 1] / c[0];
  for (int i = 1; i < n; ++i) companion(i, i - 1) = 1.0;
  return SortedEigenvalues(companion);
}

double MaxRootMagnitude(const std::vector<double>& c) {
  double largest = 0.0;
  for (const std::complex<double>& root : RootsOfLagPolynomial(c)) {
    largest = std::max(largest, std::abs(root));
  }
  return largest;
}

// Schur–Cohn (Levinson step-down) test of a monic lag polynomial: all roots lie strictly
// inside the unit circle iff every reflection coefficient has magnitude < 1. Unlike
// eigenvalues, it decides repeated roots on the circle (e.g. (1 − q⁻¹)²) without rounding.
bool IsSchurStable(std::vector<double> a) {
  for (int n = static_cast<int>(a.size()) - 1; n >= 1; --n) {
    const double reflection = a[n];
    if (!(std::abs(reflection) < 1.0)) return false;
    std::vector<double> lower(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      lower[i] = (a[i] - reflection * a[n - i]) / (1.0 - reflection * reflection);
    }
    a = std::move(lower);
  }
  return true;
}

void ValidateModelAndFree(const DiscreteOeModel& model, const std::vector<int>& free) {
  Require(!model.b.empty(), "model.b", "must have at least one coefficient");
  for (double coefficient : model.b) RequireFinite(coefficient, "model.b");
  Require(!model.f.empty() && model.f[0] == 1.0, "model.f", "must be monic (f[0] = 1)");
  for (double coefficient : model.f) RequireFinite(coefficient, "model.f");
  Require(model.delay >= 0, "model.delay",
          "must be >= 0 (got " + std::to_string(model.delay) + ")");
  Require(IsSchurStable(model.f), "model.f",
          "must be stable: all roots inside the unit circle (largest magnitude " +
              FormatValue(MaxRootMagnitude(model.f)) + ")");
  Require(!free.empty(), "model.free", "must name at least one parameter");
  const int parameters = model.parameters();
  for (std::size_t i = 0; i < free.size(); ++i) {
    Require(free[i] >= 0 && free[i] < parameters, "model.free",
            "indices must lie in 0.." + std::to_string(parameters - 1) + " (got " +
                std::to_string(free[i]) + ")");
    Require(std::find(free.begin(), free.begin() + static_cast<std::ptrdiff_t>(i), free[i]) ==
                free.begin() + static_cast<std::ptrdiff_t>(i),
            "model.free", "indices must be distinct (" + std::to_string(free[i]) + " repeats)");
  }
}

// The cascade w = u/P, v = q^{−delay} B/F w with outputs w(t − delay − i) for b_i and
// −v(t − i) for f_i. Lagged copies of w and v as states avoid expanding P·F or F², whose
// coefficients lose accuracy for high orders. Each signal is a row over [x; u].
VectorFilterRealization CascadeRealization(const std::vector<double>& prefilter,
                                           const DiscreteOeModel& model, int delay,
                                           const std::vector<int>& free) {
  const int nb = model.numerator_terms();
  const int nf = model.denominator_order();
  const int np = static_cast<int>(prefilter.size()) - 1;
  const int w_lags = std::max({np, delay + nb - 1, 1});
  const int v_lags = std::max(nf, 1);
  const int n = w_lags + v_lags;
  const auto unit = [n](int index) {
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(n + 1);
    row(index) = 1.0;
    return row;
  };
  const auto w_lag = [&](int lag) { return unit(lag - 1); };          // lag ≥ 1
  const auto v_lag = [&](int lag) { return unit(w_lags + lag - 1); };  // lag ≥ 1

  Eigen::RowVectorXd w_now = unit(n) / prefilter[0];
  for (int j = 1; j <= np; ++j) w_now -= (prefilter[j] / prefilter[0]) * w_lag(j);
  const auto w_delayed = [&](int lag) { return lag == 0 ? w_now : w_lag(lag); };
  Eigen::RowVectorXd v_now = Eigen::RowVectorXd::Zero(n + 1);
  for (int i = 0; i < nb; ++i) v_now += model.b[i] * w_delayed(delay + i);
  for (int j = 1; j <= nf; ++j) v_now -= model.f[j] * v_lag(j);

  Eigen::MatrixXd next(n, n + 1);
  next.row(0) = w_now;
  for (int k = 2; k <= w_lags; ++k) next.row(k - 1) = w_lag(k - 1);
  next.row(w_lags) = v_now;
  for (int k = 2; k <= v_lags; ++k) next.row(w_lags + k - 1) = v_lag(k - 1);

  const int p = static_cast<int>(free.size());
  Eigen::MatrixXd output(p, n + 1);
  for (int r = 0; r < p; ++r) {
    output.row(r) = free[r] < nb ? w_delayed(delay + free[r])
                                 : Eigen::RowVectorXd(-v_lag(free[r] - nb + 1));
  }
  return {next.leftCols(n), next.col(n), output.leftCols(n), output.col(n)};
}

// P = A P Aᵀ + Q for a stable A, by Bartels–Stewart on the complex Schur form A = U T Uᴴ
// (backward stable; Kronecker vectorization would cost O(n⁶)). P̃ = Uᴴ P U satisfies
// P̃ = T P̃ Tᴴ + Q̃, so column j, taken from the last, solves the upper-triangular system
//   (I − conj(T_jj) T) P̃_j = Q̃_j + T Σ_{l>j} conj(T_jl) P̃_l.
Eigen::MatrixXd SolveDiscreteLyapunov(const Eigen::MatrixXd& a, const Eigen::MatrixXd& q) {
  const int n = static_cast<int>(a.rows());
  const Eigen::ComplexSchur<Eigen::MatrixXd> schur(a);
  FOID_INVARIANT(schur.info() == Eigen::Success);  // QR on a finite matrix
  const Eigen::MatrixXcd& u = schur.matrixU();
  const Eigen::MatrixXcd& t = schur.matrixT();
  const Eigen::MatrixXcd q_tilde = u.adjoint() * q * u;
  Eigen::MatrixXcd p_tilde = Eigen::MatrixXcd::Zero(n, n);
  for (int j = n - 1; j >= 0; --j) {
    Eigen::VectorXcd later = Eigen::VectorXcd::Zero(n);
    for (int l = j + 1; l < n; ++l) later += std::conj(t(j, l)) * p_tilde.col(l);
    const Eigen::VectorXcd rhs = q_tilde.col(j) + t * later;
    const Eigen::MatrixXcd lhs = Eigen::MatrixXcd::Identity(n, n) - std::conj(t(j, j)) * t;
    p_tilde.col(j) = lhs.triangularView<Eigen::Upper>().solve(rhs);
  }
  const Eigen::MatrixXd p = (u * p_tilde * u.adjoint()).real();
  return 0.5 * (p + p.transpose());
}

// R_0 … R_{lags−1}, R_k = Σ_t γ_{t+k} γ_tᵀ, in closed form from the Lyapunov solution.
std::vector<Eigen::MatrixXd> Autocovariances(const VectorFilterRealization& filter, int lags) {
  const Eigen::MatrixXd p = SolveDiscreteLyapunov(filter.a, filter.b * filter.b.transpose());
  std::vector<Eigen::MatrixXd> r;
  r.reserve(static_cast<std::size_t>(lags));
  const Eigen::MatrixXd r0 = filter.c * p * filter.c.transpose() + filter.d * filter.d.transpose();
  r.push_back(0.5 * (r0 + r0.transpose()));
  Eigen::MatrixXd propagated =
      filter.a * p * filter.c.transpose() + filter.b * filter.d.transpose();
  for (int k = 1; k < lags; ++k) {
    r.push_back(filter.c * propagated);
    propagated = filter.a * propagated;
  }
  return r;
}

// B with leading zeros dropped and the zeros outside the unit circle reflected to 1/z̄,
// scaled by |z| each so that |B̃(e^{jω})| = |B(e^{jω})|.
std::vector<double> MinimumPhaseNumerator(const std::vector<double>& b) {
  const auto first = std::find_if(b.begin(), b.end(), [](double x) { return x != 0.0; });
  Require(first != b.end(), "design.application.criterion",
          "relative-frequency-error needs a nonzero numerator B (1/|G0|² is undefined)");
  const std::vector<double> trimmed(first, b.end());
  std::vector<std::complex<double>> roots = RootsOfLagPolynomial(trimmed);
  double gain = trimmed[0];
  bool reflected = false;
  for (std::complex<double>& root : roots) {
    const double magnitude = std::abs(root);
    Require(std::abs(magnitude - 1.0) > kUnitCircleTolerance, "design.application.criterion",
            "relative-frequency-error needs B without zeros on the unit circle (zero of "
            "magnitude " + FormatValue(magnitude) + ")");
    if (magnitude > 1.0) {
      root = 1.0 / std::conj(root);
      gain *= magnitude;
      reflected = true;
    }
  }
  // Without reflection keep the given coefficients: rebuilding them from roots only loses digits.
  if (!reflected) return trimmed;
  std::vector<double> result = PolynomialFromRoots(roots);
  for (double& coefficient : result) coefficient *= gain;
  return result;
}

}  // namespace

VectorFilterRealization OeGradientFilter(const DiscreteOeModel& model,
                                         const std::vector<int>& free) {
  ValidateModelAndFree(model, free);
  return CascadeRealization(model.f, model, model.delay, free);
}

FisherInformationBasis ComputeFisherInformationBasis(const DiscreteOeModel& model,
                                                     const std::vector<int>& free,
                                                     double noise_variance, int fir_length) {
  Require(std::isfinite(noise_variance) && noise_variance > 0.0, "noise_variance",
          "must be a finite number > 0 (got " + FormatValue(noise_variance) + ")");
  Require(fir_length >= 2 && fir_length <= 1000, "design.fir_length",
          "must lie in 2..1000 (got " + std::to_string(fir_length) + ")");
  const std::vector<Eigen::MatrixXd> r = Autocovariances(OeGradientFilter(model, free), fir_length);
  FisherInformationBasis basis;
  basis.noise_variance = noise_variance;
  basis.free = free;
  basis.terms.reserve(r.size());
  basis.terms.push_back(r[0] / noise_variance);
  for (std::size_t k = 1; k < r.size(); ++k) {
    basis.terms.push_back((r[k] + r[k].transpose()) / noise_variance);
  }
  return basis;
}

Eigen::MatrixXd FisherInformation(const FisherInformationBasis& basis,
                                  const std::vector<double>& c) {
  Require(c.size() == basis.terms.size(), "design.spectrum",
          "needs one coefficient per basis term (" + std::to_string(basis.terms.size()) +
              "), got " + std::to_string(c.size()));
  for (double coefficient : c) RequireFinite(coefficient, "design.spectrum");
  const int p = static_cast<int>(basis.free.size());
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(p, p);
  for (std::size_t k = 0; k < c.size(); ++k) m += c[k] * basis.terms[k];
  return m;
}

Eigen::MatrixXd ApplicationHessian(const DiscreteOeModel& model, const std::vector<int>& free,
                                   ApplicationCriterion criterion) {
  ValidateModelAndFree(model, free);
  switch (criterion) {
    case ApplicationCriterion::kFrequencyError:
      return 2.0 * Autocovariances(CascadeRealization(model.f, model, model.delay, free), 1)[0];
    case ApplicationCriterion::kRelativeFrequencyError: {
      // H F_θ with H = q^{nk} F/B̃: the common advance q^{nk} drops out of F F*, so the
      // cascade runs with delay 0 and prefilter B̃ (stable because minimum phase).
      const std::vector<double> prefilter = MinimumPhaseNumerator(model.b);
      return 2.0 * Autocovariances(CascadeRealization(prefilter, model, 0, free), 1)[0];
    }
  }
  FOID_UNREACHABLE("an ApplicationCriterion outside the enum");
}

}  // namespace foid
