#pragma once

#include <vector>

#include <Eigen/Dense>

#include "core/model/discrete_oe_model.h"
#include "core/identification/identification_options.h"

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
/// condition number is not squared and trying another λ costs O(p²). λ starts at 1e-3
/// and follows Nielsen's rule (Madsen, Nielsen & Tingleff, Methods for Non-Linear Least
/// Squares Problems, 2004, eq. 3.16): after a decrease it is multiplied by
/// max(1/3, 1 − (2ρ − 1)³), ρ = actual / predicted decrease; after a rejected trial (the
/// loss did not decrease, or F left the unit disc) by ν = 2, 4, 8, … The stopping rules
/// are those of IdentifyOutputError.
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
