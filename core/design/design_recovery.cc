// DesignInput with the recovery ladder and certified infeasibility: a backend's first verdict
// on these programs is often a numerical failure or a false "infeasible" (docs/design.md §1,
// "Design"). The ladder and the certification rules are documented on DesignInput in
// input_design.h.
#include <cmath>
#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/design/design_program.h"
#include "core/design/input_design.h"
#include "core/invalid_argument.h"
#include "core/sdp/csdp_solver.h"
#include "core/sdp/dsdp_solver.h"

namespace foid {
namespace {

struct LadderStep {
  bool other_backend = false;
  double scale_factor = 1.0;         // σ multiplier (BuildDesignProgram)
  double gap_tolerance = 1e-9;       // SdpSolverOptions::gap_tolerance
  double initial_point_scale = 1.0;  // SdpSolverOptions::initial_point_scale
  const char* variant = "";
};

// Step 1 is today's single solve; every later step changes one thing the backends are
// sensitive to (the algorithm, the numbers' scale, the start and the stopping rule).
constexpr LadderStep kLadder[] = {
    {false, 1.0, 1e-9, 1.0, "as built"},
    {true, 1.0, 1e-9, 1.0, "other backend"},
    {false, 10.0, 1e-9, 1.0, "rescaled sigma x10"},
    {true, 10.0, 1e-9, 1.0, "rescaled sigma x10"},
    {false, 0.1, 1e-9, 1.0, "rescaled sigma x0.1"},
    {true, 0.1, 1e-9, 1.0, "rescaled sigma x0.1"},
    {false, 1.0, 1e-7, 100.0, "start x100, gap 1e-7"},
    {true, 1.0, 1e-7, 100.0, "start x100, gap 1e-7"},
};

// A Farkas ray is accepted when it rules out every feasible point of trace below this, in
// the scaled program (its right-hand sides and feasible points are O(1): tr X_g ≤ 1).
constexpr double kCertifiedTrace = 1e6;
// CSDP's primal/dual infeasibility tolerance. E's value λ_min M(c) is read through the
// congruence by L (L Lᵀ = M_0) of the whitened LMI, which amplifies a residual r of that LMI
// up to λ_max(M_0)‖r‖ against λ_min(M_0)τ: CSDP's default 1e-8 left its λ_min 8.7e-6 below
// DSDP's (1/(s^0.5+1), two pairs, m = 40, δ = 2000, cond M_0 = 1280); 1e-9 brings the
// sweep's E within 1e-8; 1e-10 makes CSDP stop "stuck at the edge of primal feasibility".
// An E point is refined (Ladder::RefineE) when its λ_min is below the dual bound by more
// than this, relative: a tenth of the 1e-6 to which the backends are held to agree.
constexpr double kEAccuracy = 1e-7;

double FeasibilityTolerance(DesignObjective objective) {
  return objective == DesignObjective::kEOptimal ? 1e-9 : SdpSolverOptions{}.feasibility_tolerance;
}

std::unique_ptr<SdpSolver> MakeBackend(SdpBackend backend, const LadderStep& step,
                                       DesignObjective objective) {
  SdpSolverOptions options;
  options.feasibility_tolerance = FeasibilityTolerance(objective);
  options.gap_tolerance = step.gap_tolerance;
  options.initial_point_scale = step.initial_point_scale;
  return backend == SdpBackend::kCsdp ? MakeCsdpSolver(options) : MakeDsdpSolver(options);
}

SdpBackend Other(SdpBackend backend) {
  return backend == SdpBackend::kCsdp ? SdpBackend::kDsdp : SdpBackend::kCsdp;
}

bool Accepted(const SdpSolution& solution) { return solution.status == SdpStatus::kOptimal; }
bool Usable(const SdpSolution& solution) { return solution.status == SdpStatus::kInaccurate; }

enum class Verdict { kUnknown, kCertified, kRefuted };

class Ladder {
 public:
  Ladder(const FisherInformationBasis& basis, const InputDesignProblem& problem,
         const DesignSolverOptions& options)
      : basis_(basis), problem_(problem), options_(options) {}

  InputDesign Run();

 private:
  const DesignProgram& Program(double scale_factor);
  SdpSolution Attempt(const LadderStep& step, const DesignProgram* program = nullptr,
                      const char* variant = nullptr);
  Verdict Certify(const DesignProgram& program, const SdpSolution& solution);
  Verdict CertifyByLeastCostlyPower();
  InputDesign Finish(InputDesign design) const;
  InputDesign Accept(const LadderStep& step, const DesignProgram& program,
                     const SdpSolution& solution);
  void RefineE(const LadderStep& step, const DesignProgram& program,
               const SdpSolution& solution, InputDesign& design);

