#pragma once

#include <string>
#include <vector>

#include "core/design/input_design.h"
#include "core/sdp/semidefinite_program.h"

namespace foid {

/// The input-design SDP in the solver's primal standard form, and what is needed to map
/// its solution back to a spectrum. Internal to DesignInput; separate for testing.
struct DesignProgram {
  SemidefiniteProgram sdp;
  int gram_block = 0;       ///< X_g, m × m: c_k = σ Σ_i X_g(i, i+k).
  int fir_length = 0;
  double scale = 1.0;       ///< σ: the problem was divided by it.
  double condition_number = 0.0;  ///< cond(M_0), the conditioning that whitening removes.
  double e_normalization = 0.0;   ///< E only: λ_min(R); the design's λ_min M(c) = σ λ_min(R) τ.
};

/// Blocks (all in the primal X):
///   X_g (m×m)  Gram matrix of the spectrum;
///   power:     LP slack s with tr X_g + s = δ/σ;
///   spectrum:  a second Gram matrix X_h with c_k(X_g) + c_k(X_h) = [k = 0] δ_ω/σ;
///   application: S ⪰ 0 with N M̃(c) − S = κ Ṽ/σ;
///   A: Z = [[W, ·],[Q, M̃(c)]] with Z_21 = Q = L⁻¹, minimize tr W  (tr M⁻¹ = tr Qᵀ M̃⁻¹ Q);
///   D: [[M̃(c), Δ],[Δᵀ, diag Δ]] ⪰ 0 (Δ lower triangular) and a tower of 2×2 blocks
///      t ≤ (Π Δ_ii)^{1/n}, maximize t  (det M̃ ≥ Π Δ_ii);
///   E: L_R⁻¹M(c)L_R⁻ᵀ − S_E = τ P with P = λ_min(R) L_R⁻¹L_R⁻ᵀ, L_R L_Rᵀ = R, maximize τ
///      (the congruence of M(c) ⪰ t I by L_R⁻¹, t = λ_min(R) τ); R = M_0 (τ = 1 is white
///      input at the bound) or `e_reference`, the scaled FIM M(c/σ) of a near-optimal point;
///   min-power: minimize tr X_g.
/// M̃_k = L⁻¹ M_k L⁻ᵀ with L Lᵀ = M_0; Ṽ = L⁻¹ V'' L⁻ᵀ.
/// A prior P (problem.prior_information) is a constant of every information block: with
/// P̃ = L⁻¹ P L⁻ᵀ/(Nσ) the application block reads N(M̃(c) + P̃) ⪰ κṼ/σ, A's and D's lower
/// blocks M̃(c) + P̃, and E's LMI is on M(c) + P/(Nσ), all in units of the scaled per-sample
/// information (N M(c) + P = N σ L (M̃(X) + P̃) Lᵀ).
/// σ is the natural scale (the power bound, else the spectrum bound, else ‖κṼ‖/N) times
/// `scale_factor`; a factor ≠ 1 gives the same design in other numbers (the recovery
/// ladder's "rescaled program": the bounds' right-hand sides become 1/scale_factor while
/// the objective blocks keep theirs).
DesignProgram BuildDesignProgram(const FisherInformationBasis& basis,
                                 const InputDesignProblem& problem, double scale_factor = 1.0,
                                 const Eigen::MatrixXd* e_reference = nullptr);

/// Internal to DesignInput (defined in input_design.cc): the caller checks of the problem.
void ValidateDesignProblem(const FisherInformationBasis& basis, const InputDesignProblem& problem);

/// M(c) + P/N, the total information per sample of the design's N samples on top of
/// problem.prior_information P (M(c) itself without a prior).
Eigen::MatrixXd TotalInformationPerSample(const InputDesignProblem& problem,
                                          const Eigen::MatrixXd& fim);

/// Internal to DesignInput: the design-level check of a returned point. A point reported
/// optimal or inaccurate whose relative primal residual exceeds 1e-6 (seen with DSDP on
/// infeasible designs: "converged" far outside the constraints) becomes a claim of
/// kPrimalInfeasible, with the residual in the message.
void CheckDesignPoint(SdpSolution& solution);

/// Internal to DesignInput: the design of an accepted point (c mapped back, every reported
/// number recomputed from c); status, reason and solver fields are the caller's.
InputDesign DesignFromSolution(const FisherInformationBasis& basis,
                               const InputDesignProblem& problem, const DesignProgram& program,
                               const SdpSolution& solution);

/// c_k = σ Σ_i X_g(i, i+k), k = 0 … m−1.
std::vector<double> ExtractSpectrum(const DesignProgram& program, const SdpSolution& solution);

}  // namespace foid
