#pragma once

#include <vector>

#include <Eigen/Dense>

#include "core/discrete_oe_model.h"
#include "core/oe_identification.h"

namespace foid {

/// Where the Levenberg-Marquardt search for the OE loss minimum ended.
struct LevenbergMarquardtResult {
  std::vector<double> theta;  ///< Full θ at the best point found.
  int iterations = 0;         ///< Search directions computed.
  IdentificationStatus status = IdentificationStatus::kConverged;
};

/// Minimizes V(θ) = (1/2N) ‖y − ŷ(θ)‖² over the θ entries in `free`, starting from
/// `initial`. Each direction solves (Ψ̃ᵀΨ̃ + λ I) z = Ψ̃ᵀ ε with Ψ̃ = Ψ D⁻¹,
/// D = diag(ΨᵀΨ)^½ and δ = D⁻¹ z — Marquardt's scaled damping (Marquardt 1963), i.e.
/// (ΨᵀΨ + λ diag(ΨᵀΨ)) δ = Ψᵀ ε — through one SVD of Ψ̃ per direction, so the
/// condition number is not squared and trying another λ costs O(p²). λ starts at 1e-3,
/// is divided by 10 after a decrease and multiplied by 10 after a rejected trial (the
/// loss did not decrease, or F left the unit disc). The stopping rules are those of
/// IdentifyOutputError.
///
/// This is the backend of IdentifyOutputError and checks nothing: the signals must be
/// equal-length, non-empty and finite, `free` valid and distinct, the initial F stable
/// and the options in range.
LevenbergMarquardtResult MinimizeOutputErrorLoss(const Eigen::VectorXd& input,
                                                 const Eigen::VectorXd& output,
                                                 const DiscreteOeModel& initial,
                                                 const std::vector<int>& free,
                                                 const IdentificationOptions& options);

}  // namespace foid
