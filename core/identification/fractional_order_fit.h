#pragma once

#include <vector>

#include <Eigen/Dense>

#include "core/identification/identification_options.h"
#include "core/model/ora.h"

namespace foid {

/// A parameter of the fractional inertial plant k / (T s^α + 1).
enum class FractionalParameter { kGain = 0, kTimeConstant = 1, kAlpha = 2 };
/// "gain", "time_constant", "alpha".
const char* ToString(FractionalParameter parameter);

/// The values of k, T (s) and α.
struct FractionalInertialParameters {
  double gain = 1.0;
  double time_constant_s = 1.0;
  double alpha = 1.0;

  double Get(FractionalParameter parameter) const;
  void Set(FractionalParameter parameter, double value);
};

/// Settings of the direct fit.
struct FractionalFitOptions {
  int max_iterations = 100;  ///< Jacobian evaluations.
  double tolerance = 1e-10;  ///< On the relative decrease of the loss (and √ of it on the step).
  /// Central-difference step: relative for T (h = step · T), absolute for α. 10⁻⁵ ≈ ∛ε
  /// balances the O(h²) truncation against rounding in a loss of O(1) relative size.
  double difference_step = 1e-5;
};

/// The estimate of the direct fit.
struct FractionalFit {
  FractionalInertialParameters parameters;
  /// √diag of the covariance, 0 for parameters that were not estimated.
  FractionalInertialParameters standard_deviation{0.0, 0.0, 0.0};
  std::vector<FractionalParameter> estimated;
  Eigen::MatrixXd covariance;   ///< λ̂ (JᵀJ)⁻¹ over `estimated`, in that order.
  double noise_variance = 0.0;  ///< λ̂ = Σ ε² / (N − p).
  double loss = 0.0;            ///< V = (1/2N) Σ ε².
  int iterations = 0;
  IdentificationStatus status = IdentificationStatus::kConverged;
};

/// ŷ = G(q) u from zero initial state, G the ZOH discretization (period Ts) of the ORA model
/// (`ora`, as core/model/continuous_model.h builds it) of k / (T s^α + 1).
std::vector<double> SimulateFractionalInertialModel(const FractionalInertialParameters& parameters,
                                                    const OraOptions& ora,
                                                    double sampling_period_s,
                                                    const std::vector<double>& input);

/// Fits the parameters in `estimated` (the others stay at `initial`) of k / (T s^α + 1) to
/// (u, y) by minimizing V = (1/2N) Σ (y − ŷ)², the model rebuilt through ORA + ZOH at every
/// evaluation. Levenberg-Marquardt with Marquardt's scaling, (JᵀJ + λ diag JᵀJ) δ = Jᵀ ε,
/// λ ÷ 3 after a decrease and × 4 after a rejected trial (kStalled beyond 10¹²). The
/// sensitivities: ∂ŷ/∂k = ŷ/k exactly; ∂ŷ/∂T and ∂ŷ/∂α by central differences
/// (options.difference_step). The ORA model jumps at integer α (s^1 is exact, s^{1−0} the
/// band-limited filter), so a difference that would straddle an integer is one-sided on
/// the side of α. Bounds: α stays in [0.001, 1.999] (projected), a step divides T by at most
/// 10, and a trial with k = 0 is rejected. Stops (kConverged) when a step decreases the
/// loss by less than `tolerance` relative with a scaled step below √tolerance.
/// Covariance λ̂ (JᵀJ)⁻¹ at the estimate (a pseudo-inverse and kStalled if singular).
///
/// Throws InvalidArgument on the data ("data.u", "data.y"), an empty or repeated `estimated`
/// ("identification.estimate"), "plant.gain" (non-zero), "plant.time_constant" (> 0),
/// "plant.alpha" (in (0, 2)), more estimated parameters than samples, and the options.
FractionalFit FitFractionalInertialPlant(const std::vector<double>& input,
                                         const std::vector<double>& output,
                                         const FractionalInertialParameters& initial,
                                         const std::vector<FractionalParameter>& estimated,
                                         const OraOptions& ora, double sampling_period_s,
                                         const FractionalFitOptions& options = {});

/// The bias that the model's ORA puts on a direct fit, estimated at the fit itself: the
/// noise-free output of a `reference` ORA model (many pairs, wide band) at `fit`'s values is
/// fitted with the model's `ora`, and bias = that fit − fit.parameters (0 for the parameters
/// not estimated). `fit.parameters − bias` is then the bias-corrected estimate, to first order.
struct FractionalOraBias {
  FractionalInertialParameters bias{0.0, 0.0, 0.0};
  OraOptions reference;
};
/// The reference ORA for `ora`: band [ω_b/100, ω_h·100], max(16, 2·pairs) pairs (≤ 50).
OraOptions ReferenceOra(const OraOptions& ora);
FractionalOraBias EstimateOraBias(const std::vector<double>& input, const FractionalFit& fit,
                                  const OraOptions& ora, double sampling_period_s,
                                  const FractionalFitOptions& options = {});

}  // namespace foid
