#include "core/design/input_design.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <boost/math/distributions/chi_squared.hpp>

#include "core/design/design_program.h"
#include "core/design/prior_information.h"
#include "core/invalid_argument.h"

namespace foid {
namespace {

constexpr double kPrimalTolerance = 1e-6;

double MinEigenvalue(const Eigen::MatrixXd& symmetric) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(symmetric, Eigen::EigenvaluesOnly)
      .eigenvalues()(0);
}

// V'' over the free parameters of `basis`: square of their number, finite, symmetric, PSD.
void RequireHessian(const Eigen::MatrixXd& hessian, const FisherInformationBasis& basis,
                    const std::string& field) {
  const auto n = static_cast<Eigen::Index>(basis.free.size());
  Require(hessian.rows() == n && hessian.cols() == n, field,
          "must be " + std::to_string(n) + "×" + std::to_string(n) +
              " (one row and column per free parameter)");
  Require(hessian.allFinite(), field, "must be finite");
  Require((hessian - hessian.transpose()).norm() <= 1e-9 * (1.0 + hessian.norm()), field,
          "must be symmetric");
  Require(MinEigenvalue(hessian) >= -1e-9 * (1.0 + hessian.norm()), field,
          "must be positive semidefinite");
}

// The least s ≥ 0 with s·information + prior ⪰ required (λ_min is concave in s, so the set
// of such s is an interval [s*, ∞)); infinity when none up to 1e300.
double LeastSignalScale(const Eigen::MatrixXd& information, const Eigen::MatrixXd& prior,
                        const Eigen::MatrixXd& required) {
  const auto holds = [&](double s) { return MinEigenvalue(s * information + prior - required) >= 0.0; };
  if (holds(0.0)) return 0.0;
  double high = 1.0;
  while (!holds(high)) {
    if (high > 1e300) return std::numeric_limits<double>::infinity();
    high *= 2.0;
  }
  double low = high / 2.0;
  if (high == 1.0) low = 0.0;
  while (high - low > 1e-12 * high) {
    const double middle = 0.5 * (low + high);
    (holds(middle) ? high : low) = middle;
  }
  return high;
}

}  // namespace

ApplicationRequirement ScenarioApplication(const ApplicationRequirement& nominal,
                                           const ScenarioRequirement& scenario) {
  return {nominal.gamma, nominal.confidence, scenario.hessian};
}

void ValidateDesignProblem(const FisherInformationBasis& basis, const InputDesignProblem& problem) {
  Require(problem.samples >= 1 && problem.samples <= 10'000'000, "samples",
          "must be from 1 to 10^7 (got " + std::to_string(problem.samples) + ")");
  if (problem.power_bound) {
    RequireFinite(*problem.power_bound, "design.power_bound");
    Require(*problem.power_bound > 0.0, "design.power_bound",
            "must be > 0 (got " + FormatValue(*problem.power_bound) + ")");
  }
  if (problem.spectrum_bound) {
    RequireFinite(*problem.spectrum_bound, "design.spectrum_bound");
    Require(*problem.spectrum_bound > 0.0, "design.spectrum_bound",
            "must be > 0 (got " + FormatValue(*problem.spectrum_bound) + ")");
  }
  if (problem.objective == DesignObjective::kMinPower) {
    Require(problem.application.has_value(), "design.application",
            "a min-power (least-costly) design needs an application requirement");
  } else {
    Require(problem.power_bound || problem.spectrum_bound, "design.power_bound",
            std::string("an ") + ToString(problem.objective) +
                "-optimal design needs a power bound or a spectrum bound (more power is "
                "always more information)");
  }
  if (problem.application) {
    const ApplicationRequirement& app = *problem.application;
    RequireFinite(app.gamma, "design.application.gamma");
    Require(app.gamma > 0.0, "design.application.gamma",
            "must be > 0 (got " + FormatValue(app.gamma) + ")");
    RequireFinite(app.confidence, "design.application.confidence");
    Require(app.confidence > 0.0 && app.confidence < 1.0, "design.application.confidence",
            "must be in (0, 1) (got " + FormatValue(app.confidence) + ")");
    RequireHessian(app.hessian, basis, "design.application.hessian");
  }
  if (problem.prior_information.size() > 0) {
    RequirePriorInformation(problem.prior_information, static_cast<int>(basis.free.size()),
                            "design.prior_information.fim");
    // Each scenario is another model, with parameters of its own: the prior is about this one.
    Require(problem.scenarios.empty(), "design.prior_information",
            "cannot be combined with design.robust (the prior is information about the "
            "nominal model's parameters, not the scenarios')");
  }
  Require(problem.scenarios.empty() || problem.application, "design.robust",
          "needs design.application as a constraint (the scenarios extend its set)");
  for (std::size_t i = 0; i < problem.scenarios.size(); ++i) {
    const ScenarioRequirement& scenario = problem.scenarios[i];
    const std::string field = "design.robust.scenarios[" + std::to_string(i) + "]";
    Require(scenario.basis.terms.size() == basis.terms.size(), field,
            "its FIM basis must have the nominal's " + std::to_string(basis.terms.size()) +
                " terms (one per FIR coefficient)");
    RequireHessian(scenario.hessian, scenario.basis, field + ".hessian");
  }
}

double ApplicationScale(const ApplicationRequirement& requirement, int parameters) {
  const boost::math::chi_squared distribution(parameters);
  return requirement.gamma * boost::math::quantile(distribution, requirement.confidence) / 2.0;
}

ApplicationCheck CheckApplication(const FisherInformationBasis& basis, const std::vector<double>& c,
                                  long samples, const ApplicationRequirement& requirement,
                                  const Eigen::MatrixXd& prior_information) {
  return CheckApplicationInformation(FisherInformation(basis, c), c[0], samples, requirement,
                                     prior_information);
}

