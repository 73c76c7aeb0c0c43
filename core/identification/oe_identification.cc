#include "core/identification/oe_identification.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include "core/identification/sample_vector.h"
#include "core/invalid_argument.h"
#include "core/identification/oe_levenberg_marquardt.h"
#include "core/identification/oe_predictor.h"
#include "core/sample_limit.h"

namespace foid {
namespace {

void ValidateSignal(const std::vector<double>& signal, const std::string& field) {
  Require(!signal.empty(), field, "must not be empty");
  Require(signal.size() <= kMaxSignalSamples, field,
          "must have at most 10^7 samples (got " + std::to_string(signal.size()) + ")");
  for (std::size_t t = 0; t < signal.size(); ++t) {
    // The field name is built only for the offending sample: records reach 10^7.
    if (!std::isfinite(signal[t])) RequireFinite(signal[t], field + "[" + std::to_string(t) + "]");
  }
}

void ValidateCoefficients(const std::vector<double>& coefficients, const std::string& field) {
  for (std::size_t i = 0; i < coefficients.size(); ++i) {
    RequireFinite(coefficients[i], field + "[" + std::to_string(i) + "]");
  }
}

void ValidateArguments(const std::vector<double>& input, const std::vector<double>& output,
                       const DiscreteOeModel& initial, const std::vector<int>& free,
                       const IdentificationOptions& options) {
  ValidateIdentificationData(input, output);

  Require(!initial.b.empty(), "model.b", "must have at least one coefficient");
  Require(!initial.f.empty() && initial.f[0] == 1.0, "model.f",
          "must be monic, f[0] = 1 (got " +
              (initial.f.empty() ? std::string("no coefficients") : FormatValue(initial.f[0])) +
              ")");
  Require(initial.delay >= 0, "model.delay",
          "must be >= 0 (got " + std::to_string(initial.delay) + ")");
  ValidateCoefficients(initial.b, "model.b");
  ValidateCoefficients(initial.f, "model.f");

  const int parameters = initial.parameters();
  Require(!free.empty(), "model.free", "must name at least one parameter");
  std::vector<bool> seen(parameters, false);
  for (int index : free) {
    Require(index >= 0 && index < parameters, "model.free",
            "index " + std::to_string(index) + " is outside 0.." + std::to_string(parameters - 1) +
                " (θ has " + std::to_string(parameters) + " parameters)");
    Require(!seen[index], "model.free", "index " + std::to_string(index) + " appears twice");
    seen[index] = true;
  }
  Require(free.size() < input.size(), "model.free",
          "must name fewer parameters than there are samples (" + std::to_string(free.size()) +
              " free, " + std::to_string(input.size()) + " samples)");
  Require(options.warm_up_samples >= 0 &&
              static_cast<std::size_t>(options.warm_up_samples) + free.size() < input.size(),
          "identification.warm_up_samples",
          "must be >= 0 and leave more samples than free parameters (got " +
              std::to_string(options.warm_up_samples) + " of " + std::to_string(input.size()) + ")");
  Require(IsStableDenominator(initial.f), "model.f",
          "initial denominator is unstable (a root has |z| >= 1)");

  Require(options.max_iterations >= 1, "options.max_iterations",
          "must be >= 1 (got " + std::to_string(options.max_iterations) + ")");
  Require(std::isfinite(options.tolerance) && options.tolerance > 0.0 && options.tolerance < 1.0,
          "options.tolerance", "must be in (0, 1) (got " + FormatValue(options.tolerance) + ")");
}

// λ̂ (ΨᵀΨ)⁻¹ through the eigendecomposition of the information matrix scaled to unit
// diagonal, which removes the parameters' units from the conditioning. Eigenvalues below
// the rounding level of the largest are dropped (pseudo-inverse); returns false then.
bool ParameterCovariance(const Eigen::MatrixXd& sensitivities, double noise_variance,
                         Eigen::MatrixXd& covariance) {
  const Eigen::Index p = sensitivities.cols();
  const Eigen::MatrixXd information = sensitivities.transpose() * sensitivities;
  Eigen::VectorXd inverse_scale(p);
  bool regular = true;
  for (Eigen::Index i = 0; i < p; ++i) {
    const double diagonal = information(i, i);
    regular = regular && diagonal > 0.0;
    inverse_scale[i] = diagonal > 0.0 ? 1.0 / std::sqrt(diagonal) : 0.0;
  }
  const Eigen::MatrixXd scaled =
      inverse_scale.asDiagonal() * information * inverse_scale.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(scaled);
  const Eigen::VectorXd& values = eigen.eigenvalues();
  const double threshold =
      values.cwiseAbs().maxCoeff() * static_cast<double>(p) * std::numeric_limits<double>::epsilon();
  Eigen::VectorXd inverse_values(p);
  for (Eigen::Index i = 0; i < p; ++i) {
    const bool kept = values[i] > threshold;
    regular = regular && kept;
    inverse_values[i] = kept ? 1.0 / values[i] : 0.0;
  }
  const Eigen::MatrixXd& vectors = eigen.eigenvectors();
  const Eigen::MatrixXd scaled_inverse =
      vectors * inverse_values.asDiagonal() * vectors.transpose();
  covariance = noise_variance * inverse_scale.asDiagonal() * scaled_inverse *
               inverse_scale.asDiagonal();
  return regular;
}

// Fills everything that follows from θ: the model, the loss, λ̂, fit and covariance.
OeEstimate Summarize(const Eigen::VectorXd& input, const Eigen::VectorXd& output,
                     const DiscreteOeModel& initial, const std::vector<int>& free,
                     const std::vector<double>& theta, int iterations,
                     IdentificationStatus status, long warm_up) {
  OeEstimate estimate;
  estimate.model = initial.WithTheta(theta);
  estimate.free = free;
  estimate.theta = theta;
  estimate.iterations = iterations;
  const OutputErrorPrediction prediction = PredictOutputError(estimate.model, input);
  Eigen::VectorXd residual = output - prediction.output;
  ZeroWarmUp(residual, warm_up);
  const Eigen::Index counted = output.size() - std::min<Eigen::Index>(warm_up, output.size());
  const double samples = static_cast<double>(counted);
  const double sum_squares = residual.squaredNorm();
  estimate.loss = sum_squares / (2.0 * samples);
  estimate.noise_variance = sum_squares / samples;
  const Eigen::VectorXd measured = output.tail(counted);
  const double spread = (measured.array() - measured.mean()).matrix().norm();
  estimate.fit_percent = spread > 0.0 ? 100.0 * (1.0 - std::sqrt(sum_squares) / spread) : 0.0;
  Eigen::MatrixXd sensitivities = OutputErrorSensitivities(estimate.model, prediction, free);
  ZeroWarmUpRows(sensitivities, warm_up);
  const bool regular = ParameterCovariance(sensitivities, estimate.noise_variance, estimate.covariance);
  estimate.status = regular ? status : IdentificationStatus::kStalled;
  return estimate;
}

// With F fixed, ŷ = Φ b_free + (fixed part), so the correction Δ = b_free − b_initial
// solves min ‖ε_initial − Φ Δ‖ exactly. The complete orthogonal decomposition is
// column-pivoted Householder QR (rank-revealing) plus, only when the rank is deficient,
// the step that makes the solution minimum-norm instead of arbitrary.
OeEstimate SolveNumeratorLeastSquares(const Eigen::VectorXd& input, const Eigen::VectorXd& output,
                                      const DiscreteOeModel& initial,
                                      const std::vector<int>& free, long warm_up) {
  const OutputErrorPrediction prediction = PredictOutputError(initial, input);
  Eigen::MatrixXd regressors = OutputErrorSensitivities(initial, prediction, free);
  ZeroWarmUpRows(regressors, warm_up);
  Eigen::VectorXd residual = output - prediction.output;
  ZeroWarmUp(residual, warm_up);
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> decomposition(regressors);
  const Eigen::VectorXd correction = decomposition.solve(residual);
  std::vector<double> theta = initial.Theta();
  for (std::size_t j = 0; j < free.size(); ++j) {
    theta[free[j]] += correction[static_cast<Eigen::Index>(j)];
  }
  const bool full_rank = decomposition.rank() == regressors.cols();
  return Summarize(input, output, initial, free, theta, 1,
                   full_rank ? IdentificationStatus::kConverged : IdentificationStatus::kStalled,
                   warm_up);
}

OeEstimate RunLevenbergMarquardt(const Eigen::VectorXd& input, const Eigen::VectorXd& output,
                                 const DiscreteOeModel& initial, const std::vector<int>& free,
                                 const IdentificationOptions& options) {
  const LevenbergMarquardtResult search =
      MinimizeOutputErrorLoss(input, output, initial, free, options);
  return Summarize(input, output, initial, free, search.theta, search.iterations, search.status,
                   options.warm_up_samples);
}

}  // namespace

void ValidateIdentificationData(const std::vector<double>& input, const std::vector<double>& output) {
  ValidateSignal(input, "data.u");
  ValidateSignal(output, "data.y");
  Require(input.size() == output.size(), "data.y",
          "must have as many samples as data.u (data.u has " + std::to_string(input.size()) +
              ", data.y has " + std::to_string(output.size()) + ")");
}

OeEstimate IdentifyOutputError(const std::vector<double>& input, const std::vector<double>& output,
                               const DiscreteOeModel& initial, const std::vector<int>& free,
                               const IdentificationOptions& options) {
  ValidateArguments(input, output, initial, free, options);
  bool denominator_free = false;
  for (int index : free) denominator_free = denominator_free || index >= initial.numerator_terms();
  const Eigen::VectorXd u = ToEigen(input);
  const Eigen::VectorXd y = ToEigen(output);
  return denominator_free ? RunLevenbergMarquardt(u, y, initial, free, options)
                          : SolveNumeratorLeastSquares(u, y, initial, free, options.warm_up_samples);
}

OeEstimate IdentifyOutputErrorLevenbergMarquardt(const std::vector<double>& input,
                                                 const std::vector<double>& output,
                                                 const DiscreteOeModel& initial,
                                                 const std::vector<int>& free,
                                                 const IdentificationOptions& options) {
  ValidateArguments(input, output, initial, free, options);
  return RunLevenbergMarquardt(ToEigen(input), ToEigen(output), initial, free, options);
}

}  // namespace foid