  const FisherInformationBasis& basis_;
  const InputDesignProblem& problem_;
  DesignSolverOptions options_;
  std::map<double, DesignProgram> programs_;  // by scale factor, built once each
  std::vector<SolverAttempt> attempts_;
  double seconds_ = 0.0;
  std::optional<double> least_costly_power_;
  std::string certificate_;
  std::string reason_;  // of a certified infeasibility
  bool least_costly_tried_ = false;
};

const DesignProgram& Ladder::Program(double scale_factor) {
  auto found = programs_.find(scale_factor);
  if (found == programs_.end()) {
    found = programs_.emplace(scale_factor, BuildDesignProgram(basis_, problem_, scale_factor))
                .first;
  }
  return found->second;
}

SdpSolution Ladder::Attempt(const LadderStep& step, const DesignProgram* program,
                            const char* variant) {
  const SdpBackend backend = step.other_backend ? Other(options_.backend) : options_.backend;
  const std::unique_ptr<SdpSolver> solver = MakeBackend(backend, step, problem_.objective);
  SdpSolution solution = solver->Solve((program ? *program : Program(step.scale_factor)).sdp);
  CheckDesignPoint(solution);
  attempts_.push_back({solver->name(), variant ? variant : step.variant, solution.status,
                       solution.iterations, solution.seconds, solution.message});
  seconds_ += solution.seconds;
  return solution;
}

// The design of an accepted point (E refined).
InputDesign Ladder::Accept(const LadderStep& step, const DesignProgram& program,
                           const SdpSolution& solution) {
  InputDesign design = DesignFromSolution(basis_, problem_, program, solution);
  design.status = solution.status;
  design.reason = solution.message;
  design.solver = attempts_.back().name;
  design.iterations = solution.iterations;
  if (problem_.objective == DesignObjective::kEOptimal && options_.recover) {
    RefineE(step, program, solution, design);
  }
  return design;
}

// E's value λ_min M(c) is read through the whitening congruence, which amplifies the LMI's
// residual by up to cond(R) (design_program.cc). When the point's value misses the
// backend's dual bound σ λ_min(R) τ_dual by more than kEAccuracy, the program is whitened
// again by the point's own scaled FIM, whose λ_min is nearly repeated at an E optimum
// (cond ≈ 1, so the residual is no longer amplified), and solved once more by the same
// backend; the better of the two points is kept.
void Ladder::RefineE(const LadderStep& step, const DesignProgram& program,
                     const SdpSolution& solution, InputDesign& design) {
  const double bound = -solution.dual_objective * program.e_normalization * program.scale;
  const double value = design.objective_value;
  if (!(value > 0.0) || bound - value <= kEAccuracy * value) return;
  // The total information is what the LMI constrains (M(c) itself without a prior).
  const Eigen::MatrixXd reference = TotalInformationPerSample(problem_, design.fim) / program.scale;
  const DesignProgram refined =
      BuildDesignProgram(basis_, problem_, step.scale_factor, &reference);
  const SdpSolution second = Attempt(step, &refined, "E re-whitened at its first point");
  if (!Accepted(second)) return;
  InputDesign better = DesignFromSolution(basis_, problem_, refined, second);
  if (better.objective_value <= value) return;
  better.status = second.status;
  better.reason = second.message;
  better.solver = attempts_.back().name;
  better.iterations = second.iterations;
  design = std::move(better);
}

// P* = min c_0 subject to the application set alone, by this same ladder. The feasible set
// of N M(c) ⪰ κV'' is closed under c → s·c for s ≥ 1, so a bound δ is feasible exactly when
// δ ≥ P* (with no spectrum bound).
Verdict Ladder::CertifyByLeastCostlyPower() {
  if (!least_costly_tried_) {
    least_costly_tried_ = true;
    InputDesignProblem least_costly;
    least_costly.objective = DesignObjective::kMinPower;
    least_costly.samples = problem_.samples;
    least_costly.application = problem_.application;
    least_costly.scenarios = problem_.scenarios;  // a robust set is closed under c → s·c too
    least_costly.prior_information = problem_.prior_information;  // P ⪰ 0: closed too
    const InputDesign design = Ladder(basis_, least_costly, options_).Run();
    for (SolverAttempt attempt : design.attempts) {
      attempt.variant = "least-costly power: " + attempt.variant;
      attempts_.push_back(std::move(attempt));
      seconds_ += attempts_.back().seconds;
    }
    if (design.status == SdpStatus::kOptimal) least_costly_power_ = design.power;
  }
  if (!least_costly_power_) return Verdict::kUnknown;
  const double bound = *problem_.power_bound;
  const double power = *least_costly_power_;
  if (power > bound * (1.0 + kPowerCertificateTolerance)) {
    certificate_ = "least-costly power";
    reason_ = FormatValue(bound) + " is below the least-costly power " + FormatValue(power) +
              " (input units)² that the application set needs";
    return Verdict::kCertified;
  }
  return Verdict::kRefuted;
}

Verdict Ladder::Certify(const DesignProgram& program, const SdpSolution& solution) {
  if (problem_.application && problem_.power_bound && !problem_.spectrum_bound) {
    const Verdict verdict = CertifyByLeastCostlyPower();
    if (verdict != Verdict::kUnknown) return verdict;
  }
  const double trace = InfeasibilityTraceBound(program.sdp, solution.y);
  if (trace >= kCertifiedTrace) {
    certificate_ = "Farkas certificate";
    reason_ = "no input spectrum satisfies the constraints together (a Farkas certificate, "
              "checked by foid: no feasible point of trace below " + FormatValue(trace) +
              " in the scaled program) [" + solution.message + "]";
    return Verdict::kCertified;
  }
  return Verdict::kUnknown;
}

InputDesign Ladder::Finish(InputDesign design) const {
  design.attempts = attempts_;
  design.solver_seconds = seconds_;
  design.least_costly_power = least_costly_power_;
  design.certificate = certificate_;
  if (design.solver.empty() && !attempts_.empty()) design.solver = attempts_.front().name;
  return design;
}

InputDesign Ladder::Run() {
  const int steps = options_.recover ? static_cast<int>(std::size(kLadder)) : 1;
  std::optional<std::pair<LadderStep, SdpSolution>> fallback;  // the first inaccurate point
  std::string last_message;
  bool refuted = false;
  for (int s = 0; s < steps; ++s) {
    const LadderStep& step = kLadder[s];
    SdpSolution solution = Attempt(step);
    last_message = solution.message;
    if (Accepted(solution) || (!options_.recover && Usable(solution))) {
      return Finish(Accept(step, Program(step.scale_factor), solution));
    }
    if (Usable(solution) && !fallback) fallback.emplace(step, std::move(solution));
    else if (solution.status == SdpStatus::kPrimalInfeasible && options_.recover && !refuted) {
      const Verdict verdict = Certify(Program(step.scale_factor), solution);
      if (verdict == Verdict::kCertified) {
        InputDesign design;
        design.status = SdpStatus::kPrimalInfeasible;
        design.reason = reason_;
        if (certificate_ == "least-costly power") design.field = "design.power_bound";
        design.whitened_condition_number = Program(1.0).condition_number;
        return Finish(std::move(design));
      }
      refuted = verdict == Verdict::kRefuted;
    } else if (!options_.recover) {
      InputDesign design;
      design.status = solution.status;
      design.reason = solution.message;
      design.whitened_condition_number = Program(1.0).condition_number;
      return Finish(std::move(design));
    }
  }
  if (fallback) {
    InputDesign design = DesignFromSolution(basis_, problem_,
                                            Program(fallback->first.scale_factor),
                                            fallback->second);
    design.status = SdpStatus::kInaccurate;
    design.reason = "no attempt reached full accuracy; the first inaccurate point is kept [" +
                    fallback->second.message + "]";
    design.iterations = fallback->second.iterations;
    return Finish(std::move(design));
  }
  InputDesign design;
  design.status = SdpStatus::kNumericalError;
  design.whitened_condition_number = Program(1.0).condition_number;
  design.reason = std::to_string(attempts_.size()) + " attempts found no accepted point" +
                  std::string(refuted ? " (an infeasibility claim was refuted: the "
                                        "least-costly power is within the bound)"
                                      : "") +
                  "; last: " + last_message;
  return Finish(std::move(design));
}

}  // namespace

InputDesign DesignInput(const FisherInformationBasis& basis, const InputDesignProblem& problem,
                        const DesignSolverOptions& options) {
  ValidateDesignProblem(basis, problem);
  return Ladder(basis, problem, options).Run();
}

}  // namespace foid