ApplicationCheck CheckApplicationInformation(const Eigen::MatrixXd& fim, double power, long samples,
                                             const ApplicationRequirement& requirement,
                                             const Eigen::MatrixXd& prior_information) {
  const int n = static_cast<int>(fim.rows());
  Require(requirement.hessian.rows() == n && requirement.hessian.cols() == n, "fim",
          "must match the application Hessian's size (" +
              std::to_string(requirement.hessian.rows()) + ")");
  const bool has_prior = prior_information.size() > 0;
  if (has_prior) RequirePriorInformation(prior_information, n, "prior_information");
  const Eigen::MatrixXd signal_information = static_cast<double>(samples) * fim;
  const Eigen::MatrixXd information =
      has_prior ? Eigen::MatrixXd(signal_information + prior_information) : signal_information;
  const Eigen::MatrixXd required = ApplicationScale(requirement, n) * requirement.hessian;
  ApplicationCheck check;
  check.lmi_min_eigenvalue = MinEigenvalue(information - required);
  check.satisfied = check.lmi_min_eigenvalue >= 0.0;
  const Eigen::LLT<Eigen::MatrixXd> factor(information);
  if (factor.info() != Eigen::Success || MinEigenvalue(information) <= 0.0) {
    check.margin = -1.0;
    check.power_needed = std::numeric_limits<double>::infinity();
    return check;
  }
  // μ* = 1/λ_max(L⁻¹ κV'' L⁻ᵀ) with L Lᵀ = N M.
  const Eigen::MatrixXd left = factor.matrixL().solve(required);
  const Eigen::MatrixXd reduced = factor.matrixL().solve(left.transpose());
  const double largest = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(
                             0.5 * (reduced + reduced.transpose()), Eigen::EigenvaluesOnly)
                             .eigenvalues()
                             .maxCoeff();
  const double mu = largest > 0.0 ? 1.0 / largest : std::numeric_limits<double>::infinity();
  check.margin = mu - 1.0;
  check.power_needed = largest > 0.0 ? power / mu : 0.0;
  if (has_prior) {
    check.power_needed =
        power * LeastSignalScale(signal_information, prior_information, required);
  }
  return check;
}

Eigen::MatrixXd TotalInformationPerSample(const InputDesignProblem& problem,
                                          const Eigen::MatrixXd& fim) {
  if (problem.prior_information.size() == 0) return fim;
  return fim + problem.prior_information / static_cast<double>(problem.samples);
}

void CheckDesignPoint(SdpSolution& solution) {
  if ((solution.status == SdpStatus::kOptimal || solution.status == SdpStatus::kInaccurate) &&
      solution.primal_residual > kPrimalTolerance) {
    // The residual Solve recomputed decides, at the design's tighter bound.
    solution.message += "; its point violates the constraints (residual " +
                        FormatValue(solution.primal_residual) + ")";
    solution.status = SdpStatus::kPrimalInfeasible;
  }
}

InputDesign DesignFromSolution(const FisherInformationBasis& basis,
                               const InputDesignProblem& problem, const DesignProgram& program,
                               const SdpSolution& solution) {
  InputDesign design;
  design.whitened_condition_number = program.condition_number;
  design.c = ExtractSpectrum(program, solution);
  design.power = design.c[0];
  design.fim = FisherInformation(basis, design.c);
  const Eigen::MatrixXd total = TotalInformationPerSample(problem, design.fim);
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(total);
  design.covariance_bound =
      ldlt.solve(Eigen::MatrixXd::Identity(total.rows(), total.cols())) /
      static_cast<double>(problem.samples);
  switch (problem.objective) {
    case DesignObjective::kMinPower: design.objective_value = design.power; break;
    case DesignObjective::kAOptimal: design.objective_value = design.covariance_bound.trace(); break;
    case DesignObjective::kDOptimal:
      design.objective_value = std::log(std::max(total.determinant(), 0.0));
      break;
    case DesignObjective::kEOptimal: design.objective_value = MinEigenvalue(total); break;
  }
  if (problem.application) {
    design.application = CheckApplication(basis, design.c, problem.samples, *problem.application,
                                          problem.prior_information);
    for (const ScenarioRequirement& scenario : problem.scenarios) {
      design.scenario_checks.push_back(CheckApplication(
          scenario.basis, design.c, problem.samples,
          ScenarioApplication(*problem.application, scenario)));
    }
  }
  return design;
}

InputDesign DesignInput(const FisherInformationBasis& basis, const InputDesignProblem& problem,
                        const SdpSolver& solver) {
  ValidateDesignProblem(basis, problem);
  const DesignProgram program = BuildDesignProgram(basis, problem);
  SdpSolution solution = solver.Solve(program.sdp);
  CheckDesignPoint(solution);
  const bool usable =
      solution.status == SdpStatus::kOptimal || solution.status == SdpStatus::kInaccurate;
  InputDesign design = usable ? DesignFromSolution(basis, problem, program, solution) : InputDesign{};
  design.status = solution.status;
  design.reason = solution.message;
  design.solver = solver.name();
  design.iterations = solution.iterations;
  design.solver_seconds = solution.seconds;
  design.whitened_condition_number = program.condition_number;
  design.attempts.push_back({solver.name(), "as built", solution.status, solution.iterations,
                             solution.seconds, solution.message});
  if (solution.status == SdpStatus::kPrimalInfeasible) {
    design.reason = "the backend reports that no input spectrum satisfies the constraints "
                    "(not certified: one attempt, no recovery) [" + solution.message + "]";
  }
  return design;
}

}  // namespace foid
