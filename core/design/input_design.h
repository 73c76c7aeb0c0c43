#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/design/design_objective.h"
#include "core/design/fisher_information.h"
#include "core/design/robust_requirement.h"
#include "core/sdp/semidefinite_program.h"

namespace foid {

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

/// Checks any spectrum (c) against the application requirement for N samples, on top of
/// `prior_information` (total information already gathered, n×n; empty: none).
ApplicationCheck CheckApplication(const FisherInformationBasis& basis, const std::vector<double>& c,
                                  long samples, const ApplicationRequirement& requirement,
                                  const Eigen::MatrixXd& prior_information = {});

/// The same check for a per-sample information M of a signal of mean square `power` (e.g.
/// RealizedFisherInformation of a played signal): power_needed = power / μ* is the power the
/// same signal, scaled, needs. CheckApplication(basis, c, …) is this with M(c) and c_0.
/// Throws InvalidArgument on "fim" unless M matches the Hessian's size.
///
/// With `prior_information` P (total, not per sample) the information checked is N M + P:
/// margin is μ* − 1 of the pair (N M + P, κV''), and power_needed = s* · power with s* the
/// least s ≥ 0 for which s N M + P ⪰ κV'' (the prior does not scale with the signal, so s*
/// is found by bisection to a relative 1e-12; 0 when P alone meets the requirement, infinite
/// when no s does).
ApplicationCheck CheckApplicationInformation(const Eigen::MatrixXd& fim, double power, long samples,
                                             const ApplicationRequirement& requirement,
                                             const Eigen::MatrixXd& prior_information = {});

struct InputDesignProblem {
  DesignObjective objective = DesignObjective::kAOptimal;
  long samples = 500;                     ///< N of the planned experiment.
  std::optional<double> power_bound;      ///< c_0 ≤ δ
  std::optional<double> spectrum_bound;   ///< Φu(ω) ≤ δ_ω for all ω
  std::optional<ApplicationRequirement> application;
  /// Robust design: further models whose application sets the spectrum must satisfy too
  /// (each with the application's γ and confidence); needs `application`.
  std::vector<ScenarioRequirement> scenarios;
  /// Information about the free parameters gathered before this experiment, in the FIM's
  /// order (FisherInformationBasis::free): the total P = Σ_j N_j M_j of earlier experiments,
  /// not per sample; symmetric PSD, n×n. Empty: none. The design then optimizes the total
  /// P + N M(c): min-power the least c_0 with P + N M(c) ⪰ κV''; A, D, E the criterion of
  /// (P + N M(c)) / N. A zero P is today's design, number for number.
  Eigen::MatrixXd prior_information;
};

/// The requirement of a robust-design scenario: the nominal's γ and confidence, its V''.
ApplicationRequirement ScenarioApplication(const ApplicationRequirement& nominal,
                                           const ScenarioRequirement& scenario);

/// One solve of the design SDP by one backend (a step of the recovery ladder).
struct SolverAttempt {
  std::string name;     ///< Backend: "dsdp" or "csdp".
  std::string variant;  ///< The ladder step: "as built", "other backend", "rescaled ×10" …
  SdpStatus status = SdpStatus::kNumericalError;  ///< After foid's own checks.
  int iterations = 0;   ///< The backend's own count.
  double seconds = 0.0;  ///< Wall time (a diagnostic, never an input to the numerics).
  std::string message;  ///< The backend's stop reason and foid's verdict on the point.
};

/// The SDP backends foid ships.
enum class SdpBackend { kDsdp = 0, kCsdp = 1 };
const char* ToString(SdpBackend backend);

/// DesignInput certifies a power bound δ infeasible by the least-costly power P* only when
/// P* > δ (1 + this): P* is itself a solve's result, held to this relative accuracy.
inline constexpr double kPowerCertificateTolerance = 1e-6;

/// How DesignInput solves: which backend first, and whether to climb the recovery ladder.
/// CSDP first: on the whitened, bound-divided programs DesignInput builds it needed 12-23
/// iterations where DSDP needed 23-97, solved 1.4-10× faster (bench/results.md, m = 10…160),
/// and failed no first attempt of the design sweep at m = 10…80 where DSDP failed 0.13-0.33 %
/// (docs/design.md §1 "Design", *Design sweep*).
struct DesignSolverOptions {
  SdpBackend backend = SdpBackend::kCsdp;
  /// false: one attempt and the backend's verdict as it is, without the recovery ladder (the
  /// design sweep uses it to measure first-try failure rates).
  bool recover = true;
};

struct InputDesign {
  SdpStatus status = SdpStatus::kNumericalError;
  std::string reason;                ///< Why a design is not optimal, in words.
  /// The spec field an unsuccessful outcome is blamed on: "design.power_bound" when the
  /// least-costly power shows the bound is too small, else "design".
  std::string field = "design";
  std::vector<double> c;             ///< Φu(ω) = c_0 + 2 Σ c_k cos kω
  double power = 0.0;                ///< c_0
  Eigen::MatrixXd fim;               ///< Per-sample M(c) of the new experiment alone.
  /// (N M(c) + P)⁻¹: M(c)⁻¹ / N without a prior P (problem.prior_information).
  Eigen::MatrixXd covariance_bound;
  /// c_0, or tr, log det or λ_min of the total per sample M_t = M(c) + P/N (tr M_t⁻¹/N for A),
  /// from c. Without a prior M_t = M(c).
  double objective_value = 0.0;
  std::optional<ApplicationCheck> application;
  /// CheckApplication of c on each of problem.scenarios, in order.
  std::vector<ApplicationCheck> scenario_checks;
  double whitened_condition_number = 0.0;  ///< cond(M_0) before whitening.
  std::string solver;                ///< Backend of the accepted attempt (else the first).
  int iterations = 0;                ///< Of that attempt.
  double solver_seconds = 0.0;       ///< Sum over all attempts.
  std::vector<SolverAttempt> attempts;  ///< Every solve, in order, including certification.
  /// The least-costly power (min c_0 subject to the application set, (input units)²), when
  /// it was computed to certify or refute an infeasibility claim.
  std::optional<double> least_costly_power;
  /// How an infeasible outcome was certified: "least-costly power" or "Farkas certificate";
  /// empty otherwise.
  std::string certificate;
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
///
/// Recovery ladder (options.recover): a solve whose point is not accepted (status optimal
/// and relative primal residual ≤ 1e-6, the checks of SdpSolver::Solve and of the design) is
/// retried in this order, stopping at the first accepted point:
///   1. the chosen backend on the program as built (the default path: one solve);
///   2. the other backend on the same program;
///   3-4. both backends on the program rescaled by σ×10 (bounds' right-hand sides 0.1);
///   5-6. both on the program rescaled by σ×0.1;
///   7-8. both from another starting point (initial_point_scale 100) with a looser gap
///        tolerance (1e-7; the acceptance checks stay at 1e-5 / 1e-6).
/// A claim of primal infeasibility (or a "converged" point that violates the constraints)
/// is trusted only when certified: with an application set and a power bound (no spectrum
/// bound) by the least-costly power P* (the min-power design, solved by this same ladder):
/// P* > δ(1 + 1e-6) certifies it and the reason names P*; P* ≤ δ refutes it and the ladder
/// goes on. Otherwise by a Farkas ray y checked by foid (InfeasibilityTraceBound ≥ 1e6 in
/// the scaled program: no feasible point with trace below 10^6 times its data's scale).
/// An uncertified claim is never reported as infeasible: if no step is accepted the status
/// is the last inaccurate point's (kInaccurate) or kNumericalError.
InputDesign DesignInput(const FisherInformationBasis& basis, const InputDesignProblem& problem,
                        const DesignSolverOptions& options = {});

/// One solve with `solver`, no ladder and no certification (the backend's verdict as it
/// is): for comparing backends and for measuring them.
InputDesign DesignInput(const FisherInformationBasis& basis, const InputDesignProblem& problem,
                        const SdpSolver& solver);

}  // namespace foid
