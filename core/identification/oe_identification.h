#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/identification/identification_options.h"
#include "core/model/discrete_oe_model.h"

namespace foid {

/// The estimate and its diagnostics.
struct OeEstimate {
  DiscreteOeModel model;            ///< The initial model with the free parameters replaced.
  std::vector<int> free;            ///< Indices into θ that were estimated.
  std::vector<double> theta;        ///< Full θ (fixed entries keep their initial values).
  Eigen::MatrixXd covariance;       ///< λ̂ (Σ ψ ψᵀ)⁻¹ over the free parameters.
  double noise_variance = 0.0;      ///< λ̂ = (1/N) Σ ε².
  double loss = 0.0;                ///< V_N = (1/2N) Σ ε²  (paper eq. 17).
  double fit_percent = 0.0;         ///< 100 (1 − ‖y − ŷ‖ / ‖y − ȳ‖).
  int iterations = 0;               ///< Search directions computed (1 for least squares).
  IdentificationStatus status = IdentificationStatus::kConverged;
};

/// Throws InvalidArgument unless "data.u" and "data.y" are non-empty, of equal length, at
/// most 10^7 samples and finite (the field names the first bad index, e.g. "data.y[12]").
void ValidateIdentificationData(const std::vector<double>& input, const std::vector<double>& output);

/// Prediction-error estimate of an OE model (paper eqs. 15-18). `initial` fixes the
/// structure (nb, nf, nk), the values of parameters that are not free, and the starting
/// point. The predictor ŷ = q^{−nk} B/F u starts from zero initial conditions (as
/// DiscreteOeModel::Filter), ε = y − ŷ, and the loss is V = (1/2N) Σ ε².
///
/// With F fixed (no free f) ŷ is affine in the free b's and the estimate is the exact
/// linear least-squares solution (rank-revealing QR; iterations = 1; a rank-deficient
/// regressor gives the minimum-norm solution and kStalled). Otherwise
/// Levenberg-Marquardt (Marquardt's scaling by diag(ΨᵀΨ), Nielsen's damping update; see
/// core/identification/oe_levenberg_marquardt.h) with the analytic gradients
///   ∂ŷ/∂b_i = q^{−nk−i} u / F,   ∂ŷ/∂f_i = −q^{−i} ŷ / F,
/// rejecting (and damping more) every step whose F has a root with |z| ≥ 1. It stops
/// with kConverged when a trial step has relative loss decrease < tolerance and scaled
/// step ‖D δ‖ < √tolerance ‖D θ‖ (D = diag(ΨᵀΨ)^½), or when every column of Ψ is
/// orthogonal to ε within the tolerance; kMaxIterations after options.max_iterations
/// directions; kStalled when the damping passes 1e12 without a decrease (the best
/// point is kept).
///
/// The covariance is λ̂ (ΨᵀΨ)⁻¹ at the estimate; when ΨᵀΨ is singular it is the
/// pseudo-inverse (finite, never NaN) and the status is kStalled.
///
/// Throws InvalidArgument on "data.u"/"data.y" (not empty, equal lengths, at most 10^7
/// samples, every sample finite — the field names the index, e.g. "data.y[12]"),
/// "model.b" (not empty), "model.f" (monic, initial denominator stable),
/// "model.delay" (≥ 0), non-finite coefficients ("model.b[i]", "model.f[i]"),
/// "model.free" (not empty, indices in 0..n−1, no duplicates, fewer than the samples),
/// "options.max_iterations" (≥ 1) and "options.tolerance" (finite, in (0, 1)).
OeEstimate IdentifyOutputError(const std::vector<double>& input, const std::vector<double>& output,
                               const DiscreteOeModel& initial, const std::vector<int>& free,
                               const IdentificationOptions& options = {});

/// IdentifyOutputError that always runs Levenberg-Marquardt, also when F is fixed and
/// the problem is linear. Same validation and result; exists so that the least-squares
/// path can be cross-checked against the iterative one.
OeEstimate IdentifyOutputErrorLevenbergMarquardt(const std::vector<double>& input,
                                                 const std::vector<double>& output,
                                                 const DiscreteOeModel& initial,
                                                 const std::vector<int>& free,
                                                 const IdentificationOptions& options = {});

}  // namespace foid
