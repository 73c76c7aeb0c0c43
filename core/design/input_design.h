#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/design/fisher_information.h"
#include "core/sdp/semidefinite_program.h"

namespace foid {

/// What the design optimizes (docs/design.md §1 "Design").
enum class DesignObjective {
  kMinPower = 0,  ///< Least costly: minimize c_0 subject to the application set.
  kAOptimal = 1,  ///< Minimize tr M(c)⁻¹.
  kDOptimal = 2,  ///< Maximize log det M(c).
  kEOptimal = 3,  ///< Maximize λ_min M(c).
};
const char* ToString(DesignObjective objective);

/// ε_SI(α) ⊂ Θapp(γ), as the LMI  N·M(c) ⪰ κ·V''app  with  κ = γ χ²_α(n)/2  (paper eqs.
/// 21-26; the ½ comes from Vapp ≈ ½ (θ−θ0)ᵀ V''app (θ−θ0)).
struct ApplicationRequirement {
  double gamma = 100.0;       ///< Allowed degradation 1/γ.
  double confidence = 0.95;   ///< α of the identification ellipsoid.
  Eigen::MatrixXd hessian;    ///< V''app over the free parameters (symmetric PSD).
};

/// κ = γ χ²_α(n)/2 for n free parameters.
double ApplicationScale(const ApplicationRequirement& requirement, int parameters);

struct ApplicationCheck {
  bool satisfied = false;
  /// μ* − 1, where μ* is the largest μ with N M(c) ⪰ μ κ V'' (the smallest generalized
  /// eigenvalue of the pair): ≥ 0 exactly when ε_SI ⊂ Θapp; dimensionless. −1 when M(c)
  /// is singular (the spectrum excites too few frequencies).
  double margin = 0.0;
  /// The power at which a spectrum of this shape would just satisfy the requirement:
  /// c_0 / μ* (infinite when μ* = 0).
  double power_needed = 0.0;
  /// λ_min(N M − κ V''), in the units of N·M (the LMI's own residual).
  double lmi_min_eigenvalue = 0.0;
};

/// Checks any spectrum (c) against the application requirement for N samples.
ApplicationCheck CheckApplication(const FisherInformationBasis& basis, const std::vector<double>& c,
                                  long samples, const ApplicationRequirement& requirement);

struct InputDesignProblem {
  DesignObjective objective = DesignObjective::kAOptimal;
  long samples = 500;                     ///< N of the planned experiment.
  std::optional<double> power_bound;      ///< c_0 ≤ δ
  std::optional<double> spectrum_bound;   ///< Φu(ω) ≤ δ_ω for all ω
  std::optional<ApplicationRequirement> application;
};

struct InputDesign {
  SdpStatus status = SdpStatus::kNumericalError;
  std::string reason;                ///< Why a design is not optimal, in words.
  std::vector<double> c;             ///< Φu(ω) = c_0 + 2 Σ c_k cos kω
  double power = 0.0;                ///< c_0
  Eigen::MatrixXd fim;               ///< Per-sample M(c).
  Eigen::MatrixXd covariance_bound;  ///< M(c)⁻¹ / N
  double objective_value = 0.0;      ///< c_0, tr M⁻¹/N, log det M or λ_min M, from c.
  std::optional<ApplicationCheck> application;
  double whitened_condition_number = 0.0;  ///< cond(M_0) before whitening.
  std::string solver;
  int iterations = 0;
  double solver_seconds = 0.0;
};

/// Solves the input design SDP. The spectrum is parameterized by its Gram matrix X ⪰ 0
/// (c_k = Σ_i X_{i,i+k}: every such c is a non-negative FIR spectrum and every one is
/// reached — the trace-parameterization form of the positive-real lemma), placed in the
/// solver's primal with the FIM, bounds and application LMI as equality-coupled blocks.
/// The problem is whitened (M_k → L⁻¹ M_k L⁻ᵀ, L Lᵀ = M_0) and divided by its natural
/// scale (the power bound, else the spectrum bound, else the application's) so that one
/// well-scaled SDP is solved; c is mapped back and every reported number is recomputed
/// from c. Throws InvalidArgument on combinations that are not a well-posed design
/// ("design.power_bound", "design.spectrum_bound", "design.application"); infeasibility
/// and solver trouble are returned in `status`.
InputDesign DesignInput(const FisherInformationBasis& basis, const InputDesignProblem& problem,
                        const SdpSolver& solver);

}  // namespace foid
