#include "core/identification/oe_initialization.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numeric>
#include <string>

#include "core/identification/sample_vector.h"
#include "core/invalid_argument.h"
#include "core/identification/oe_predictor.h"
#include "core/model/polynomial.h"

namespace foid {
namespace {

constexpr int kMaximumNumeratorTerms = 100;
constexpr int kMaximumDenominatorOrder = 100;
constexpr int kMaximumDelay = 10'000;
constexpr int kMaximumInstrumentalPasses = 10;
constexpr double kInstrumentalTolerance = 1e-8;
// Where a root on the unit circle is put: inside, with a margin that keeps 1/F's impulse
// response decaying within a few hundred samples.
constexpr double kUnitCircleRadius = 0.99;

int FirstRow(const OeStructure& structure) {
  return std::max(structure.nf, structure.nk + structure.nb - 1);
}

// The regressors φ(t) = [u(t−nk) … u(t−nk−nb+1), −y(t−1) … −y(t−nf)] for t = t0 … N−1, in
// the order of θ = [b…, f…].
Eigen::MatrixXd Regressors(const OeStructure& structure, const Eigen::VectorXd& input,
                           const Eigen::VectorXd& output) {
  const Eigen::Index first = FirstRow(structure);
  const Eigen::Index rows = input.size() - first;
  Eigen::MatrixXd phi(rows, structure.nb + structure.nf);
  for (int i = 0; i < structure.nb; ++i)
    phi.col(i) = input.segment(first - structure.nk - i, rows);
  for (int i = 1; i <= structure.nf; ++i)
    phi.col(structure.nb + i - 1) = -output.segment(first - i, rows);
  return phi;
}

DiscreteOeModel ModelFromTheta(const OeStructure& structure, const Eigen::VectorXd& theta,
                               double sampling_period_s) {
  DiscreteOeModel model;
  model.b.assign(theta.data(), theta.data() + structure.nb);
  model.f.assign(1, 1.0);
  model.f.insert(model.f.end(), theta.data() + structure.nb, theta.data() + theta.size());
  model.delay = structure.nk;
  model.sampling_period_s = sampling_period_s;
  return model;
}

// Reflects the roots of F(z) = z^nf + f_1 z^{nf−1} + … that are not strictly inside the
// unit circle: z → 1/z̄ (|z| = 1 → 0.99 z). Returns whether anything changed.
bool ReflectIntoUnitDisc(std::vector<double>& f) {
  if (IsStableDenominator(f)) return false;
  const int order = static_cast<int>(f.size()) - 1;
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(order, order);
  for (int i = 0; i < order; ++i) companion(0, i) = -f[i + 1];
  for (int i = 1; i < order; ++i) companion(i, i - 1) = 1.0;
  std::vector<std::complex<double>> roots = SortedEigenvalues(companion);
  for (std::complex<double>& root : roots) {
    const double magnitude = std::abs(root);
    if (magnitude >= 1.0) {
      root = magnitude > 1.0 / kUnitCircleRadius ? 1.0 / std::conj(root)
                                                 : root * (kUnitCircleRadius / magnitude);
    }
  }
  f = PolynomialFromRoots(roots);
  return true;
}

double OutputErrorLoss(const DiscreteOeModel& model, const Eigen::VectorXd& input,
                       const Eigen::VectorXd& output) {
  const Eigen::VectorXd residual = output - PredictOutputError(model, input).output;
  return residual.squaredNorm() / (2.0 * static_cast<double>(output.size()));
}

// One SRIV pass from `current`: prefilter by 1/F, instruments from the noise-free output.
Eigen::VectorXd InstrumentalStep(const OeStructure& structure, const DiscreteOeModel& current,
                                 const Eigen::VectorXd& input, const Eigen::VectorXd& output) {
  const Eigen::VectorXd noise_free = PredictOutputError(current, input).output;
  const Eigen::VectorXd input_filtered = FilterByInverseDenominator(current.f, input);
  const Eigen::VectorXd output_filtered = FilterByInverseDenominator(current.f, output);
  const Eigen::VectorXd noise_free_filtered = FilterByInverseDenominator(current.f, noise_free);
  const Eigen::MatrixXd phi = Regressors(structure, input_filtered, output_filtered);
  const Eigen::MatrixXd zeta = Regressors(structure, input_filtered, noise_free_filtered);
  const Eigen::Index first = FirstRow(structure);
  const Eigen::VectorXd target = output_filtered.tail(output_filtered.size() - first);
  // Σ ζ φᵀ is square but not symmetric; column-pivoted QR copes with near-singularity.
  return (zeta.transpose() * phi).colPivHouseholderQr().solve(zeta.transpose() * target);
}

}  // namespace

void ValidateOeStructure(const OeStructure& structure, std::size_t samples) {
  Require(structure.nb >= 1 && structure.nb <= kMaximumNumeratorTerms, "model.structure.nb",
          "must be from 1 to 100 numerator coefficients (got " + std::to_string(structure.nb) + ")");
  Require(structure.nf >= 0 && structure.nf <= kMaximumDenominatorOrder, "model.structure.nf",
          "must be from 0 to 100 denominator coefficients (got " + std::to_string(structure.nf) + ")");
  Require(structure.nk >= 0 && structure.nk <= kMaximumDelay, "model.structure.nk",
          "must be a delay from 0 to 10000 samples (got " + std::to_string(structure.nk) + ")");
  const long parameters = structure.nb + structure.nf;
  const long rows = static_cast<long>(samples) - FirstRow(structure);
  Require(rows >= 2 * parameters, "model.structure",
          "needs at least 2 (nb + nf) = " + std::to_string(2 * parameters) +
              " regression rows, but " + std::to_string(samples) + " samples leave " +
              std::to_string(std::max(0L, rows)) + " after max(nf, nk + nb - 1) = " +
              std::to_string(FirstRow(structure)) + " start-up samples");
}

OeInitialization InitializeOutputError(const std::vector<double>& input,
                                       const std::vector<double>& output,
                                       const OeStructure& structure, double sampling_period_s) {
  const Eigen::VectorXd u = ToEigen(input);
  const Eigen::VectorXd y = ToEigen(output);
  const Eigen::Index first = FirstRow(structure);
  const Eigen::VectorXd least_squares = Regressors(structure, u, y)
                                            .completeOrthogonalDecomposition()
                                            .solve(y.tail(y.size() - first));
  OeInitialization out;
  out.arx = ModelFromTheta(structure, least_squares, sampling_period_s);
  out.stabilized = ReflectIntoUnitDisc(out.arx.f);
  out.arx_loss = OutputErrorLoss(out.arx, u, y);
  out.instrumental = out.arx;
  if (structure.nf > 0) {
    Eigen::VectorXd theta = ToEigen(out.instrumental.Theta());
    for (int pass = 1; pass <= kMaximumInstrumentalPasses; ++pass) {
      const Eigen::VectorXd next = InstrumentalStep(structure, out.instrumental, u, y);
      if (!next.allFinite()) break;  // a singular Σ ζ φᵀ: keep the last model
      DiscreteOeModel model = ModelFromTheta(structure, next, sampling_period_s);
      out.stabilized = ReflectIntoUnitDisc(model.f) || out.stabilized;
      out.instrumental = std::move(model);
      out.instrumental_iterations = pass;
      const Eigen::VectorXd reached = ToEigen(out.instrumental.Theta());
      const bool settled = (reached - theta).norm() <= kInstrumentalTolerance * reached.norm();
      theta = reached;
      if (settled) break;
    }
  }
  out.instrumental_loss = OutputErrorLoss(out.instrumental, u, y);
  return out;
}

OeStructureEstimate IdentifyOutputErrorFromData(const std::vector<double>& input,
                                                const std::vector<double>& output,
                                                const OeStructure& structure,
                                                double sampling_period_s,
                                                const IdentificationOptions& options) {
  ValidateIdentificationData(input, output);
  ValidateOeStructure(structure, input.size());
  OeStructureEstimate out;
  out.initialization = InitializeOutputError(input, output, structure, sampling_period_s);
  std::vector<int> free(static_cast<std::size_t>(structure.nb + structure.nf));
  std::iota(free.begin(), free.end(), 0);
  out.estimate =
      IdentifyOutputError(input, output, out.initialization.instrumental, free, options);
  return out;
}

}  // namespace foid
