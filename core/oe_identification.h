#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/discrete_oe_model.h"

namespace foid {

struct IdentificationOptions {
  int max_iterations = 200;
  /// Stop when the relative decrease of the loss and the scaled step fall below this.
  double tolerance = 1e-12;
};

enum class IdentificationStatus {
  kConverged = 0,
  kMaxIterations = 1,
  kStalled = 2,  ///< No step decreased the loss (e.g. the optimum lies on the stability border).
};
const char* ToString(IdentificationStatus status);

struct OeEstimate {
  DiscreteOeModel model;            ///< The initial model with the free parameters replaced.
  std::vector<int> free;            ///< Indices into θ that were estimated.
  std::vector<double> theta;        ///< Full θ (fixed entries keep their initial values).
  Eigen::MatrixXd covariance;       ///< λ̂ (Σ ψ ψᵀ)⁻¹ over the free parameters.
  double noise_variance = 0.0;      ///< λ̂ = (1/N) Σ ε².
  double loss = 0.0;                ///< V_N = (1/2N) Σ ε²  (paper eq. 17).
  double fit_percent = 0.0;         ///< 100 (1 − ‖y − ŷ‖ / ‖y − ȳ‖).
  int iterations = 0;
  IdentificationStatus status = IdentificationStatus::kConverged;
};

/// Prediction-error estimate of an OE model (paper eqs. 15-18). `initial` fixes the
/// structure (nb, nf, nk), the values of parameters that are not free, and the starting
/// point. With F fixed (no free f) the predictor is linear in θ and the estimate is the
/// linear least-squares solution; otherwise Levenberg-Marquardt with analytic gradients
///   ∂ŷ/∂b_i = q^{−nk−i} u / F,   ∂ŷ/∂f_i = −q^{−i} ŷ / F,
/// rejecting steps that make F unstable. Throws InvalidArgument on "data.u"/"data.y"
/// (equal lengths ≥ 1, finite) and "model.free" (indices in range, no duplicates, not
/// empty, fewer than the samples).
OeEstimate IdentifyOutputError(const std::vector<double>& input, const std::vector<double>& output,
                               const DiscreteOeModel& initial, const std::vector<int>& free,
                               const IdentificationOptions& options = {});

}  // namespace foid
